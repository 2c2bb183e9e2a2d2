"""Every claim's check can fail: a perturbation of what it measures moves its verdict.

A measure that ignores its inputs (a quantity computed as ``abs(x - (x - y) - y)``, zero
whatever ``x`` and ``y`` are) gives the same verdict whatever the data and the formulas say,
and the reproduction check would never notice a wrong result.  This test proves, for every
claim of the registry (``config/claims.yaml``), that its verdict depends on the quantity it
measures: :data:`MUTATIONS` perturbs each claim at its source, either an input (a variable of
an evidence dataset: the model's Theta_Hopf, a sweep's limits or labels, a run's ordinates) or
the formula the measure computes one side from (a module-level name the measure looks up,
monkeypatched), and the claim, evaluated alone on a fresh
:class:`~nes_repro.claims.registry.ClaimInputs`, must get a verdict other than its
unperturbed one.  Each perturbation is sized to be
physically meaningful against the claim's criterion (a limit a few per cent off, a printed
coefficient with a flipped sign, a regime label changed), not arbitrarily large.  The judged
number itself is never perturbed: that could not catch a measure that ignores its inputs.

Where the inputs cancel from a claim by the mathematics (an identity between a printed closed
form and its defining equation holds for any ``a``, ``b``, ``alpha``), the mutation is of one
side of the identity; those claims are the formula-patch entries of the table.

The coverage test makes the table follow the registry: a claim added without a mutation, or a
mutation left behind by a removed claim, fails it by name.

The measures read a built ``results/`` tree: the one under ``NES_REPRO_BUILT_TREE``
(``scripts/test.sh`` runs the ``plan`` tests in its full reproduction build), else the
repository's own ``results/`` when it holds a complete build (``results/claims.json``);
otherwise the mutation tests skip, saying so.

Adding a claim: one entry of :data:`MUTATIONS` under its id, made by :func:`data` (an edit of
one evidence dataset, from the edit helpers below) or :func:`patch` (a wrapper of a function
the measure looks up), with a one-line reason: what is perturbed, by how much, and why that
size matters against the claim's criterion.
"""

from __future__ import annotations

import dataclasses
import importlib
import json
import math
import os
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import xarray as xr

from nes_repro.claims import registry
from nes_repro.claims.measures_fig6 import fig6_limit_is_rho_eps_U
from nes_repro.claims.report import NOT_EVALUATED, evaluate_claims, load_registry
from nes_repro.theory.zeroth_order import MU_MAX, mitigation_limit_zeroth_order, rho0_U

ROOT = Path(__file__).resolve().parents[1]
REGISTRY = ROOT / "config" / "claims.yaml"

Edit = Callable[[Any], Any]
Wrap = Callable[[Any], Any]


@dataclasses.dataclass(frozen=True)
class Mutation:
    """One perturbation of a claim's source.

    Attributes
    ----------
    reason : str
        What is perturbed, by how much, and why that size is meaningful.
    data : mapping
        Evidence key (:data:`nes_repro.claims.registry.INPUT_FILES`) -> edit of the loaded
        dataset (of the list of datasets for ``sweeps``), returning the perturbed one.
    patch : mapping
        ``"module.name"`` -> wrapper taking the original object and returning its replacement.
    """

    reason: str
    data: Mapping[str, Edit] = dataclasses.field(default_factory=dict)
    patch: Mapping[str, Wrap] = dataclasses.field(default_factory=dict)


def data(key: str, edit: Edit, reason: str) -> Mutation:
    return Mutation(reason, data={key: edit})


def patch(target: str, wrap: Wrap, reason: str) -> Mutation:
    return Mutation(reason, patch={target: wrap})


# ----------------------------------------------------------------------------- dataset edits
# Each edit works on a deep copy, so that no loaded dataset is ever changed in place.


def var(name: str, f: Callable[[np.ndarray, xr.Dataset], Any]) -> Edit:
    """``ds[name] = f(values, ds)`` (same dimensions)."""

    def edit(ds: xr.Dataset) -> xr.Dataset:
        out = ds.copy(deep=True)
        out[name] = (out[name].dims, np.asarray(f(out[name].values.copy(), out)))
        return out

    return edit


def scaled(name: str, factor: float) -> Edit:
    return var(name, lambda v, ds: v * factor)


def attr(name: str, value: Callable[[float], Any]) -> Edit:
    """``ds.attrs[name] = value(float(ds.attrs[name]))``."""

    def edit(ds: xr.Dataset) -> xr.Dataset:
        out = ds.copy(deep=True)
        out.attrs[name] = value(float(out.attrs[name]))
        return out

    return edit


def chain(*edits: Edit) -> Edit:
    def edit(ds):
        for e in edits:
            ds = e(ds)
        return ds

    return edit


def offsets(name: str, ref: str, f: Callable[[np.ndarray, xr.Dataset], Any]) -> Edit:
    """``ds[name] = ref + f(ds[name] - ref, ds)``, ``ref`` an attribute or variable of ``ds``:
    the offsets from a reference ordinate (r^LF, s^LF, mu^opt_0) edited."""

    def base(ds) -> float:
        return float(ds.attrs[ref]) if ref in ds.attrs else float(ds[ref])

    return var(name, lambda v, ds: base(ds) + f(v - base(ds), ds))


def times(factor: float) -> Callable[[np.ndarray, xr.Dataset], np.ndarray]:
    return lambda v, ds: v * factor


def exponent_moved(dp: float) -> Callable[[np.ndarray, xr.Dataset], np.ndarray]:
    """Multiply by ``(eps / eps_max)^dp``: a fitted log-log exponent in eps moves by ``dp``."""
    return lambda v, ds: v * (ds.eps.values / ds.eps.values.max()) ** dp


def label(name: str, index: int, new: str) -> Edit:
    """One categorical label of a dataset changed."""

    def f(v, ds):
        v = v.astype(object)
        v[index] = new
        return v.astype(str)

    return var(name, f)


def at(name: str, sel: dict, value: Callable[[xr.Dataset], Any]) -> Edit:
    """``ds[name].loc[sel] = value(ds)``: one block of a labelled dataset edited."""

    def edit(ds: xr.Dataset) -> xr.Dataset:
        out = ds.copy(deep=True)
        out[name].loc[sel] = value(out)
        return out

    return edit


def eps_row(name: str, src: float, dst: float) -> Edit:
    """Row ``eps = dst`` of an (eps, mu) variable of the analytic limits replaced by row ``src``."""

    def f(v, ds):
        e = [float(x) for x in ds.eps.values]
        v[e.index(dst)] = v[e.index(src)]
        return v

    return var(name, f)


def _is(ds: xr.Dataset, key: str, value: Any) -> bool:
    if key == "system":
        return ds.attrs["system"] == value
    return math.isclose(float(ds.attrs[key]), value, rel_tol=1e-9)


def sweeps(edit: Edit, systems=("slow", "full"), eps=registry.FIG6_EPS) -> Edit:
    """``edit`` applied to the sweeps of ``systems`` at ``eps`` (the others unchanged)."""

    def chosen(ds) -> bool:
        return any(_is(ds, "system", s) for s in systems) and any(_is(ds, "eps", e) for e in eps)

    return lambda dss: [edit(ds) if chosen(ds) else ds for ds in dss]


def limits_scaled(factor: float) -> Edit:
    """A sweep's limit and every end of its band scaled: the whole measurement moved."""
    return chain(*(scaled(v, factor) for v in ("rho_limit", "rho_harmful", "rho_lo", "rho_hi")))


def swapped(key: str, a: Any, b: Any, eps: float | None = None) -> Edit:
    """The ``key`` attribute (``system`` or ``eps``) of the sweeps ``a`` and ``b`` swapped (at
    ``eps`` only, when given): runs filed under each other's label."""

    def relabel(ds):
        if eps is not None and not _is(ds, "eps", eps):
            return ds
        for old, new in ((a, b), (b, a)):
            if _is(ds, key, old):
                out = ds.copy(deep=True)
                out.attrs[key] = new
                return out
        return ds

    return lambda dss: [relabel(ds) for ds in dss]


# ----------------------------------------------------------------------------- function patches


def result_times(factor: float) -> Wrap:
    return lambda orig: lambda *a, **k: orig(*a, **k) * factor


def result_plus(delta: float) -> Wrap:
    return lambda orig: lambda *a, **k: orig(*a, **k) + delta


def entries_times(**factors: float) -> Wrap:
    """Entries of a dict-valued function (``fold_points``) scaled."""

    def wrap(orig):
        def f(*a, **k):
            out = dict(orig(*a, **k))
            for key, fac in factors.items():
                out[key] *= fac
            return out

        return f

    return wrap


def entry_negated(i: int, j: int) -> Wrap:
    """Entry ``(i, j)`` of a matrix-valued function with its sign flipped."""

    def wrap(orig):
        def f(*a, **k):
            m = np.array(orig(*a, **k), dtype=float)
            m[i, j] = -m[i, j]
            return m

        return f

    return wrap


def item(index: int, f_item: Callable[[Any], Any]) -> Wrap:
    """Item ``index`` of a tuple-valued function replaced by ``f_item(item)``."""

    def wrap(orig):
        def f(*a, **k):
            out = list(orig(*a, **k))
            out[index] = f_item(out[index])
            return tuple(out)

        return f

    return wrap


def cubic_negated(orig):
    """``_g_printed`` with the sign of the cubic term 3 alpha s^2 / 8 of g~2 flipped."""

    def f(r, s, D, mu, alpha, eps=0.0, a=0j, b=0j):
        f_, g1, g2 = orig(r, s, D, mu, alpha, eps, a, b)
        return f_, g1, g2 - 0.75 * alpha * s**2

    return f


def implicit_denominator(orig):
    """``_drho1`` returning the implicit-differentiation denominator as the printed one."""

    def f(*a, **k):
        num, _, implicit = orig(*a, **k)
        return num, implicit, implicit

    return f


def first_order_below(eps_max: float) -> Wrap:
    """The solved eq:defNewrhoml replaced by its first-order truncation below ``eps_max``."""

    def wrap(orig):
        from nes_repro.theory.scaling_law import rho_eps_U_asymptotic

        def f(a, b, mu, alpha, eps, **k):
            if eps < eps_max:
                return rho_eps_U_asymptotic(a, b, mu, alpha, eps)
            return orig(a, b, mu, alpha, eps, **k)

        return f

    return wrap


def first_order_term_times(factor: float) -> Wrap:
    """eq:mitlimEps with its O(eps^(2/3)) term (the part beyond rho^U_0) scaled."""
    return lambda orig: (
        lambda a, b, mu, al, eps: rho0_U(a, b, mu) + factor * (orig(a, b, mu, al, eps) - rho0_U(a, b, mu))
    )


def f3_times(factor: float) -> Wrap:
    """``_parts`` of eq:drho1 with f3 = K^inf eps^(2/3) scaled."""

    def wrap(orig):
        def f(*a):
            f1, f2, f3 = orig(*a)
            return f1, f2, lambda r, m: factor * f3(r, m)

        return f

    return wrap


def eps_hat_times(factor: float) -> Wrap:
    """``fold_scaling`` with its eps_hat scaled (no longer eps f^LF a2 / a1^2)."""

    def wrap(orig):
        def f(*a):
            fs = orig(*a)
            return dataclasses.replace(fs, eps_hat=fs.eps_hat * factor)

        return f

    return wrap


def bi_for_ai(orig):
    """``airy_zeros`` answering the first zeros of Bi', Bi instead of Ai', Ai."""
    from scipy.special import bi_zeros

    b, bp, _, _ = bi_zeros(1)
    return lambda: (float(-bp[0]), float(-b[0]))


def swap_neighbours(row: int, i: int) -> Callable[[np.ndarray, xr.Dataset], np.ndarray]:
    def f(v, ds):
        v[row, [i, i + 1]] = v[row, [i + 1, i]]
        return v

    return f


M = "nes_repro.claims.measures"
MP = "nes_repro.claims.measures_paper"
MS = "nes_repro.claims.measures_series"
MD = "nes_repro.claims.measures_data"
REG = "nes_repro.claims.registry"  # the predictions of Fig. 6 (ClaimInputs.predictions)
ZO = "nes_repro.theory.zeroth_order"

# One mutation per claim id of config/claims.yaml (test_every_claim_has_one_mutation).
MUTATIONS: dict[str, Mutation] = {
    # ------------------------------------------------------------------ Section 3: zeroth order
    "attracting_where_H_increasing": patch(
        f"{M}.critical_manifold_derivative",
        result_times(-1.0),
        "d_sH with its sign flipped (the printed 'd_sH < 0 defines the attracting zone', errata E6)",
    ),
    "folds_eq_rNrm": patch(
        f"{M}.fold_points",
        entries_times(s_LF=1.01),
        "s^LF of eq:rNrm 1 % high: 1e7 times the 1e-9 threshold of an exact closed form",
    ),
    "no_extrema_beyond_bound": patch(
        f"{M}.MU_MAX",
        lambda orig: 0.5,
        "the bound of eq:rocond 13 % low (1/2 for 1/sqrt 3): mu = 0.5005 still has folds, d_sH < 0",
    ),
    "projections_eq_N2": patch(
        f"{M}.fold_points",
        entries_times(r_LF=1.001, r_RF=1.001),
        "the fold ordinates 0.1 % high: the roots of H(s) = r^RF, r^LF leave eq:N2 by 2e-4 to 1e-3",
    ),
    "fixed_points_closed_form": patch(
        f"{M}.fixed_points",
        lambda orig: lambda rho, a, b, mu, alpha: orig(rho, a, b.conjugate(), mu, alpha),
        "eqPFSF evaluated with b_I of flipped sign (a sign typo of a printed coefficient)",
    ),
    "rho_S_existence": patch(
        f"{M}.rho_S",
        result_times(1.05),
        "rho^S of eq:exPF 5 % high: the probe 'just below' it lies beyond the true rho^S, no root",
    ),
    "complete_suppression_negligible": data(
        "sweeps",
        sweeps(limits_scaled(10.0), systems=("full",)),
        "the full-order limits x10 (the order of magnitude the sentence assumes): rho_T/limit < 0.1",
    ),
    "rho10_closed_form": patch(
        f"{M}.rho0_U",
        result_times(1.01),
        "eq:rho10 1 % high: 1e6 times the 1e-8 threshold of an exact closed form",
    ),
    "mu_star_below_bound": data(
        "limits",
        scaled("mu_star", 1.05),
        "mu* 5 % high: no longer where rho^U_0 touches rho^S, the residual is 0.025 against 1e-6",
    ),
    "zeroth_order_alpha_independent": patch(
        f"{ZO}.fixed_points",
        lambda orig: lambda rho, a, b, mu, alpha: orig(rho, a, b, mu, alpha + 0.01),
        "eqPFSF with alpha 0.01 high (1 % at alpha = 1, 0.03 % at 40): the limit then depends on alpha",
    ),
    "muopt0_closed_form": patch(
        f"{M}.mu0_opt",
        result_times(1.01),
        "eq:muopt0 1 % high: |closed form - argmax| = 4e-3 against the 1e-6 threshold",
    ),
    # ------------------------------------------------------------------ Section 4: scaling law
    "eps23_exponent": data(
        "jump_scaling",
        offsets("r_jump", "r_LF", exponent_moved(-1 / 6)),
        "the jump offsets r_jump - r^LF re-scaled to the exponent 1/2 of a regular perturbation",
    ),
    "fold_jacobian_eigenvalues": patch(
        f"{M}.fold_jacobian",
        entry_negated(0, 1),
        "J_12 of eq:Jacf with its sign flipped: det J != 0, no zero eigenvalue",
    ),
    "aa_closed_form": patch(
        f"{M}.centre_manifold_coefficients_printed",
        item(0, lambda a1: 1.01 * a1),
        "the printed a1 of eq:aa 1 % high: 100 times the 1e-4 threshold",
    ),
    "fig2_numerical_matches_airy": data(
        "normal_form",
        scaled("q", 1.01),
        "the integrated q 1 % high (a solver error of 1e-2 against the 1e-3 threshold)",
    ),
    "airy_zeros": patch(
        f"{M}.airy_zeros",
        bi_for_ai,
        "the first zeros of Bi', Bi for those of Ai', Ai (the wrong Airy function)",
    ),
    "fig2_first_zero": data(
        "normal_form",
        attr("eps_hat", lambda e: 1.01 * e),
        "eps_hat 1 % high: the predicted zero 1.01879 eps_hat^(2/3) moves 0.7 %, 7 times the threshold",
    ),
    "fig2_singularity": data(
        "normal_form",
        attr("status", lambda s: "0"),
        "the run's status set to 'finished' (no escape): no singularity was reached",
    ),
    "r0_crossing": data(
        "jump_scaling",
        offsets("r0_pred", "r_LF", times(1.1)),
        "K^0 10 % high (r^0 - r^LF x 1.1): twice the 5 % threshold",
    ),
    "landing_after_rinf": data(
        "jump_scaling",
        offsets("rinf_pred", "r_LF", times(0.6)),
        "K^inf 40 % low in the jump-scaling runs (below the 68 % they land at): those 7 of 12 jumps hold",
    ),
    "fig6_limit_is_rho_eps_U": data(
        "limits",
        scaled("rho_S", 0.99),
        "rho^S 1 % low: at eps = 0.001, within 0.08 % of rho^S next to 1/sqrt 3, rho^U_eps crosses it",
    ),
    "mitlimEps_first_order": patch(
        f"{M}.rho_eps_U_asymptotic",
        first_order_term_times(1.1),
        "the first-order term of eq:mitlimEps 10 % high: twice the 5 % threshold",
    ),
    "rho_eps_eps23": patch(
        f"{M}.rho0_U",
        result_times(1 + 1e-4),
        "rho^U_0 1e-4 high (the size of the eps = 1e-7 to 1e-6 corrections): the differences stall",
    ),
    "fig8_eps23": data(
        "optimal_damping",
        offsets("mu_eps_opt", "mu0_opt", exponent_moved(-1 / 6)),
        "mu^opt_eps - mu^opt_0 re-scaled to the exponent 1/2 of a regular perturbation",
    ),
    # ------------------------------------------------------------------ Section 5.1: the wing
    "hopf_point": data(
        "model",
        var("sigma_hopf", lambda v, ds: v + 1e-3),
        "Theta_Hopf one unit of the last printed digit high (1e-3, twice the 5e-4 threshold)",
    ),
    "hopf_transversal": data(
        "model",
        var("sigma_hopf", lambda v, ds: v + 0.02),
        "Theta_Hopf 0.02 high: the grid Theta between the true and the shifted point change side",
    ),
    "fig4_regimes": data(
        "fig04",
        label("regime", 2, "no_mitigation"),
        "the SMR of Theta = 0.97 detected as no mitigation (a regime label changed)",
    ),
    "fig5_relaxation_oscillations": data(
        "fig05",
        label("jump_kind", 0, "right_to_left"),
        "the first jump of Fig. 5 labelled right -> left (a regime label changed)",
    ),
    "fig5_first_fast_part": data(
        "fig05",
        var("r_land", lambda v, ds: 1.15 * ds.r_jump.values),
        "each jump lands 15 % above its take-off (not horizontal: 1.5 times the 10 % threshold)",
    ),
    "fig5_airy_agreement": data(
        "law05",
        var("s_star", lambda v, ds: v + 0.1 * float(ds.s_LF)),
        "the law's s*(r) shifted by 10 % of s^LF: twice the 5 % threshold",
    ),
    "fig5_rinf_better_than_rLF": data(
        "law05",
        offsets("r_inf", "r_LF", times(2.0)),
        "K^inf doubled (r^inf - r^LF x 2): the landings, at 0.85 of the true offset, are nearer r^LF",
    ),
    "fig7_monotone": data(
        "theta_rho",
        var("sigma", swap_neighbours(0, 10)),
        "two neighbouring Theta of the first Fig. 7 curve swapped: Theta(rho) falls there",
    ),
    # ------------------------------------------------------------------ Section 5.2: Fig. 6
    "fig6_zeroth_order_inaccurate": patch(
        f"{REG}.mitigation_limit_zeroth_order",
        result_times(1.1),
        "rho^*_0 10 % high: where it is rho^S (errors < 3 %) it now misses the limits by > 3 % too",
    ),
    "fig6_solved_very_good_eps0001": data(
        "sweeps",
        sweeps(limits_scaled(1.05), eps=(0.001,)),
        "both simulated limits at eps = 0.001 5 % high: beyond the 3 % of 'very good'",
    ),
    "fig6_closer_to_full_eps0005": data(
        "sweeps",
        swapped("system", "slow", "full", eps=0.005),
        "the slow-flow and full-order sweeps at eps = 0.005 swapped (system labels changed)",
    ),
    "fig6_closer_to_full_eps002": data(
        "sweeps",
        swapped("system", "slow", "full", eps=0.02),
        "the slow-flow and full-order sweeps at eps = 0.02 swapped (system labels changed)",
    ),
    "fig6_full_below_slow": data(
        "sweeps",
        swapped("system", "slow", "full", eps=0.1),
        "the slow-flow and full-order sweeps at eps = 0.1 swapped (system labels changed)",
    ),
    "fig6_full_slightly_below_slow": data(
        "sweeps",
        sweeps(limits_scaled(0.8), systems=("full",)),
        "the full-order limits 20 % low: a gap beyond the 15 % of 'slightly' at every point",
    ),
    "fig6_below_slow_as_eps_grows": data(
        "sweeps",
        sweeps(limits_scaled(0.9), systems=("slow",)),
        "the slow-flow limits 10 % low: the prediction above them",
    ),
    "fig6_depreciates_with_eps": data(
        "sweeps",
        swapped("eps", 0.001, 0.02),
        "the sweeps at eps = 0.001 and 0.02 swapped (eps labels changed)",
    ),
    "fig6_closer_to_full_absolute": data(
        "sweeps",
        sweeps(limits_scaled(0.97), systems=("full",), eps=(0.001,)),
        "the full-order limits at eps = 0.001 3 % lower: the distance to them then shrinks to eps = 0.005",
    ),
    "fig6_closer_to_full_as_eps_grows": data(
        "sweeps",
        swapped("eps", 0.001, 0.02),
        "the sweeps at eps = 0.001 and 0.02 swapped (eps labels changed)",
    ),
    "fig6_eps01_depreciates_again": data(
        "sweeps",
        swapped("eps", 0.02, 0.1),
        "the sweeps at eps = 0.02 and 0.1 swapped (eps labels changed)",
    ),
    "fig6_eps01_qualitative": patch(
        f"{REG}.rho_eps_U",
        lambda orig: lambda a, b, mu, alpha, eps: mitigation_limit_zeroth_order(a, b, mu),
        "rho^U_eps replaced by rho^*_0, which peaks at mu^opt_0 = 0.38 and falls beyond, as the limits do",
    ),
    "fig6_no_interior_max_eps01": data(
        "limits",
        eps_row("rho_eps_U", 0.02, 0.1),
        "the eps = 0.1 curve replaced by the eps = 0.02 one, which has an interior maximum",
    ),
    "fig6_interior_max_smaller_eps": data(
        "limits",
        eps_row("rho_eps_U", 0.1, 0.02),
        "the eps = 0.02 curve replaced by the eps = 0.1 one, which increases to the end",
    ),
    "fig6_asymptotic_deteriorates": data(
        "limits",
        chain(eps_row("rho_eps_U_asym", 0.1, 0.001), eps_row("rho_eps_U", 0.1, 0.001)),
        "the eps = 0.001 curves replaced by the eps = 0.1 ones: the asymptotic law misses there too",
    ),
    # ------------------------------------------------------------------ Section 5.2: Fig. 8
    "fig8_asymptotic_qualitative": data(
        "optimal_damping",
        var("mu_eps_opt_asym", lambda v, ds: v + 0.06),
        "the asymptotic mu^opt_eps 0.06 high: beyond the 0.05 of 'qualitatively'",
    ),
    "fig8_numeric_to_bound": data(
        "optimal_damping",
        var("mu_eps_opt", lambda v, ds: v - 0.01),
        "the numeric mu^opt_eps 0.01 low: 5 times the 2e-3 margin to 1/sqrt 3",
    ),
    # ------------------------------------------------------------------ the paper's algebra
    "averaged_ab_demodulated": data(
        "paired_runs",
        var("periodic_r", lambda v, ds: v * np.where(ds.system.values == "full", 1.1, 1.0)),
        "the full order's mean r 10 % high: three times the 3 % threshold (a wrong a, b moves tens of %)",
    ),
    "polar_form_f_g": patch(
        f"{MP}._g_printed",
        cubic_negated,
        "g~2 with the cubic sign corrected (errata E4): three of the four terms hold",
    ),
    "critical_manifold_eq_RealCM": patch(
        f"{MP}._g_printed",
        cubic_negated,
        "g~2 with its cubic term's sign flipped (errata E4): eq:RealCM no longer solves g~2 = 0",
    ),
    "smr_is_relaxation": data(
        "paired_runs",
        var("relax_period", lambda v, ds: v * np.where(ds.system.values == "full", 1.1, 1.0)),
        "the full order's relaxation period 10 % longer: beyond the 7 % threshold",
    ),
    "fold_jacobian_entries": patch(
        f"{MP}.fold_jacobian_printed",
        entry_negated(0, 1),
        "the printed J_12 of eq:Jacf with its sign flipped",
    ),
    "normal_form_rescaling": patch(
        f"{MP}._first_zero_u",
        lambda orig: lambda eps, a1, a2, f_lf: orig(eps, 1.01 * a1, a2, f_lf),
        "the integration with a_1 1 % off the rescaling's: the zero moves 0.3 %, 3 times the threshold",
    ),
    "normal_form_branches": patch(
        f"{MP}.centre_manifold_coefficients",
        item(1, lambda a2: -a2),
        "a_2 with its sign flipped (only a1 a2 is physical, errata E8): y > 0 on both sides",
    ),
    "normal_form_parabola": patch(
        f"{MP}.centre_manifold_coefficients",
        item(0, lambda a1: 1.01 * a1),
        "a_1 1 % high: the normal form's parabola 1 % off the curvature of M_0 (threshold 1e-4)",
    ),
    "K0_relation": patch(
        f"{MP}._K_printed",
        result_times(1.001),
        "the printed K^0 0.1 % high: 100 times the last printed digit of 1.01879",
    ),
    "Kinf_relation": patch(
        f"{MP}.fold_scaling",
        eps_hat_times(1.01),
        "eps_hat 1 % off f^LF a_2/a_1^2 in eq:srAi1: the pole moves 0.7 %, against 1e-5",
    ),
    "drho1_printed": patch(
        f"{MS}._drho1",
        implicit_denominator,
        "eq:drho1's denominator corrected to d_rho (errata E9): the printed slope then holds",
    ),
    "drho1_zero_gives_optimum": patch(
        f"{MS}._parts",
        f3_times(1.1),
        "f_3 = K^inf eps^(2/3) of eq:drho1 10 % high: its zero leaves the argmax by 1e-3 to 5e-3",
    ),
    "se2_infinite_derivative": patch(
        f"{MP}.rho_S",
        result_times(1 - 1e-4),
        "rho^S 1e-4 low (the branch point misplaced): the derivative stays finite, the slope flattens",
    ),
    # ------------------------------------------------------------------ the scaling law on the runs
    "eps13_exponent": data(
        "fold_passage",
        offsets("s_cross", "s_LF", exponent_moved(1 / 6)),
        "the fold-passage offsets s^LF - s re-scaled to the exponent 1/2 of a regular perturbation",
    ),
    "K0_measured": data(
        "jump_scaling",
        offsets("r_jump", "r_LF", times(1.1)),
        "the jump offsets r_jump - r^LF 10 % high: twice the 5 % threshold",
    ),
    "landing_exponent": data(
        "jump_scaling",
        offsets("r_land", "r_LF", exponent_moved(0.065)),
        "the landing offsets re-scaled to grow as eps^(2/3), as the assumption makes them",
    ),
    # ------------------------------------------------------------------ Fig. 4 from the theory
    "fig4_sequence_predicted": data(
        "fig04_theory",
        scaled("rho_U", 0.95),
        "rho^U_eps 5 % low: Theta = 0.97 (rho 2.7 % below it) predicted 'no mitigation'",
    ),
    "fig4_sequence_nespar": data(
        "fig04_nespar",
        label("regime", 1, "smr"),
        "the periodic regime of Theta = 0.945 at xi_h = 5 detected as SMR (a regime label changed)",
    ),
    "fig4_no_nes_lco": data(
        "fig04",
        var("x_bare", lambda v, ds: v * (1 + 0.2 * ds.t.values / ds.t.values[-1])),
        "the no-NES runs times 1 + 0.2 t/t_end (still growing: 4 % between quarters, against 2 %)",
    ),
    # ------------------------------------------------------------------ Section 5.2 and the conclusion
    "smr_limit_value": data(
        "smr_bound",
        var("relaxing", lambda v, ds: np.where(ds.mu.values[:, None] > MU_MAX, 1, v).astype(v.dtype)),
        "relaxation flagged at every rho beyond 1/sqrt 3: SMR where the folds are gone",
    ),
    "series_next_term": patch(
        f"{MS}.rho_eps_U",
        first_order_below(1e-3),
        "the solved law equal to its first-order truncation at small eps: no second-order term",
    ),
    "fig8_premise_optimum": patch(
        f"{MD}.mu_eps_opt",
        result_plus(0.06),
        "mu^opt_eps 0.06 high: beyond the 0.05 threshold at every eps",
    ),
    "ccl_zeroth_limit_depreciates": data(
        "sweeps",
        swapped("eps", 0.02, 0.1),
        "the sweeps at eps = 0.02 and 0.1 swapped (eps labels changed)",
    ),
    "ccl_zeroth_trajectory_depreciates": data(
        "jump_scaling",
        chain(var("r_jump", lambda v, ds: v[::-1]), var("r_land", lambda v, ds: v[::-1])),
        "the jump and landing ordinates attached to the eps in reverse order",
    ),
    # the statements first listed as not checkable
    "eps_terms_same_regime": data(
        "eps_terms",
        at("regime", {"flow": "kept", "side": "below"}, lambda ds: "no_mitigation"),
        "the flow keeping the O(eps) terms labelled no mitigation below the limit",
    ),
    "fixed_points_near_M0": patch(
        "nes_repro.claims.measures_slow.fixed_points",
        lambda orig: lambda *a: tuple(1.01 * s for s in orig(*a)),
        "the zeroth-order fixed points 1 % off s^e_1, s^e_2: the eps > 0 roots no longer approach them",
    ),
    "se2_stops_growth": data(
        "se2_bound",
        var("reached_bound", lambda v, ds: np.zeros_like(v)),
        "no run reaches the amplitude bound, also where s^e_2 does not stop it",
    ),
    "slow_parts_near_M0": data(
        "slow_parts",
        at("distance", {"branch": "right"}, lambda ds: 3.0 * ds["distance"].sel(branch="left").values),
        "the right branch's distance three times the left one's: it scales as eps too",
    ),
    "limit_is_smr_to_no_mitigation": data(
        "limit_regimes",
        at("regime", {"side": "below"}, lambda ds: "periodic"),
        "the runs below the limit labelled periodic, not SMR",
    ),
}


# ----------------------------------------------------------------------------- evaluation


def _built_results() -> tuple[Path | None, str]:
    env = os.environ.get("NES_REPRO_BUILT_TREE")
    if env:
        res = Path(env) / "results"
        if not (res / "claims.json").is_file():
            pytest.fail(f"NES_REPRO_BUILT_TREE names no complete build: no {res / 'claims.json'}")
        return res, ""
    res = ROOT / "results"
    if (res / "claims.json").is_file():
        return res, ""
    return None, (
        "no built results to perturb: NES_REPRO_BUILT_TREE is not set and results/claims.json "
        "does not exist (build first: snakemake all --cores 2)"
    )


@pytest.fixture(scope="module")
def results_dir() -> Path:
    res, why = _built_results()
    if res is None:
        pytest.skip(why)
    profile = json.loads((res / "claims.json").read_text())["profile"]
    if profile != "full":
        # sized on the full configuration's data (15 simulated mu, the full grids)
        pytest.skip(f"the mutations are sized for a full build; {res} holds a {profile!r} one")
    return res


@pytest.fixture(scope="module")
def claims() -> dict[str, dict]:
    return {c["id"]: c for c in load_registry(REGISTRY)["claims"]}


def _clear_caches() -> None:
    # cached by their arguments, not by the functions that computed them: a patched formula
    # must not be answered from the cache, nor leave its answers there for the next claim
    registry._predictions.cache_clear()


def _verdict(claim: dict, inputs: registry.ClaimInputs) -> str:
    _clear_caches()
    try:
        one = {"verdict_rule": "", "claims": [claim], "unchecked": []}
        return evaluate_claims(one, inputs)["claims"][0]["verdict"]
    finally:
        _clear_caches()


@pytest.fixture(scope="module")
def baseline(results_dir, claims) -> dict[str, str]:
    """The unperturbed verdict of every claim, each on a fresh ClaimInputs, before any mutation."""
    return {cid: _verdict(c, registry.ClaimInputs.from_results(results_dir)) for cid, c in claims.items()}


def _mutated_inputs(results_dir: Path, m: Mutation) -> registry.ClaimInputs:
    inputs = registry.ClaimInputs.from_results(results_dir)
    for key, edit in m.data.items():
        inputs._cache[key] = edit(inputs[key])
    return inputs


def _apply_patches(m: Mutation, monkeypatch: pytest.MonkeyPatch) -> None:
    for target, wrap in m.patch.items():
        module, name = target.rsplit(".", 1)
        mod = importlib.import_module(module)
        monkeypatch.setattr(mod, name, wrap(getattr(mod, name)))


def test_every_claim_has_one_mutation():
    ids = [c["id"] for c in load_registry(REGISTRY)["claims"]]
    missing = [i for i in ids if i not in MUTATIONS]
    stale = sorted(set(MUTATIONS) - set(ids))
    assert not missing, f"claims without a mutation in tests/test_claims_mutation.py MUTATIONS: {missing}"
    assert not stale, f"mutations of claims that config/claims.yaml no longer has: {stale}"
    assert all(m.reason and (m.data or m.patch) for m in MUTATIONS.values())


@pytest.mark.plan
@pytest.mark.parametrize("cid", sorted(MUTATIONS))
def test_the_mutation_moves_the_verdict(cid, results_dir, claims, baseline, monkeypatch):
    if cid not in claims:
        pytest.skip(f"{cid} is not in the registry (test_every_claim_has_one_mutation fails)")
    m = MUTATIONS[cid]
    before = baseline[cid]
    assert before != NOT_EVALUATED, f"{cid}: not evaluated on the built tree, its mutation proves nothing"
    _apply_patches(m, monkeypatch)
    after = _verdict(claims[cid], _mutated_inputs(results_dir, m))
    assert after != before, f"{cid}: still {before!r} under the mutation ({m.reason})"


def test_a_mu_without_rho_eps_U_fails_fig6_limit_is_rho_eps_U():
    # the minimum over the grid skipped nan before: a grid of limits missing everywhere but
    # far from rho^S passed
    mu = np.array([0.1, 0.3, 0.5])
    lim = xr.Dataset(
        {
            "rho_S": ("mu", np.array([10.0, 5.0, 3.0])),
            "rho_eps_U": (("eps", "mu"), np.array([[1.0, np.nan, 2.0], [1.0, 2.0, 2.5]])),
        },
        coords={"eps": [0.001, 0.005], "mu": mu},
    )
    pts, _ = fig6_limit_is_rho_eps_U(registry.ClaimInputs({}, {"limits": lim}))
    assert [p.status for p in pts] == ["fails", "holds"]
    assert pts[0].detail["mu_without_rho_eps_U"] == [0.3]
