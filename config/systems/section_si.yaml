# Pitch-plunge typical section in quasi-steady incompressible flow, in SI units (per metre of
# span): Hodges and Pierce, Introduction to Structural Dynamics and Aeroelasticity (2nd ed.,
# 2011), sections 5.2-5.4; Theodorsen's function set to C(k) = 1 and the apparent-mass terms
# dropped (quasi-steady theory).  Written from the textbook, not from the paper's wing.
#
# Degrees of freedom: plunge h [m], positive down, and pitch theta [rad], nose up, about the
# elastic axis, which lies a b behind mid-chord (semi-chord b, a = -0.2: at 40 % chord).
# The centre of mass is x_theta b behind the elastic axis: static moment S = m x_theta b,
# inertia about the elastic axis I = m r^2 b^2.
#   m h'' + S theta'' + c_h h' + k_h h         = -L
#   S h'' + I theta'' + c_t theta' + k_t theta = b (1/2 + a) L + M_d
# Quasi-steady lift (angle of attack at the three-quarter chord) acting at the quarter chord,
# and the pitch-damping moment of thin-airfoil theory (q = 2 pi rho_a b):
#   L   = q U^2 [theta + h'/U + b (1/2 - a) theta'/U]
#   M_d = -(q/2) b^3 U (1/2 - a) theta'            (= -pi rho_a b^3 U (1/2 - a) theta')
# Moving the aerodynamic terms to the left gives C~(U) and K~(U) below: the lift slope
# couples plunge velocity and pitch (q U, q U^2), and the pitch stiffness loses
# q b (1/2 + a) U^2 (divergence at U_D = sqrt(k_t / (q b (1/2 + a))) = 49.4 m/s).
# Structural damping: 1 % of critical in each uncoupled dof, c_h = 2 zeta m w_h,
# c_t = 2 zeta I w_t.
# With the values below the pitch-dominated mode flutters first: Hopf point U = 21.96 m/s,
# omega = 27.4 rad/s (4.4 Hz); the plunge-dominated mode then decays at about 3.0 1/s.
#
# NES: a cubic spring-damper-mass on the section, x_n behind the elastic axis (x_n in metres,
# the chord runs from -0.4 m to 0.6 m); the section there moves down by h + x_n theta, so
# w = h_n - (h + x_n theta): A = (1, x_n), Lagrangian coupling B~ = A^T.  m_h = m: eps is
# the NES mass as a fraction of the section's.  xi_h = k~_h / m_h [1/(m^2 s^2)]: at eps = 0.01
# the NES strokes at the limit are a few centimetres (docs/design.md, units).
name: section_si
description: >
  Pitch-plunge typical section (Hodges and Pierce, quasi-steady aerodynamics) in SI units per
  metre of span, flow speed U [m/s] as the parameter; NES x_n metres behind the elastic axis.
parameter:
  name: U                # flow speed [m/s]
  range: [0.0, 40.0]
constants:
  rho_a: 1.225           # air density [kg/m^3]
  b: 0.5                 # semi-chord [m]
  a: -0.2                # elastic axis a b behind mid-chord
  x_theta: 0.2           # centre of mass x_theta b behind the elastic axis
  r2: 0.25               # squared radius of gyration about the elastic axis, in b^2
  m: 25.0                # mass per span [kg/m]
  w_h: 15.0              # uncoupled plunge frequency [rad/s]
  w_t: 30.0              # uncoupled pitch frequency [rad/s]
  zeta: 0.01             # structural damping ratio of each dof
  S: m*x_theta*b         # static moment [kg]
  I: m*r2*b**2           # pitch inertia [kg m]
  q: 2*pi*rho_a*b        # lift per unit angle and U^2 [kg/m^2]
  x_n: 0.5               # NES position behind the elastic axis [m]
placement:               # nes-repro design --vary x_n=LO:HI
  x_n:
    range: [-0.4, 0.6]
    description: NES position behind the elastic axis [m] (leading edge -0.4, trailing edge 0.6)
dofs: [h, theta]
mass:
  - [m, S]
  - [S, I]
damping:
  - [2*zeta*m*w_h + q*U,     q*b*(0.5 - a)*U]
  - [-q*b*(0.5 + a)*U,       2*zeta*I*w_t - q*b**2*(0.5 + a)*(0.5 - a)*U + 0.5*q*b**2*(0.5 - a)*U]
stiffness:
  - [m*w_h**2, q*U**2]
  - [0,        I*w_t**2 - q*b*(0.5 + a)*U**2]
nes:
  A: [1, x_n]
  B_tilde: [1, x_n]
  m_h: 25.0              # = m
  xi_h: 20000.0          # k~_h / m_h [1/(m^2 s^2)]
