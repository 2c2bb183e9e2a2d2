"""Self-describing xarray datasets of the analytic predictions (pipeline intermediates).

Each builder returns an :class:`xarray.Dataset` whose coordinates are named for the swept
parameter and whose variables carry ``units``, ``long_name`` and the paper ``equation``
they implement.  Provenance attrs (package version, git commit, config) are added by
:func:`nes_repro.pipeline.io.write_dataset`.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import PrimaryStructure
from nes_repro.theory.centre_manifold import airy_zeros
from nes_repro.theory.equations import number_refs
from nes_repro.theory.reduction import ModalReduction, growth_rate
from nes_repro.theory.scaling_law import (
    airy_law_qa,
    airy_law_s,
    fold_scaling,
    mu_eps_opt_asymptotic,
    mu_eps_opt_branch,
    rho_eps_U,
    rho_eps_U_asymptotic,
)
from nes_repro.theory.zeroth_order import (
    MU_MAX,
    critical_manifold,
    fold_points,
    is_attracting,
    mitigation_limit_zeroth_order,
    mu0_opt,
    mu_star,
    rho0_U,
    rho_S,
)

__all__ = [
    "reduction_dataset",
    "critical_manifold_dataset",
    "airy_law_dataset",
    "analytic_limits_dataset",
    "theta_rho_dataset",
    "optimal_damping_dataset",
    "mu_grid",
    "data_variable",
    "normal_form_reference",
]


def data_variable(data, dims, units: str = "1", long_name: str = "", equation: str = "") -> xr.Variable:
    """A float variable of a dataset with the attributes every variable of the pipeline carries.

    Parameters
    ----------
    data : array_like
        The values (stored as float).
    dims : tuple of str
        Its dimensions.
    units, long_name : str
        The netCDF ``units`` and ``long_name`` attributes.
    equation : str, optional
        The paper's equation label (``"eq:laidNES"``); stored with its number in the paper
        (:func:`~nes_repro.theory.equations.number_refs`), omitted when empty.

    Returns
    -------
    xarray.Variable
    """
    attrs = {"units": units, "long_name": long_name}
    if equation:
        attrs["equation"] = number_refs(equation)
    return xr.Variable(dims, np.asarray(data, dtype=float), attrs=attrs)


def mu_grid(n: int, margin: float = 1e-3) -> np.ndarray:
    """``n`` values of mu strictly inside ``(0, 1/sqrt 3)``: ``[margin, (1-margin)/sqrt 3]``."""
    if n < 2:
        raise ParameterError(f"n_mu must be >= 2, got {n}")
    if not 0 < margin < 0.5:
        raise ParameterError(f"mu_margin must be in (0, 0.5), got {margin}")
    return np.linspace(margin * MU_MAX, (1 - margin) * MU_MAX, n)


def reduction_dataset(red: ModalReduction) -> xr.Dataset:
    """The reduced model: Hopf point, omega, a, b, mu, alpha (eq:rhodef, eq:slowcomplex2)."""
    ds = xr.Dataset(
        {
            "sigma_hopf": data_variable(
                red.sigma_hopf, (), "1", f"Hopf point ({red.primary.parameter_name})"
            ),
            "omega": data_variable(red.omega, (), "1", "Im lambda_1 at the Hopf point"),
            "a_re": data_variable(red.a.real, (), "1", "Re a", "eq:slowcomplex2"),
            "a_im": data_variable(red.a.imag, (), "1", "Im a", "eq:slowcomplex2"),
            "b_re": data_variable(red.b.real, (), "1", "Re b", "eq:slowcomplex2"),
            "b_im": data_variable(red.b.imag, (), "1", "Im b", "eq:slowcomplex2"),
            "mu": data_variable(red.mu, (), "1", "mu = eta_h/omega", "eq:parammualp"),
            "alpha": data_variable(red.alpha, (), "1", "alpha = k_h/omega^2", "eq:parammualp"),
            "eps": data_variable(red.eps, (), "1", "small parameter"),
        }
    )
    ds.attrs["parameter_name"] = red.primary.parameter_name
    return ds


def critical_manifold_dataset(
    mu: float, alpha: float, n_s: int = 600, s_max_factor: float = 1.35
) -> xr.Dataset:
    """``H(s)`` with its attracting mask and the points s^LF, s^RF, s^D, s^U (Fig. 1).

    ``s`` runs over ``[0, s_max_factor * s^U]``.
    """
    fp = fold_points(mu, alpha)
    s = np.linspace(0.0, s_max_factor * fp["s_U"], n_s)
    ds = xr.Dataset(
        {
            "r": data_variable(critical_manifold(s, mu, alpha), ("s",), "1", "r = H(s)", "eq:RealCMa"),
            "attracting": xr.Variable(
                ("s",),
                is_attracting(s, mu, alpha).astype("i1"),
                attrs={"units": "1", "long_name": "1 where d_s H > 0 (attracting)"},
            ),
        },
        coords={"s": data_variable(s, ("s",), "1", "NES amplitude s")},
    )
    for k, v in fp.items():
        ds[k] = data_variable(v, (), "1" if k != "Delta_LF" else "rad", k, "eq:rNrm / eq:N2")
    ds.attrs.update({"mu": mu, "alpha": alpha})
    return ds


def airy_law_dataset(red: ModalReduction, rho: float, n_r: int = 800, r_span: float = 0.12) -> xr.Dataset:
    """Scaling law ``s*(r)`` near the left fold (eq:srAi1) and r^LF, r^0, r^inf (Fig. 5a)."""
    fs = fold_scaling(rho, red.a, red.b, red.mu, red.alpha, red.eps)
    if not math.isfinite(fs.Kinf):
        raise ParameterError(f"f^LF <= 0 at rho={rho}: the slow flow does not reach the fold")
    r = np.linspace(max(fs.r_LF - r_span, 1e-6), fs.r_inf, n_r)[:-1]
    ds = xr.Dataset(
        {"s_star": data_variable(airy_law_s(r, fs), ("r",), "1", "s*(r), Airy scaling law", "eq:srAi1")},
        coords={"r": data_variable(r, ("r",), "1", "modal amplitude r")},
    )
    for k in ("s_LF", "r_LF", "a1", "a2", "f_LF", "eps_hat", "K0", "Kinf", "r0", "r_inf"):
        ds[k] = data_variable(getattr(fs, k), (), "1", k, "eq:aa, eq:vepsh, eq:rinfty")
    ds.attrs.update({"rho": rho, "mu": red.mu, "alpha": red.alpha, "eps": red.eps})
    return ds


def analytic_limits_dataset(
    a: complex, b: complex, alpha: float, eps_values, n_mu: int = 200, mu_margin: float = 1e-3
) -> xr.Dataset:
    """Predicted mitigation limits against (eps, mu) (Fig. 6 lines).

    Variables: ``rho0_star`` (eq:laidNES), ``rho_eps_U`` (solved eq:defNewrhoml),
    ``rho_eps_U_asym`` (eq:mitlimEps); plus ``rho0_U``, ``rho_S`` and ``mu_star``.
    """
    eps_values = np.asarray(eps_values, dtype=float)
    mus = mu_grid(n_mu, mu_margin)
    sol = np.full((eps_values.size, mus.size), np.nan)
    asym = np.full_like(sol, np.nan)
    for i, e in enumerate(eps_values):
        for j, m in enumerate(mus):
            sol[i, j] = rho_eps_U(a, b, m, alpha, e)
            asym[i, j] = rho_eps_U_asymptotic(a, b, m, alpha, e)
    zero = np.array([mitigation_limit_zeroth_order(a, b, m) for m in mus])
    ds = xr.Dataset(
        {
            "rho0_star": data_variable(zero, ("mu",), "1", "zeroth-order mitigation limit", "eq:laidNES"),
            "rho0_U": data_variable([rho0_U(a, b, m) for m in mus], ("mu",), "1", "rho^U_0", "eq:rho10"),
            "rho_S": data_variable([rho_S(a, b, m) for m in mus], ("mu",), "1", "rho^S", "eq:exPF"),
            "rho_eps_U": data_variable(sol, ("eps", "mu"), "1", "rho^U_eps solved", "eq:defNewrhoml"),
            "rho_eps_U_asym": data_variable(asym, ("eps", "mu"), "1", "rho^U_eps asymptotic", "eq:mitlimEps"),
            "mu_star": data_variable(mu_star(a, b), (), "1", "mu*: rho^U_0 = rho^S"),
        },
        coords={
            "eps": data_variable(eps_values, ("eps",), "1", "small parameter eps"),
            "mu": data_variable(mus, ("mu",), "1", "NES damping mu", "eq:parammualp"),
        },
    )
    ds.attrs.update({"alpha": alpha, "mu_margin": mu_margin, **_ab_attrs(a, b)})
    return ds


def _ab_attrs(a: complex, b: complex) -> dict[str, float]:
    """The slow-flow coefficients as attrs: every limit of the dataset depends on them (eq:slowcomplex2)."""
    return {"a_re": a.real, "a_im": a.imag, "b_re": b.real, "b_im": b.imag}


def theta_rho_dataset(
    primary: PrimaryStructure,
    omega: float,
    sigma_hopf: float,
    eps_values,
    rho_max: float = 4.0,
    n_rho: int = 200,
) -> xr.Dataset:
    """Physical parameter against rho (Fig. 7): ``sigma(rho)`` for each eps (eq:rhodef)."""
    from nes_repro.theory.reduction import sigma_of_rho

    eps_values = np.asarray(eps_values, dtype=float)
    rhos = np.linspace(0.0, rho_max, n_rho)

    def inv(r: float, e: float) -> float:
        try:
            return sigma_of_rho(primary, r, e, omega, sigma_hopf)
        except ParameterError:  # rho beyond the maximum of Re lambda_1 / (eps omega)
            return math.nan

    sig = np.array([[inv(r, e) for r in rhos] for e in eps_values])
    if np.isnan(sig[-1, -1]):
        raise ParameterError(f"rho_max={rho_max} is not reached for eps={eps_values[-1]}: lower rho_max")
    # consistency: rho(sigma(rho)) = rho
    back = growth_rate(primary, float(sig[-1, -1])) / (eps_values[-1] * omega)
    if not math.isclose(back, rhos[-1], rel_tol=1e-8, abs_tol=1e-10):
        raise RuntimeError("sigma_of_rho inversion failed")
    return xr.Dataset(
        {"sigma": data_variable(sig, ("eps", "rho"), "1", primary.parameter_name, "eq:rhodef")},
        coords={
            "eps": data_variable(eps_values, ("eps",), "1", "small parameter eps"),
            "rho": data_variable(rhos, ("rho",), "1", "generalised bifurcation parameter rho"),
        },
        attrs={"parameter_name": primary.parameter_name, "sigma_hopf": sigma_hopf},
    )


#: Largest step of the numeric mu^opt_eps between neighbouring eps of Fig. 8: where the
#: optimum moves faster (the wing near eps = 0.042), eps midpoints are added.
MU_OPT_STEP_MAX = 0.01
#: Rounds of midpoint insertion (each at most doubles the points of a steep stretch).
_REFINE_ROUNDS = 4


def optimal_damping_dataset(
    a: complex, b: complex, alpha: float, eps_values, mu_margin: float = 1e-3, n_grid: int = 60
) -> xr.Dataset:
    """Optimal NES damping against eps (Fig. 8): mu^opt_0, numeric mu^opt_eps, eq:muoptEpsAs.

    ``eps_values`` are refined by midpoints where mu^opt_eps moves by more than
    :data:`MU_OPT_STEP_MAX` between neighbours, so that the drawn line follows the optimum.
    """
    opt = {
        float(e): mu_eps_opt_branch(a, b, alpha, float(e), mu_margin=mu_margin, n_grid=n_grid)
        for e in np.asarray(eps_values, dtype=float)
    }
    for _ in range(_REFINE_ROUNDS):
        es = sorted(opt)
        steep = [
            0.5 * (e0 + e1) for e0, e1 in zip(es, es[1:]) if abs(opt[e1][0] - opt[e0][0]) > MU_OPT_STEP_MAX
        ]
        if not steep:
            break
        for e in steep:
            opt[e] = mu_eps_opt_branch(a, b, alpha, e, mu_margin=mu_margin, n_grid=n_grid)
    eps_values = np.array(sorted(opt))
    opt = [opt[e] for e in eps_values]
    num = np.array([o[0] for o in opt])
    asym = np.array([mu_eps_opt_asymptotic(a, b, alpha, e) for e in eps_values])
    return xr.Dataset(
        {
            "mu0_opt": data_variable(mu0_opt(a, b), (), "1", "mu^opt_0", "eq:muopt0"),
            "mu_eps_opt": data_variable(
                num, ("eps",), "1", "numeric maximiser of rho^U_eps", "eq:defNewrhoml, eq:drho1"
            ),
            "mu_eps_opt_asym": data_variable(
                asym, ("eps",), "1", "asymptotic mu^opt_eps", "eq:muoptEpsAs (sign corrected)"
            ),
            "maximum_branch": xr.Variable(
                ("eps",),
                np.array([o[1] for o in opt], dtype="i2"),
                attrs={
                    "units": "1",
                    "long_name": "rank, from low mu, of the local maximum of rho^U_eps(mu) at the optimum",
                },
            ),
            "n_maxima": xr.Variable(
                ("eps",),
                np.array([o[2] for o in opt], dtype="i2"),
                attrs={"units": "1", "long_name": "local maxima of rho^U_eps(mu) on the search grid"},
            ),
            "at_boundary": xr.Variable(
                ("eps",),
                (num >= (1 - 1.5 * mu_margin) * MU_MAX).astype("i1"),
                attrs={"units": "1", "long_name": "1 where rho^U_eps has no interior maximum"},
            ),
        },
        coords={"eps": data_variable(eps_values, ("eps",), "1", "small parameter eps")},
        attrs={"alpha": alpha, "mu_margin": mu_margin, "mu_max": MU_MAX, **_ab_attrs(a, b)},
    )


def normal_form_reference(eps_hat: float, v: np.ndarray) -> dict[str, np.ndarray]:
    """Airy law ``q_a*(v)`` on ``v`` and the lines of Fig. 2: its first zero and singularity."""
    z0, zi = airy_zeros()
    return {
        "q_star": airy_law_qa(np.asarray(v, dtype=float), eps_hat),
        "v_zero": z0 * eps_hat ** (2 / 3),
        "v_sing": zi * eps_hat ** (2 / 3),
    }
