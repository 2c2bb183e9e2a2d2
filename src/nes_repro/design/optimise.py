"""NES design for any unstable structure: ``nes-repro design``.

Given a linear primary structure that loses stability through a Hopf bifurcation
(:class:`~nes_repro.model.structure.PrimaryStructure`, e.g. from a structure file,
:mod:`nes_repro.model.structure_file`) and the attachment ``A``, ``B~`` of a purely cubic NES,
:func:`design`

1. finds the Hopf point ``sigma_Hopf``, ``omega`` and the slow-flow coefficients ``a``,
   ``b`` (:func:`~nes_repro.theory.reduction.reduce_system`; the reduction does not depend on
   the NES damping or stiffness);
2. computes the mitigation limit against ``mu = eta_h / omega`` at zeroth order
   (eq:laidNES: ``rho^U_0`` below ``mu*``, ``rho^S`` above) and with the eps-correction of
   the scaling law (eq:defNewrhoml), in rho units and in units of the physical parameter
   ``sigma`` (eq:rhodef inverted along the eigenvalue curve);
3. maximises both over ``mu`` (``mu^opt_0``, ``mu^opt_eps``) and reports the optimal NES
   damping, its physical value and the sigma margin over the bare structure's Hopf point;
4. checks the paper's mechanism (:func:`nes_repro.theory.mechanism.check_reduction`) at
   the optimum and along the mu grid; where it fails at the optimum, or where the theory's
   curve could hold the optimum (within :data:`COMPETING_FRACTION` of its maximum), the
   theory's optimum is not trusted and the design maximises the *simulated* full-order
   limit over mu instead (:mod:`nes_repro.design.sim_search`, ``optimise="auto"``);
5. optionally (``validate=True``) runs the full-order mitigation-limit search of
   :mod:`nes_repro.simulate.limits` at the theory's optimum and reports the simulated limit
   next to the predicted one; where that simulation refutes the theory (beyond the
   validation tolerance) the theory does not hold (``theory_holds`` False, the refuting
   validation kept as ``theory_validation``) and, with ``optimise="auto"``, the optimum is
   simulated as in step 4.  The mechanism flag is a set of necessary conditions; this
   self-check is what catches a structure on which they all hold and the theory is still
   off (docs/design.md, section 8).

The modules: :mod:`~nes_repro.design.theory_path` (steps 1-3 and the maximiser over mu),
:mod:`~nes_repro.design.sim_search` (the simulated optimum),
:mod:`~nes_repro.design.simulated` (one simulated limit, the simulated answers at a
converged step), :mod:`~nes_repro.design.validate` (the verdict and record),
:mod:`~nes_repro.design.placement` (placement x mu map, mass curve),
:mod:`~nes_repro.design.report` / :mod:`~nes_repro.design.report_map` (writers).

The mitigation limit in rho units does not depend on the NES stiffness ``k_h``: the slow
flow is invariant under ``phi -> phi / sqrt(alpha)``, so ``xi_h`` only sets the amplitude of
the mitigated regimes (``s, r ~ 1 / sqrt(alpha)``), and it enters the full-order runs.

A structure that cannot be designed raises :class:`DesignError` (a
:class:`~nes_repro.model.errors.ParameterError`, so the command line exits with status 2 and one
line naming the cause): the first instability is not a Hopf bifurcation or involves two
modes, the NES does not see the unstable mode, or no mu gives a mitigation limit beyond
the Hopf point.  A quantity that does not exist for this structure is ``None`` with a
warning naming the condition: eq:muopt0 for ``b_I <= 0``, ``mu*`` when ``rho^U_0 < rho^S``
for every mu, and the eps-corrected limit when eq:defNewrhoml has no root for any mu
(``f^LF`` changes sign above the landing-point condition): the design then falls back on
the zeroth-order optimum (``optimum == "zeroth_order"``, ``rho_eps_U_max`` null).
An optimum at the end of the mu range (no interior maximum, e.g. ``mu^opt >= 1/sqrt(3)``)
is not an error: ``mu_eps_opt`` is then ``None``, ``optimum == "boundary"``, a warning says
so, and the boundary-adjacent ``mu_design`` is the value reported and validated.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from nes_repro.design.answer import ANSWER_KEYS, limit_answer
from nes_repro.design.convergence import structure_step
from nes_repro.design.report import complex_str
from nes_repro.design.simulated import checked_refusal, refutation, simulated_design, validated
from nes_repro.design.theory_path import DesignError, reduce_for_design, theory_curves, theory_result
from nes_repro.design.validate import json_float
from nes_repro.model.errors import ParameterError, check_positive
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.model.structure_spec import StructureSpec, check_mu_range
from nes_repro.simulate.cost import DESIGN_EIGEN_SOLVES, EigenEstimate, check_work
from nes_repro.simulate.progress import ProgressBar
from nes_repro.theory.roots import solve_mu0_opt, solve_mu_star
from nes_repro.theory.zeroth_order import MU_MAX

__all__ = [
    "COMPETING_FRACTION",
    "DesignError",
    "DEFAULT_MU_RANGE",
    "DESIGN_KEYS",
    "design",
    "design_structure",
]

#: Default search interval of mu: the one of :func:`nes_repro.theory.scaling_law.mu_eps_opt`,
#: strictly inside ``(0, 1/sqrt 3)`` where the fold points exist (eq:rocond).
DEFAULT_MU_RANGE = (1e-3, MU_MAX * (1.0 - 1e-3))

#: A mu where the mechanism fails makes the theory's optimum untrusted when the theory's
#: limit there is at least this fraction of its maximum: within the validation tolerance
#: (5 %) of the maximum the theory cannot rank that mu below its optimum.  Far below the
#: maximum (e.g. at mu -> 0, where the time scales never separate) the failure does not
#: concern the optimum.
COMPETING_FRACTION = 0.95

#: Keys always present in the result of :func:`design` (values may be ``None``).
DESIGN_KEYS = (
    "system",
    "parameter_name",
    "parameter_range",
    "n_dof",
    "eps",
    "m_h",
    "xi_h",
    "alpha",
    "coupling",
    "sigma_hopf",
    "omega",
    "growth_slope",
    "a_re",
    "a_im",
    "b_re",
    "b_im",
    "mu_range",
    "mu_star",
    "mu0_opt",
    "mu0_opt_closed_form",
    "rho0_U_max",
    "sigma0_limit",
    "mu_eps_opt",
    "mu_eps_opt_asym",
    "optimum",
    "mu_theory",
    "design_source",
    "mu_design",
    "rho_eps_U_max",
    "sigma_limit",
    "sigma_margin",
    "sigma_margin_percent",
    "zeta_h",
    "c_h_tilde",
    "m_h_tilde",
    "k_h_tilde",
    "at_optimum",
    "curve",
    "simulated_optimum",
    "step",
    "convergence",
    "validated",
    "theory_validation",
    "warnings",
    *ANSWER_KEYS,
)


def _needs_simulation(out: dict[str, Any], optimise: str) -> tuple[bool, str]:
    """Whether the optimum must come from simulation, and why."""
    if optimise == "simulation":
        return True, "requested (optimise='simulation')"
    if optimise == "theory":
        return False, ""
    if (out["at_optimum"] or {}).get("paper_mechanism") is False:
        return True, f"the paper's mechanism fails at the theory's optimum mu={out['mu_theory']:.4g}"
    c = out["curve"]
    vals = [
        v if v is not None else np.nan
        for v in (c["rho_eps"] if out["rho_eps_U_max"] is not None else c["rho0"])
    ]
    top = np.nanmax(vals)
    bad = [
        m for m, v, ok in zip(c["mu"], vals, c["paper_mechanism"]) if not ok and v >= COMPETING_FRACTION * top
    ]
    if bad:
        return True, (
            f"the paper's mechanism fails at mu in [{min(bad):.4g}, {max(bad):.4g}], where the theory's "
            f"limit is within {1 - COMPETING_FRACTION:.0%} of its maximum"
        )
    return False, ""


#: Points of the theory's limit curves over mu (``design(n_mu=...)``); DESIGN_EIGEN_SOLVES
#: was counted with it.
N_MU = 61

#: A theory design estimated longer than this (s) shows its progress (on a terminal).
PROGRESS_S = 5.0


def _theory_progress(primary: PrimaryStructure, n_mu: int, options: dict[str, Any]) -> ProgressBar:
    """Guard the theory's eigen-solves (a structure with many DOF is dear before any simulation)
    and give its progress bar (the Hopf point, the curves, each mu) when it takes more than a
    few seconds."""
    est = EigenEstimate(int(DESIGN_EIGEN_SOLVES * max(1.0, n_mu / N_MU)), primary.n_dof)
    check_work(est, force=bool(options.get("force", False)))
    show = options.get("progress") if est.seconds > PROGRESS_S else False
    # the Hopf point, the limit curves, then one step per mu of their inversions
    return ProgressBar(show, f"design: theory ({est.describe()})", "step", total=2 + n_mu)


def _theory_part(
    primary: PrimaryStructure,
    A: Any,
    B_tilde: Any,
    nes: tuple[float, float, float],
    mu_range: tuple[float, float],
    n_mu: int,
    default_range: bool,
    optimise: str,
    validation_options: dict[str, Any] | None,
) -> tuple[Any, float, Any, dict[str, Any]]:
    """The reduction, the theory's curves and its result, with the eigen-solve guard and progress."""
    eps, m_h, xi_h = nes
    warnings: list[str] = []
    bar = _theory_progress(primary, n_mu, validation_options or {})
    try:
        red, slope = reduce_for_design(primary, A, B_tilde, eps, m_h, xi_h)
        bar.update(1)
        try:
            tc = theory_curves(red, *mu_range, n_mu, default_range, warnings)
        except DesignError as err:
            if optimise == "theory" or ": no mitigation:" not in str(err):
                raise
            raise checked_refusal(primary, red, err, dict(validation_options or {}), mu_range) from None
        bar.update(1)
        out = theory_result(primary, A, B_tilde, red, slope, tc, mu_range, warnings, lambda: bar.update(1))
    finally:
        bar.close()
    return red, slope, tc, out


def _nes_values(out: dict[str, Any], omega: float) -> None:
    """Physical NES values at the design point (mu_design)."""
    mu, eps, m_h = out["mu_design"], out["eps"], out["m_h"]
    out.update(
        zeta_h=mu * omega,
        c_h_tilde=eps * m_h * mu * omega,
        m_h_tilde=eps * m_h,
        k_h_tilde=m_h * out["xi_h"],
    )


def _check_inputs(
    eps: float, m_h: float, xi_h: float, n_mu: int, optimise: str
) -> tuple[float, float, float]:
    eps = check_positive("eps", eps)
    m_h = check_positive("m_h", m_h)
    xi_h = check_positive("xi_h", xi_h)
    if not (isinstance(n_mu, int) and n_mu >= 5):
        raise ParameterError(f"n_mu must be an integer >= 5, got {n_mu!r}")
    if optimise not in ("auto", "theory", "simulation"):
        raise ParameterError(f"optimise must be 'auto', 'theory' or 'simulation', got {optimise!r}")
    return eps, m_h, xi_h


def _null_reasons(out: dict[str, Any], warnings: list[str], a: complex, b: complex) -> dict[str, str]:
    """The reason of every null top-level value of a design result."""
    fixed = {
        "mu_star": solve_mu_star(a, b).reason,
        "mu0_opt_closed_form": f"eq:muopt0 is not real for b={complex_str(b.real, b.imag)} "
        "(it needs b_I > 0, docs/errata.md E14)",
        "mu0_opt": solve_mu0_opt(a, b).reason or "no interior optimum in the mu range",
        "mu_eps_opt": "no interior optimum of rho^U_eps in the mu range",
        "mu_eps_opt_asym": "eq:muoptEpsAs needs an interior mu^opt_0 and f^LF > 0 at rho^U_0",
    }
    reasons = {}
    for k, v in out.items():
        if v is not None or k in ("reasons", "warnings"):
            continue
        hit = next((w for w in warnings if k in _keys_named(w)), None)
        reasons[k] = hit or fixed.get(k) or "the limit it derives from is null (see warnings)"
    return reasons


def _keys_named(warning: str) -> set[str]:
    # warnings about nulls start with the keys they null: "k1, k2: reason"
    head, sep, _ = warning.partition(": ")
    return {x.strip() for x in head.split(",")} if sep else set()


def design(
    primary: PrimaryStructure,
    A: Sequence[float] | np.ndarray,
    B_tilde: Sequence[float] | np.ndarray,
    eps: float,
    m_h: float = 1.0,
    xi_h: float = 1.0,
    mu_range: tuple[float, float] | None = None,
    validate: bool = False,
    n_mu: int = N_MU,
    validate_mu: Sequence[float] | None = None,
    validation_options: dict[str, Any] | None = None,
    optimise: str = "auto",
    check_convergence: bool = True,
) -> dict[str, Any]:
    """Optimal NES for ``primary`` and its predicted or simulated limit.

    Parameters
    ----------
    primary : PrimaryStructure
        Linear primary structure; ``primary.sigma_range`` is scanned for the Hopf point.
    A, B_tilde : (N,) array_like
        NES influence vectors (``w = h - A x``; NES force ``B~ (...)`` on the primary).
    eps : float
        Small parameter, ``m~_h = eps m_h``.
    m_h : float
        Rescaled NES mass.
    xi_h : float
        NES cubic stiffness ``k_h`` (does not change the limit in rho; used for
        ``alpha = k_h / omega^2`` and the simulations).
    mu_range : (float, float), optional
        Search interval of ``mu``, inside ``(0, 1/sqrt 3)``; default
        :data:`DEFAULT_MU_RANGE`.
    validate : bool
        Where the theory's optimum is used, run the full-order mitigation-limit search at
        ``mu_design`` (and ``validate_mu``).
    n_mu : int
        Number of grid points of the limit curves.
    validate_mu : sequence of float, optional
        Additional values of mu to simulate (points on the curve); default
        :func:`~nes_repro.design.validate.auto_validation_mu`; ``()`` for none.
    validation_options : dict, optional
        Fields of :class:`nes_repro.simulate.limit_search.LimitSettings` for the full-order
        searches, and ``tolerance`` (of the verdict), ``force``, ``progress``,
        ``n_limits_max`` and ``mu_tolerance`` (of the simulated optimum).
    optimise : {"auto", "theory", "simulation"}
        Source of the optimum: ``"auto"`` simulates where the mechanism fails (module
        docstring), ``"theory"`` never, ``"simulation"`` always.
    check_convergence : bool
        Rerun each reported simulated limit with the step halved and refine it until it
        does not move (:mod:`nes_repro.design.convergence`); a map's cells skip it.

    Returns
    -------
    dict
        JSON-ready; keys :data:`DESIGN_KEYS` (+ the validation keys when simulated).
        ``mu_design`` is the recommended mu and ``rho_limit_answer`` its limit, with
        ``limit_source`` naming where it comes from.

    Raises
    ------
    DesignError
        First instability not a Hopf bifurcation, two unstable modes, NES not coupled to
        the unstable mode, or no mitigation for any mu in the range.
    ParameterError
        For invalid inputs (naming the parameter).
    """
    eps, m_h, xi_h = _check_inputs(eps, m_h, xi_h, n_mu, optimise)
    default_range = mu_range is None
    lo, hi = DEFAULT_MU_RANGE if default_range else check_mu_range(mu_range, "mu_range")
    red, slope, tc, out = _theory_part(
        primary, A, B_tilde, (eps, m_h, xi_h), (lo, hi), n_mu, default_range, optimise, validation_options
    )
    warnings = out["warnings"]
    out.update(design_source="theory", simulated_optimum=None, theory_validation=None, step=None)
    out["convergence"] = None
    simulate, why = _needs_simulation(out, optimise)
    options = dict(validation_options or {})
    if simulate or validate:
        options, out["step"] = structure_step(red, options, (lo, hi))
    if simulate:
        warnings.append(f"optimum by simulation: {why}")
        out.update(simulated_design(primary, red, out, options, check_convergence=check_convergence))
        out["validated"] = out.get("rho_limit_sim") is not None
    elif validate:
        ref = out
        if not tc.eps_law:
            # compare the simulation with the zeroth-order prediction, and say so
            ref = dict(out, rho_eps_U_max=json_float(tc.rho0_max), sigma_limit=out["sigma0_limit"])
            warnings.append("validation: compared with the zeroth-order limit rho^U_0 (no eps-corrected one)")
        nes_opt = NES(eps=eps, mass=m_h, damping=tc.mu_opt * red.omega, stiffness=xi_h, A=A, B_tilde=B_tilde)
        extra = None if validate_mu is None else list(validate_mu)
        out.update(validated(primary, red, ref, nes_opt, extra, options, check_convergence))
        out["validated"] = True
        why = refutation(out) if optimise == "auto" else ""
        if why:
            warnings.append(f"optimum by simulation: {why}")
            out["theory_validation"] = out["validation"]
            same_step = out["validation"].get("dt") in (None, options["dt"])
            known = out["validation"]["points"] if same_step else ()
            out.update(simulated_design(primary, red, out, options, known, check_convergence))
    _nes_values(out, red.omega)
    out.update(limit_answer(out))
    if out["paper_mechanism"] is False and out["limit_source"] is None:
        warnings.append(
            "the paper's limit does not apply here: run design with optimise='auto' for the simulated limit"
        )
    out["reasons"] = _null_reasons(out, warnings, red.a, red.b)
    return out


def design_structure(
    spec: StructureSpec,
    eps: float,
    *,
    m_h: float | None = None,
    xi_h: float | None = None,
    mu_range: tuple[float, float] | None = None,
    validate: bool = False,
    **kwargs: Any,
) -> dict[str, Any]:
    """:func:`design` for a :class:`~nes_repro.model.structure_spec.StructureSpec`.

    ``m_h``, ``xi_h`` and ``mu_range`` default to the values of the structure file.
    """
    out = design(
        spec.primary,
        spec.A,
        spec.B_tilde,
        eps,
        m_h=spec.m_h if m_h is None else m_h,
        xi_h=spec.xi_h if xi_h is None else xi_h,
        mu_range=spec.mu_range if mu_range is None else mu_range,
        validate=validate,
        **kwargs,
    )
    out["source"] = spec.source
    out["placement"] = {k: spec.constants[k] for k in spec.placement}
    return out
