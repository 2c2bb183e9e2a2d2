"""Validity atlas of the scaling law over (eps, mu): grid, per-chunk limits and the merged atlas.

Beyond the paper.  Fig. 6 shows four eps slices; the atlas maps the simulated mitigation
limits of the slow flow (eq:slowRealSlow2) and of the full-order system
(eq:airfiolnodim2a) on a log-spaced eps grid times a mu grid, and the relative error of
the three predictions -- the zeroth order (eq:laidNES), the solved eq:defNewrhoml and the
asymptotic eq:mitlimEps -- against each simulated reference.

Uncertainty
-----------
A simulated limit is known only within its harmless/harmful band
``[rho_lo, rho_hi]`` (:func:`nes_repro.pipeline.sweeps.limit_sweep_dataset`: the refined
bracket, widened to the interleaving band when the search found the boundary
non-monotone).  Every relative error is therefore an interval: ``err_lo <= err <= err_hi``
with ``err = prediction / reference - 1``; :func:`abs_error_bounds` gives the smallest and
largest ``|err|`` compatible with the band, which is what a "within 5 %" verdict uses.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import xarray as xr

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import MU_MAX
from nes_repro.pipeline.analytics import data_variable as _v
from nes_repro.pipeline.settings import search_settings
from nes_repro.pipeline.sweeps import N_SIMULATIONS_ATTRS, NON_MONOTONE_ATTRS, ROUNDOFF_ATTRS
from nes_repro.theory.scaling_law import mu_eps_opt, mu_eps_opt_asymptotic, rho_eps_U, rho_eps_U_asymptotic
from nes_repro.theory.zeroth_order import mitigation_limit_zeroth_order, mu0_opt

__all__ = [
    "atlas_eps_grid",
    "atlas_mu_grid",
    "eps_tag",
    "relative_error_bounds",
    "abs_error_bounds",
    "grid_argmax",
    "merge_atlas",
    "LAWS",
    "search_settings",
    "atlas_chunk_dataset",
]

#: Predictions compared with the simulations: name -> (variable, equation label).
LAWS = {
    "zeroth": ("rho0_star", "eq:laidNES"),
    "solved": ("rho_eps_U", "eq:defNewrhoml"),
    "asymptotic": ("rho_eps_U_asym", "eq:mitlimEps"),
}
_CHUNK_VARS = (
    "rho_limit",
    "rho_harmful",
    "rho_lo",
    "rho_hi",
    "theta_limit",
    "non_monotone",
    "roundoff_sensitive",
    "n_simulations",
)


def atlas_eps_grid(eps_min: float, eps_max: float, n_eps: int) -> np.ndarray:
    """``n_eps`` log-spaced eps in ``[eps_min, eps_max]``, rounded to 3 significant digits.

    Rounding makes each value survive the round trip through a file name
    (:func:`eps_tag`) exactly, so a job's wildcard and the grid agree bit for bit.
    """
    if not (0 < eps_min < eps_max) or n_eps < 2:
        raise ParameterError(
            f"atlas eps grid needs 0 < eps_min < eps_max and n_eps >= 2, got {eps_min}, {eps_max}, {n_eps}"
        )
    g = np.array([float(f"{e:.3g}") for e in np.geomspace(eps_min, eps_max, n_eps)])
    if np.unique(g).size != g.size:
        raise ParameterError(f"n_eps={n_eps} too large for 3-digit eps tags on [{eps_min}, {eps_max}]")
    return g


def atlas_mu_grid(mu_min: float, n_mu: int, margin: float) -> np.ndarray:
    """``n_mu`` equispaced mu on ``[mu_min, (1 - margin) / sqrt(3)]`` (strictly inside the range)."""
    hi = (1.0 - margin) * MU_MAX
    if not (0 < mu_min < hi) or n_mu < 1:
        raise ParameterError(f"atlas mu grid needs 0 < mu_min < {hi:.6g} and n_mu >= 1, got {mu_min}, {n_mu}")
    return np.linspace(mu_min, hi, n_mu)


def eps_tag(e: float) -> str:
    """File-name tag of an eps value (``%g``: exact for :func:`atlas_eps_grid` values)."""
    return f"{float(e):g}"


def relative_error_bounds(pred, ref_lo, ref_hi) -> tuple[np.ndarray, np.ndarray]:
    """Range ``[err_lo, err_hi]`` of ``pred / ref - 1`` for a reference anywhere in ``[ref_lo, ref_hi]``.

    ``pred`` may itself be an interval: pass a tuple ``(pred_lo, pred_hi)``.  All values
    references must be > 0 where finite (a prediction may be negative); NaN propagates.
    """
    p_lo, p_hi = pred if isinstance(pred, tuple) else (pred, pred)
    p_lo, p_hi = np.asarray(p_lo, float), np.asarray(p_hi, float)
    r_lo, r_hi = np.asarray(ref_lo, float), np.asarray(ref_hi, float)
    with np.errstate(invalid="ignore", divide="ignore"):
        # p / r is monotone in each argument on r > 0, so the extremes are at the corners
        # (a prediction can be negative: eq:mitlimEps at large eps)
        corners = np.stack([p_lo / r_lo, p_lo / r_hi, p_hi / r_lo, p_hi / r_hi])
    return np.min(corners, axis=0) - 1.0, np.max(corners, axis=0) - 1.0


def abs_error_bounds(err_lo, err_hi) -> tuple[np.ndarray, np.ndarray]:
    """Smallest and largest ``|err|`` over ``[err_lo, err_hi]`` (0 when the interval holds 0)."""
    lo, hi = np.asarray(err_lo, float), np.asarray(err_hi, float)
    amax = np.fmax(np.abs(lo), np.abs(hi))
    amin = np.where((lo <= 0) & (hi >= 0), 0.0, np.fmin(np.abs(lo), np.abs(hi)))
    nan = ~(np.isfinite(lo) & np.isfinite(hi))
    return np.where(nan, np.nan, amin), np.where(nan, np.nan, amax)


def grid_argmax(x: np.ndarray, y: np.ndarray) -> float:
    """Maximiser of sampled ``y(x)``: parabola through the best grid point and its neighbours.

    At an end of the grid (or with too few finite points) the grid point itself is
    returned: the atlas reports such cases as "optimum at the end of the mu range".
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(y)
    if not ok.any():
        return math.nan
    k = int(np.nanargmax(y))
    if k == 0 or k == x.size - 1 or not (ok[k - 1] and ok[k + 1]):
        return float(x[k])
    c = np.polyfit(x[k - 1 : k + 2], y[k - 1 : k + 2], 2)
    if c[0] >= 0:
        return float(x[k])
    return float(np.clip(-c[1] / (2 * c[0]), x[k - 1], x[k + 1]))


def _chunk_lookup(chunks: Sequence[xr.Dataset]) -> dict[tuple[str, float], xr.Dataset]:
    out = {}
    for ds in chunks:
        key = (str(ds.attrs["system"]), float(ds.attrs["eps"]))
        if key in out:
            raise ParameterError(f"two atlas chunks for system={key[0]} eps={key[1]:g}")
        out[key] = ds
    return out


def merge_atlas(
    chunks: Sequence[xr.Dataset],
    eps_values: Sequence[float],
    mus: Sequence[float],
    a: complex,
    b: complex,
    alpha: float,
    systems: Sequence[str] = ("slow", "full"),
    mu_margin: float = 1e-3,
) -> xr.Dataset:
    """One dataset over ``(system, eps, mu)``: simulated limits, predictions, errors, optimal mu.

    Parameters
    ----------
    chunks : sequence of xarray.Dataset
        One :func:`nes_repro.pipeline.sweeps.limit_sweep_dataset` per (system, eps), on
        the mu grid ``mus``.
    eps_values, mus : sequences of float
        The atlas grid (:func:`atlas_eps_grid`, :func:`atlas_mu_grid`).
    a, b, alpha : reduction coefficients of the structure (``alpha = xi_h / omega^2``).
    systems : sequence of {"slow", "full"}
    mu_margin : float
        Margin of the theory's optimal-mu search (eq:muopt0 / eq:defNewrhoml maximiser).

    Returns
    -------
    xarray.Dataset
        Simulated ``rho_limit, rho_harmful, rho_lo, rho_hi, theta_limit, non_monotone,
        n_simulations`` on ``(system, eps, mu)``; predictions ``rho0_star`` (mu),
        ``rho_eps_U``, ``rho_eps_U_asym`` (eps, mu); ``err``, ``err_lo``, ``err_hi``,
        ``abs_err_min``, ``abs_err_max`` on ``(law, reference, eps, mu)`` (reference = a
        simulated system); the slow-flow/full-order gap ``gap*`` (eps, mu) when both
        systems are present; optimal mu of the theory and of each system (eps).
    """
    eps_values = np.asarray(eps_values, float)
    mus = np.asarray(mus, float)
    systems = list(systems)
    sim = _stack_chunks(chunks, systems, eps_values, mus)
    pred = {
        "rho0_star": np.array([mitigation_limit_zeroth_order(a, b, m) for m in mus]),
        "rho_eps_U": np.array([[rho_eps_U(a, b, m, alpha, e) for m in mus] for e in eps_values]),
        "rho_eps_U_asym": np.array(
            [[rho_eps_U_asymptotic(a, b, m, alpha, e) for m in mus] for e in eps_values]
        ),
    }
    data = (
        _simulated_vars(sim)
        | _prediction_vars(pred)
        | _error_vars(pred, sim, len(systems), eps_values.size, mus.size)
        | _optimum_vars(a, b, alpha, eps_values, mus, sim, len(systems), mu_margin)
    )
    if "slow" in systems and "full" in systems:
        data |= _gap_vars(sim, systems.index("slow"), systems.index("full"))
    search = chunks[0].attrs.get("search", {}) if chunks else {}
    return xr.Dataset(
        data,
        coords={
            "system": xr.Variable(
                ("system",), np.array(systems, dtype=object), attrs={"long_name": "simulated system"}
            ),
            "eps": _v(eps_values, ("eps",), "1", "small parameter eps (mass ratio)"),
            "mu": _v(mus, ("mu",), "1", "NES damping mu", "eq:parammualp"),
            "law": xr.Variable(
                ("law",),
                np.array(list(LAWS), dtype=object),
                attrs={"long_name": "predicted mitigation limit"},
            ),
            "reference": xr.Variable(
                ("reference",),
                np.array(systems, dtype=object),
                attrs={"long_name": "simulated system the prediction is compared with"},
            ),
        },
        attrs={"alpha": alpha, "mu_margin": mu_margin, "search": search},
    )


_DIMS3, _DIMS4 = ("system", "eps", "mu"), ("law", "reference", "eps", "mu")


def _stack_chunks(chunks, systems: list[str], eps_values: np.ndarray, mus: np.ndarray) -> dict:
    """The chunk variables stacked on ``(system, eps, mu)``; a missing or misfit chunk is an error."""
    look = _chunk_lookup(chunks)
    shape = (len(systems), eps_values.size, mus.size)
    sim = {k: np.full(shape, np.nan) for k in _CHUNK_VARS}
    for i, s in enumerate(systems):
        for j, e in enumerate(eps_values):
            ds = look.get((s, float(e)))
            if ds is None:
                raise ParameterError(f"atlas chunk missing: system={s} eps={e:g}")
            if ds.sizes["mu"] != mus.size or not np.allclose(ds.mu.values, mus, rtol=1e-12, atol=0):
                raise ParameterError(f"atlas chunk system={s} eps={e:g} is on another mu grid")
            for k in _CHUNK_VARS:
                sim[k][i, j] = ds[k].values
    return sim


def _simulated_vars(sim: dict) -> dict:
    d3 = _DIMS3
    return {
        "rho_limit": _v(sim["rho_limit"], d3, "1", "simulated mitigation limit (last harmless rho)"),
        "rho_harmful": _v(sim["rho_harmful"], d3, "1", "first harmful rho of the refined bracket"),
        "rho_lo": _v(sim["rho_lo"], d3, "1", "lower end of the harmless/harmful band"),
        "rho_hi": _v(sim["rho_hi"], d3, "1", "upper end of the harmless/harmful band"),
        "theta_limit": _v(sim["theta_limit"], d3, "1", "physical parameter Theta at the limit"),
        "non_monotone": xr.Variable(
            d3, np.nan_to_num(sim["non_monotone"]).astype("i1"), attrs=NON_MONOTONE_ATTRS
        ),
        "roundoff_sensitive": xr.Variable(
            d3, np.nan_to_num(sim["roundoff_sensitive"]).astype("i1"), attrs=ROUNDOFF_ATTRS
        ),
        "n_simulations": xr.Variable(
            d3, np.nan_to_num(sim["n_simulations"]).astype("i8"), attrs=N_SIMULATIONS_ATTRS
        ),
    }


def _prediction_vars(pred: dict) -> dict:
    return {
        "rho0_star": _v(pred["rho0_star"], ("mu",), "1", "zeroth-order limit", "eq:laidNES"),
        "rho_eps_U": _v(pred["rho_eps_U"], ("eps", "mu"), "1", "rho^U_eps solved", "eq:defNewrhoml"),
        "rho_eps_U_asym": _v(
            pred["rho_eps_U_asym"], ("eps", "mu"), "1", "rho^U_eps asymptotic", "eq:mitlimEps"
        ),
    }


def _error_vars(pred: dict, sim: dict, n_sys: int, n_eps: int, n_mu: int) -> dict:
    """Relative error of each law against each simulated reference, with its band."""
    err_shape = (len(LAWS), n_sys, n_eps, n_mu)
    err = {k: np.full(err_shape, np.nan) for k in ("err", "err_lo", "err_hi", "abs_err_min", "abs_err_max")}
    for li, law in enumerate(LAWS):
        p = np.broadcast_to(pred[LAWS[law][0]], (n_eps, n_mu))
        for si in range(n_sys):
            with np.errstate(invalid="ignore", divide="ignore"):
                err["err"][li, si] = p / sim["rho_limit"][si] - 1.0
            lo, hi = relative_error_bounds(p, sim["rho_lo"][si], sim["rho_hi"][si])
            err["err_lo"][li, si], err["err_hi"][li, si] = lo, hi
            err["abs_err_min"][li, si], err["abs_err_max"][li, si] = abs_error_bounds(lo, hi)
    d4 = _DIMS4
    return {
        "err": _v(err["err"], d4, "1", "prediction / simulated limit - 1"),
        "err_lo": _v(err["err_lo"], d4, "1", "lower bound of the relative error over the band"),
        "err_hi": _v(err["err_hi"], d4, "1", "upper bound of the relative error over the band"),
        "abs_err_min": _v(err["abs_err_min"], d4, "1", "smallest |relative error| over the band"),
        "abs_err_max": _v(err["abs_err_max"], d4, "1", "largest |relative error| over the band"),
    }


def _optimum_vars(a, b, alpha, eps_values, mus, sim: dict, n_sys: int, mu_margin: float) -> dict:
    """The optimal mu of the theory (three laws) and of each simulated system."""
    return {
        "mu_opt_zeroth": _v(mu0_opt(a, b), (), "1", "mu^opt_0", "eq:muopt0"),
        "mu_opt_solved": _v(
            [mu_eps_opt(a, b, alpha, e, mu_margin=mu_margin) for e in eps_values],
            ("eps",),
            "1",
            "maximiser of the solved rho^U_eps over mu",
            "eq:defNewrhoml",
        ),
        "mu_opt_asym": _v(
            [mu_eps_opt_asymptotic(a, b, alpha, e) for e in eps_values],
            ("eps",),
            "1",
            "mu^opt_eps",
            "eq:muoptEpsAs",
        ),
        "mu_opt_sim": _v(
            [
                [grid_argmax(mus, sim["rho_limit"][i, j]) for j in range(eps_values.size)]
                for i in range(n_sys)
            ],
            ("system", "eps"),
            "1",
            "maximiser of the simulated limit over the mu grid (parabolic refinement)",
        ),
    }


def _gap_vars(sim: dict, s: int, f: int) -> dict:
    """The slow-flow / full-order gap, with the bounds both bands allow."""
    with np.errstate(invalid="ignore", divide="ignore"):
        gap = sim["rho_limit"][s] / sim["rho_limit"][f] - 1.0
    glo, ghi = relative_error_bounds((sim["rho_lo"][s], sim["rho_hi"][s]), sim["rho_lo"][f], sim["rho_hi"][f])
    gmin, gmax = abs_error_bounds(glo, ghi)
    return {
        "gap": _v(gap, ("eps", "mu"), "1", "slow-flow limit / full-order limit - 1"),
        "gap_lo": _v(glo, ("eps", "mu"), "1", "lower bound of the gap over both bands"),
        "gap_hi": _v(ghi, ("eps", "mu"), "1", "upper bound of the gap over both bands"),
        "abs_gap_min": _v(gmin, ("eps", "mu"), "1", "smallest |gap| over both bands"),
        "abs_gap_max": _v(gmax, ("eps", "mu"), "1", "largest |gap| over both bands"),
    }


def atlas_chunk_dataset(
    system: str, primary, nes_for_mu, eps: float, mus, settings, progress=None
) -> xr.Dataset:
    """Simulated limits of one atlas job (one system, one eps, every mu of the grid).

    ``nes_for_mu(mu) -> (NES, ModalReduction)`` at this eps.  The search range of the
    full-order system is sized from the eigenvalue curve
    (:func:`nes_repro.simulate.limits.reachable_rho_max`): at eps = 0.2 the limits lie at
    Theta ~ 1.1-1.6, far above the Theta = 1.3 a fixed bracket would allow.
    """
    from nes_repro.pipeline.sweeps import limit_sweep_dataset

    ds = limit_sweep_dataset(system, primary, nes_for_mu, mus, settings, progress=progress)
    if not math.isclose(float(ds.attrs["eps"]), float(eps), rel_tol=1e-12):
        raise ParameterError(f"nes_for_mu built eps={ds.attrs['eps']}, expected {eps}")
    ds.attrs["eps"] = float(eps)  # the grid value exactly (the file-name tag)
    return ds
