"""Evidence for docs/errata.md (E3): printed vs validated slow-flow coefficients a, b.

Integrates the full rescaled wing+NES system (eps = 0.005, zeta_h = 0.25, rho = 1.8,
start on the critical mode) and the complex slow flow eq:slowcomplex2 with the validated
and the printed a, b (solve_ivp DOP853, rtol 1e-10), and prints the time at which the
modal amplitude r first exceeds 0.15 and the rms distance to the (smoothed) full-order r.
Run: python scripts/errata_evidence_ab.py  (about 1 minute).
"""

import numpy as np
from scipy.integrate import solve_ivp
from scipy.ndimage import uniform_filter1d

from nes_repro.model.structure import coupling_vector, mass_normalised_matrices
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.theory.reduction import hopf_point, printed_a_b, reduce_system

eps = 0.005
zeta = 0.25
p = wing_primary()
th = hopf_point(p)
nes = wing_nes(eps, zeta)
red = reduce_system(p, nes, th)
ap, bp = printed_a_b(red)
A = nes.A
B = coupling_vector(p, nes)
eta = nes.damping
k = nes.stiffness
w_ = red.omega
rho = 1.8
Th = red.sigma(rho)
C, K = mass_normalised_matrices(p, Th)
# start on the critical mode: y = 2 Re(r1 q), q small
q0 = 0.005
y0 = 2 * np.real(red.r1 * q0)
z0 = np.concatenate([y0[:2], y0[2:], [A @ y0[:2], A @ y0[2:]]])  # w=0 initially


def full(t, z):
    x = z[0:2]
    xd = z[2:4]
    h = z[4]
    hd = z[5]
    w = h - A @ x
    wd = hd - A @ xd
    hdd = -eta * wd - k * w**3
    xdd = -C @ xd - K @ x - eps * B * hdd
    return np.concatenate([xd, xdd, [hd, hdd]])


tend = 8 / eps / w_
t = np.linspace(0, tend, 40001)
s = solve_ivp(full, (0, tend), z0, method="DOP853", rtol=1e-10, atol=1e-12, t_eval=t)
x = s.y[0:2]
xd = s.y[2:4]
h = s.y[4]
hd = s.y[5]
v = x + eps * np.outer(B, h)
vd = xd + eps * np.outer(B, hd)
r = 2 * abs(red.kappa) * abs(red.l1 @ np.vstack([v, vd]))
tau = eps * w_ * t


def slow(a, b):
    ph1 = -2 * red.kappa * q0

    def sf(T, u):
        p1 = u[0] + 1j * u[1]
        p2 = u[2] + 1j * u[3]
        d1 = -eps * ((a - rho) * p1 + b * p2)
        d2 = -p1 / 2 - (red.mu + 1j) * p2 / 2 + 1j * 0.375 * red.alpha * abs(p2) ** 2 * p2
        return [d1.real, d1.imag, d2.real, d2.imag]

    ss = solve_ivp(
        sf, (0, w_ * tend), [ph1.real, ph1.imag, 0, 0], method="DOP853", rtol=1e-10, atol=1e-12, t_eval=w_ * t
    )
    return np.hypot(ss.y[0], ss.y[1])


def first_peak(rr):
    # first local max above 0.1
    idx = np.flatnonzero((rr[1:-1] > rr[:-2]) & (rr[1:-1] >= rr[2:]) & (rr[1:-1] > 0.1))
    return (tau[idx[0] + 1], rr[idx[0] + 1]) if idx.size else (None, rr.max())


print("full", first_peak(r), "max", r.max())
for name, (a, b) in {"validated": (red.a, red.b), "printed": (ap, bp)}.items():
    rs = slow(a, b)
    print(name, a, b, first_peak(rs), "max", rs.max())


def cross(rr, lev=0.15):
    i = np.flatnonzero(rr > lev)
    return tau[i[0]] if i.size else None


print("full cross", cross(r))

rf = uniform_filter1d(r, 200)
for name, (a, b) in {"validated": (red.a, red.b), "printed": (ap, bp)}.items():
    rs = slow(a, b)
    print(
        name,
        "cross",
        cross(rs),
        "rms(r-rfull)",
        np.sqrt(np.mean((rs - rf) ** 2)),
        "max|.|",
        np.max(np.abs(rs - rf)),
    )
    # jump times: r local maxima of smoothed
    for rr, lab in ((rf, "full"), (rs, name)):
        idx = np.flatnonzero((rr[1:-1] > rr[:-2]) & (rr[1:-1] >= rr[2:]) & (rr[1:-1] > 0.12)) + 1
        print("  ", lab, "peaks tau", np.round(tau[idx][:6], 3), np.round(rr[idx][:6], 4))
