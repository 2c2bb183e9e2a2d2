import numpy as np
import pytest

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import (
    NES,
    PrimaryStructure,
    coupling_vector,
    state_matrix,
)
from nes_repro.model.wing import WingParameters, wing_nes


def test_wing_matrices_match_eq_matex(wing):
    th = 0.9
    p = WingParameters()
    C = wing.damping_matrix(th)
    K = wing.stiffness_matrix(th)
    np.testing.assert_allclose(C, [[p.zeta_x + p.gamma * th, 0], [-p.eta * p.gamma * th, p.zeta_phi]])
    np.testing.assert_allclose(K, [[p.Omega**2, p.gamma * th**2], [0, p.r_phi**2 - p.eta * p.gamma * th**2]])


def test_state_matrix_reproduces_second_order_dynamics(wing):
    # D y for y = (x, x') must equal (x', -M^-1 (C x' + K x))
    rng = np.random.default_rng(0)
    x, xd = rng.normal(size=2), rng.normal(size=2)
    th = 0.95
    y = np.concatenate([x, xd])
    expected = np.concatenate(
        [xd, -np.linalg.solve(wing.mass, wing.damping_matrix(th) @ xd + wing.stiffness_matrix(th) @ x)]
    )
    np.testing.assert_allclose(state_matrix(wing, th) @ y, expected, rtol=1e-13)


def test_coupling_conventions(wing):
    lag = wing_nes(0.01, 0.3, delta=-0.8)
    pap = wing_nes(0.01, 0.3, delta=-0.8, coupling="paper_eq")
    np.testing.assert_allclose(lag.A, [1.0, 0.8])
    np.testing.assert_allclose(lag.B_tilde, lag.A)  # Lagrangian: B~ = A^T
    np.testing.assert_allclose(pap.B_tilde, [1.0, -0.8])
    np.testing.assert_allclose(coupling_vector(wing, lag), np.linalg.solve(wing.mass, [1.0, 0.8]))


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"eps": 0.0}, "eps"),
        ({"eps": -1.0}, "eps"),
        ({"zeta_h": -0.1}, "zeta_h"),
        ({"xi_h": 0.0}, "xi_h"),
        ({"m_h": float("nan")}, "m_h"),
    ],
)
def test_nonphysical_nes_rejected_with_name(kwargs, name):
    args = {"eps": 0.01, "zeta_h": 0.3} | kwargs
    with pytest.raises(ParameterError, match=name):
        wing_nes(**args)


def test_bad_coupling_and_bad_matrices():
    with pytest.raises(ParameterError, match="coupling"):
        wing_nes(0.01, 0.3, coupling="bogus")
    with pytest.raises(ParameterError, match="square"):
        PrimaryStructure(mass=np.ones((2, 3)), damping=(np.eye(2),), stiffness=(np.eye(2),))
    with pytest.raises(ParameterError, match="shape"):
        PrimaryStructure(mass=np.eye(2), damping=(np.eye(3),), stiffness=(np.eye(2),))
    with pytest.raises(ParameterError, match="same length"):
        NES(0.01, 1.0, 0.1, 1.0, A=[1.0, 0.0], B_tilde=[1.0])
    with pytest.raises(ParameterError, match="zeta_x"):
        WingParameters(zeta_x=-1)


def test_wing_nes_takes_mu_or_zeta_h():
    from nes_repro.model.wing import wing_hopf_frequency, wing_primary
    from nes_repro.theory.reduction import critical_eigenpair, hopf_point, reduce_system

    primary = wing_primary()
    omega = critical_eigenpair(primary, hopf_point(primary))[0].imag
    assert wing_hopf_frequency() == pytest.approx(omega, rel=1e-12)
    by_mu = wing_nes(0.005, mu=0.3)
    assert by_mu.damping == pytest.approx(0.3 * omega, rel=1e-12)
    assert reduce_system(primary, by_mu).mu == pytest.approx(0.3, rel=1e-12)
    assert wing_nes(0.005, 0.25).damping == wing_nes(0.005, zeta_h=0.25).damping == 0.25
    # another wing: omega is that wing's
    params = WingParameters(eta=0.3)
    other = wing_primary(params)
    nes = wing_nes(0.01, mu=0.2, params=params)
    assert reduce_system(other, nes).mu == pytest.approx(0.2, rel=1e-12)
    for kw in ({}, {"zeta_h": 0.25, "mu": 0.3}):
        with pytest.raises(ParameterError, match="exactly one of zeta_h and mu"):
            wing_nes(0.005, **kw)
