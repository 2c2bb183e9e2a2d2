# One-DOF self-excited oscillator with negative linear damping (Van der Pol type):
#   m x'' + (c0 - sigma) x' + k x = 0,
# stable for sigma < c0, Hopf bifurcation at sigma_Hopf = c0 with omega = sqrt(k/m).
# An ungrounded NES is attached to the mass (A = B~ = 1).  The slow-flow coefficients are
# derived by hand in docs/design.md:  a = j m_h A B~ / (2 m),  b = j a = -m_h A B~ / (2 m),
# rho(sigma) = (sigma - c0) / (2 m eps omega)
# (tests/test_design.py::test_van_der_pol_hand_derivation).
name: van_der_pol
description: >
  1-DOF oscillator m x'' + (c0 - sigma) x' + k x = 0 with negative damping sigma
  (Van der Pol type, linear part); ungrounded NES on the mass.
parameter:
  name: sigma            # negative-damping gain (e.g. from a flow or a feedback loop)
  range: [0.0, 0.5]
constants:
  m: 2.0
  k: 8.0                 # omega = sqrt(k/m) = 2 at the Hopf point
  c0: 0.1                # structural damping: sigma_Hopf = c0
dofs: [x]
mass: [[m]]
damping: [[c0 - sigma]]
stiffness: [[k]]
nes:
  A: [1]
  B_tilde: [1]
  m_h: 1
  xi_h: 4
