"""The plotted data of the eight paper figures as tidy tables (one row per plotted point).

Each ``figXX_table`` takes exactly the datasets of the matching ``make_figure`` and returns
a :class:`pandas.DataFrame`: a ``series`` column names the curve (as in the legend), the
other columns are the plotted coordinates with their units in brackets (``[-]`` for the
dimensionless quantities of the paper).  Values are the plotted ones, before any clipping
for display; NaN marks a point the figure leaves out.  The figure rules write them to
``figures/data/<figure>.csv`` next to the PDF (:func:`nes_repro.figures._style.save_csv`);
the atlas figures carry their own ``table`` function.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import pandas as pd
import xarray as xr

__all__ = [
    "fig01_table",
    "fig02_table",
    "fig03_table",
    "fig04_table",
    "fig05_table",
    "fig06_table",
    "fig07_table",
    "fig08_table",
    "TABLES",
]


def _series(name: str, **cols) -> pd.DataFrame:
    """One series: equal-length columns (scalars are broadcast) plus the ``series`` label."""
    n = max(np.size(v) for v in cols.values())
    data = {"series": [name] * n}
    for k, v in cols.items():
        a = np.asarray(v)
        data[k] = np.broadcast_to(a, (n,)) if a.ndim == 0 else a
    return pd.DataFrame(data)


def _concat(parts: Sequence[pd.DataFrame]) -> pd.DataFrame:
    return pd.concat(list(parts), ignore_index=True)


def _parameters(**values: float) -> pd.DataFrame:
    """The one row of series ``parameters``: the values the figure states on itself."""
    return _series("parameters", **{f"{k} [-]": float(v) for k, v in values.items()})


def _slow_flow_coefficients(ds: xr.Dataset) -> dict[str, float]:
    """``a``, ``b`` (eq:slowcomplex2) and ``alpha``: what the predicted limits depend on."""
    return {k: ds.attrs[k] for k in ("a_re", "a_im", "b_re", "b_im", "alpha")}


def fig01_table(cm: xr.Dataset) -> pd.DataFrame:
    """Fig. 1: ``r = H(s)`` (eq:RealCMa) split into attracting / repelling parts, folds, ``s^D``, ``s^U``.

    Both parts run over the whole ``s`` grid, ``r`` being NaN where the other part is
    drawn, so that each part is one line with gaps.  ``mu`` and ``alpha`` (the title) are
    columns of every row.
    """
    s, r = cm["s"].values, cm["r"].values
    att = cm["attracting"].values.astype(bool)
    f = {k: float(cm[k]) for k in ("s_LF", "s_RF", "s_D", "s_U", "r_LF", "r_RF")}
    par = {"mu [-]": float(cm.attrs["mu"]), "alpha [-]": float(cm.attrs["alpha"])}
    return _concat(
        [
            _series("attracting", **{"s [-]": s, "r [-]": np.where(att, r, np.nan)}, **par),
            _series("repelling", **{"s [-]": s, "r [-]": np.where(~att, r, np.nan)}, **par),
            _series(
                "fold points", **{"s [-]": [f["s_LF"], f["s_RF"]], "r [-]": [f["r_LF"], f["r_RF"]]}, **par
            ),
            _series("s^D, s^U", **{"s [-]": [f["s_D"], f["s_U"]], "r [-]": [f["r_RF"], f["r_LF"]]}, **par),
        ]
    )


def fig02_table(nf: xr.Dataset) -> pd.DataFrame:
    """Fig. 2: integration of eq:slowRealSlow3, Airy law, the two branches of M_0, two levels.

    ``eps_hat`` and the initial point (the title) are columns of every row.
    """
    vb = np.linspace(float(nf.v.min()), 0.0, 300)
    vz, vs = nf.attrs["v_zero"], nf.attrs["v_sing"]
    par = {
        "eps_hat [-]": float(nf.attrs["eps_hat"]),
        "q_a(0) [-]": float(nf.attrs["q0"]),
        "v(0) [-]": float(nf.attrs["v0"]),
    }
    return _concat(
        [
            _series("integration", **{"q_a [-]": nf.q.values, "v [-]": nf.v.values}, **par),
            _series("Airy law q_a*", **{"q_a [-]": nf.q_star.values, "v [-]": nf.v_law.values}, **par),
            _series("M0 attracting", **{"q_a [-]": -np.sqrt(-vb), "v [-]": vb}, **par),
            _series("M0 repelling", **{"q_a [-]": np.sqrt(-vb), "v [-]": vb}, **par),
            _series("first zero of q_a*", **{"q_a [-]": np.nan, "v [-]": vz}, **par),
            _series("first singularity of q_a*", **{"q_a [-]": np.nan, "v [-]": vs}, **par),
        ]
    )


def fig03_table() -> pd.DataFrame:
    """Fig. 3 (sketch): the section outline and the named points, in units of the semichord b."""
    from nes_repro.figures.fig03_wing_sketch import geometry

    return geometry()


def fig04_table(runs: xr.Dataset) -> pd.DataFrame:
    """Fig. 4: heave with and without the NES, one row per (Theta, t), with the detected regime."""
    parts = []
    for k in range(runs.sizes["theta"]):
        th, reg = float(runs.theta[k]), str(runs.regime.values[k])
        for var, name in (("x_nes", "with NES"), ("x_bare", "without NES")):
            parts.append(
                _series(
                    name,
                    **{
                        "Theta [-]": th,
                        "t [-]": runs.t.values,
                        "x [-]": runs[var].isel(theta=k).values,
                        "regime": reg,
                    },
                )
            )
    at = runs.attrs
    xi = np.atleast_1d(at["xi_primary"])
    parts.append(
        _parameters(
            eps=at["eps"], zeta_h=at["zeta_h"], xi_h=at["xi_h"], m_h=at["m_h"], xi_x=xi[0], xi_phi=xi[1]
        )
    )
    return _concat(parts)


def fig05_table(traj: xr.Dataset, law: xr.Dataset, cm: xr.Dataset) -> pd.DataFrame:
    """Fig. 5: (a) M_0, trajectory, s*(r), r^LF, r^inf in (s, r); (b) s(tau), r(tau), first cycle.

    As in Fig. 1, each part of M_0 runs over the whole ``s`` grid with NaN where the other
    part is drawn.
    """
    att = cm.attracting.values.astype(bool)
    s, r = cm.s.values, cm.r.values
    sel = traj.sel(tau=slice(0, traj.attrs["tau_cycle_end"]))
    a = [
        _series("M0 attracting", **{"s [-]": s, "r [-]": np.where(att, r, np.nan)}),
        _series("M0 repelling", **{"s [-]": s, "r [-]": np.where(~att, r, np.nan)}),
        _series("slow flow (eq:slowRealSlow2)", **{"s [-]": traj.s.values, "r [-]": traj.r.values}),
        _series("scaling law s*(r) (eq:srAi1)", **{"s [-]": law.s_star.values, "r [-]": law.r.values}),
        _series("r^LF", **{"s [-]": np.nan, "r [-]": float(law.r_LF)}),
        _series("r^inf", **{"s [-]": np.nan, "r [-]": float(law.r_inf)}),
    ]
    b = [
        _series("s(tau)", **{"tau [-]": sel.tau.values, "s [-]": sel.s.values}),
        _series("r(tau)", **{"tau [-]": sel.tau.values, "r [-]": sel.r.values}),
    ]
    for p in a:
        p.insert(0, "panel", "a")
    for p in b:
        p.insert(0, "panel", "b")
    at = traj.attrs
    par = _parameters(
        eps=at["eps"], zeta_h=at["eta_h"], Theta=at["sigma"], rho=at["rho"], mu=at["mu"], alpha=at["alpha"]
    )
    par.insert(0, "panel", "")
    return _concat(a + b + [par])


def fig06_table(limits: xr.Dataset, sweeps: Sequence[xr.Dataset] = ()) -> pd.DataFrame:
    """Fig. 6: the three predicted limits per (eps, mu) and the simulated limits with their band."""
    parts = []
    mu = limits.mu.values
    for k, e in enumerate(limits.eps.values):
        for name, y in (
            ("rho0* zeroth order (eq:laidNES)", limits.rho0_star.values),
            ("rho^U_eps solved (eq:defNewrhoml)", limits.rho_eps_U.isel(eps=k).values),
            ("rho^U_eps asymptotic (eq:mitlimEps)", limits.rho_eps_U_asym.isel(eps=k).values),
        ):
            parts.append(_series(name, **{"eps [-]": float(e), "mu [-]": mu, "rho [-]": y}))
    for sw in sweeps:
        name = "full order" if sw.attrs["system"] == "full" else "slow flow"
        parts.append(
            _series(
                name,
                **{
                    "eps [-]": float(sw.attrs["eps"]),
                    "mu [-]": sw.mu.values,
                    "rho [-]": sw.rho_limit.values,
                    "rho_lo [-]": sw.rho_lo.values,
                    "rho_hi [-]": sw.rho_hi.values,
                    "non_monotone [bool]": sw.non_monotone.values.astype(bool)
                    if "non_monotone" in sw
                    else False,
                    "roundoff_sensitive [bool]": sw.roundoff_sensitive.values.astype(bool)
                    if "roundoff_sensitive" in sw
                    else False,
                },
            )
        )
    parts.append(_parameters(**_slow_flow_coefficients(limits)))
    return _concat(parts)


def fig07_table(tr: xr.Dataset) -> pd.DataFrame:
    """Fig. 7: the physical parameter against rho for each eps, and the Hopf point."""
    name = tr.attrs.get("parameter_name", "Theta")
    parts = [
        _series(
            f"{name}(rho) (eq:rhodef)",
            **{"eps [-]": float(e), "rho [-]": tr.rho.values, f"{name} [-]": tr.sigma.isel(eps=k).values},
        )
        for k, e in enumerate(tr.eps.values)
    ]
    parts.append(
        _series("Hopf point", **{"eps [-]": np.nan, "rho [-]": np.nan, f"{name} [-]": tr.attrs["sigma_hopf"]})
    )
    return _concat(parts)


def fig08_table(od: xr.Dataset) -> pd.DataFrame:
    """Fig. 8: mu^opt_0, the numeric and the asymptotic mu^opt_eps against eps."""
    eps = od.eps.values
    return _concat(
        [
            _series("mu^opt_0 (eq:muopt0)", **{"eps [-]": eps, "mu_opt [-]": float(od.mu0_opt)}),
            _series(
                "mu^opt_eps: max of solved rho^U_eps",
                **{
                    "eps [-]": eps,
                    "mu_opt [-]": od.mu_eps_opt.values,
                    "maximum_branch [-]": od.maximum_branch.values.astype(float),
                },
            ),
            _series(
                "mu^opt_eps asymptotic (eq:muoptEpsAs)",
                **{"eps [-]": eps, "mu_opt [-]": od.mu_eps_opt_asym.values},
            ),
            _series("1/sqrt(3)", **{"eps [-]": eps, "mu_opt [-]": od.attrs["mu_max"]}),
            _parameters(**_slow_flow_coefficients(od)),
        ]
    )


#: Figure name -> table function (same arguments as the figure's ``make_figure``).
TABLES: dict[str, Callable[..., pd.DataFrame]] = {
    "fig01_critical_manifold": fig01_table,
    "fig02_normal_form": fig02_table,
    "fig03_wing_sketch": fig03_table,
    "fig04_full_system_regimes": fig04_table,
    "fig05_slow_flow_scaling_law": fig05_table,
    "fig06_mitigation_limits": fig06_table,
    "fig07_theta_vs_rho": fig07_table,
    "fig08_optimal_damping": fig08_table,
}
