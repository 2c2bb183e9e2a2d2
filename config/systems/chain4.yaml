# Four-link follower-force column (Ziegler-type quadruple pendulum): rigid massless links
# of length l, point masses m at the four joints above the base, rotational springs k and
# hinge dampers at the hinges, air drag on the masses, a tangential follower force P at the
# free end; absolute link angles theta_i.  Dimensionless with m = l = k = 1; sigma = P l / k.
# Derivation as for chain3.yaml (docs/design.md, section 3.3):
#   M~_ij = 5 - max(i, j)                     (kinetic energy of the point masses)
#   K~(P) = K_s - P (I - 1 e_4^T)            (hinge springs; follower-force work)
#   C~    = c_e M~ + c_h K_s                 (air drag on the masses + hinge dampers)
# The NES is horizontal at joint j: X_j = l (theta_1 + ... + theta_j), A_i = 1 for i <= j
# and 0 otherwise, B~ = A^T.  `joint` is a discrete placement parameter; the entries of A
# are the polynomials in j that take these 0/1 values at j = 1, 2, 3, 4.
name: chain4
description: >
  4-link column under a tangential follower force P at the tip, external and hinge
  damping; NES at a joint.
parameter:
  name: P                # follower load P l / k
  range: [0.0, 1.5]
constants:
  c_e: 0.1               # external (air) damping on the masses
  c_h: 0.05              # hinge damping
  joint: 3               # joint carrying the NES (1 = next to the base, 4 = tip)
placement:
  joint:
    values: [1, 2, 3, 4]
    description: joint carrying the NES (1 = next to the base, 4 = tip)
dofs: [theta1, theta2, theta3, theta4]
mass:
  - [4, 3, 2, 1]
  - [3, 3, 2, 1]
  - [2, 2, 2, 1]
  - [1, 1, 1, 1]
damping:
  - [4*c_e + 2*c_h, 3*c_e - c_h,   2*c_e,         c_e]
  - [3*c_e - c_h,   3*c_e + 2*c_h, 2*c_e - c_h,   c_e]
  - [2*c_e,         2*c_e - c_h,   2*c_e + 2*c_h, c_e - c_h]
  - [c_e,           c_e,           c_e - c_h,     c_e + c_h]
stiffness:
  - [2 - P, -1,     0,      P]
  - [-1,    2 - P,  -1,     P]
  - [0,     -1,     2 - P,  -1 + P]
  - [0,     0,      -1,     1]
nes:
  A: [1, (joint - 1)*(joint**2 - 8*joint + 18)/6, -(joint - 2)*(joint - 1)*(2*joint - 9)/6, (joint - 3)*(joint - 2)*(joint - 1)/6]
  B_tilde: [1, (joint - 1)*(joint**2 - 8*joint + 18)/6, -(joint - 2)*(joint - 1)*(2*joint - 9)/6, (joint - 3)*(joint - 2)*(joint - 1)/6]
  m_h: 1
  xi_h: 1
