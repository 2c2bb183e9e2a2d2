"""Measured passage of the slow flow through the left fold, against the Airy law.

The eps-corrected limit eq:defNewrhoml assumes that the trajectory leaves the left fold at
``r^inf = r^LF + K^inf eps^(2/3)`` (eq:rinfty) and then jumps horizontally.  This module
measures where the slow flow eq:slowRealSlow2 actually crosses the middle of the jump,
``s = s^RF`` (the abscissa of the right fold, between the fold and the landing point
``s^U``), and compares the excess ``r_exit - r^LF`` with ``K^inf eps^(2/3)``; the ratio
tends to 1 where the Airy law holds and is far from it in the canard regime of
:mod:`nes_repro.theory.mechanism` (docs/mechanism.md).
"""

from __future__ import annotations

import math

import numpy as np

from nes_repro.model.errors import ParameterError
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.slow_flow import SlowFlowSystem
from nes_repro.theory.reduction import ModalReduction
from nes_repro.theory.scaling_law import fold_scaling
from nes_repro.theory.zeroth_order import fold_points

__all__ = ["fold_exit"]


def fold_exit(
    red: ModalReduction,
    rho: float,
    t_end: float = 40.0,
    dt: float = 0.02,
    r0: float = 1e-3,
) -> dict[str, float]:
    """First crossing of ``s = s^RF`` by the slow flow from a small perturbation.

    Parameters
    ----------
    red : ModalReduction
    rho : float
    t_end : float
        Horizon in slow time ``tau``.
    dt : float
        RK4 step in fast time ``T``; samples every 5 steps, ``r`` at the crossing by linear
        interpolation between the two samples around it.
    r0 : float
        Initial ``|phi1|`` (``phi2 = 0``).

    Returns
    -------
    dict
        ``r_exit`` (r at the crossing), ``r_max`` (largest r before it), ``r_LF``,
        ``r_inf`` (eq:rinfty), ``ratio = (r_exit - r^LF) / (r^inf - r^LF)``, ``tau_exit``.

    Raises
    ------
    ParameterError
        If the trajectory does not cross ``s^RF`` within the horizon (it stays on the
        left branch: a periodic regime or complete suppression).
    """
    fp = fold_points(red.mu, red.alpha)
    fs = fold_scaling(rho, red.a, red.b, red.mu, red.alpha, red.eps)
    sys_ = SlowFlowSystem.from_reduction(red, rho, "radial")
    res = simulate(
        sys_,
        sys_.initial_state(r0),
        t_end=t_end,
        dt=dt,
        sample_dt=5 * dt * red.eps,
        bound=5.0 * fp["r_LF"],
    )
    run = res.run(0)
    r, s = np.abs(run["r"]), run["s"]
    k = np.flatnonzero(s > fp["s_RF"])
    if k.size == 0 or k[0] == 0:
        raise ParameterError(
            f"the slow flow at rho={rho:.6g} does not jump to the right branch within tau={t_end}"
        )
    i = int(k[0])
    w = (fp["s_RF"] - s[i - 1]) / (s[i] - s[i - 1])
    r_exit = float(r[i - 1] + w * (r[i] - r[i - 1]))
    excess = fs.r_inf - fp["r_LF"]
    return {
        "r_exit": r_exit,
        "r_max": float(r[:i].max()),
        "r_LF": fp["r_LF"],
        "r_inf": fs.r_inf,
        "ratio": (r_exit - fp["r_LF"]) / excess if math.isfinite(excess) and excess != 0 else math.nan,
        "tau_exit": float(run["tau"][i]),
    }
