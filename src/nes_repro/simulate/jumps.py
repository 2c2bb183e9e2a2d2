"""Jump and landing points of relaxation oscillations, and the eps^(2/3) law (section 4).

Definitions (on a slow-flow trajectory ``(tau, r, s)``, fold points of eq:rNrm)
-----------------------------------------------------------------------------
A *jump* is an upward crossing of ``s_mid = (s^LF + s^RF)/2``: between the two fold
abscissas the critical manifold is repelling (eq:RealCMa), so a trajectory there is in
its fast epoch.  For each jump:

``r_jump`` (the jump point)
    ``r`` at the last upward crossing of ``s = s^LF`` before the jump: the point where
    the trajectory passes the fold abscissa and leaves the left attracting branch (for
    ``s > s^LF`` the manifold is repelling).  In the normal form eq:slowRealSlow3 this
    is ``q_a = 0``, whose Airy prediction is ``r^0 = r^LF + K^0 eps^(2/3)`` (eq:0Aip).
``r_mid``
    ``r`` at the ``s_mid`` crossing itself, the middle of the fast jump; the Airy
    prediction of the escape (``q_a -> inf``) is ``r^inf = r^LF + K^inf eps^(2/3)``
    (eq:0Ai, eq:rinfty).  ``r`` changes only by O(eps) during the fast epoch.
``r_land``
    ``r`` where the trajectory first reaches the right attracting branch after the
    jump: the first crossing of ``H(s) = r`` with ``s > s^RF`` (eq:RealCMa), i.e. the
    arrival point that section 4.3 approximates by ``r^inf`` (zeroth order:
    ``r^LF``, arrival at ``s^U``).

All crossings are located by linear interpolation between samples.  The exponent of
``r_jump - r^LF`` (and of ``r_mid - r^LF``) over eps is measured by a least-squares
fit in log-log coordinates (:func:`fit_power_law`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from nes_repro.model.errors import ParameterError
from nes_repro.theory.zeroth_order import check_mu, critical_manifold, fold_points

__all__ = [
    "JumpEvent",
    "PowerLawFit",
    "JumpScaling",
    "detect_jumps",
    "fit_power_law",
    "measure_jump_scaling",
]


@dataclass(frozen=True)
class JumpEvent:
    """One left-to-right jump of a relaxation oscillation (slow time ``tau``)."""

    tau_jump: float
    r_jump: float
    tau_mid: float
    r_mid: float
    tau_land: float
    r_land: float
    s_land: float


def _cross(t: np.ndarray, x: np.ndarray, g: np.ndarray, i: int) -> tuple[float, float]:
    """Linear interpolation of ``(t, x)`` where ``g`` crosses 0 between ``i`` and ``i+1``."""
    d = g[i + 1] - g[i]
    w = 0.0 if d == 0 else -g[i] / d
    return t[i] + w * (t[i + 1] - t[i]), x[i] + w * (x[i + 1] - x[i])


def detect_jumps(tau: np.ndarray, r: np.ndarray, s: np.ndarray, mu: float, alpha: float) -> list[JumpEvent]:
    """All left-to-right jumps of a slow-flow trajectory (see the module docstring).

    Parameters
    ----------
    tau, r, s : (n,) arrays
        Samples of the trajectory (``r`` is taken in absolute value: the radial form
        of eq:slowRealSlow2 has a signed ``r``).
    mu, alpha : float
        NES parameters; ``0 < mu < 1/sqrt(3)`` (eq:rocond).

    Returns
    -------
    list of JumpEvent
        Jumps whose landing was found before the end of the samples (a jump whose
        landing is not reached is dropped).
    """
    check_mu(mu)
    tau = np.asarray(tau, dtype=float)
    r = np.abs(np.asarray(r, dtype=float))
    s = np.asarray(s, dtype=float)
    if not (tau.shape == r.shape == s.shape) or tau.ndim != 1:
        raise ParameterError("tau, r, s must be 1-D arrays of equal length")
    fp = fold_points(mu, alpha)
    s_LF, s_RF = fp["s_LF"], fp["s_RF"]
    s_mid = 0.5 * (s_LF + s_RF)
    g_mid = s - s_mid
    g_lf = s - s_LF
    g_land = np.asarray(critical_manifold(s, mu, alpha)) - r
    up_mid = np.flatnonzero((g_mid[:-1] < 0) & (g_mid[1:] >= 0))
    up_lf = np.flatnonzero((g_lf[:-1] < 0) & (g_lf[1:] >= 0))
    land = np.flatnonzero((g_land[:-1] < 0) & (g_land[1:] >= 0) & (s[1:] > s_RF))
    events: list[JumpEvent] = []
    for i in up_mid:
        before = up_lf[up_lf <= i]
        if before.size == 0:
            continue
        j = before[-1]
        after = land[land >= i]
        if after.size == 0:
            continue
        k = after[0]
        t_jump, r_jump = _cross(tau, r, g_lf, j)
        t_mid, r_mid = _cross(tau, r, g_mid, i)
        t_land, r_land = _cross(tau, r, g_land, k)
        _, s_land = _cross(tau, s, g_land, k)
        events.append(JumpEvent(t_jump, r_jump, t_mid, r_mid, t_land, r_land, s_land))
    return events


@dataclass(frozen=True)
class PowerLawFit:
    """Least-squares fit ``y = C x^p`` in log-log coordinates.

    Attributes
    ----------
    exponent, exponent_stderr : float
        ``p`` and its standard error.
    prefactor : float
        ``C``.
    max_log_residual : float
        Largest ``|log y - log(C x^p)|``.
    """

    exponent: float
    exponent_stderr: float
    prefactor: float
    max_log_residual: float


def fit_power_law(x: Sequence[float], y: Sequence[float]) -> PowerLawFit:
    """Fit ``y = C x^p`` (``x, y > 0``) by linear least squares on ``(log x, log y)``."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.shape != y.shape or x.size < 3:
        raise ParameterError("fit_power_law needs at least 3 (x, y) pairs of equal length")
    if np.any(~np.isfinite(x)) or np.any(~np.isfinite(y)) or np.any(x <= 0) or np.any(y <= 0):
        raise ParameterError("fit_power_law needs finite, positive x and y")
    lx, ly = np.log(x), np.log(y)
    A = np.column_stack([lx, np.ones_like(lx)])
    coef, *_ = np.linalg.lstsq(A, ly, rcond=None)
    res = ly - A @ coef
    dof = max(x.size - 2, 1)
    sigma2 = float(res @ res) / dof
    cov = sigma2 * np.linalg.inv(A.T @ A)
    return PowerLawFit(
        exponent=float(coef[0]),
        exponent_stderr=float(math.sqrt(cov[0, 0])),
        prefactor=float(math.exp(coef[1])),
        max_log_residual=float(np.max(np.abs(res))),
    )


@dataclass(frozen=True)
class JumpScaling:
    """First-jump measurements over eps and their power-law fits.

    Attributes
    ----------
    eps : (m,) array
    r_jump, r_mid, r_land : (m,) arrays
        Measured on the first jump of each run (:func:`detect_jumps`).
    r_LF : float
    r0_pred, rinf_pred : (m,) arrays
        Airy-law predictions ``r^0``, ``r^inf`` (``nes_repro.theory.scaling_law.fold_scaling``).
    fit_jump, fit_mid : PowerLawFit
        Fits of ``r_jump - r^LF`` and ``r_mid - r^LF`` against eps.
    rho, mu, alpha : float
    variant : str
        Slow-flow variant integrated.
    dt : float
        RK4 step (fast time).
    """

    eps: np.ndarray
    r_jump: np.ndarray
    r_mid: np.ndarray
    r_land: np.ndarray
    r_LF: float
    r0_pred: np.ndarray
    rinf_pred: np.ndarray
    fit_jump: PowerLawFit
    fit_mid: PowerLawFit
    rho: float
    mu: float
    alpha: float
    variant: str
    dt: float

    def landing_errors(self) -> dict[str, np.ndarray]:
        """``|r_land - r^inf|`` and ``|r_land - r^LF|`` (Fig. 5's comparison)."""
        return {
            "vs_rinf": np.abs(self.r_land - self.rinf_pred),
            "vs_rLF": np.abs(self.r_land - self.r_LF),
        }


def measure_jump_scaling(
    a: complex,
    b: complex,
    mu: float,
    alpha: float,
    rho: float,
    eps_values: Sequence[float],
    variant: str = "radial",
    r_init: float = 0.04,
    s_init: float = 0.15,
    t_end: float = 4.0,
    dt: float = 0.05,
    n_samples: int = 40000,
) -> JumpScaling:
    """Measure the first jump of the slow flow for each eps and fit the exponents.

    Every run starts at ``(s, r) = (s_init, r_init)``, ``Delta = 0`` (the initial
    condition of Fig. 5) and is integrated over ``t_end`` slow-time units (enough for
    the first relaxation cycle when ``f^LF > 0``) with the RK4 step ``dt`` in fast
    time; ``n_samples`` samples per run are kept (a fast-time sampling interval of
    ``t_end / (eps n_samples)``, at most ``dt``-granular).

    Parameters
    ----------
    a, b : complex
        Slow-flow coefficients.
    mu, alpha, rho : float
        NES parameters and the (fixed) generalised bifurcation parameter.
    eps_values : sequence of float
    variant : {"radial", "complex"}
        ``"radial"`` is eq:slowRealSlow2, from which the scaling law is derived.

    Returns
    -------
    JumpScaling

    Raises
    ------
    ParameterError
        If a run shows no complete jump (``f^LF <= 0``: the trajectory stops on the
        left branch, or ``t_end`` too short).
    """
    from nes_repro.simulate.integrate import simulate
    from nes_repro.simulate.slow_flow import SlowFlowSystem
    from nes_repro.theory.scaling_law import fold_scaling

    check_mu(mu)
    eps_values = np.asarray(eps_values, dtype=float)
    if eps_values.ndim != 1 or eps_values.size < 3 or np.any(eps_values <= 0):
        raise ParameterError("eps_values must hold at least 3 positive values")
    systems = [SlowFlowSystem(a, b, mu, alpha, e, rho, variant) for e in eps_values]
    y0 = systems[0].initial_state(r_init, s_init)
    sample_dt = [max(dt * e, t_end / n_samples) for e in eps_values]
    res = simulate(systems, y0, t_end=t_end, dt=dt, sample_dt=sample_dt, time="slow")
    fp = fold_points(mu, alpha)
    rj, rm, rd, p0, pinf = [], [], [], [], []
    for k, e in enumerate(eps_values):
        run = res.run(k)
        ev = detect_jumps(run["tau"], run["r"], run["s"], mu, alpha)
        if not ev:
            raise ParameterError(
                f"eps={e:g}: no complete left-to-right jump within t_end={t_end} "
                f"(rho={rho}, f^LF may be <= 0)"
            )
        rj.append(ev[0].r_jump)
        rm.append(ev[0].r_mid)
        rd.append(ev[0].r_land)
        fs = fold_scaling(rho, a, b, mu, alpha, e)
        p0.append(fs.r0)
        pinf.append(fs.r_inf)
    rj, rm, rd = np.array(rj), np.array(rm), np.array(rd)
    r_LF = fp["r_LF"]
    return JumpScaling(
        eps=eps_values,
        r_jump=rj,
        r_mid=rm,
        r_land=rd,
        r_LF=r_LF,
        r0_pred=np.array(p0),
        rinf_pred=np.array(pinf),
        fit_jump=fit_power_law(eps_values, rj - r_LF),
        fit_mid=fit_power_law(eps_values, rm - r_LF),
        rho=float(rho),
        mu=float(mu),
        alpha=float(alpha),
        variant=variant,
        dt=float(dt),
    )
