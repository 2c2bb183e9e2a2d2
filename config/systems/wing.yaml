# The paper's 2-DOF aeroelastic wing (Bergeot 2021, section 6) with its NES.
# x = (heave x, pitch phi); sigma = reduced flow speed Theta.
# Matrices: eq:matex with the parameters eq:airfoilpar; NES: eq:NESpar.
# The coupling is the Lagrangian one, B~ = A^T = (1, -delta)^T (docs/errata.md, E1).
# Must reproduce nes_repro.model.wing_primary() / wing_nes() exactly
# (tests/test_structure_io.py::test_wing_yaml_reproduces_wing_primary).
name: wing
description: >
  2-DOF aeroelastic wing (heave, pitch) in quasi-steady flow, NES at offset delta = -0.8
  (Bergeot 2021, eq:airfiolnodim2a, eq:matex, eq:airfoilpar, eq:NESpar).
parameter:
  name: Theta            # reduced flow speed U / (b omega_phi)
  range: [0.0, 2.0]
constants:               # eq:airfoilpar
  zeta_x: 0.01
  zeta_phi: 0.01
  s_phi: 0.2
  r_phi: 0.5
  Omega: 0.5
  eta: 0.4
  gamma: 0.2
  delta: -0.8            # eq:NESpar: NES offset d / b
placement:               # nes-repro design --vary delta=LO:HI
  delta:
    range: [-1.5, 1.5]
    description: NES offset d / b along the chord (positive towards the trailing edge)
dofs: [x, phi]
mass:                    # M~
  - [1,     s_phi]
  - [s_phi, r_phi**2]
damping:                 # C~(Theta)
  - [zeta_x + gamma*Theta, 0]
  - [-eta*gamma*Theta,     zeta_phi]
stiffness:               # K~(Theta)
  - [Omega**2, gamma*Theta**2]
  - [0,        r_phi**2 - eta*gamma*Theta**2]
nes:
  A: [1, -delta]         # w = h - (x - delta phi)
  B_tilde: [1, -delta]   # Lagrangian coupling B~ = A^T
  m_h: 1                 # eq:NESpar
  xi_h: 5                # eq:NESpar
