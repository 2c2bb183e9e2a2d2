"""Every analytic prediction of the paper for one parameter point, as a :class:`Prediction`.

This is the single place that chains reduction -> zeroth order -> scaling law; the
command line (``nes-repro predict``) and the design tool call it.

Each quantity is computed on its own: one that does not exist for this structure (no
folds, ``b_I <= 0`` for eq:muopt0, ``f^LF <= 0``, ...) is ``None`` with its reason in
``reasons[name]`` (and in ``warnings``), and never stops the others.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, fields
from types import MappingProxyType
from typing import Any

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.theory._collector import NUMERIC_ERRORS, Collector, warnings_of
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
    "Prediction",
    "PREDICTION_KEYS",
    "WING_ALIASES",
]

#: Stable JSON contract of ``nes-repro predict --json`` (more keys may be added).
PREDICTION_KEYS = (
    # the reduction
    *("theta_hopf", "sigma_hopf", "parameter_name", "omega", "a_re", "a_im", "b_re", "b_im", "mu"),
    "alpha",
    # the operating point and the folds
    *("rho", "theta", "sigma", "s_LF", "r_LF", "s_RF", "r_RF", "s_D", "s_U"),
    # the fixed points and the zeroth-order limits
    *("s_e1", "s_e2", "rho_S", "rho0_U", "rho0_star", "mu_star", "mu0_opt"),
    # the scaling law
    *("a1", "a2", "f_LF", "K0", "Kinf", "r_inf", "rho_eps_U", "rho_eps_U_asym", "mu_eps_opt"),
    *(
        "rho_eps_U_theta",
        "rho_eps_U_sigma",
        "paper_mechanism",
        "paper_mechanism_reason",
        "reasons",
        "warnings",
    ),
)

#: The JSON names the wing's command line keeps for its parameter Theta, beside the general
#: ones (alias -> name of the :class:`Prediction` field).
WING_ALIASES = {"theta_hopf": "sigma_hopf", "theta": "sigma", "rho_eps_U_theta": "rho_eps_U_sigma"}

Number = float | None


@dataclass(frozen=True)
class Prediction:
    """Every analytic prediction at one point (:func:`predict`); ``None`` where a quantity
    does not exist, with its reason in ``reasons``.

    Attributes
    ----------
    sigma_hopf : float
        Hopf point ``sigma_Hopf`` of the bifurcation parameter sigma.
    parameter_name : str
        Name of sigma for the structure (``"Theta"`` for the wing).
    omega : float
        Frequency ``omega`` of the critical mode at the Hopf point.
    a_re, a_im, b_re, b_im : float
        Slow-flow coefficients ``a``, ``b`` (eq:slowcomplex2).
    eps, mu, alpha : float
        ``eps``, ``mu = eta_h / omega`` and ``alpha = xi_h / omega^2`` of the NES.
    rho, sigma : float or None
        The operating point: rho (eq:rhodef) and the bifurcation parameter.
    s_LF, r_LF, s_RF, r_RF, s_D, s_U : float or None
        Fold points of the critical manifold and their landing points (eq:rocond).
    rho_S : float or None
        ``rho^S`` (eq:exPF), beyond which there is no nontrivial fixed point.
    s_e1, s_e2 : float or None
        Fixed points of the zeroth-order slow flow (eq:eqPFSF); ``s_e1_stability``,
        ``s_e2_stability`` their stability (``"stable"`` / ``"unstable"``).
    mu_star, mu0_opt : float or None
        ``mu*`` and the zeroth-order optimal damping ``mu^opt_0`` (eq:muopt0).
    rho0_U, rho0_U_branch, rho_f0, rho0_star, rho0_limit : float, str or None
        Zeroth-order limit ``rho^U_0``, the fixed point it is reached on, the ``f^LF = 0``
        point, ``rho^*_0`` (eq:laidNES) and the limit with the f^LF and a_R conditions.
    rho_eps_U, rho_eps_U_asym, rho_eps_U_sigma : float or None
        The scaling-law limit ``rho^U_eps`` (eq:defNewrhoml), its expansion
        (eq:mitlimEps) and the bifurcation parameter at ``rho^U_eps``.
    paper_mechanism : bool or None
        Whether the paper's limit mechanism holds (docs/mechanism.md); why (or why it was
        not assessed) in ``paper_mechanism_reason``.
    mu_eps_opt, mu_eps_opt_asym : float or None
        Optimal damping with the eps-correction and its expansion (eq:muoptEpsAs).
    a1, a2, f_LF, eps_hat, K0, Kinf, r0, r_inf : float or None
        The scaling law at rho: its coefficients, ``f^LF``, ``eps_hat``, ``K^0``, ``K^inf``
        (eq:rinfty) and the radii they give.
    reasons : Mapping[str, str]
        For every null field, the condition that makes it not exist.
    warnings : tuple of str
        The reasons that are facts about this structure, one per reason, and the notes.
    """

    sigma_hopf: float
    parameter_name: str
    omega: float
    a_re: float
    a_im: float
    b_re: float
    b_im: float
    eps: float
    mu: float
    alpha: float
    rho: Number
    sigma: Number
    s_LF: Number
    r_LF: Number
    s_RF: Number
    r_RF: Number
    s_D: Number
    s_U: Number
    rho_S: Number
    s_e1: Number
    s_e2: Number
    s_e1_stability: str | None
    s_e2_stability: str | None
    mu_star: Number
    mu0_opt: Number
    rho0_U: Number
    rho0_U_branch: str | None
    rho_f0: Number
    rho0_star: Number
    rho0_limit: Number
    rho_eps_U: Number
    rho_eps_U_asym: Number
    rho_eps_U_sigma: Number
    paper_mechanism_reason: str
    paper_mechanism: bool | None
    mu_eps_opt: Number
    mu_eps_opt_asym: Number
    a1: Number
    a2: Number
    f_LF: Number
    eps_hat: Number
    K0: Number
    Kinf: Number
    r0: Number
    r_inf: Number
    reasons: Mapping[str, str]
    warnings: tuple[str, ...]

    def to_json(self, aliases: Mapping[str, str] = WING_ALIASES) -> dict[str, Any]:
        """JSON-ready dict: every field, and each ``aliases`` key beside the field it names.

        Parameters
        ----------
        aliases : mapping, optional
            Extra JSON names (alias -> field); default :data:`WING_ALIASES`, the names of
            ``nes-repro predict --json``.  ``{}`` for the fields only.
        """
        before = {v: k for k, v in aliases.items()}
        out: dict[str, Any] = {}
        for f in fields(self):
            if f.name in before:
                out[before[f.name]] = getattr(self, f.name)
            out[f.name] = getattr(self, f.name)
        reasons = dict(self.reasons)
        for alias, name in aliases.items():
            if name in reasons:
                reasons[alias] = reasons[name]
        out["reasons"] = reasons
        out["warnings"] = list(self.warnings)
        return out


#: Signature of the check of the paper's limit mechanism (docs/mechanism.md): given the
#: reduction and ``rho^U_0`` it returns ``(applies, reason)``; ``applies`` is ``None`` when
#: it cannot tell.
MechanismCheck = Callable[[ModalReduction, float], tuple[bool | None, str]]


def predict(
    primary: PrimaryStructure,
    nes: NES,
    sigma: float | None = None,
    rho: float | None = None,
    reduction: ModalReduction | None = None,
    with_optimum: bool = True,
    mechanism: MechanismCheck | None = paper_mechanism,
) -> Prediction:
    """All zeroth-order and scaling-law predictions at one point.

    Parameters
    ----------
    primary, nes : PrimaryStructure, NES
    sigma, rho : float, optional
        The operating point, either as the bifurcation parameter of the structure
        (``primary.parameter_name``: theta for the wing) or as rho (eq:rhodef).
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
    Prediction
        A quantity that does not exist is ``None``; ``reasons[name]`` names the condition,
        and ``warnings`` repeats the reasons about this structure.
        ``Prediction.to_json()`` is the JSON of ``nes-repro predict`` (keys
        :data:`PREDICTION_KEYS` and more).

    Raises
    ------
    ParameterError
        Bad input only (both ``sigma`` and ``rho``, a non-finite operating point).
    """
    _check_operating_point(sigma, rho)
    red = reduction or reduce_system(primary, nes)
    a, b, mu, alpha, eps = red.a, red.b, red.mu, red.alpha, red.eps
    c = Collector()
    for k, v in (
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
        c.put(k, v)
    silent = {"paper_mechanism"}
    rho = _operating_point(c, red, sigma, rho)
    folds = 0 < mu < MU_MAX
    no_folds = (
        f"mu={mu:.6g} >= 1/sqrt(3)={MU_MAX:.6f}: the critical manifold has no fold points (eq:rocond)"
        if mu > 0
        else f"mu={mu:.6g} <= 0 (no NES damping): the critical manifold has no fold points (eq:rocond)"
    )
    _folds_and_rho_S(c, a, b, mu, alpha, folds, no_folds)
    _fixed_points(c, rho, a, b, mu, alpha, _NO_OP)
    ms, m0 = _optimal_damping_zeroth(c, a, b)
    if folds:
        _limits(c, red, ms)
    else:
        c.null(
            ("rho0_U", "rho0_U_branch", "rho_f0", "rho0_star", "rho0_limit", "rho_eps_U")
            + ("rho_eps_U_asym", "rho_eps_U_sigma"),
            no_folds,
        )
    if _paper_mechanism(c, red, mechanism):
        silent.discard("paper_mechanism")
    if with_optimum:
        c.guarded(("mu_eps_opt",), lambda: _mu_eps_opt(a, b, alpha, eps, c))
        c.guarded(("mu_eps_opt_asym",), lambda: _mu_eps_asym(a, b, alpha, eps, m0))
    else:
        c.null(("mu_eps_opt", "mu_eps_opt_asym"), "not computed (with_optimum=False)")
        silent |= {"mu_eps_opt", "mu_eps_opt_asym"}

    _scaling(c, rho, a, b, mu, alpha, eps, folds, no_folds, _NO_OP)
    c.out.setdefault("paper_mechanism_reason", c.reasons.get("paper_mechanism", ""))
    warnings = tuple(warnings_of(c.reasons, silent) + c.notes)
    return Prediction(**c.out, reasons=MappingProxyType(dict(c.reasons)), warnings=warnings)


_NO_OP = "no operating point (theta or rho) given: rho-dependent values are null"


def _check_operating_point(sigma: float | None, rho: float | None) -> None:
    """Refuse both operating points at once, or a non-finite one."""
    if sigma is not None and rho is not None:
        raise ParameterError("give either sigma or rho, not both")
    for name, v in (("sigma", sigma), ("rho", rho)):
        if v is not None and not math.isfinite(float(v)):
            raise ParameterError(f"{name} must be finite, got {float(v)}")


def _operating_point(c: Collector, red: ModalReduction, sigma, rho):
    """Put ``rho`` and ``sigma``; returns rho (``None`` without an operating point)."""
    try:
        if sigma is not None:
            rho = red.rho(sigma)
        elif rho is not None:
            sigma = red.sigma(rho)
    except ParameterError as err:
        c.null(("sigma",), str(err))
    c.put("rho", rho, _NO_OP)
    if "sigma" not in c.out:
        c.put("sigma", sigma, _NO_OP)
    return rho


def _folds_and_rho_S(c: Collector, a, b, mu, alpha, folds: bool, no_folds: str) -> None:
    keys_fold = ("s_LF", "r_LF", "s_RF", "r_RF", "s_D", "s_U")
    if folds:
        c.guarded(keys_fold, lambda: [fold_points(mu, alpha)[k] for k in keys_fold])
    else:
        c.null(keys_fold, no_folds)
    if mu > 0:
        c.guarded(("rho_S",), lambda: [rho_S(a, b, mu)])
    else:
        c.null(("rho_S",), f"mu={mu:.6g} <= 0: rho^S (eq:exPF) needs NES damping")


def _optimal_damping_zeroth(c: Collector, a, b) -> tuple[Root, Root]:
    """``mu*`` and ``mu^opt_0`` (eq:muopt0), each alone; returns their roots."""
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
    return ms, m0


def _limits(c: Collector, red: ModalReduction, ms: Root) -> None:
    """The zeroth-order and scaling-law limits (the structure has folds)."""
    a, b, mu, alpha, eps = red.a, red.b, red.mu, red.alpha, red.eps
    r0 = solve_rho0_U(a, b, mu, alpha)
    c.root("rho0_U", r0)
    c.put("rho0_U_branch", r0.kind if r0.ok else None, r0.reason)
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
            c.put("rho_eps_U_sigma", red.sigma(re.value))
        except ParameterError as err:
            c.put("rho_eps_U_sigma", None, str(err))
    else:
        c.put("rho_eps_U_sigma", None, "rho_eps_U is null")


def _paper_mechanism(c: Collector, red: ModalReduction, mechanism: MechanismCheck | None) -> bool:
    """Put ``paper_mechanism``; True when it was assessed (its reasons are then warnings)."""
    rho_ref = c.out.get("rho_eps_U") or c.out.get("rho0_U")
    if mechanism is None:
        c.put("paper_mechanism", None, "not assessed (no mechanism check given to predict)")
        return False
    if not rho_ref:
        c.put("paper_mechanism", None, "not assessed: neither rho^U_eps nor rho^U_0 exists")
        return False
    c.guarded(("paper_mechanism",), lambda: _mechanism(mechanism, red, rho_ref, c))
    if c.out.get("paper_mechanism") is False:  # a fact about the structure: warn
        c.notes.append(c.out["paper_mechanism_reason"] + " (nes-repro limit full, design --validate)")
    return True


def _fixed_points(c: Collector, rho, a, b, mu, alpha, no_op: str) -> None:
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


def _zeroth_limits(c: Collector, a, b, mu, alpha, r0: Root, ms: Root):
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


def _asym(a, b, mu, alpha, eps, c: Collector):
    fs = fold_scaling(c.out["rho0_U"], a, b, mu, alpha, eps)
    if not fs.f_LF > 0:
        return [(None, f"f^LF={fs.f_LF:.4g} <= 0 at rho^U_0: K^inf (eq:rinfty) does not exist there")]
    if c.out.get("rho0_U_branch") == "s_e1":
        c.notes.append(
            "rho_eps_U_asym: mu > mu*, eq:mitlimEps expands around rho^U_0 where s^U is s^e_1, "
            "not the limit rho^S"
        )
    v = rho_eps_U_asymptotic(a, b, mu, alpha, eps)
    return [(v, "eq:mitlimEps is not finite here (the finite difference of s^e_2 at rho^U_0 failed)")]


def _mu_eps_opt(a, b, alpha, eps, c: Collector):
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


def _mechanism(check: MechanismCheck, red: ModalReduction, r0: float, c: Collector):
    applies, reason = check(red, r0)
    c.out["paper_mechanism_reason"] = reason
    return [(applies, reason)]


def _scaling(c: Collector, rho, a, b, mu, alpha, eps, folds: bool, no_folds: str, no_op: str) -> None:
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
    except NUMERIC_ERRORS as err:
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
