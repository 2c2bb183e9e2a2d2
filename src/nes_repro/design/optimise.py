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

from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from nes_repro.design.answer import limit_answer
from nes_repro.design.convergence import structure_step
from nes_repro.design.options import DesignOptions
from nes_repro.design.report import complex_str
from nes_repro.design.result import (
    DESIGN_KEYS,
    Design,
    NESValues,
    Origin,
    SimulatedPart,
    TheoryPart,
    design_view,
)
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
    "Design",
    "DesignOptions",
    "design",
    "design_structure",
    "needs_simulation",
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


def needs_simulation(theory: TheoryPart, optimise: str) -> tuple[bool, str]:
    """Whether the optimum must come from simulation, and why (step 4 of the module docstring).

    Parameters
    ----------
    theory : TheoryPart
        The theory's part of the design (its mechanism flag at the optimum and on the curve).
    optimise : {"auto", "theory", "simulation"}

    Returns
    -------
    (bool, str)
        Whether to simulate the optimum, and the reason ("" if not).
    """
    if optimise == "simulation":
        return True, "requested (optimise='simulation')"
    if optimise == "theory":
        return False, ""
    if (theory.at_optimum or {}).get("paper_mechanism") is False:
        return True, f"the paper's mechanism fails at the theory's optimum mu={theory.mu_theory:.4g}"
    c = theory.curve
    vals = [
        v if v is not None else np.nan
        for v in (c["rho_eps"] if theory.rho_eps_U_max is not None else c["rho0"])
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


def _theory_progress(primary: PrimaryStructure, n_mu: int, options: DesignOptions) -> ProgressBar:
    """Guard the theory's eigen-solves (a structure with many DOF is dear before any simulation)
    and give its progress bar (the Hopf point, the curves, each mu) when it takes more than a
    few seconds."""
    est = EigenEstimate(int(DESIGN_EIGEN_SOLVES * max(1.0, n_mu / N_MU)), primary.n_dof)
    check_work(est, force=options.force)
    show = options.progress if est.seconds > PROGRESS_S else False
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
    options: DesignOptions,
    warnings: list[str],
) -> tuple[Any, Any, TheoryPart]:
    """The reduction, the theory's curves and its part, with the eigen-solve guard and progress."""
    eps, m_h, xi_h = nes
    bar = _theory_progress(primary, n_mu, options)
    try:
        red, slope = reduce_for_design(primary, A, B_tilde, eps, m_h, xi_h)
        bar.update(1)
        try:
            tc = theory_curves(red, *mu_range, n_mu, default_range, warnings)
        except DesignError as err:
            if optimise == "theory" or ": no mitigation:" not in str(err):
                raise
            raise checked_refusal(primary, red, err, options, mu_range) from None
        bar.update(1)
        theory = theory_result(primary, A, B_tilde, red, slope, tc, mu_range, warnings, lambda: bar.update(1))
    finally:
        bar.close()
    return red, tc, theory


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


def _null_reasons(out: Mapping[str, Any], warnings: list[str], a: complex, b: complex) -> dict[str, str]:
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
    options: DesignOptions | None = None,
    optimise: str = "auto",
    check_convergence: bool = True,
    origin: Origin | None = None,
) -> Design:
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
    options : DesignOptions, optional
        Options of the full-order searches (limit-search settings, verdict tolerance,
        ``force``, ``progress``, budget of the simulated optimum); default
        ``DesignOptions()``.
    optimise : {"auto", "theory", "simulation"}
        Source of the optimum: ``"auto"`` simulates where the mechanism fails (module
        docstring), ``"theory"`` never, ``"simulation"`` always.
    check_convergence : bool
        Rerun each reported simulated limit with the step halved and refine it until it
        does not move (:mod:`nes_repro.design.convergence`); a map's cells skip it.
    origin : Origin, optional
        The structure file of ``primary`` (:func:`design_structure`).

    Returns
    -------
    Design
        Its parts' fields read as attributes: ``mu_design`` is the recommended mu and
        ``rho_limit_answer`` its limit, with ``limit_source`` naming where it comes from;
        :meth:`~nes_repro.design.result.Design.to_json` is the JSON-ready dict (keys
        :data:`DESIGN_KEYS`, + the validation keys when simulated).

    Raises
    ------
    DesignError
        First instability not a Hopf bifurcation, two unstable modes, NES not coupled to
        the unstable mode, or no mitigation for any mu in the range.
    ParameterError
        For invalid inputs (naming the parameter).
    """
    eps, m_h, xi_h = _check_inputs(eps, m_h, xi_h, n_mu, optimise)
    if options is None:
        options = DesignOptions()
    elif not isinstance(options, DesignOptions):
        raise ParameterError(f"options must be a DesignOptions, got {type(options).__name__}")
    default_range = mu_range is None
    lo, hi = DEFAULT_MU_RANGE if default_range else check_mu_range(mu_range, "mu_range")
    warnings: list[str] = []
    red, tc, theory = _theory_part(
        primary, A, B_tilde, (eps, m_h, xi_h), (lo, hi), n_mu, default_range, optimise, options, warnings
    )
    sim = SimulatedPart(mu_design=theory.mu_theory)
    simulate, why = needs_simulation(theory, optimise)
    if simulate or validate:
        options, step = structure_step(red, options, (lo, hi))
        sim = replace(sim, step=step)
    if simulate:
        warnings.append(f"optimum by simulation: {why}")
        view = design_view(theory, sim, warnings)
        sim = simulated_design(
            primary, red, view, sim, options, warnings, check_convergence=check_convergence
        )
        sim = replace(sim, validated=sim.rho_limit_sim is not None)
    elif validate:
        sim = _validated(
            primary, red, tc, theory, sim, (A, B_tilde), validate_mu, options, warnings, check_convergence
        )
        sim = _refuted(primary, red, theory, sim, optimise, options, warnings, check_convergence)
    nes = NESValues.at(sim.mu_design, red.omega, eps, m_h, xi_h)
    answer = limit_answer(design_view(theory, sim, warnings, nes))
    if answer.paper_mechanism is False and answer.limit_source is None:
        warnings.append(
            "the paper's limit does not apply here: run design with optimise='auto' for the simulated limit"
        )
    reasons = _null_reasons(design_view(theory, sim, warnings, nes, answer), warnings, red.a, red.b)
    return Design(theory, sim, nes, answer, tuple(warnings), reasons, origin)


def _validated(
    primary: PrimaryStructure,
    red: Any,
    tc: Any,
    theory: TheoryPart,
    sim: SimulatedPart,
    attachment: tuple[Any, Any],
    validate_mu: Sequence[float] | None,
    options: DesignOptions,
    warnings: list[str],
    check_convergence: bool = True,
) -> SimulatedPart:
    """The full-order validation at the theory's optimum (``validate=True``)."""
    ref = design_view(theory, sim, warnings)
    if not tc.eps_law:
        # compare the simulation with the zeroth-order prediction, and say so
        ref = {**ref, "rho_eps_U_max": json_float(tc.rho0_max), "sigma_limit": theory.sigma0_limit}
        warnings.append("validation: compared with the zeroth-order limit rho^U_0 (no eps-corrected one)")
    A, B_tilde = attachment
    nes_opt = NES(
        eps=theory.eps,
        mass=theory.m_h,
        damping=tc.mu_opt * red.omega,
        stiffness=theory.xi_h,
        A=A,
        B_tilde=B_tilde,
    )
    extra = None if validate_mu is None else list(validate_mu)
    return validated(primary, red, ref, sim, nes_opt, extra, options, warnings, check_convergence)


def _refuted(
    primary: PrimaryStructure,
    red: Any,
    theory: TheoryPart,
    sim: SimulatedPart,
    optimise: str,
    options: DesignOptions,
    warnings: list[str],
    check_convergence: bool,
) -> SimulatedPart:
    """``sim``, or the simulated optimum where its validation refutes the theory (``optimise="auto"``)."""
    why = refutation(design_view(theory, sim, warnings)) if optimise == "auto" else ""
    if not why:
        return sim
    warnings.append(f"optimum by simulation: {why}")
    sim = replace(sim, theory_validation=sim.validation)
    same_step = sim.validation.get("dt") in (None, options.limit["dt"])
    known = sim.validation["points"] if same_step else ()
    view = design_view(theory, sim, warnings)
    return simulated_design(primary, red, view, sim, options, warnings, known, check_convergence)


def design_structure(
    spec: StructureSpec,
    eps: float,
    *,
    m_h: float | None = None,
    xi_h: float | None = None,
    mu_range: tuple[float, float] | None = None,
    validate: bool = False,
    **kwargs: Any,
) -> Design:
    """:func:`design` for a :class:`~nes_repro.model.structure_spec.StructureSpec`.

    ``m_h``, ``xi_h`` and ``mu_range`` default to the values of the structure file; the
    result's ``origin`` is the file (``source``, ``placement`` in its JSON).
    """
    return design(
        spec.primary,
        spec.A,
        spec.B_tilde,
        eps,
        m_h=spec.m_h if m_h is None else m_h,
        xi_h=spec.xi_h if xi_h is None else xi_h,
        mu_range=spec.mu_range if mu_range is None else mu_range,
        validate=validate,
        origin=Origin(spec.source, {k: spec.constants[k] for k in spec.placement}),
        **kwargs,
    )
