"""The SI-unit example structures of config/systems/ against their textbook models."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from nes_repro.model.structure import state_matrix
from nes_repro.model.structure_file import load_structure
from nes_repro.theory.reduction import critical_eigenpair, hopf_point

SYSTEMS = "config/systems/"


@pytest.mark.parametrize(
    "name, sigma_hopf, omega",
    [("section_si", 21.968, 27.390), ("tower_si", 46.605, 6.3990), ("helicopter_si", 4.690, 15.959)],
)
def test_hopf_points_are_the_files_comments(name, sigma_hopf, omega):
    p = load_structure(SYSTEMS + f"{name}.yaml").primary
    sh = hopf_point(p)
    assert sh == pytest.approx(sigma_hopf, abs=1e-3)
    assert critical_eigenpair(p, sh)[0].imag == pytest.approx(omega, rel=1e-4)


def test_tower_hopf_point_is_den_hartog_s_criterion():
    """2 zeta w_1 m_1 = (1/2) rho_a D A1 U phi^T L phi / phi^T phi, first mode phi."""
    c = load_structure(SYSTEMS + "tower_si.yaml").constants
    w1 = 0.6180339887498949 * np.sqrt(c["k"] / c["m"])
    u_h = 2 * c["zeta"] * w1 * c["m"] / (0.5 * c["rho_a"] * c["D"] * c["A1"] * c["l"])
    p = load_structure(SYSTEMS + "tower_si.yaml").primary
    assert hopf_point(p) == pytest.approx(u_h, rel=1e-9)


def test_jeffcott_whirl_onset_is_kimball_s_closed_form():
    """Omega_H = omega_n (1 + c_e / c_i), whirling at omega_n; the backward whirl decays at
    (c_e + c_i) / m at the same frequency, so the single-mode premise fails."""
    from nes_repro.theory.mechanism import MODE_SEPARATION_MIN, check_reduction
    from nes_repro.theory.reduction import reduce_system

    spec = load_structure(SYSTEMS + "jeffcott_si.yaml")
    c = spec.constants
    wn = np.sqrt(c["k"] / c["m"])
    sh = hopf_point(spec.primary)
    assert sh == pytest.approx(wn * (1 + c["c_e"] / c["c_i"]), rel=1e-9)
    assert critical_eigenpair(spec.primary, sh)[0].imag == pytest.approx(wn, rel=1e-9)
    ev = np.linalg.eigvals(state_matrix(spec.primary, sh))
    assert np.min(np.abs(ev - complex(-(c["c_e"] + c["c_i"]) / c["m"], wn))) < 1e-6 * wn
    red = reduce_system(spec.primary, spec.nes(0.01, 0.3 * wn), sh)
    chk = check_reduction(red, 0.5)
    assert chk.extra["mode_separation_ratio"] == pytest.approx(6.0 / (0.01 * wn), rel=1e-3)
    assert chk.extra["mode_separation_ratio"] < MODE_SEPARATION_MIN and not chk.conditions["single_mode"]


def _blade_by_blade(c, omega_rotor, t_end, y0_multiblade):
    """The N-blade model in the rotating frame, integrated blade by blade (periodic coefficients)."""
    n, S, I = int(c["N"]), c["S"], c["I"]
    kz = c["K_z"] + c["e"] * S * omega_rotor**2
    mx, my = c["M_x"] + n * c["m_b"], c["M_y"] + n * c["m_b"]
    cx, cy = 2 * c["z_g"] * mx * c["w_x"], 2 * c["z_g"] * my * c["w_y"]
    kx, ky = mx * c["w_x"] ** 2, my * c["w_y"] ** 2
    phase = 2 * np.pi * np.arange(n) / n

    def rhs(t, y):
        x, yy, z = y[0], y[1], y[2 : 2 + n]
        xd, yd, zd = y[2 + n], y[3 + n], y[4 + n :]
        psi = omega_rotor * t + phase
        s, co = np.sin(psi), np.cos(psi)
        # unknowns x'', y'', zeta_k'': hub and blade equations as a linear system
        a = np.zeros((2 + n, 2 + n))
        f = np.zeros(2 + n)
        a[0, 0], a[0, 2:] = mx, S * s
        f[0] = -cx * xd - kx * x - S * np.sum(2 * omega_rotor * zd * co - omega_rotor**2 * z * s)
        a[1, 1], a[1, 2:] = my, -S * co
        f[1] = -cy * yd - ky * yy - S * np.sum(2 * omega_rotor * zd * s + omega_rotor**2 * z * co)
        for k in range(n):
            a[2 + k, 0], a[2 + k, 1], a[2 + k, 2 + k] = S * s[k], -S * co[k], I
            f[2 + k] = -c["C_z"] * zd[k] - kz * z[k]
        acc = np.linalg.solve(a, f)
        return np.concatenate((y[2 + n :], acc))

    x, yy, zc, zs, xd, yd, zcd, zsd = y0_multiblade
    z0 = zc * np.cos(phase) + zs * np.sin(phase)
    zd0 = (zcd + omega_rotor * zs) * np.cos(phase) + (zsd - omega_rotor * zc) * np.sin(phase)
    y0 = np.concatenate(([x, yy], z0, [xd, yd], zd0))
    sol = solve_ivp(rhs, (0, t_end), y0, rtol=1e-10, atol=1e-12, dense_output=True)
    return sol


def test_helicopter_multiblade_matrices_match_the_blade_by_blade_model():
    spec = load_structure(SYSTEMS + "helicopter_si.yaml")
    c = spec.constants
    drop = 6.0  # Omega = 24 rad/s, inside the y-band: a growing ground resonance
    omega_rotor = c["Omega_0"] - drop
    y0 = np.array([0.01, 0.02, 0.01, -0.02, 0.0, 0.0, 0.0, 0.0])
    t = np.linspace(0.0, 3.0, 31)
    ref = _blade_by_blade(c, omega_rotor, t[-1], y0).sol(t)
    D = state_matrix(spec.primary, drop)
    mb = solve_ivp(lambda _, y: D @ y, (0, t[-1]), y0, rtol=1e-10, atol=1e-12, dense_output=True).sol(t)
    np.testing.assert_allclose(mb[:2], ref[:2], atol=1e-7 * np.abs(ref[:2]).max())
    assert np.abs(ref[:2, -1]).max() > 3 * np.abs(y0[:2]).max()  # it does grow: the band is unstable
