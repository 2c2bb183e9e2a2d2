"""The single-mode reduction's premise: the other modes decay much faster than the slow flow.

The reduction of Section 2 keeps the critical pair of the primary and drops the other modes'
contributions (LaTeX L290).  They respond to the NES force, which the full-order model keeps;
that response is negligible only when they relax much faster than the slowly modulated
critical mode.  :func:`other_modes_decay` measures it; :func:`nes_repro.theory.mechanism.check_reduction`
uses it as the condition ``"single_mode"`` of the paper's mechanism.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

__all__ = ["MODE_DECAY_MIN", "other_modes_decay", "with_single_mode"]

#: Smallest decay rate of every non-critical mode, in units of the critical mode's slow
#: rate ``eps omega``, for which the single-mode reduction is used.  The reduction slaves
#: those modes to the critical one; they follow the slowly modulated NES force
#: adiabatically only when they relax much faster than the modulation, and the full-order
#: limit departs from the slow flow's as the ratio falls: the lightly damped 3-link column
#: of docs/design.md section 3.3 (second mode at a ratio of about 25 at eps = 0.005) is 7 %
#: off, the shipped structures at ratios of 42 and more are within 2 % of the slow flow
#: once the first-harmonic floor is removed (benchmarks/design_textbook.py).  Ziegler's
#: pendulum (ratio 13.1) is off by -9 % to +14 %, but that is mostly the coefficient drift
#: of its flat eigenvalue curve (:mod:`nes_repro.theory.coefficient_drift`: within 1.5 % of
#: the simulation), so it does not measure this threshold.
MODE_DECAY_MIN = 40.0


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

    from nes_repro.model.errors import ParameterError
    from nes_repro.theory.reduction import state_matrix

    primary = red.primary
    if primary.n_dof < 2:
        return math.inf, math.inf, float(red.sigma_hopf)
    s0 = float(red.sigma_hopf)
    rho = float(rho_ref) if rho_ref is not None and math.isfinite(rho_ref) else 1.0
    try:
        s1 = float(red.sigma(rho))
    except ParameterError:
        s1 = float(primary.sigma_range[1])
    worst, where = math.inf, s0
    for sg in np.linspace(s0, s1, n_sigma):
        ev = np.linalg.eigvals(state_matrix(primary, float(sg)))
        ev = ev[np.argsort(-ev.real)]
        other = ev[2:]  # the critical pair first (complex conjugates share the real part)
        d = float(np.min(-other.real))
        if d < worst:
            worst, where = d, float(sg)
    return worst / (red.eps * red.omega), worst, where


def with_single_mode(chk: Any, red) -> Any:
    """A :class:`~nes_repro.theory.mechanism.MechanismCheck` with the condition ``"single_mode"``.

    The other modes must decay at least :data:`MODE_DECAY_MIN` times faster than
    ``eps omega`` up to ``chk.rho_ref``; where they do not, the check fails with the reason.
    """
    ratio, decay, where = other_modes_decay(red, chk.rho_ref)
    ok = ratio >= MODE_DECAY_MIN
    reasons = list(chk.reasons)
    if not ok:
        unit = red.eps * red.omega
        reasons.append(
            "paper mechanism does not apply: the single-mode reduction's premise fails: another "
            f"mode decays at only {decay / unit:.3g} eps omega ({red.primary.parameter_name}="
            f"{where:.5g}, Re lambda={-decay:.4g}), less than {MODE_DECAY_MIN:g} eps omega (the "
            f"slow time scale) up to rho={chk.rho_ref:.6g}; its response to the NES is not negligible"
        )
    return replace(
        chk,
        applies=chk.applies and ok,
        conditions={**chk.conditions, "single_mode": ok},
        reasons=reasons,
        extra={**chk.extra, "mode_decay_ratio": ratio},
    )
