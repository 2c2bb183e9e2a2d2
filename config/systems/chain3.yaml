# Three-link chain (Ziegler-type triple pendulum) loaded by a tangential follower force P
# at its free end: a classical non-conservative system that loses stability by flutter.
# Rigid massless links of length l, point masses m at the three joints above the base,
# rotational springs k at the hinges, absolute link angles theta_i.  Dimensionless with
# m = l = k = 1 (time unit sqrt(m l^2 / k)); sigma = P l / k.
#   M~_ij = 4 - max(i, j)                     (kinetic energy of the point masses)
#   K~(P) = K_s - P (I - 1 e_3^T)            (hinge springs; follower-force work)
#   C~    = c_e M~ + c_h K_s                 (air drag on the masses + hinge dampers)
# The NES is attached horizontally at joint j: X_j = l (theta_1 + ... + theta_j), so
# A_i = 1 for i <= j and 0 otherwise, and, from the Lagrangian, B~ = A^T.  The file's
# joint is 2, A = (1, 1, 0); `joint` is a discrete placement parameter, and the entries of
# A are written as the polynomials in j that take these 0/1 values at j = 1, 2, 3.  (At the
# tip, A = (1, 1, 1), the theory's limit is tiny (rho^U_0 = 0.045 at eps = 0.005) and the
# paper's mechanism fails there: `nes-repro design` simulates the optimum, rho = 0.094 at
# mu = 0.20, a margin of about 0.02 % in P; docs/design.md, section 8.)
name: chain3
description: >
  3-link chain (triple pendulum) under a tangential follower force P at the tip, external
  and hinge damping; NES at the second joint.
parameter:
  name: P                # follower load P l / k
  range: [0.0, 1.5]
constants:
  c_e: 0.1               # external (air) damping on the masses
  c_h: 0.05              # hinge damping
  joint: 2               # joint carrying the NES (1 = next to the base, 3 = tip)
placement:               # nes-repro design --vary joint=1:3
  joint:
    values: [1, 2, 3]
    description: joint carrying the NES (1 = next to the base, 3 = tip)
dofs: [theta1, theta2, theta3]
mass:
  - [3, 2, 1]
  - [2, 2, 1]
  - [1, 1, 1]
damping:
  - [3*c_e + 2*c_h, 2*c_e - c_h,   c_e]
  - [2*c_e - c_h,   2*c_e + 2*c_h, c_e - c_h]
  - [c_e,           c_e - c_h,     c_e + c_h]
stiffness:
  - [2 - P, -1,     P]
  - [-1,    2 - P,  -1 + P]
  - [0,     -1,     1]
nes:
  A: [1, (joint - 1)*(4 - joint)/2, (joint - 1)*(joint - 2)/2]
  B_tilde: [1, (joint - 1)*(4 - joint)/2, (joint - 1)*(joint - 2)/2]
  m_h: 1
  xi_h: 1
