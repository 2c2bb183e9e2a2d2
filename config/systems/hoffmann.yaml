# Minimal model of friction-induced mode-coupling flutter (Hoffmann, Fischer, Begley and
# Gaul, Mech. Res. Commun. 29 (2002) 197-205): a point mass m on a moving belt, held by two
# springs k1, k2 inclined at alpha1, alpha2 to the belt, pressed on it through a normal
# contact stiffness kn; the belt drags the mass with the Coulomb force mu_f N, N = kn y.
# Tangential x, normal y; linearised about the sliding equilibrium:
#   m x'' + c x' + k11 x + (k12 - mu_f kn) y = 0
#   m y'' + c y' + k21 x + k22 y            = 0
#   k11 = k1 cos^2 a1 + k2 cos^2 a2,   k22 = k1 sin^2 a1 + k2 sin^2 a2 + kn,
#   k12 = k21 = k1 sin a1 cos a1 + k2 sin a2 cos a2
# The friction term makes K~ non-symmetric.  Without damping the two modes merge at
# mu_f = (k12 + (k11 - k22)^2 / (4 k21)) / kn = (1 + 1/4) / 1 = 1.25 for the values below (coalescence,
# then flutter); the light damping c moves the Hopf point just beyond.  At the Hopf point
# the other mode has the same frequency and decays at only about c / m: the single-mode
# reduction's premise fails unless eps is very small, and `design` says so and simulates.
name: hoffmann
description: >
  Hoffmann-Gaul minimal friction model: mass on a moving belt, two inclined springs and a
  normal contact stiffness, Coulomb friction coefficient mu_f as the bifurcation parameter
  (mode-coupling flutter); NES in the tangential direction.
parameter:
  name: mu_f             # friction coefficient
  range: [0.0, 2.0]
constants:
  m: 1
  c: 0.02                # viscous damping of each dof (c M)
  k1: 1
  k2: 3
  kn: 1
  alpha1: 3*pi/4         # spring directions (cos alpha, sin alpha), angles to the belt
  alpha2: pi/4
  k11: k1*cos(alpha1)**2 + k2*cos(alpha2)**2
  k12: k1*sin(alpha1)*cos(alpha1) + k2*sin(alpha2)*cos(alpha2)
  k21: k12
  k22: k1*sin(alpha1)**2 + k2*sin(alpha2)**2 + kn
dofs: [x, y]
mass: [[m, 0], [0, m]]
damping: [[c, 0], [0, c]]
stiffness:
  - [k11, k12 - mu_f*kn]
  - [k21, k22]
nes:
  A: [1, 0]              # NES on the mass, tangential
  B_tilde: [1, 0]
  m_h: 1
  xi_h: 1
