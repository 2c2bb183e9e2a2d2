# Jeffcott rotor with internal (rotating) damping, in SI units: the whirl instability of a
# rotor above its critical speed (Kimball 1924; Genta, Dynamics of Rotating Systems, 2005,
# section 4.7; Childs, Turbomachinery Rotordynamics, 1993, ch. 1).
# A disc of mass m at mid-span of a massless isotropic shaft of bending stiffness k, spun at
# Omega.  External (non-rotating) damping c_e acts on the disc velocity; internal damping
# c_i acts on the velocity relative to the shaft, which rotates at Omega: in the fixed frame
# its force is -c_i (v - Omega e_z x r), i.e. a circulatory term c_i Omega:
#   m x'' + (c_e + c_i) x' + k x + c_i Omega y = 0
#   m y'' + (c_e + c_i) y' + k y - c_i Omega x = 0
# In complex form z = x + i y: m z'' + (c_e + c_i) z' + (k - i c_i Omega) z = 0.  A root
# lambda = i w with w real needs w = omega_n = sqrt(k/m) and c_i Omega = (c_e + c_i) omega_n:
# the forward whirl loses stability at Omega_H = omega_n (1 + c_e / c_i) (tested), here
# omega_n = 200 rad/s, Omega_H = 300 rad/s, whirling at omega = 200 rad/s.  The backward
# whirl, at the same |frequency| in the fixed frame, then decays at (c_e + c_i)/m = 6 1/s: its
# eigenvalue -6 + 200j lies 6 1/s from the critical one, 3 eps omega at eps = 0.01, so the
# single-mode premise fails and `design` answers by simulation (docs/design.md, section 9).
#
# NES: horizontal, on the disc (A = B~ = (1, 0), Lagrangian).  m_h = m: eps is the NES mass
# as a fraction of the disc's.  xi_h = k~_h / m_h [1/(m^2 s^2)] (alpha = xi_h / omega^2 = 4).
name: jeffcott_si
description: >
  Jeffcott rotor with internal shaft damping (Kimball whirl) in SI units, spin speed Omega
  [rad/s] as the parameter; NES on the disc, horizontal.
parameter:
  name: Omega            # spin speed [rad/s]
  range: [0.0, 600.0]
constants:
  m: 10.0                # disc mass [kg]
  k: 4.0e5               # shaft bending stiffness at the disc [N/m]
  c_e: 20.0              # external damping [N s/m]
  c_i: 40.0              # internal (rotating) damping [N s/m]
dofs: [x, y]
mass:
  - [m, 0]
  - [0, m]
damping:
  - [c_e + c_i, 0]
  - [0, c_e + c_i]
stiffness:
  - [k, c_i*Omega]
  - [-c_i*Omega, k]
nes:
  A: [1, 0]
  B_tilde: [1, 0]
  m_h: 10.0              # = m
  xi_h: 1.6e5            # k~_h / m_h [1/(m^2 s^2)]
