# Ziegler's double pendulum: two rigid massless links of length l, point masses 2m at the
# middle joint and m at the tip, rotational springs k and hinge dampers c_h at both hinges,
# a tangential (follower) force P at the tip; absolute link angles theta_1, theta_2.
# Dimensionless with m = l = k = 1; the parameter is P l / k.
#   kinetic energy  T = (2m + m) l^2 th1'^2 / 2 + m l^2 th1' th2' + m l^2 th2'^2 / 2
#                   M~ = [[3, 1], [1, 1]]
#   hinge springs   V = k th1^2 / 2 + k (th2 - th1)^2 / 2,  K_s = [[2, -1], [-1, 1]]
#   follower force  virtual work -P sin(th2 - th_i) delta th_i, linearised P (th_i - th2):
#                   K~(P) = K_s - P [[1, -1], [0, 0]]  (not symmetric: no potential)
#   hinge dampers   C~ = c_h K_s
# Without damping the flutter load is P = 7/2 - sqrt(2) = 2.086; with the hinge dampers the
# Routh-Hurwitz condition gives the Hopf point P = (41 + 14 c_h^2) / 28 = 1.46449 at
# c_h = 0.02 (the destabilisation paradox: however small c_h, P < 41/28 < 2.086);
# tests/test_structure_io.py checks the tool's Hopf point against it.
# The NES is horizontal at a joint: at the tip X_2 = l (th1 + th2), A = (1, 1); at the
# middle joint X_1 = l th1, A = (1, 0); B~ = A^T (Lagrangian).  `joint` is a discrete
# placement parameter: A_2 = joint - 1 takes the values 0 and 1.
name: ziegler
description: >
  Ziegler's follower-force double pendulum (masses 2m and m), hinge dampers; NES at a joint.
parameter:
  name: P                # follower load P l / k
  range: [0.0, 2.0]
constants:
  c_h: 0.02              # hinge damping
  joint: 2               # joint carrying the NES (1 = middle, 2 = tip)
placement:
  joint:
    values: [1, 2]
    description: joint carrying the NES (1 = middle, 2 = tip)
dofs: [theta1, theta2]
mass:
  - [3, 1]
  - [1, 1]
damping:
  - [2*c_h, -c_h]
  - [-c_h,  c_h]
stiffness:
  - [2 - P, -1 + P]
  - [-1,    1]
nes:
  A: [1, joint - 1]
  B_tilde: [1, joint - 1]
  m_h: 1
  xi_h: 1
