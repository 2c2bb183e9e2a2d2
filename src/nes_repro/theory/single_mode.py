"""The single-mode reduction's premise: the other modes stay far from the critical one.

The reduction of Section 2 keeps the critical pair of the primary and drops the other modes'
contributions (LaTeX L290).  They respond to the NES force, which the full-order model keeps.
That force oscillates at the critical frequency, ``lambda_1 ~ j omega``, slowly modulated on
the time scale ``1 / (eps omega)``; mode ``k`` answers it through ``1 / (lambda_1 - lambda_k)``,
while the critical mode's own answer, resonant, scales as ``1 / (eps omega)``.  The dropped
response is therefore ``eps omega / |lambda_1 - lambda_k|`` of the kept one: small when every
other eigenvalue is far from the critical one, in decay rate *or* in frequency.
:func:`other_modes_separation` measures that distance; :func:`nes_repro.theory.mechanism.check_reduction`
uses it as the condition ``"single_mode"`` of the paper's mechanism.
:func:`other_modes_decay` (the decay rate alone) is kept as information: a lightly damped
mode far from the critical frequency does not break the reduction.
"""

from __future__ import annotations

import math
from typing import Any

__all__ = [
    "MODE_SEPARATION_MIN",
    "other_modes_decay",
    "other_modes_separation",
    "with_single_mode",
]

#: Smallest distance ``min_k |lambda_k - lambda_1|`` of every non-critical eigenvalue from
#: the critical one, in units of the slow rate ``eps omega``, for which the single-mode
#: reduction is used: the dropped response is at most about ``1 / ratio`` of the kept one
#: (module docstring), so 20 bounds it by the 5 % tolerance of a design's self-check.  The
#: bound is conservative: once the coefficient drift is taken out
#: (:mod:`nes_repro.theory.coefficient_drift`), the converged full-order limits at the
#: theory's optimum of the SI structures and the wing lie within 3.5 % of the drifted law at
#: ratios from 3 to 324
#: (docs/design.md, "The single-mode premise, measured"; ``benchmarks/units_invariance.py
#: --premise``).  The decay rate alone does not order these cases (the tower, whose other
#: mode decays at only 6.3 eps omega, is within 1 %).
MODE_SEPARATION_MIN = 20.0


def other_modes_decay(red, rho_ref: float, n_sigma: int = 5) -> tuple[float, float, float]:
    """Slowest decay of the non-critical modes from the Hopf point to ``rho_ref``.

    The eigenvalues of the bare primary's state matrix (eq:matA) are computed at
    ``n_sigma`` values of the parameter evenly spaced from ``sigma_Hopf`` to the value at
    ``rho_ref`` (eq:rhodef inverted; the end of the file's range if ``rho_ref`` lies
    beyond it); the pair with the largest real part is the critical one.

    Returns
    -------
    (ratio, decay, sigma) : tuple of float
        ``decay = min -Re lambda_k`` over the other modes, the sigma where it is reached,
        and ``ratio = decay / (eps omega)`` (``inf`` for a 1-DOF primary).
    """
    import numpy as np

    from nes_repro.model.structure import state_matrix

    primary = red.primary
    if primary.n_dof < 2:
        return math.inf, math.inf, float(red.sigma_hopf)
    s0 = float(red.sigma_hopf)
    worst, where = math.inf, s0
    for sg in np.linspace(s0, _sigma_at(red, rho_ref), n_sigma):
        ev = np.linalg.eigvals(state_matrix(primary, float(sg)))
        ev = ev[np.argsort(-ev.real)]
        other = ev[2:]  # the critical pair first (complex conjugates share the real part)
        d = float(np.min(-other.real))
        if d < worst:
            worst, where = d, float(sg)
    return worst / (red.eps * red.omega), worst, where


def other_modes_separation(red, rho_ref: float, n_sigma: int = 5) -> tuple[float, float, float]:
    """Smallest distance of the other eigenvalues from the critical one, Hopf point to ``rho_ref``.

    The eigenvalues of the bare primary's state matrix (eq:matA) are computed at ``n_sigma``
    values of the parameter evenly spaced from ``sigma_Hopf`` to the value at ``rho_ref`` (the
    end of the file's range if ``rho_ref`` lies beyond it); the critical eigenvalue is the
    one of largest real part with ``Im > 0``, and it and its conjugate are left out.

    Returns
    -------
    (ratio, distance, sigma) : tuple of float
        ``distance = min_k |lambda_k - lambda_1|`` over the other eigenvalues and the sampled
        parameter values, the sigma where it is reached, and ``ratio = distance / (eps omega)``
        (``inf`` for a 1-DOF primary).
    """
    import numpy as np

    from nes_repro.model.structure import state_matrix

    primary = red.primary
    if primary.n_dof < 2:
        return math.inf, math.inf, float(red.sigma_hopf)
    worst, where = math.inf, float(red.sigma_hopf)
    for sg in np.linspace(float(red.sigma_hopf), _sigma_at(red, rho_ref), n_sigma):
        ev = np.linalg.eigvals(state_matrix(primary, float(sg)))
        upper = np.flatnonzero(ev.imag > 1e-12)
        i = upper[np.argmax(ev.real[upper])]
        j = int(np.argmin(np.abs(ev - np.conj(ev[i]))))  # its conjugate
        other = np.delete(ev, [i, j])
        d = float(np.min(np.abs(other - ev[i])))
        if d < worst:
            worst, where = d, float(sg)
    return worst / (red.eps * red.omega), worst, where


def _sigma_at(red, rho_ref: float | None) -> float:
    from nes_repro.model.errors import ParameterError

    rho = float(rho_ref) if rho_ref is not None and math.isfinite(rho_ref) else 1.0
    try:
        return float(red.sigma(rho))
    except ParameterError:
        return float(red.primary.sigma_range[1])


def with_single_mode(chk: Any, red) -> Any:
    """A :class:`~nes_repro.theory.mechanism.MechanismCheck` with the condition ``"single_mode"``.

    Every other eigenvalue must lie at least :data:`MODE_SEPARATION_MIN` times ``eps omega``
    from the critical one up to ``chk.rho_ref`` (:func:`other_modes_separation`); where one
    does not, the check fails with the reason.  The decay ratio of
    :func:`other_modes_decay` is reported beside it.
    """
    ratio, dist, where = other_modes_separation(red, chk.rho_ref)
    decay_ratio = other_modes_decay(red, chk.rho_ref)[0]
    ok = ratio >= MODE_SEPARATION_MIN
    reason = None
    if not ok:
        reason = (
            "paper mechanism does not apply: the single-mode reduction's premise fails: another "
            f"eigenvalue lies only {ratio:.3g} eps omega from the critical one "
            f"({red.primary.parameter_name}={where:.5g}, |lambda_k - lambda_1|={dist:.4g}), less than "
            f"{MODE_SEPARATION_MIN:g} eps omega up to rho={chk.rho_ref:.6g}; its response to the NES "
            f"may be up to about {1 / ratio:.0%} of the critical mode's"
        )
    return chk.with_condition(
        "single_mode", ok, reason, mode_separation_ratio=ratio, mode_decay_ratio=decay_ratio
    )
