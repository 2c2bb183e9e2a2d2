"""Property tests: random primary structures, N = 1..4 DOF.

The generator guarantees a Hopf point inside the parameter range by construction:
``M``, ``K(sigma) = K0 + sigma K1 + sigma^2 K2`` symmetric positive definite for every
``sigma >= 0`` (``K0`` positive definite, ``K1``, ``K2`` semidefinite), so ``det K > 0`` and no
eigenvalue can cross the imaginary axis at 0 (no divergence); ``C(sigma) = C0 - sigma C1``
with ``C0`` positive definite (stable at ``sigma = 0``) and ``C1 = v v^T + G`` (``G``
skew-symmetric, gyroscopic), whose rank-one negative damping makes one eigenvalue tend to
``+sigma v^T M^-1 v`` as ``sigma -> inf``: stability is lost, and only through a Hopf
bifurcation.  The range is then set to ``(0, u sigma_H)``, ``u in [1.5, 3]``, with
``sigma_H`` found by a bracket grown geometrically (two pairs crossing at once has
probability zero and is rejected).
"""

import math

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from nes_repro.design.optimise import DesignError, design
from nes_repro.design.options import DesignOptions
from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure, state_matrix
from nes_repro.theory.predict import predict
from nes_repro.theory.reduction import (
    critical_eigenpair,
    growth_rate,
    hopf_point,
    reduce_system,
)
from nes_repro.theory.zeroth_order import MU_MAX


def _spd(rng, n, shift):
    X = rng.normal(size=(n, n))
    return X @ X.T / n + shift * np.eye(n)


def _max_real(p, s):
    return float(np.max(np.linalg.eigvals(state_matrix(p, s)).real))


def make_structure(n: int, seed: int, u: float, degree_k: int, degree_c: int) -> PrimaryStructure:
    rng = np.random.default_rng(seed)
    M = _spd(rng, n, 0.3)
    K = [_spd(rng, n, 0.3)] + [rng.uniform(0, 0.5) * _spd(rng, n, 0.0) for _ in range(degree_k)]
    C0 = rng.uniform(0.02, 0.2) * _spd(rng, n, 0.2)
    v = rng.normal(size=n)
    G = rng.normal(size=(n, n))
    C1 = np.outer(v, v) + 0.3 * (G - G.T)
    C = [C0, -C1] + [0.05 * rng.uniform(-1, 1) * _spd(rng, n, 0.0) for _ in range(degree_c - 1)]

    def P(hi):
        return PrimaryStructure(mass=M, damping=tuple(C), stiffness=tuple(K), sigma_range=(0.0, hi))

    hi = 0.5
    while _max_real(P(hi), hi) <= 0:
        hi *= 2
        if hi > 1e4:  # the quadratic damping term may re-stabilise: reject
            break
    assume(hi <= 1e4)
    try:
        sh = hopf_point(P(hi), n_scan=801)
    except ParameterError:
        assume(False)
    return P(u * sh)


structures = st.builds(
    make_structure,
    n=st.integers(1, 4),
    seed=st.integers(0, 2**32 - 1),
    u=st.floats(1.5, 3.0),
    degree_k=st.integers(0, 2),
    degree_c=st.integers(1, 2),
)

nes_params = st.fixed_dictionaries(
    {
        "mu": st.floats(0.05, 0.55),
        "eps": st.floats(1e-3, 3e-2),
        "m_h": st.floats(0.5, 3.0),
        "xi_h": st.floats(1.0, 10.0),
        "seed": st.integers(0, 2**32 - 1),
        "reciprocal": st.booleans(),
    }
)


def _nes(p: PrimaryStructure, q, omega: float) -> NES:
    rng = np.random.default_rng(q["seed"])
    A = rng.normal(size=p.n_dof)
    B = A.copy() if q["reciprocal"] else rng.normal(size=p.n_dof)
    return NES(eps=q["eps"], mass=q["m_h"], damping=q["mu"] * omega, stiffness=q["xi_h"], A=A, B_tilde=B)


@given(structures)
def test_hopf_point_inside_the_range_and_biorthogonal_modes(p):
    lo, hi = p.sigma_range
    sh = hopf_point(p)
    assert lo < sh < hi
    assert abs(growth_rate(p, sh)) < 1e-9
    lam, r1, l1 = critical_eigenpair(p, sh)
    assert lam.imag > 0
    D = state_matrix(p, sh)
    # L^T R = I with the plain transpose, checked against an independent decomposition
    w, R = np.linalg.eig(D)
    k = int(np.argmin(np.abs(w - lam)))
    scale = np.max(np.abs(l1)) * np.max(np.abs(R))
    others = np.delete(np.arange(w.size), k)
    assert abs(l1 @ r1 - 1) < 1e-9
    assert np.max(np.abs(l1 @ R[:, others])) < 1e-9 * scale
    np.testing.assert_allclose(l1 @ D, lam * l1, atol=1e-9 * np.max(np.abs(l1)) * np.max(np.abs(D)))
    np.testing.assert_allclose(D @ r1, lam * r1, atol=1e-9 * np.max(np.abs(r1)) * np.max(np.abs(D)))


@given(structures, nes_params, st.complex_numbers(min_magnitude=0.1, max_magnitude=10, allow_nan=False))
def test_reduction_is_independent_of_the_eigenvector_scaling(p, q, c):
    sh = hopf_point(p)
    omega = critical_eigenpair(p, sh)[0].imag
    nes = _nes(p, q, omega)
    red = reduce_system(p, nes, sh)
    assume(abs(red.a) > 1e-8)
    # b = j a at the Hopf point (docs/derivation.md section 3), for every structure
    assert red.b == pytest.approx(1j * red.a, rel=1e-8, abs=1e-12)
    # r1 -> c r1, l1 -> l1 / c leaves a and b unchanged
    from nes_repro.theory.reduction import coupling_matrices

    n = p.n_dof
    D1, D2, D3 = coupling_matrices(p, nes, sh)
    from nes_repro.model.structure import mass_normalised_matrices

    C, K = mass_normalised_matrices(p, sh)
    r1, l1 = c * red.r1, red.l1 / c
    kappa = (nes.A @ K @ r1[:n] + nes.A @ C @ r1[n:]) / omega**2
    a = -(l1 @ D1 @ r1) / omega
    b = kappa * (-1j * (l1 @ D2) / omega + (l1 @ D3))
    assert (a, b) == (pytest.approx(red.a, rel=1e-9), pytest.approx(red.b, rel=1e-9))
    # rho(sigma) and its inverse
    s = sh + 0.3 * (p.sigma_range[1] - sh)
    assert red.sigma(red.rho(s)) == pytest.approx(s, rel=1e-9)


def _check_nulls(pred):
    out = pred.to_json({})
    for k, v in out.items():
        if v is None:
            assert out["reasons"].get(k), f"{k} is null without a reason"
    assert all(isinstance(w, str) and w and "\n" not in w for w in out["warnings"])


@given(structures, nes_params, st.floats(0.0, 0.5))
def test_predict_never_raises_and_every_null_has_a_reason(p, q, t):
    sh = hopf_point(p)
    omega = critical_eigenpair(p, sh)[0].imag
    nes = _nes(p, q, omega)
    red = reduce_system(p, nes, sh)
    sigma = sh + t * (p.sigma_range[1] - sh)
    out = predict(p, nes, sigma=sigma, reduction=red)
    _check_nulls(out)
    assert (out.s_LF is None) == (not 0 < red.mu < MU_MAX)
    if out.rho_eps_U is not None:
        assert out.rho_eps_U <= out.rho0_limit + 1e-9 * (1 + abs(out.rho0_limit))
    # no operating point: the rho-dependent values are null, with that reason
    out = predict(p, nes, reduction=red, with_optimum=False)
    _check_nulls(out)
    assert out.rho is None and "no operating point" in out.reasons["f_LF"]


@given(structures, nes_params)
def test_design_never_raises_but_for_an_undesignable_structure(p, q):
    sh = hopf_point(p)
    omega = critical_eigenpair(p, sh)[0].imag
    nes = _nes(p, q, omega)
    try:
        # the wing's step keeps the searches cheap (the structure's own step and the
        # convergence rerun have their tests: test_structure_step_on_random_structures,
        # test_design_convergence.py), as do short, coarse searches: the property is about
        # exceptions and nulls, not the limits' accuracy
        d = design(
            p,
            nes.A,
            nes.B_tilde,
            q["eps"],
            m_h=q["m_h"],
            xi_h=q["xi_h"],
            n_mu=9,
            options=DesignOptions(limit={"dt": 0.05, "t_end": 30.0, "rtol": 1e-2, "n_verify": 0}),
            check_convergence=False,
        )
    except DesignError as err:
        msg = str(err)
        assert msg and "\n" not in msg
        assert "no mitigation" in msg or "does not see the unstable mode" in msg
        return
    for k, v in d.to_json().items():
        if v is None:
            assert d.reasons.get(k), f"{k} is null without a reason"
    assert math.isfinite(d.rho0_U_max) and d.rho0_U_max > 0


@given(structures, nes_params)
def test_structure_step_on_random_structures(p, q):
    """The structure's step and initial amplitude exist and resolve every time scale."""
    from nes_repro.design.convergence import structure_step
    from nes_repro.design.optimise import DEFAULT_MU_RANGE
    from nes_repro.design.step import R0_FRACTION, STEP_FRACTION

    sh = hopf_point(p)
    nes = _nes(p, q, critical_eigenpair(p, sh)[0].imag)
    red = reduce_system(p, nes, sh)
    opts, rec = structure_step(red, DesignOptions(), DEFAULT_MU_RANGE)
    assert STEP_FRACTION / 2 < rec["fraction"] <= STEP_FRACTION and opts.limit["dt"] == rec["dt"] > 0
    assert rec["omega_fastest"] >= max(rec["omega_modes"], rec["omega_nes"]) >= red.omega
    assert R0_FRACTION / 2 < opts.limit["r0"] * math.sqrt(red.alpha) <= R0_FRACTION
