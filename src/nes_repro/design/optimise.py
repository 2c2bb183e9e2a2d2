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
4. optionally (``validate=True``) runs the full-order mitigation-limit search of
   :mod:`nes_repro.simulate.limits` at the optimum and reports the simulated limit next to the
   predicted one.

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

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from nes_repro.design.answer import ANSWER_KEYS, limit_answer
from nes_repro.design.maximise import _boundary_message, _maximise
from nes_repro.design.reasons import _null_reasons
from nes_repro.design.report import _complex_str
from nes_repro.design.validate import _f, _sigma, _validate
from nes_repro.model.errors import ParameterError, check_positive
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.model.structure_spec import StructureSpec, check_mu_range
from nes_repro.theory.predict import predict
from nes_repro.theory.reduction import (
    growth_rate,
    hopf_point,
    reduce_system,
)
from nes_repro.theory.roots import solve_rho_eps_U
from nes_repro.theory.scaling_law import mu_eps_opt_asymptotic, rho_eps_U
from nes_repro.theory.zeroth_order import (
    MU_MAX,
    mitigation_limit_zeroth_order,
    mu0_opt,
    mu_star,
    rho0_U,
    rho_S,
)

__all__ = [
    "DesignError",
    "DEFAULT_MU_RANGE",
    "DESIGN_KEYS",
    "design",
    "design_structure",
]

#: Default search interval of mu: the one of :func:`nes_repro.theory.scaling_law.mu_eps_opt`,
#: strictly inside ``(0, 1/sqrt 3)`` where the fold points exist (eq:rocond).
DEFAULT_MU_RANGE = (1e-3, MU_MAX * (1.0 - 1e-3))

#: Keys always present in the result of :func:`design` (values may be ``None``).
DESIGN_KEYS = (
    "system",
    "parameter_name",
    "n_dof",
    "eps",
    "m_h",
    "xi_h",
    "alpha",
    "sigma_hopf",
    "theta_hopf",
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
    "validated",
    "warnings",
    *ANSWER_KEYS,
)


class DesignError(ParameterError):
    """The structure or the NES admits no meaningful design; the message says why."""


def design(
    primary: PrimaryStructure,
    A: Sequence[float] | np.ndarray,
    B_tilde: Sequence[float] | np.ndarray,
    eps: float,
    m_h: float = 1.0,
    xi_h: float = 1.0,
    mu_range: tuple[float, float] | None = None,
    validate: bool = False,
    n_mu: int = 61,
    validate_mu: Sequence[float] | None = None,
    validation_options: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """Optimal NES for ``primary`` and its predicted (and optionally simulated) limit.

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
        Run the full-order mitigation-limit search at ``mu_design`` (and ``validate_mu``).
    n_mu : int
        Number of grid points of the limit curves.
    validate_mu : sequence of float, optional
        Additional values of mu to simulate (points on the curve); default
        :func:`auto_validation_mu` (4 values spread over the range); ``()`` for none.
    validation_options : dict, optional
        Fields of :class:`nes_repro.simulate.limit_search.LimitSettings` for the full-order search, and
        ``tolerance`` (default :data:`VALIDATION_TOLERANCE`) of the verdict.

    Returns
    -------
    dict
        JSON-ready; keys :data:`DESIGN_KEYS` (+ :data:`VALIDATION_KEYS` when validated).
        ``at_optimum`` holds the :func:`~nes_repro.theory.predict.predict` output at the optimum
        (fold point, Airy-law constants, ...); ``curve`` the limit curves against mu.

    Raises
    ------
    DesignError
        First instability not a Hopf bifurcation, two unstable modes, NES not coupled to
        the unstable mode, or no mitigation for any mu in the range.
    ParameterError
        For invalid inputs (naming the parameter).
    """
    eps = check_positive("eps", eps)
    m_h = check_positive("m_h", m_h)
    xi_h = check_positive("xi_h", xi_h)
    if not (isinstance(n_mu, int) and n_mu >= 5):
        raise ParameterError(f"n_mu must be an integer >= 5, got {n_mu!r}")
    default_range = mu_range is None
    lo, hi = DEFAULT_MU_RANGE if default_range else check_mu_range(mu_range, "mu_range")
    warnings: list[str] = []
    name = primary.name
    pname = primary.parameter_name

    # 1. Hopf point and reduction (independent of the NES damping and stiffness)
    try:
        sigma_h = hopf_point(primary)
    except ParameterError as err:
        raise DesignError(f"{name}: {err}") from None
    nes0 = NES(eps=eps, mass=m_h, damping=0.0, stiffness=xi_h, A=A, B_tilde=B_tilde)
    red = reduce_system(primary, nes0, sigma_h)
    omega = red.omega
    a, b = red.a, red.b
    alpha = xi_h / omega**2
    n = primary.n_dof
    rU = red.r1[:n]
    seen = abs(nes0.A @ rU) / (np.linalg.norm(nes0.A) * np.linalg.norm(rU))
    if seen < 1e-8:
        raise DesignError(
            f"{name}: the NES does not see the unstable mode: A r1 = 0 (|A r1|/(|A||r1|)="
            f"{seen:.2g}), it is attached at a node of the mode; move it (change A)"
        )
    hd = 1e-6 * max(1.0, abs(sigma_h))
    slope = (growth_rate(primary, sigma_h + hd) - growth_rate(primary, sigma_h - hd)) / (2 * hd)

    # 2. limit curves against mu
    def rho_eps(mu: float) -> float:
        return rho_eps_U(a, b, mu, alpha, eps)

    mu_opt, rho_max, where, grid, rho_eps_grid = _maximise(rho_eps, lo, hi, n_mu)
    rho0_grid = np.array([mitigation_limit_zeroth_order(a, b, m) for m in grid])
    mu0, rho0_max, where0, _, _ = _maximise(lambda m: rho0_U(a, b, m), lo, hi, 400)
    mu0_cf = mu0_opt(a, b)
    if not rho0_max > 0:
        raise DesignError(
            f"{name}: no mitigation: the best zeroth-order limit rho^U_0={rho0_max:.4g} "
            f"(at mu={mu0:.4g}) is not beyond the Hopf point (rho <= 0); with a_R="
            f"{a.real + 0.0:.4g} the NES cannot delay the instability. Attach it elsewhere "
            "(A, B~)"
        )
    if where0 != "interior":
        warnings.append(_boundary_message(where0, mu0, lo, hi, "zeroth order", default_range, a.real))
    elif not math.isfinite(mu0_cf):
        warnings.append(
            "the closed form eq:muopt0 is undefined for this b "
            f"(b = {_complex_str(b.real, b.imag)}; it needs b_I > 0); mu0_opt is the "
            "numeric maximiser of rho^U_0"
        )
    elif abs(mu0_cf - mu0) > 1e-6:
        warnings.append(
            f"closed form eq:muopt0 gives mu={mu0_cf:.8g}, the numeric maximiser of "
            f"rho^U_0 is {mu0:.8g}; the numeric value is used"
        )
    eps_law = where != "none"
    if not eps_law:
        # not an input error: the eps-corrected law has no root for this structure; the
        # design falls back on the zeroth-order optimum and says why
        why = solve_rho_eps_U(a, b, float(mu0), alpha, eps).reason
        warnings.append(
            f"rho_eps_U_max, sigma_limit, mu_eps_opt: eq:defNewrhoml has no root for any mu in "
            f"[{lo:.6g}, {hi:.6g}] (at mu={mu0:.4g}: {why}); the design point is the "
            f"zeroth-order optimum, rho^U_0={rho0_max:.4g} at mu={mu0:.4g}"
        )
        mu_opt, rho_max = float(mu0), math.nan
    elif where != "interior":
        warnings.append(_boundary_message(where, mu_opt, lo, hi, "eps-corrected", default_range, a.real))
    if eps_law and not rho_max > 0:
        raise DesignError(
            f"{name}: no mitigation: the best eps-corrected limit rho^U_eps={rho_max:.4g} "
            f"(at mu={mu_opt:.4g}) is not beyond the Hopf point (rho <= 0); a_R="
            f"{a.real:.4g}. Attach the NES elsewhere (A, B~) or reduce m_h"
        )
    mu_design = float(mu_opt)
    ms = mu_star(a, b)

    # 3. physical values at the design point
    nes_opt = NES(eps=eps, mass=m_h, damping=mu_design * omega, stiffness=xi_h, A=A, B_tilde=B_tilde)
    red_opt = reduce_system(primary, nes_opt, sigma_h)
    sig_lim = _sigma(red, rho_max, warnings) if eps_law else None
    sig0_lim = _sigma(red, rho0_max, warnings) if math.isfinite(rho0_max) else None
    pred = predict(primary, nes_opt, rho=rho_max if eps_law else None, reduction=red_opt, with_optimum=False)
    at_opt = {
        k: pred.get(k)
        for k in (
            "mu",
            "rho",
            "sigma",
            "s_LF",
            "r_LF",
            "s_U",
            "rho_S",
            "rho0_U",
            "rho0_star",
            "a1",
            "a2",
            "f_LF",
            "Kinf",
            "r_inf",
            "eps_hat",
            "rho_eps_U",
            "rho_eps_U_asym",
            "rho_f0",
            "rho0_limit",
            "rho0_U_branch",
            "paper_mechanism",
            "paper_mechanism_reason",
        )
    }
    for w in pred.get("warnings", []):
        if eps_law or "no operating point" not in w:
            warnings.append(f"at the optimum: {w}")
    try:
        mu_asym = mu_eps_opt_asymptotic(a, b, alpha, eps) if where0 == "interior" else None
    except ParameterError:
        mu_asym = None
    sigma_curve0 = [_f(_sigma(red, r, warnings)) if math.isfinite(r) else None for r in rho0_grid]
    sigma_curve = [_f(_sigma(red, r, warnings)) if math.isfinite(r) else None for r in rho_eps_grid]
    margin = None if sig_lim is None else sig_lim - sigma_h
    out: dict[str, Any] = {
        "system": name,
        "parameter_name": pname,
        "n_dof": n,
        "eps": eps,
        "m_h": m_h,
        "xi_h": xi_h,
        "alpha": alpha,
        "sigma_hopf": sigma_h,
        "theta_hopf": sigma_h,
        "omega": omega,
        "growth_slope": slope,
        "a_re": a.real,
        "a_im": a.imag,
        "b_re": b.real,
        "b_im": b.imag,
        "mu_range": [lo, hi],
        "mu_star": _f(ms),
        "mu0_opt": _f(mu0) if where0 == "interior" else None,
        "mu0_opt_closed_form": _f(mu0_cf),
        "rho0_U_max": _f(rho0_max),
        "sigma0_limit": _f(sig0_lim),
        "mu_eps_opt": mu_design if where == "interior" else None,
        "mu_eps_opt_asym": _f(mu_asym),
        "optimum": "interior" if where == "interior" else ("boundary" if eps_law else "zeroth_order"),
        "mu_design": mu_design,
        "rho_eps_U_max": _f(rho_max),
        "sigma_limit": _f(sig_lim),
        "sigma_margin": _f(margin),
        "sigma_margin_percent": (
            _f(100.0 * margin / abs(sigma_h)) if margin is not None and sigma_h != 0 else None
        ),
        "zeta_h": mu_design * omega,
        "c_h_tilde": eps * m_h * mu_design * omega,
        "m_h_tilde": eps * m_h,
        "k_h_tilde": m_h * xi_h,
        "at_optimum": at_opt,
        "curve": {
            "mu": [float(x) for x in grid],
            "rho0": [_f(x) for x in rho0_grid],
            "rho_eps": [_f(x) for x in rho_eps_grid],
            "sigma0": sigma_curve0,
            "sigma_eps": sigma_curve,
            "rho_S": [_f(rho_S(a, b, m)) for m in grid],
        },
        "validated": False,
        "warnings": warnings,
    }
    out.update(limit_answer(out))
    if out["paper_mechanism"] is False and not validate:
        warnings.append(
            "the paper's limit does not apply here: run design --validate for the simulated limit"
        )
    out["reasons"] = _null_reasons(out, warnings, a, b)
    if validate:
        ref = out
        if not eps_law:
            # compare the simulation with the zeroth-order prediction, and say so
            ref = dict(out, rho_eps_U_max=_f(rho0_max), sigma_limit=_f(sig0_lim))
            warnings.append("validation: compared with the zeroth-order limit rho^U_0 (no eps-corrected one)")
        out.update(
            _validate(
                primary,
                red,
                ref,
                nes_opt,
                None if validate_mu is None else list(validate_mu),
                validation_options or {},
            )
        )
        out["validated"] = True
        out.update(limit_answer(out))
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
    return out
