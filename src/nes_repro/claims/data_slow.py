"""Data for the claims first listed as not checkable (rule ``claims_data``).

* the slow flow with and without the O(eps) terms of eq:slowcomplexb (footnote of section 3.1):
  regimes on either side of the slow-flow limit;
* the slow flow where s^e_2 > s^U holds or fails (section 3.5): bounded or growing;
(the slow parts of Fig. 5 and the full-order regimes on either side of the limit of Fig. 6:
:mod:`nes_repro.claims.data_figures`).

Each function returns a self-describing dataset (coordinates named for what they sweep, units,
long names, the equation and parameters in ``attrs``); the rule writes it with provenance.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass

import numpy as np
import xarray as xr

from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.simulate.regimes import classify_run
from nes_repro.simulate.slow_flow import SlowFlowSystem
from nes_repro.theory.first_order_terms import first_order_terms
from nes_repro.theory.reduction import ModalReduction
from nes_repro.theory.scaling_law import rho_eps_U
from nes_repro.theory.zeroth_order import (
    fixed_points,
    fold_points,
    mitigation_limit_zeroth_order,
    s_up,
)

__all__ = [
    "BracketPoints",
    "Se2Settings",
    "nearest_simulated_mu",
    "bracket_rho",
    "side_coord",
    "coord",
    "eps_terms_dataset",
    "se2_bound_dataset",
]

#: Step factors of the repeated runs: a label that changes with the step is undecided.
STEP_FACTORS = (1.0, 0.5)


@dataclass(frozen=True)
class BracketPoints:
    """Points on either side of a simulated limit band (config ``claims_data.eps_terms`` and
    ``claims_data.limit_regimes``): ``rho_factor[0]`` x the band's lower end and
    ``rho_factor[1]`` x its upper end, at the simulated mu nearest to each target ``mu``."""

    eps: tuple[float, ...]
    mu: tuple[float, ...]
    rho_factor: tuple[float, float]


@dataclass(frozen=True)
class Se2Settings:
    """``claims_data.se2_bound``: rho = factor x min(rho*_0, rho^U_eps) below, x rho*_0 above."""

    eps: float
    mu: tuple[float, ...]
    below: tuple[float, ...]
    above: tuple[float, ...]


def nearest_simulated_mu(simulated: Sequence[float], targets: Sequence[float]) -> list[int]:
    """Indices of the simulated mu nearest to each target, without repeats, in grid order."""
    sim = np.asarray(simulated, dtype=float)
    return sorted({int(np.argmin(np.abs(sim - t))) for t in targets})


def coord(values, long_name: str, units: str = "1") -> tuple:
    """``(values, attrs)`` of a dataset coordinate (float values, long name and units)."""
    return (np.asarray(values, dtype=float), {"long_name": long_name, "units": units})


def _regimes(runs: list[tuple[SlowFlowSystem, np.ndarray, float, float]], st: LimitSettings) -> np.ndarray:
    """Regimes of slow-flow runs ``(system, y0, bound, step scale)`` over the limit search's
    horizon (slow time), at each of :data:`STEP_FACTORS`: array ``(step, run)``."""
    out = []
    for k in STEP_FACTORS:
        res = simulate(
            [r[0] for r in runs],
            np.array([r[1] for r in runs]),
            t_end=st.t_end,
            dt=[k * st.dt * r[3] for r in runs],
            bound=[r[2] for r in runs],
            raise_on_nonfinite=False,
        )
        out.append([classify_run(res, b).regime for b in range(len(runs))])
    return np.array(out, dtype=object)


def _pair(red: ModalReduction, eps: float, rho: float, st: LimitSettings) -> list[tuple]:
    """eq:slowcomplex2 and the slow flow keeping the O(eps) terms, as runs of :func:`_regimes`.

    The second is eq:slowcomplex2 with the equivalent coefficients
    (:meth:`~nes_repro.theory.first_order_terms.FirstOrderTerms.effective`): its time is
    ``nu T`` (the step scales with ``nu``, the slow time is the same) and its ``phi1`` is
    ``g/nu`` times the original (the initial state and the bound scale with it).
    """
    a, b, mu, alpha = red.a, red.b, red.mu, red.alpha
    bound = st.bound_factor * max(fold_points(mu, alpha)["r_LF"], st.r0)
    plain = SlowFlowSystem(a, b, mu, alpha, eps, rho, "complex")
    y0 = plain.initial_state(st.r0, st.s0)
    eff = first_order_terms(red).effective(a, b, mu, alpha, eps)
    kept = SlowFlowSystem(eff.a, eff.b, eff.mu, eff.alpha, eff.eps, rho, "complex")
    z = eff.phi1_factor * complex(y0[0], y0[1])
    y0k = np.array([z.real, z.imag, y0[2], y0[3]])
    return [(plain, y0, bound, 1.0), (kept, y0k, bound * abs(eff.phi1_factor), eff.time_factor)]


def bracket_rho(
    sweeps: dict[float, xr.Dataset], pts: BracketPoints
) -> tuple[list[int], np.ndarray, np.ndarray]:
    """``(indices, mu, rho)`` of :class:`BracketPoints` on the sweeps ``{eps: dataset}``.

    The simulated mu nearest to ``pts.mu`` (:func:`nearest_simulated_mu`; the sweeps at the
    eps of ``pts`` share their mu grid) and ``rho[eps, mu, side]`` = ``rho_factor`` x the
    band's ends (``rho_lo``, ``rho_hi``).
    """
    ref = sweeps[pts.eps[0]]
    idx = nearest_simulated_mu(ref.mu.values, pts.mu)
    mus = ref.mu.values[idx].astype(float)
    rho = np.empty((len(pts.eps), len(idx), 2))
    for i, e in enumerate(pts.eps):
        sw = sweeps[e]
        if not np.allclose(sw.mu.values[idx], mus, rtol=1e-12):
            raise ValueError(
                f"the {sw.attrs.get('system')} sweeps at eps = {pts.eps} do not share their mu grid"
            )
        rho[i, :, 0] = pts.rho_factor[0] * sw.rho_lo.values[idx]
        rho[i, :, 1] = pts.rho_factor[1] * sw.rho_hi.values[idx]
    return idx, mus, rho


def side_coord() -> tuple:
    """The ``side`` coordinate: below or above a limit band."""
    return ("side", np.array(["below", "above"], dtype=object), {"long_name": "side of the limit band"})


def eps_terms_dataset(
    reduction_of_mu: Callable[[float], ModalReduction],
    sweeps: dict[float, xr.Dataset],
    pts: BracketPoints,
    st: LimitSettings,
) -> xr.Dataset:
    """Regimes of eq:slowcomplex2 and of eq:slowcomplex with its O(eps) terms (footnote, l. 377).

    Parameters
    ----------
    reduction_of_mu : callable
        ``mu -> ModalReduction`` of the wing with that NES damping.
    sweeps : dict
        The slow-flow limit sweeps of Fig. 6 by eps.
    pts : BracketPoints
        eps, target mu and rho factors (:func:`bracket_rho`).
    st : LimitSettings
        The slow-flow search's protocol (initial state, horizon, step, bound), used by both flows
        in the complex form.

    Returns
    -------
    xarray.Dataset
        ``rho[eps, mu, side]`` and ``regime[step, eps, mu, side, flow]`` (:data:`STEP_FACTORS`;
        flow ``dropped``: eq:slowcomplex2, ``kept``: with the O(eps) terms).
    """
    _, mus, rho = bracket_rho(sweeps, pts)
    runs = []
    for i, e in enumerate(pts.eps):
        for j, m in enumerate(mus):
            red = reduction_of_mu(float(m))
            for r in rho[i, j]:
                runs += _pair(red, float(e), float(r), st)
    reg = _regimes(runs, st).reshape(len(STEP_FACTORS), len(pts.eps), len(mus), 2, 2)
    flows = "O(eps) terms of eq:slowcomplexb dropped (eq:slowcomplex2) or kept"
    return xr.Dataset(
        {
            "rho": (
                ("eps", "mu", "side"),
                rho,
                {"long_name": "generalised bifurcation parameter", "units": "1"},
            ),
            "regime": (
                ("step", "eps", "mu", "side", "flow"),
                reg,
                {"long_name": "regime (nes_repro.simulate.regimes)"},
            ),
        },
        coords={
            "eps": ("eps", *coord(pts.eps, "small parameter eps")),
            "mu": ("mu", *coord(mus, "NES damping mu (simulated mu of the slow-flow sweep)")),
            "side": side_coord(),
            "flow": ("flow", np.array(["dropped", "kept"], dtype=object), {"long_name": flows}),
            "step": ("step", *coord(STEP_FACTORS, "RK4 step / limit-search step")),
        },
        attrs={"rho_factor": list(pts.rho_factor), "search": json_settings(st), "variant": "complex"},
    )


def json_settings(st: LimitSettings) -> str:
    """The run protocol as JSON (a dataset attribute)."""
    import json

    return json.dumps(asdict(st), sort_keys=True)


def se2_points(red: ModalReduction, eps: float, st: Se2Settings) -> list[tuple[float, bool, float]]:
    """``(rho, condition, s^e_2)`` of section 3.5's mechanism at one mu.

    rho = ``st.below`` x min(rho*_0, rho^U_eps) and ``st.above`` x rho*_0 (eq:laidNES,
    defNewrhoml); the condition is the zeroth-order one: s^e_2 (eqPFSFb) exists and
    exceeds s^U (eq:N2).
    """
    a, b, mu, alpha = red.a, red.b, red.mu, red.alpha
    rho0 = mitigation_limit_zeroth_order(a, b, mu)
    low = min(rho0, rho_eps_U(a, b, mu, alpha, eps))
    out = []
    for rho in [f * low for f in st.below] + [f * rho0 for f in st.above]:
        s2 = fixed_points(rho, a, b, mu, alpha)[1]
        out.append((float(rho), bool(math.isfinite(s2) and s2 > s_up(mu, alpha)), float(s2)))
    return out


def _late_max(tau: np.ndarray, x: np.ndarray, tau_from: float) -> float:
    """Largest ``x`` after ``tau_from`` (nan when the run stopped before)."""
    sel = x[tau > tau_from]
    return float(np.max(sel)) if sel.size else math.nan


def _se2_runs(systems: list[SlowFlowSystem], bounds: list[float], search: LimitSettings) -> tuple[list, list]:
    """Per step of :data:`STEP_FACTORS`: reached the bound (0/1), largest s after half the horizon."""
    y0 = systems[0].initial_state(search.r0, search.s0)
    blew, s_late = [], []
    for k in STEP_FACTORS:
        res = simulate(
            systems,
            y0,
            t_end=search.t_end,
            dt=k * search.dt,
            sample_dt=0.01,
            bound=bounds,
            raise_on_nonfinite=False,
        )
        blew.append([int(classify_run(res, b).regime == "no_mitigation") for b in range(len(systems))])
        s_late.append(
            [_late_max(res.run(b)["tau"], res.run(b)["s"], search.t_end / 2) for b in range(len(systems))]
        )
    return blew, s_late


def se2_bound_dataset(
    reduction_of_mu: Callable[[float], ModalReduction], st: Se2Settings, search: LimitSettings
) -> xr.Dataset:
    """eq:slowRealSlow2 where s^e_2 > s^U holds or fails (section 3.5, LaTeX line 565).

    Parameters
    ----------
    reduction_of_mu : callable
        ``mu -> ModalReduction`` of the wing with that NES damping (a, b, alpha).
    st : Se2Settings
        eps, mu and the rho factors (:func:`se2_points`).
    search : LimitSettings
        The Fig. 6 slow-flow protocol: radial form, initial state, horizon, step, and the bound
        ``bound_factor r^LF``.

    Returns
    -------
    xarray.Dataset
        Over ``(mu, point)``: rho, the zeroth-order condition, s^e_2, s^U; over
        ``(step, mu, point)`` (:data:`STEP_FACTORS`): whether the run reached the bound and its
        largest ``s`` over the second half of the horizon.
    """
    rows, systems, bounds = [], [], []
    for m in st.mu:
        red = reduction_of_mu(float(m))
        for rho, cond, s2 in se2_points(red, st.eps, st):
            rows.append((rho, cond, s2, s_up(red.mu, red.alpha)))
            systems.append(SlowFlowSystem(red.a, red.b, red.mu, red.alpha, st.eps, rho, "radial"))
            bounds.append(search.bound_factor * max(fold_points(red.mu, red.alpha)["r_LF"], search.r0))
    blew, s_late = _se2_runs(systems, bounds, search)
    sh = (len(st.mu), len(st.below) + len(st.above))
    rows = np.array(rows)
    grid, runs = ("mu", "point"), ("step", "mu", "point")
    late = "largest s over the second half of the horizon (nan: stopped before)"
    return xr.Dataset(
        {
            "rho": (grid, rows[:, 0].reshape(sh), {"long_name": "rho", "units": "1"}),
            "condition": (
                grid,
                rows[:, 1].reshape(sh).astype(np.int8),
                {"long_name": "s^e_2 exists and s^e_2 > s^U (eqPFSFb, eq:N2)", "units": "1"},
            ),
            "s_e2": (grid, rows[:, 2].reshape(sh), {"long_name": "s^e_2 (eqPFSFb)", "units": "1"}),
            "s_U": (grid, rows[:, 3].reshape(sh), {"long_name": "s^U (eq:N2)", "units": "1"}),
            "reached_bound": (
                runs,
                np.array(blew, dtype=np.int8).reshape((len(STEP_FACTORS), *sh)),
                {"long_name": "the run reached the amplitude bound (unbounded growth)", "units": "1"},
            ),
            "s_max_late": (
                runs,
                np.array(s_late).reshape((len(STEP_FACTORS), *sh)),
                {"long_name": late, "units": "1"},
            ),
        },
        coords={
            "mu": ("mu", *coord(st.mu, "NES damping mu")),
            "point": (
                "point",
                np.arange(sh[1]),
                {"long_name": "rho point (below..., above...)", "units": "1"},
            ),
            "step": ("step", *coord(STEP_FACTORS, "RK4 step / limit-search step")),
        },
        attrs={
            "eps": float(st.eps),
            "rho_factor_below": list(st.below),
            "rho_factor_above": list(st.above),
            "search": json_settings(search),
            "variant": "radial",
        },
    )
