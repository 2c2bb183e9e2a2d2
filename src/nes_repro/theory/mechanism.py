"""When the paper's limit mechanism holds, and what sets the limit when it does not.

The mitigation limit of the paper (eq:laidNES and its eps correction eq:defNewrhoml) is the
rho at which the trajectory that leaves the left fold lands on the right attracting branch
of the critical manifold *beyond* the large-amplitude fixed point ``s^e_2``.  Three things
must hold for that picture (derivation and evidence: docs/mechanism.md):

1. ``s^e_2`` is a **threshold** of the reduced flow ``H'(s) s' = f_s(s)`` (eq:SysAsAno12)
   on the right branch: it lies on the attracting branch (``s^e_2 > s^RF``) and is
   *unstable* there (the paper's "largest unstable fixed point"), so that below it the
   flow runs down to the right fold (SMR) and above it to infinity.  A *stable*
   ``s^e_2`` would trap the trajectory instead.
2. The trajectory **reaches the left fold**: ``f^LF(rho) > 0``.  ``f^LF`` is affine in rho
   and vanishes at the folded singularity ``rho^F`` (:func:`rho_fold_singular`), where the
   fixed point ``s^e_1`` crosses the fold.  Below ``rho^F`` the trajectory is caught by
   ``s^e_1`` on the left branch (periodic mitigation) however far ``s^e_2`` has moved, so
   if ``rho^F > rho^*_0`` the zeroth-order limit is ``rho^F``, not ``rho^U_0``
   (:func:`zeroth_order_limit`).
3. The fold passage is of **Airy type**: the scaling law eq:rinfty assumes ``f`` constant
   along the passage.  Keeping its first variation ``f_q`` along the fold direction gives
   the canard-point normal form ``eps_hat Q' = Q^2 + V``, ``V' = 1 + (f_q/f^LF) Q``; over
   the Airy inner scale ``Q ~ eps_hat^(1/3)`` the neglected term is
   ``kappa = |f_q| |eps a2/a1^2|^(1/3) / (f^LF)^(2/3)`` (:func:`fold_passage_kappa`).
   The eps correction is an asymptotic statement for ``kappa -> 0``; at ``kappa >~ 1``
   (``f^LF`` small next to ``eps^(1/2)``, i.e. rho within ``O(eps^(1/2))`` of ``rho^F``) the
   passage is a canard and eq:defNewrhoml does not describe the limit.

:func:`check_mechanism` evaluates the three conditions, names the ones that fail and
gives the zeroth-order limit that applies.  A fourth, generic condition of every slow-flow
prediction is checked with them: the time scales separate,
``eps |rho - a_R| / mu <= SEP_MAX`` (:func:`time_scale_ratio`).

:func:`check_reduction`, which sees the structure, adds the premise of the single-mode
reduction itself (the other modes' contributions are negligible, LaTeX L290): every other
eigenvalue of the primary lies at least ``MODE_SEPARATION_MIN`` times the slow rate of the
critical mode, ``eps omega`` (slow time ``tau = eps omega t``), from the critical one, over
the parameter range from the Hopf point to the predicted limit
(:func:`other_modes_separation`; the other modes answer the NES force through
``1 / (lambda_1 - lambda_k)``, :mod:`nes_repro.theory.single_mode`), and the premise of
frozen coefficients: ``a``, ``b``, ``omega`` taken at the Hopf point describe the limit,
i.e. eq:defNewrhoml with them taken at the limit's own parameter value moves the limit by at
most ``DRIFT_MAX`` (:mod:`nes_repro.theory.coefficient_drift`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from nes_repro.theory.coefficient_drift import DRIFT_MAX, with_frozen_coefficients
from nes_repro.theory.fold_singular import (
    f_at_left_fold,
    fold_passage_kappa,
    fold_slope,
    rho_fold_singular,
    rho_fold_singular_numeric,
)
from nes_repro.theory.roots import largest_fixed_point, solve_rho0_limit
from nes_repro.theory.single_mode import (
    MODE_SEPARATION_MIN,
    other_modes_decay,
    other_modes_separation,
    with_single_mode,
)
from nes_repro.theory.zeroth_order import (
    check_mu,
    critical_manifold_derivative,
    f_on_manifold,
    fold_points,
    mitigation_limit_zeroth_order,
    rho0_U,
    rho_S,
)

__all__ = [
    "DRIFT_MAX",
    "KAPPA_MAX",
    "MODE_SEPARATION_MIN",
    "other_modes_decay",
    "other_modes_separation",
    "SEP_MAX",
    "MechanismCheck",
    "check_mechanism",
    "check_reduction",
    "paper_mechanism",
    "fold_passage_kappa",
    "fold_slope",
    "reduced_flow",
    "rho_fold_singular",
    "rho_fold_singular_numeric",
    "s_e2_is_threshold",
    "time_scale_ratio",
    "zeroth_order_limit",
]

#: Largest fold-passage parameter for which the Airy scaling law (and so rho^U_eps) is
#: taken to describe the limit: the neglected term equals the kept one at kappa = 1.
KAPPA_MAX = 1.0

#: Largest ratio of the slow rate to the fast one (:func:`time_scale_ratio`) for which the
#: eps -> 0 picture is used: an order-of-magnitude convention (one decade), not derived.
SEP_MAX = 0.1


def time_scale_ratio(rho: float, a: complex, mu: float, eps: float) -> float:
    """``eps |rho - a_R| / mu``: slow rate over fast rate.

    In fast time the slow variable ``r`` grows at ``eps (rho - a_R)`` at large amplitude
    (eq:slowReal, ``s/r -> 0``) while the fast subsystem relaxes to the critical manifold
    at the rate set by its trace ``-mu`` (one eigenvalue ``-mu`` at the folds).  The
    slow-fast analysis of sections 4 and 5 is the limit of this ratio -> 0.
    """
    return eps * abs(rho - a.real) / mu


def _s_e2(rho: float, a: complex, b: complex, mu: float, alpha: float) -> float:
    # the larger root of eq:eqPFSF, also where only one root has s^2 > 0
    return float(largest_fixed_point(rho, a, b, mu, alpha))


def reduced_flow(s, rho: float, a: complex, b: complex, mu: float, alpha: float):
    """``s' = f_s(s) / H'(s)`` on the critical manifold (eq:SysAsAno12), in slow time."""
    return f_on_manifold(s, rho, a, b, mu, alpha) / critical_manifold_derivative(s, mu, alpha)


def s_e2_is_threshold(rho: float, a: complex, b: complex, mu: float, alpha: float) -> tuple[bool, str]:
    """Whether ``s^e_2`` separates SMR from escape on the right branch at ``rho``.

    True when ``s^e_2`` exists, lies on the right attracting branch (``s^e_2 > s^RF``) and
    the reduced flow :func:`reduced_flow` is negative just below it and positive just above
    it (an unstable fixed point; sign test at ``s^e_2 (1 -+ 1e-4)``).  Returns the flag and
    the reason when it is False.
    """
    s2 = _s_e2(rho, a, b, mu, alpha)
    if not math.isfinite(s2):
        return False, f"s^e_2 does not exist at rho={rho:.6g} (rho^S={rho_S(a, b, mu):.6g})"
    sRF = fold_points(mu, alpha)["s_RF"]
    if s2 <= sRF:
        return False, f"s^e_2={s2:.6g} is not on the right attracting branch (s^RF={sRF:.6g})"
    lo = float(reduced_flow(s2 * (1 - 1e-4), rho, a, b, mu, alpha))
    hi = float(reduced_flow(s2 * (1 + 1e-4), rho, a, b, mu, alpha))
    if lo < 0 < hi:
        return True, ""
    if lo > 0 > hi:
        return False, f"s^e_2={s2:.6g} is stable at rho={rho:.6g}: it traps the trajectory"
    return False, f"s^e_2={s2:.6g} is a degenerate fixed point at rho={rho:.6g}"


def zeroth_order_limit(a: complex, b: complex, mu: float, alpha: float) -> tuple[float, str, str]:
    """Zeroth-order mitigation limit including the folded-singularity case.

    :func:`nes_repro.theory.roots.solve_rho0_limit` (the first rho above
    ``max(rho^F, a_R)`` at which the landing point ``s^U`` is beyond ``s^e_2``, else
    ``rho^S``), labelled by the special point it equals.  When ``rho^F > rho^*_0`` it is
    ``rho^F``: below it ``s^e_1`` holds the trajectory on the left branch, above it the jump
    from the fold lands beyond ``s^e_2`` (docs/mechanism.md, section 2).

    Returns
    -------
    (rho, branch, reason) : (float, str, str)
        ``branch`` is ``"rho0_U"``, ``"rho_S"`` (eq:laidNES), ``"rho_F"``, ``"a_R"``,
        ``"root"`` (another crossing) or ``"none"`` (``rho = nan``, ``reason`` says why).
    """
    res = solve_rho0_limit(a, b, mu, alpha)
    if not res.ok:
        return math.nan, "none", res.reason or "no zeroth-order limit"
    v = res.value
    for name, ref in (
        ("rho_F", rho_fold_singular(a, b, mu, alpha)),
        ("rho0_U", rho0_U(a, b, mu)),
        ("rho_S", rho_S(a, b, mu)),
        ("a_R", a.real),
    ):
        if math.isclose(v, ref, rel_tol=1e-7, abs_tol=1e-9):
            return v, name, ""
    return v, "root", ""


#: Diagnostics of :func:`check_reduction` that :meth:`MechanismCheck.to_dict` reports.
_REPORTED_EXTRA = ("mode_separation_ratio", "mode_decay_ratio", "coefficient_drift")


@dataclass(frozen=True)
class MechanismCheck:
    """Outcome of :func:`check_mechanism`.

    Attributes
    ----------
    applies : bool
        All conditions hold: eq:laidNES / eq:defNewrhoml describe the limit.
    conditions : dict of str to bool
        ``"s_e2_threshold"``, ``"fold_reached"``, ``"airy_passage"``, ``"time_scales"``.
    reasons : list of str
        One line per failed condition, each starting with
        ``"paper mechanism does not apply: "``.
    rho_F, kappa, rho_ref, sep : float
        Folded-singularity rho, fold-passage parameter, the rho both were evaluated at and
        the time-scale ratio there.
    rho0_limit : float
        Zeroth-order limit of :func:`zeroth_order_limit`; ``rho0_branch`` names its branch
        (``nan`` and ``"none"`` when it is not established, with a reason).
    """

    applies: bool
    conditions: dict[str, bool]
    reasons: list[str]
    rho_F: float
    kappa: float
    rho_ref: float
    sep: float
    rho0_limit: float
    rho0_branch: str
    extra: dict[str, float] = field(default_factory=dict)

    def with_condition(self, name: str, ok: bool, reason: str | None, **extra: float) -> MechanismCheck:
        """This check with one more condition ``name`` (its ``reason`` kept where it fails) and
        diagnostics ``extra`` (the premises of :func:`check_reduction`)."""
        return replace(
            self,
            applies=self.applies and ok,
            conditions={**self.conditions, name: ok},
            reasons=[*self.reasons, *([] if ok or reason is None else [reason])],
            extra={**self.extra, **extra},
        )

    def to_dict(self) -> dict:
        """JSON-ready dict (non-finite floats as ``None``)."""

        def c(x):
            return x if not isinstance(x, float) or math.isfinite(x) else None

        return {
            "mechanism_applies": self.applies,
            "mechanism_conditions": dict(self.conditions),
            "mechanism_reasons": list(self.reasons),
            "rho_F": c(self.rho_F),
            "kappa_fold": c(self.kappa),
            "kappa_rho": c(self.rho_ref),
            "time_scale_ratio": c(self.sep),
            "rho0_limit": c(self.rho0_limit),
            "rho0_branch": self.rho0_branch,
            **{k: c(self.extra[k]) for k in _REPORTED_EXTRA if k in self.extra},
        }


def check_mechanism(
    a: complex,
    b: complex,
    mu: float,
    alpha: float,
    eps: float,
    rho_pred: float | None = None,
    kappa_max: float = KAPPA_MAX,
    sep_max: float = SEP_MAX,
) -> MechanismCheck:
    """Check the three conditions of the paper's limit mechanism (module docstring).

    Parameters
    ----------
    a, b, mu, alpha, eps : slow-flow coefficients and small parameter
    rho_pred : float, optional
        The predicted limit at which the fold passage is judged (``rho^U_eps``); defaults to
        the zeroth-order limit eq:laidNES.
    kappa_max, sep_max : float
        Thresholds on :func:`fold_passage_kappa` and :func:`time_scale_ratio`.
    """
    check_mu(mu)
    r_star = mitigation_limit_zeroth_order(a, b, mu)
    r_F = rho_fold_singular(a, b, mu, alpha)
    lim0, branch, why0 = zeroth_order_limit(a, b, mu, alpha)
    reasons: list[str] = []
    if why0:
        reasons.append("no zeroth-order limit: " + why0)
    cond: dict[str, bool] = {}
    pre = "paper mechanism does not apply: "
    if not math.isclose(r_star, rho0_U(a, b, mu), rel_tol=1e-12, abs_tol=1e-14):
        cond["s_e2_threshold"] = True  # eq:laidNESb: the limit is where s^e_2 vanishes
    else:
        ok, why = s_e2_is_threshold(r_star, a, b, mu, alpha)
        cond["s_e2_threshold"] = ok
        if not ok:
            reasons.append(pre + why + " (rho^U_0)")
    fLF = f_at_left_fold(r_star, a, b, mu, alpha)
    cond["fold_reached"] = fLF > 0
    if not cond["fold_reached"]:
        reasons.append(
            pre + f"f^LF={fLF:.4g} <= 0 at rho^*_0={r_star:.6g}: the slow flow stops at s^e_1 "
            f"before the left fold up to the folded singularity rho^F={r_F:.6g}, the "
            "zeroth-order limit"
        )
    rho_ref = rho_pred if rho_pred is not None and math.isfinite(rho_pred) else r_star
    kap = fold_passage_kappa(rho_ref, a, b, mu, alpha, eps)
    cond["airy_passage"] = kap <= kappa_max
    if not cond["airy_passage"] and cond["fold_reached"]:
        reasons.append(
            pre + f"fold passage parameter kappa={kap:.3g} > {kappa_max:g} at rho={rho_ref:.6g} "
            f"(f^LF small: rho^F={r_F:.6g} is within O(eps^1/2) of the limit); the passage is "
            "a canard, not the Airy law of eq:rinfty; use the simulated limit"
        )
    sep = time_scale_ratio(rho_ref, a, mu, eps)
    cond["time_scales"] = sep <= sep_max
    if not cond["time_scales"]:
        reasons.append(
            pre + f"time scales do not separate: eps |rho - a_R| / mu={sep:.3g} > {sep_max:g} "
            f"at rho={rho_ref:.6g}"
        )
    return MechanismCheck(
        applies=all(cond.values()),
        conditions=cond,
        reasons=reasons,
        rho_F=r_F,
        kappa=kap,
        rho_ref=rho_ref,
        sep=sep,
        rho0_limit=lim0,
        rho0_branch=branch,
        extra={"f_LF": fLF},
    )


def check_reduction(red, rho_pred: float | None = None) -> MechanismCheck:
    """:func:`check_mechanism` for a :class:`~nes_repro.theory.reduction.ModalReduction`.

    ``rho_pred`` is the predicted limit (``rho^U_eps``); ``None`` or ``nan`` judges the
    fold passage at the zeroth-order limit eq:laidNES.  Adds the condition
    ``"single_mode"``: every other eigenvalue lies at least :data:`MODE_SEPARATION_MIN` times
    the critical mode's slow rate ``eps omega`` from the critical one
    (:func:`other_modes_separation`), and ``"frozen_coefficients"``: the limit with the
    coefficients taken at its own parameter value moves by at most :data:`DRIFT_MAX`
    (:func:`~nes_repro.theory.coefficient_drift.with_frozen_coefficients`).
    """
    chk = check_mechanism(red.a, red.b, red.mu, red.alpha, red.eps, rho_pred=rho_pred)
    return with_frozen_coefficients(with_single_mode(chk, red), red)


def paper_mechanism(red, rho_ref: float) -> tuple[bool, str]:
    """The check in the form of the ``mechanism`` hook of :func:`nes_repro.theory.predict.predict`.

    ``(applies, reason)`` of :func:`check_reduction` with the fold passage judged at
    ``rho_ref`` (predict passes ``rho^U_0``; ``rho^U_eps`` is the better argument where it
    exists).  ``reason`` joins the failed conditions, or says that all hold.
    """
    chk = check_reduction(red, rho_pred=rho_ref)
    if chk.applies:
        return True, (
            f"the paper's mechanism holds: s^e_2 is a threshold, f^LF > 0, kappa={chk.kappa:.3g} "
            f"<= {KAPPA_MAX:g}, eps |rho - a_R| / mu={chk.sep:.3g} <= {SEP_MAX:g}, other eigenvalues "
            f"{_fmt_ratio(chk.extra.get('mode_separation_ratio'))} eps omega away "
            f"(>= {MODE_SEPARATION_MIN:g}), coefficient drift "
            f"{chk.extra.get('coefficient_drift', 0.0):+.1%} (<= {DRIFT_MAX:.0%}) at rho={chk.rho_ref:.6g}"
        )
    return False, "; ".join(chk.reasons)


def _fmt_ratio(x: float | None) -> str:
    return "inf" if x is None or not math.isfinite(x) else f"{x:.3g}"
