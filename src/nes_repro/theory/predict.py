"""Every analytic prediction of the paper for one parameter point, as a flat dict.

This is the single place that chains reduction -> zeroth order -> scaling law; the
command line (``nes-repro predict``), the pipeline and the design tool all call it.

Each quantity is computed on its own: one that does not exist for this structure (no
folds, ``b_I <= 0`` for eq:muopt0, ``f^LF <= 0``, ...) is ``None`` with its reason in
``reasons[key]`` (and in ``warnings``), and never stops the others.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.theory.mechanism import paper_mechanism
from nes_repro.theory.reduction import ModalReduction, reduce_system
from nes_repro.theory.roots import (
    Root,
    rho_f_zero,
    solve_mu0_opt,
    solve_mu_star,
    solve_rho0_limit,
    solve_rho0_U,
    solve_rho_eps_U,
)
from nes_repro.theory.scaling_law import (
    fold_scaling,
    mu_eps_opt,
    mu_eps_opt_asymptotic,
    rho_eps_U_asymptotic,
)
from nes_repro.theory.zeroth_order import (
    MU_MAX,
    fixed_point_stability,
    fixed_points,
    fold_points,
    mu0_opt,
    rho_S,
)

__all__ = [
    "predict",
    "PREDICTION_KEYS",
]

#: Stable JSON contract of ``nes-repro predict --json`` (more keys may be added).
PREDICTION_KEYS = (
    "theta_hopf",
    "omega",
    "a_re",
    "a_im",
    "b_re",
    "b_im",
    "mu",
    "alpha",
    "rho",
    "s_LF",
    "r_LF",
    "s_RF",
    "r_RF",
    "s_D",
    "s_U",
    "s_e1",
    "s_e2",
    "rho_S",
    "rho0_U",
    "rho0_star",
    "mu_star",
    "mu0_opt",
    "a1",
    "a2",
    "f_LF",
    "K0",
    "Kinf",
    "r_inf",
    "rho_eps_U",
    "rho_eps_U_asym",
    "mu_eps_opt",
    "warnings",
)

#: Signature of the check of the paper's limit mechanism (issue 9, item 6): given the
#: reduction and ``rho^U_0`` it returns ``(applies, reason)``; ``applies`` is ``None`` when
#: it cannot tell.
MechanismCheck = Callable[[ModalReduction, float], tuple[bool | None, str]]

_NUMERIC_ERRORS = (ParameterError, ArithmeticError, ValueError, np.linalg.LinAlgError)


class _Collector:
    """Values and the reason of every null."""

    def __init__(self) -> None:
        self.out: dict[str, Any] = {}
        self.reasons: dict[str, str] = {}
        self.notes: list[str] = []

    def put(self, key: str, value: Any, reason: str | None = None) -> None:
        if isinstance(value, (float, np.floating)):
            value = float(value)
            if not math.isfinite(value):
                value = None
        self.out[key] = value
        if value is None:
            self.reasons[key] = reason or "not computed"

    def null(self, keys, reason: str) -> None:
        for k in keys:
            self.put(k, None, reason)

    def root(self, key: str, r: Root) -> None:
        self.put(key, r.value if r.ok else None, r.reason)

    def guarded(self, keys, fn) -> None:
        """``fn()`` returns the values of ``keys``; a numerical failure nulls them all."""
        try:
            vals = fn()
        except _NUMERIC_ERRORS as err:
            self.null(keys, f"numerical failure: {err}")
            return
        for k, v in zip(keys, vals):
            if isinstance(v, tuple):
                self.put(k, *v)
            else:
                self.put(k, v)


def _warnings(reasons: dict[str, str], silent: set[str]) -> list[str]:
    """One warning per distinct reason, naming the keys it nulls."""
    by_reason: dict[str, list[str]] = {}
    for k, r in reasons.items():
        if k not in silent:
            by_reason.setdefault(r, []).append(k)
    return [f"{', '.join(ks)}: {r}" for r, ks in by_reason.items()]


def predict(
    primary: PrimaryStructure,
    nes: NES,
    sigma: float | None = None,
    rho: float | None = None,
    reduction: ModalReduction | None = None,
    with_optimum: bool = True,
    mechanism: MechanismCheck | None = paper_mechanism,
) -> dict[str, Any]:
    """All zeroth-order and scaling-law predictions at one point.

    Parameters
    ----------
    primary, nes : PrimaryStructure, NES
    sigma, rho : float, optional
        The operating point, either as the physical parameter or as rho (eq:rhodef).
        If neither is given, quantities that need rho are null.
    reduction : ModalReduction, optional
        Precomputed reduction.
    with_optimum : bool
        Also compute ``mu_eps_opt`` (a maximisation over mu, ~0.1 s).
    mechanism : callable or None
        :data:`MechanismCheck` deciding whether the paper's limit mechanism holds
        (``paper_mechanism``), judged at ``rho^U_eps`` where it exists, else at ``rho^U_0``;
        default :func:`nes_repro.theory.mechanism.paper_mechanism` (docs/mechanism.md).
        ``None`` skips the check (``paper_mechanism`` null, "not assessed").

    Returns
    -------
    dict
        Keys :data:`PREDICTION_KEYS` plus ``theta`` / ``sigma``, ``eps``, ``s_e1_stability``,
        ``s_e2_stability``, ``K0``, ``r0``, ``eps_hat``, ``mu_eps_opt_asym``,
        ``rho_eps_U_theta``, ``rho_f0`` (the ``f^LF = 0`` point), ``rho0_limit``,
        ``rho0_U_branch``, ``paper_mechanism`` (+ ``paper_mechanism_reason`` when a check is
        given), ``reasons``.  A quantity that does not
        exist is ``None``; ``reasons[key]`` names the condition, and ``warnings`` repeats the
        reasons about this structure.

    Raises
    ------
    ParameterError
        Bad input only (both ``sigma`` and ``rho``, a non-finite operating point).
    """
    if sigma is not None and rho is not None:
        raise ParameterError("give either sigma (theta) or rho, not both")
    for name, v in (("sigma", sigma), ("rho", rho)):
        if v is not None and not math.isfinite(float(v)):
            raise ParameterError(f"{name} must be finite, got {v!r}")
    red = reduction or reduce_system(primary, nes)
    a, b, mu, alpha, eps = red.a, red.b, red.mu, red.alpha, red.eps
    c = _Collector()
    put = c.put
    for k, v in (
        ("theta_hopf", red.sigma_hopf),
        ("sigma_hopf", red.sigma_hopf),
        ("parameter_name", primary.parameter_name),
        ("omega", red.omega),
        ("a_re", a.real),
        ("a_im", a.imag),
        ("b_re", b.real),
        ("b_im", b.imag),
        ("eps", eps),
        ("mu", mu),
        ("alpha", alpha),
    ):
        put(k, v)
    silent = {"paper_mechanism"}
    try:
        if sigma is not None:
            rho = red.rho(sigma)
        elif rho is not None:
            sigma = red.sigma(rho)
    except ParameterError as err:
        c.null(("theta", "sigma"), str(err))
    no_op = "no operating point (theta or rho) given: rho-dependent values are null"
    put("rho", rho, no_op)
    if "sigma" not in c.out:
        put("theta", sigma, no_op)
        put("sigma", sigma, no_op)

    folds = 0 < mu < MU_MAX
    no_folds = (
        f"mu={mu:.6g} >= 1/sqrt(3)={MU_MAX:.6f}: the critical manifold has no fold points (eq:rocond)"
        if mu > 0
        else f"mu={mu:.6g} <= 0 (no NES damping): the critical manifold has no fold points (eq:rocond)"
    )
    keys_fold = ("s_LF", "r_LF", "s_RF", "r_RF", "s_D", "s_U")
    if folds:
        c.guarded(keys_fold, lambda: [fold_points(mu, alpha)[k] for k in keys_fold])
    else:
        c.null(keys_fold, no_folds)
    if mu > 0:
        c.guarded(("rho_S",), lambda: [rho_S(a, b, mu)])
    else:
        c.null(("rho_S",), f"mu={mu:.6g} <= 0: rho^S (eq:exPF) needs NES damping")
    _fixed_points(c, rho, a, b, mu, alpha, no_op)

    # zeroth order: each quantity alone
    ms = solve_mu_star(a, b)
    c.root("mu_star", ms)
    m0 = solve_mu0_opt(a, b)
    c.root("mu0_opt", m0)
    m_cf = mu0_opt(a, b)
    if not math.isfinite(m_cf) and m0.ok:
        c.notes.append(
            f"eq:muopt0 has no real value for b_I={b.imag:.4g} (docs/errata.md E14); mu0_opt is "
            "the root of the stationary equation d rho^U_0/d mu = 0"
        )
    if m0.ok and ms.ok and m0.value >= ms.value:
        c.notes.append(f"mu0_opt={m0.value:.6g} >= mu*={ms.value:.6g}: the paper assumes mu0_opt < mu*")
    if folds:
        r0 = solve_rho0_U(a, b, mu, alpha)
        c.root("rho0_U", r0)
        put("rho0_U_branch", r0.kind if r0.ok else None, r0.reason)
        if r0.reason:
            c.notes.append(r0.reason)
        c.guarded(("rho_f0",), lambda: [rho_f_zero(a, b, mu, alpha)])
        c.guarded(("rho0_star", "rho0_limit"), lambda: _zeroth_limits(c, a, b, mu, alpha, r0, ms))
        re = solve_rho_eps_U(a, b, mu, alpha, eps)
        c.root("rho_eps_U", re)
        if re.ok and re.reason:
            c.notes.append(f"rho_eps_U: {re.reason}")
        c.guarded(("rho_eps_U_asym",), lambda: _asym(a, b, mu, alpha, eps, c))
        if re.ok:
            try:
                put("rho_eps_U_theta", red.sigma(re.value))
            except ParameterError as err:
                put("rho_eps_U_theta", None, str(err))
        else:
            put("rho_eps_U_theta", None, "rho_eps_U is null")
    else:
        c.null(
            ("rho0_U", "rho0_U_branch", "rho_f0", "rho0_star", "rho0_limit", "rho_eps_U")
            + ("rho_eps_U_asym", "rho_eps_U_theta"),
            no_folds,
        )
    rho_ref = c.out.get("rho_eps_U") or c.out.get("rho0_U")
    if mechanism is None:
        put("paper_mechanism", None, "not assessed (no mechanism check given to predict)")
    elif not rho_ref:
        put("paper_mechanism", None, "not assessed: neither rho^U_eps nor rho^U_0 exists")
    else:
        c.guarded(("paper_mechanism",), lambda: _mechanism(mechanism, red, rho_ref, c))
        silent.discard("paper_mechanism")
        if c.out.get("paper_mechanism") is False:  # a fact about the structure: warn
            c.notes.append(c.out["paper_mechanism_reason"] + " (nes-repro limit full, design --validate)")

    if with_optimum:
        c.guarded(("mu_eps_opt",), lambda: _mu_eps_opt(a, b, alpha, eps, c))
        c.guarded(("mu_eps_opt_asym",), lambda: _mu_eps_asym(a, b, alpha, eps, m0))
    else:
        c.null(("mu_eps_opt", "mu_eps_opt_asym"), "not computed (with_optimum=False)")
        silent |= {"mu_eps_opt", "mu_eps_opt_asym"}

    _scaling(c, rho, a, b, mu, alpha, eps, folds, no_folds, no_op)
    out = c.out
    out["reasons"] = dict(c.reasons)
    out["warnings"] = _warnings(c.reasons, silent) + c.notes
    return out


def _fixed_points(c: _Collector, rho, a, b, mu, alpha, no_op: str) -> None:
    keys = ("s_e1", "s_e2", "s_e1_stability", "s_e2_stability")
    if rho is None:
        c.null(keys, no_op)
        return
    if not mu > 0:
        c.null(keys, f"mu={mu:.6g} <= 0: the critical manifold has no fold and eq:eqPFSF needs mu > 0")
        return
    s1, s2 = fixed_points(rho, a, b, mu, alpha)
    rS = rho_S(a, b, mu)
    if not (math.isfinite(s1) or math.isfinite(s2)):
        if rho > rS:
            why = f"rho={rho:.6g} > rho^S={rS:.6g}: no nontrivial fixed point (eq:exPF)"
        else:
            why = f"rho={rho:.6g}: the roots of eq:eqPFSF are complex or have s^2 <= 0 (no fixed point)"
        c.null(keys, why)
        return
    one = "only one root of eq:eqPFSF has s^2 > 0: it is s_e2, the larger one"
    c.put("s_e1", s1, one)
    c.put("s_e2", s2, one)
    for k, s in (("s_e1_stability", s1), ("s_e2_stability", s2)):
        if math.isfinite(s):
            c.guarded((k,), lambda s=s: [fixed_point_stability(s, rho, a, b, mu, alpha)])
        else:
            c.put(k, None, one)


def _zeroth_limits(c: _Collector, a, b, mu, alpha, r0: Root, ms: Root):
    """``rho^*_0`` (eq:laidNES) and the zeroth-order limit with the f^LF and a_R conditions."""
    rS = rho_S(a, b, mu)
    if not r0.ok:
        return [(None, "rho0_U is null"), (None, "rho0_U is null")]
    star = rS if (ms.ok and mu > ms.value) else min(r0.value, rS)
    lim = solve_rho0_limit(a, b, mu, alpha)
    if lim.ok and abs(lim.value - star) > 1e-9 * (1 + abs(star)):
        c.notes.append(
            f"rho0_limit={lim.value:.6g} differs from rho^*_0={star:.6g} (eq:laidNES): "
            f"{lim.reason or 'the first rho above max(rho_f, a_R) where s^e_2 < s^U'}"
        )
    return [star, (lim.value, lim.reason)]


def _asym(a, b, mu, alpha, eps, c: _Collector):
    fs = fold_scaling(c.out["rho0_U"], a, b, mu, alpha, eps)
    if not fs.f_LF > 0:
        return [(None, f"f^LF={fs.f_LF:.4g} <= 0 at rho^U_0: K^inf (eq:rinfty) does not exist there")]
    if c.out.get("rho0_U_branch") == "s_e1":
        c.notes.append(
            "rho_eps_U_asym: mu > mu*, eq:mitlimEps expands around rho^U_0 where s^U is s^e_1, "
            "not the limit rho^S"
        )
    return [rho_eps_U_asymptotic(a, b, mu, alpha, eps)]


def _mu_eps_opt(a, b, alpha, eps, c: _Collector):
    m = mu_eps_opt(a, b, alpha, eps, refine_ends=True)
    if not math.isfinite(m):
        return [(None, "eq:defNewrhoml has no root for any mu in (1e-3, 1/sqrt(3)(1 - 1e-3))")]
    if m == MU_MAX * (1 - 1e-3):  # exactly an end of the search grid of mu_eps_opt
        c.notes.append(
            "rho^U_eps(mu) has no interior maximum: mu_eps_opt is the upper end of the "
            "search interval, 1/sqrt(3) (1 - 1e-3)"
        )
    elif m == 1e-3:
        c.notes.append(
            "rho^U_eps(mu) has no interior maximum: mu_eps_opt is the lower end of the search interval, 1e-3"
        )
    return [m]


def _mu_eps_asym(a, b, alpha, eps, m0: Root):
    if not m0.ok:
        return [(None, f"needs mu0_opt: {m0.reason}")]
    v = mu_eps_opt_asymptotic(a, b, alpha, eps)
    if math.isfinite(v) and not 0 < v < MU_MAX:
        return [(None, f"eq:muoptEpsAs gives mu={v:.6g}, outside (0, 1/sqrt(3)) where the folds exist")]
    return [(v, "eq:muoptEpsAs: the finite differences around mu0_opt are undefined")]


def _mechanism(check: MechanismCheck, red: ModalReduction, r0: float, c: _Collector):
    applies, reason = check(red, r0)
    c.out["paper_mechanism_reason"] = reason
    return [(applies, reason)]


def _scaling(c: _Collector, rho, a, b, mu, alpha, eps, folds: bool, no_folds: str, no_op: str) -> None:
    keys = ("f_LF", "K0", "Kinf", "r0", "r_inf", "eps_hat")
    if not folds:
        c.null(("a1", "a2") + keys, no_folds)
        return
    c.guarded(("a1", "a2"), lambda: _a1a2(a, b, mu, alpha, eps))
    if rho is None:
        c.null(keys, no_op)
        return
    try:
        fs = fold_scaling(rho, a, b, mu, alpha, eps)
    except _NUMERIC_ERRORS as err:
        c.null(keys, f"numerical failure: {err}")
        return
    c.put("f_LF", fs.f_LF)
    c.put("eps_hat", fs.eps_hat)
    why = (
        f"f^LF={fs.f_LF:.4g} <= 0 at rho={rho:.6g}: the slow flow does not reach the left fold "
        "(eq:rinfty needs f^LF > 0)"
    )
    for k in ("K0", "Kinf", "r0", "r_inf"):
        c.put(k, getattr(fs, k), why)


def _a1a2(a, b, mu, alpha, eps):
    fs = fold_scaling(0.0, a, b, mu, alpha, eps)
    return [fs.a1, fs.a2]
