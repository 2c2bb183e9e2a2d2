"""Every analytic prediction of the paper for one parameter point, as a flat dict.

This is the single place that chains reduction -> zeroth order -> scaling law; the
command line (``nes-repro predict``), the pipeline and the design tool all call it.
"""

from __future__ import annotations

import math
from typing import Any

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.theory.reduction import ModalReduction, reduce_system
from nes_repro.theory.scaling_law import (
    fold_scaling,
    mu_eps_opt,
    mu_eps_opt_asymptotic,
    rho_eps_U,
    rho_eps_U_asymptotic,
)
from nes_repro.theory.zeroth_order import (
    MU_MAX,
    fixed_point_stability,
    fixed_points,
    fold_points,
    mitigation_limit_zeroth_order,
    mu0_opt,
    mu_star,
    rho0_U,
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


def _clean(x: Any) -> Any:
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def predict(
    primary: PrimaryStructure,
    nes: NES,
    sigma: float | None = None,
    rho: float | None = None,
    reduction: ModalReduction | None = None,
    with_optimum: bool = True,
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

    Returns
    -------
    dict
        Keys :data:`PREDICTION_KEYS` plus ``theta`` / ``sigma``, ``eps``, ``s_e1_stability``,
        ``K0``, ``r0``, ``eps_hat``, ``mu_eps_opt_asym``, ``rho_eps_U_theta``.
        Missing quantities are ``None`` with a reason in ``warnings``.
    """
    if sigma is not None and rho is not None:
        raise ParameterError("give either sigma (theta) or rho, not both")
    red = reduction or reduce_system(primary, nes)
    a, b, mu, alpha, eps = red.a, red.b, red.mu, red.alpha, red.eps
    warnings: list[str] = []
    if sigma is not None:
        rho = red.rho(sigma)
    elif rho is not None:
        sigma = red.sigma(rho)
    out: dict[str, Any] = {
        "theta_hopf": red.sigma_hopf,
        "sigma_hopf": red.sigma_hopf,
        "parameter_name": primary.parameter_name,
        "omega": red.omega,
        "a_re": a.real,
        "a_im": a.imag,
        "b_re": b.real,
        "b_im": b.imag,
        "eps": eps,
        "mu": mu,
        "alpha": alpha,
        "rho": rho,
        "theta": sigma,
        "sigma": sigma,
    }
    keys_fold = ("s_LF", "r_LF", "s_RF", "r_RF", "s_D", "s_U")
    folds_ok = 0 < mu < MU_MAX
    if folds_ok:
        fp = fold_points(mu, alpha)
        out.update({k: fp[k] for k in keys_fold})
    else:
        out.update({k: None for k in keys_fold})
        warnings.append(
            f"mu={mu:.6g} >= 1/sqrt(3)={MU_MAX:.6f} (or <= 0): the critical manifold has "
            "no fold points (eq:rocond); fold, scaling-law and limit quantities are null"
        )
    out["rho_S"] = rho_S(a, b, mu) if mu > 0 else None
    if rho is not None and mu > 0:
        s1, s2 = fixed_points(rho, a, b, mu, alpha)
        out["s_e1"], out["s_e2"] = _clean(s1), _clean(s2)
        if not math.isfinite(s1) and not math.isfinite(s2):
            warnings.append(f"rho={rho:.6g} > rho^S={out['rho_S']:.6g}: no nontrivial fixed point (eq:exPF)")
        out["s_e1_stability"] = fixed_point_stability(s1, rho, a, b, mu, alpha) if math.isfinite(s1) else None
        out["s_e2_stability"] = fixed_point_stability(s2, rho, a, b, mu, alpha) if math.isfinite(s2) else None
    else:
        out.update({"s_e1": None, "s_e2": None, "s_e1_stability": None, "s_e2_stability": None})
        if rho is None:
            warnings.append("no operating point (theta or rho) given: rho-dependent values are null")

    out["mu0_opt"] = _clean(mu0_opt(a, b))
    if out["mu0_opt"] is None:
        from nes_repro.theory.zeroth_order import mu0_opt_numeric

        out["mu0_opt"] = mu0_opt_numeric(a, b)
        warnings.append(
            f"eq:muopt0 has no real value for b_I={b.imag:.4g} <= 0 (docs/errata.md E14); "
            "mu0_opt is the numeric maximiser of rho^U_0"
        )
    ms = mu_star(a, b)
    out["mu_star"] = _clean(ms)
    if folds_ok:
        out["rho0_U"] = rho0_U(a, b, mu)
        out["rho0_star"] = mitigation_limit_zeroth_order(a, b, mu)
        out["rho_eps_U"] = _clean(rho_eps_U(a, b, mu, alpha, eps))
        out["rho_eps_U_asym"] = _clean(rho_eps_U_asymptotic(a, b, mu, alpha, eps))
        if out["rho_eps_U"] is None:
            warnings.append("eq:defNewrhoml has no root: rho^U_eps is null")
        else:
            try:
                out["rho_eps_U_theta"] = red.sigma(out["rho_eps_U"])
            except ParameterError as err:
                out["rho_eps_U_theta"] = None
                warnings.append(str(err))
    else:
        out.update({"rho0_U": None, "rho0_star": None, "rho_eps_U": None, "rho_eps_U_asym": None})
    out.setdefault("rho_eps_U_theta", None)
    if with_optimum:
        out["mu_eps_opt"] = _clean(mu_eps_opt(a, b, alpha, eps))
        out["mu_eps_opt_asym"] = _clean(mu_eps_opt_asymptotic(a, b, alpha, eps))
        if out["mu_eps_opt"] is not None and out["mu_eps_opt"] >= MU_MAX * (1 - 1.5e-3):
            warnings.append(
                "rho^U_eps(mu) has no interior maximum: mu_eps_opt is the upper end of the "
                "search interval, 1/sqrt(3) (1 - 1e-3)"
            )
        elif out["mu_eps_opt"] is not None and out["mu_eps_opt"] <= 1.5e-3 * MU_MAX:
            warnings.append(
                "rho^U_eps(mu) has no interior maximum: mu_eps_opt is the lower end of the "
                "search interval, 1e-3/sqrt(3)"
            )
    else:
        out["mu_eps_opt"] = out["mu_eps_opt_asym"] = None

    scal = ("a1", "a2", "f_LF", "K0", "Kinf", "r0", "r_inf", "eps_hat")
    if folds_ok:
        fs = fold_scaling(rho if rho is not None else math.nan, a, b, mu, alpha, eps)
        out["a1"], out["a2"] = fs.a1, fs.a2
        if rho is not None:
            out.update({k: _clean(getattr(fs, k)) for k in scal[2:]})
            if fs.f_LF <= 0:
                warnings.append(
                    f"f^LF={fs.f_LF:.4g} <= 0 at rho={rho:.6g}: the slow flow does not reach "
                    "the left fold; K0, Kinf, r_inf are null"
                )
        else:
            out.update({k: None for k in scal[2:]})
    else:
        out.update({k: None for k in scal})
    out["warnings"] = warnings
    return {k: _clean(v) for k, v in out.items()}
