"""The same structure written in other units: :func:`scaled_copy`.

A structure file may use any consistent units.  Writing time in a unit ``c`` times smaller
(``t' = c t``: seconds -> 1/c seconds) multiplies every frequency by ``c``: the damping
matrices ``C~_k`` by ``c``, the stiffness matrices ``K~_k`` by ``c**2``, the NES cubic
stiffness ``xi_h`` by ``c**2`` and its damping ``eta_h`` by ``c`` (``mu = eta_h / omega`` does
not change).  Writing every degree of freedom in a unit ``L`` times smaller
(``x' = L x``: metres -> millimetres, ``L = 1000``) leaves the linear primary unchanged and
divides ``xi_h`` by ``L**2`` (the force ``k~_h w~^3`` is the same).  The bifurcation
parameter keeps its unit, so the copy's limit ``sigma`` is the original's: an answer that
moves under :func:`scaled_copy` depends on the units, which it must not (docs/design.md).
"""

from __future__ import annotations

from dataclasses import replace

from nes_repro.model.errors import check_positive
from nes_repro.model.structure_spec import StructureSpec

__all__ = ["scaled_copy"]


def scaled_copy(spec: StructureSpec, time: float = 1.0, length: float = 1.0) -> StructureSpec:
    """``spec`` with time measured in a unit ``time`` times smaller, lengths ``length`` times.

    Parameters
    ----------
    spec : StructureSpec
        The structure and its NES attachment.
    time : float
        ``c`` of ``t' = c t``: every angular frequency of the copy is ``c`` times the original's.
    length : float
        ``L`` of ``x' = L x`` for every degree of freedom (and the NES displacement).

    Returns
    -------
    StructureSpec
        The copy; ``data`` (the parsed file) is dropped: its constants are the original's.
    """
    c = check_positive("time", time)
    L = check_positive("length", length)
    p = spec.primary
    primary = replace(
        p,
        damping=tuple(c * d for d in p.damping),
        stiffness=tuple(c * c * k for k in p.stiffness),
        cubic=None if p.cubic is None else c * c * p.cubic / (L * L),
        name=f"{p.name} (time x{c:g}, length x{L:g})",
    )
    return replace(spec, primary=primary, xi_h=spec.xi_h * c * c / (L * L), data=None)
