# Galloping of a slender square-section tower, two lumped masses, in SI units.
# Den Hartog's galloping criterion with Parkinson's quasi-steady cross-wind force (Blevins,
# Flow-Induced Vibration, 2nd ed. 1990, ch. 4; Simiu and Scanlan, Wind Effects on Structures,
# 3rd ed. 1996, ch. 17): for small motions the cross-wind force per unit height on a section
# of width D moving at y' in a wind U is
#   F = (1/2) rho_a U^2 D A1 (y'/U) = (1/2) rho_a U D A1 y',
# A1 = -(dC_L/dalpha + C_D) at alpha = 0, 2.69 for a square (Parkinson and Smith 1964): a
# negative aerodynamic damping growing linearly with U.
# The tower (height 2 l) is lumped into two equal masses m at mid-height and top, each
# carrying the wind load of a length l, joined by equal shear springs k (ground-mid,
# mid-top); structural damping stiffness-proportional, beta K with beta = 2 zeta / w_1
# (zeta = 0.6 % in the first mode, 1.5 % in the second):
#   M y'' + (beta K - (1/2) rho_a D A1 U L) y' + K y = 0,
#   M = m I,  K = k [[2, -1], [-1, 1]],  L = l I.
# Modes: w_1 = 0.618 sqrt(k/m) = 6.40 rad/s (1.02 Hz), w_2 = 1.618 sqrt(k/m) = 16.75 rad/s.
# The first mode gallops first: Hopf point U = 46.6 m/s, where
# 2 zeta w_1 m = (1/2) rho_a D A1 U l; the second mode then decays at 0.22 1/s, only
# 7 eps omega at eps = 0.005 (a lightly damped second mode: docs/design.md, premise).
#
# NES: a cubic tuned-mass-like sink at the top (A = B~ = (0, 1), Lagrangian).  m_h = m: eps
# is the NES mass as a fraction of one lumped mass.  xi_h = k~_h / m_h [1/(m^2 s^2)].
name: tower_si
description: >
  Two-mass square-section tower in galloping (Den Hartog, Parkinson quasi-steady force) in SI
  units, wind speed U [m/s] as the parameter; NES at the top.
parameter:
  name: U                # wind speed [m/s]
  range: [0.0, 120.0]
constants:
  rho_a: 1.225           # air density [kg/m^3]
  D: 1.0                 # section width [m]
  A1: 2.69               # galloping coefficient of a square section (Parkinson and Smith)
  l: 10.0                # height carried by each mass [m]
  m: 10000.0             # lumped mass [kg]
  k: 1.072e6             # shear stiffness of each storey [N/m]
  zeta: 0.006            # first-mode structural damping ratio
  w_1: 0.6180339887498949*sqrt(k/m)   # first natural frequency [rad/s]
  beta: 2*zeta/w_1       # stiffness-proportional damping coefficient [s]
  g: 0.5*rho_a*D*A1*l    # aerodynamic damping per unit wind speed [kg/m]
dofs: [y_mid, y_top]
mass:
  - [m, 0]
  - [0, m]
damping:
  - [2*beta*k - g*U, -beta*k]
  - [-beta*k,        beta*k - g*U]
stiffness:
  - [2*k, -k]
  - [-k,  k]
nes:
  A: [0, 1]
  B_tilde: [0, 1]
  m_h: 10000.0           # = m
  xi_h: 40.0             # k~_h / m_h [1/(m^2 s^2)]
