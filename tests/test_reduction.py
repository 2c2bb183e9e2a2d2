from pathlib import Path

import numpy as np
import pytest

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import PrimaryStructure
from nes_repro.theory.reduction import (
    coupling_matrices,
    critical_eigenpair,
    growth_rate,
    hopf_point,
    printed_a_b,
)


def test_hopf_point_of_the_wing(theta_hopf, wing):
    # paper, section 6: Theta_Hopf = 0.933
    assert theta_hopf == pytest.approx(0.933, abs=5e-4)
    assert abs(growth_rate(wing, theta_hopf)) < 1e-12
    assert growth_rate(wing, theta_hopf - 1e-3) < 0 < growth_rate(wing, theta_hopf + 1e-3)


def test_biorthogonality_plain_transpose(wing, theta_hopf):
    lam, r1, l1 = critical_eigenpair(wing, theta_hopf)
    from nes_repro.model.structure import state_matrix

    D = state_matrix(wing, theta_hopf)
    assert lam.imag > 0
    np.testing.assert_allclose(D @ r1, lam * r1, atol=1e-12)
    np.testing.assert_allclose(l1 @ D, lam * l1, atol=1e-12)
    assert l1 @ r1 == pytest.approx(1.0, abs=1e-12)
    # plain transpose, not Hermitian: l1^T conj(r1) = 0 (biorthogonal to the conjugate mode)
    assert abs(l1 @ np.conj(r1)) < 1e-12


def test_a_b_independent_of_eigenvector_scaling(wing_red):
    # rescaling r1 -> c r1, l1 -> l1/c leaves a and b unchanged
    red = wing_red
    D1, D2, D3 = coupling_matrices(red.primary, red.nes, red.sigma_hopf)
    c = 0.3 - 2.1j
    r1, l1 = c * red.r1, red.l1 / c
    n = red.primary.n_dof
    from nes_repro.model.structure import mass_normalised_matrices

    C, K = mass_normalised_matrices(red.primary, red.sigma_hopf)
    kappa = (red.nes.A @ K @ r1[:n] + red.nes.A @ C @ r1[n:]) / red.omega**2
    a = -(l1 @ D1 @ r1) / red.omega
    b = kappa * (-1j * (l1 @ D2) / red.omega + l1 @ D3)
    assert a == pytest.approx(red.a, rel=1e-12)
    assert b == pytest.approx(red.b, rel=1e-12)


def test_b_equals_j_a_identity(wing_red):
    # At the Hopf point (K + lambda C) r^U = -lambda^2 r^U = omega^2 r^U, so kappa = A r^U
    # and b = j a for any attachment; a structural check of the derivation.
    n = wing_red.primary.n_dof
    assert wing_red.kappa == pytest.approx(wing_red.nes.A @ wing_red.r1[:n], rel=1e-10)
    assert wing_red.b == pytest.approx(1j * wing_red.a, rel=1e-10)


def test_printed_a_b_differ_by_omega_factors(wing_red):
    a_p, b_p = printed_a_b(wing_red)
    assert a_p == pytest.approx(wing_red.a * wing_red.omega, rel=1e-12)
    # printed b misses 1/omega on the D2 term and 1/omega on the whole (1/omega^2 vs ^3)
    assert abs(b_p - wing_red.b) > 1e-3


def test_mu_alpha_and_rho_inverse(wing_red):
    assert wing_red.mu == pytest.approx(0.25 / wing_red.omega)
    assert wing_red.alpha == pytest.approx(5.0 / wing_red.omega**2)
    for rho in (0.5, 1.8, 4.0):
        th = wing_red.sigma(rho)
        assert wing_red.rho(th) == pytest.approx(rho, rel=1e-10)


def test_omega_equals_imaginary_part_at_hopf(wing_red, wing):
    lam = critical_eigenpair(wing, wing_red.sigma_hopf)[0]
    assert wing_red.omega == pytest.approx(lam.imag, rel=1e-14)
    assert 0.5 < wing_red.omega < 1.0


def test_non_hopf_and_stable_systems_rejected():
    stable = PrimaryStructure(
        mass=np.eye(1),
        damping=(np.array([[0.1]]),),
        stiffness=(np.array([[1.0]]),),
        sigma_range=(0.0, 1.0),
    )
    with pytest.raises(ParameterError, match="no instability"):
        hopf_point(stable)
    # divergence: stiffness 1 - 2 sigma crosses zero, a real eigenvalue goes unstable
    divergence = PrimaryStructure(
        mass=np.eye(1),
        damping=(np.array([[0.1]]),),
        stiffness=(np.array([[1.0]]), np.array([[-2.0]])),
        sigma_range=(0.0, 1.0),
    )
    with pytest.raises(ParameterError, match="not a Hopf"):
        hopf_point(divergence)


ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("sigma_range", [[0.0, 3.0], [0.0, 2.0]])
def test_an_undamped_structure_is_neutral_not_unstable(tmp_path, sigma_range):
    # Ziegler's pendulum without hinge damping: Re lambda = 0 up to flutter, and its
    # round-off (1e-16) must neither place a Hopf point at P = 6e-9 nor call it unstable
    import yaml

    from nes_repro.model.structure_file import load_structure

    d = yaml.safe_load((ROOT / "config/systems/ziegler.yaml").read_text())
    d["constants"]["c_h"] = 0
    d["parameter"]["range"] = sigma_range
    f = tmp_path / "undamped.yaml"
    f.write_text(yaml.safe_dump(d))
    with pytest.raises(ParameterError, match="neutrally stable at P=0.0 .* no damping"):
        hopf_point(load_structure(f).primary)


def test_a_lightly_damped_structure_keeps_its_hopf_point(tmp_path):
    # a damping ratio far above round-off (c_h = 1e-4) is a damped structure: its Hopf point
    # is found, near the undamped flutter load 2.086 (the destabilisation paradox, P < 41/28)
    import yaml

    from nes_repro.model.structure_file import load_structure

    d = yaml.safe_load((ROOT / "config/systems/ziegler.yaml").read_text())
    d["constants"]["c_h"] = 1e-4
    f = tmp_path / "light.yaml"
    f.write_text(yaml.safe_dump(d))
    p = hopf_point(load_structure(f).primary)
    assert 1.3 < p < 41 / 28 + 1e-3


def test_sigma_of_rho_reaches_as_far_as_the_limit_searches_cap():
    # the inverse searches up to 4 range-widths from the Hopf point, as reachable_rho_max
    # samples: a rho whose parameter lies 3.5 widths away is found (the geometric bracket
    # used to stop at 3.1 widths, and the limit search then failed on a reachable rho)
    import numpy as np

    from nes_repro.model.structure import PrimaryStructure
    from nes_repro.theory.reduction import hopf_point, sigma_of_rho

    p = PrimaryStructure(
        mass=np.eye(1),
        damping=(np.array([[0.02]]), np.array([[-1.0]])),
        stiffness=(np.array([[100.0]]), np.zeros((1, 1))),
        sigma_range=(0.0, 0.2),
    )
    sh = hopf_point(p)
    eps, omega = 0.01, 10.0
    target = sh + 3.5  # the range is 0.2 wide, its span counted as 1
    rho = (target - 0.02) / 2 / (eps * omega)  # Re lambda = (sigma - 0.02) / 2
    assert sigma_of_rho(p, rho, eps, omega, sh) == pytest.approx(target, rel=1e-3)


def _wing_copy(wing):
    """The same structure, built again: no memo of the first one's eigen-solves."""
    return PrimaryStructure(
        wing.mass,
        wing.damping,
        wing.stiffness,
        wing.cubic,
        wing.parameter_name,
        wing.sigma_range,
        wing.dof_names,
    )


def test_a_memoised_eigen_solve_is_the_first_one_to_the_bit(wing, theta_hopf):
    fresh = _wing_copy(wing)
    sigmas = [theta_hopf * f for f in (0.9, 1.0, 1.1)]
    first = [critical_eigenpair(fresh, s) for s in sigmas]
    again = [critical_eigenpair(fresh, s) for s in reversed(sigmas)][::-1]
    other = [critical_eigenpair(_wing_copy(wing), s) for s in sigmas]
    for a, b, c in zip(first, again, other):
        assert a[0] == b[0] == c[0]
        for i in (1, 2):
            assert np.array_equal(a[i], b[i]) and np.array_equal(a[i], c[i])
            a[i][0] = 99.0  # the caller's copy: the memo is not touched
    assert critical_eigenpair(fresh, sigmas[0])[1][0] != 99.0
    assert growth_rate(fresh, sigmas[2]) == first[2][0].real
    memo = fresh.__dict__["_critical_eig_memo"]
    assert len(memo) == 3 and not memo[float(sigmas[0])][1].flags.writeable


def test_the_memo_is_bounded_and_left_out_of_a_pickle(wing, theta_hopf, monkeypatch):
    import pickle

    from nes_repro.theory import reduction

    monkeypatch.setattr(reduction, "EIG_MEMO_SIZE", 4)
    fresh = _wing_copy(wing)
    for k in range(10):
        growth_rate(fresh, theta_hopf * (1 + 0.01 * k))
    memo = fresh.__dict__["_critical_eig_memo"]
    assert sorted(memo) == [theta_hopf * (1 + 0.01 * k) for k in range(6, 10)]  # the oldest went first
    back = pickle.loads(pickle.dumps(fresh))
    assert "_critical_eig_memo" not in back.__dict__
    assert growth_rate(back, theta_hopf) == growth_rate(fresh, theta_hopf)


def test_a_structure_keeps_the_matrices_it_was_built_with(wing):
    mass = np.array(wing.mass)
    s = PrimaryStructure(mass, wing.damping, wing.stiffness)
    mass[0, 0] = 7.0  # the caller's array changes: the structure, and its memos, do not
    assert s.mass[0, 0] == wing.mass[0, 0]
    with pytest.raises(ValueError):
        s.stiffness[0][0, 0] = 1.0
