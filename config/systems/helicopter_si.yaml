# Helicopter ground resonance (Coleman and Feingold, NACA Report 1351, 1958), SI units:
# a fuselage on its landing gear (in-plane hub motions x, y) and an articulated rotor of N
# identical blades with lag hinges and lag dampers.  Johnson, Helicopter Theory (1980),
# section 12.4, and Bramwell, Helicopter Dynamics (2001), ch. 9, give the model; the
# equations below are re-derived here.
#
# Blade k at azimuth psi_k = Omega t + 2 pi k / N lags by zeta_k about a hinge at radius e;
# S and I are its first and second mass moments about the hinge, C_z the lag damper, K_z
# the lag spring (0: articulated).  Lagrange's equations, linearised about zeta = 0:
#   I zeta_k'' + C_z zeta_k' + (K_z + e S Omega^2) zeta_k + S (x'' sin psi_k - y'' cos psi_k) = 0
#   (M_x + N m_b) x'' + C_x x' + K_x x + S sum_k (zeta_k'' sin psi_k + 2 Omega zeta_k' cos psi_k
#                                                   - Omega^2 zeta_k sin psi_k) = 0
#   (M_y + N m_b) y'' + C_y y' + K_y y + S sum_k (-zeta_k'' cos psi_k + 2 Omega zeta_k' sin psi_k
#                                                   + Omega^2 zeta_k cos psi_k) = 0
# In Coleman's multiblade coordinates zeta_k = zeta_0 + zeta_c cos psi_k + zeta_s sin psi_k
# (N >= 3; the collective and differential modes do not couple to the hub) the sums are
# (N/2) zeta_s'' and -(N/2) zeta_c'', and the cyclic lag equations, projected on
# (2/N) cos psi_k and (2/N) sin psi_k, have constant coefficients:
#   I (zeta_c'' + 2 Omega zeta_s' - Omega^2 zeta_c) + C_z (zeta_c' + Omega zeta_s)
#       + (K_z + e S Omega^2) zeta_c - S y'' = 0
#   I (zeta_s'' - 2 Omega zeta_c' - Omega^2 zeta_s) + C_z (zeta_s' - Omega zeta_c)
#       + (K_z + e S Omega^2) zeta_s + S x'' = 0
# Multiplied by N/2, the four equations have the symmetric mass matrix below.
# Ground resonance: the regressive lag mode, at Omega (1 - nu) in the fixed frame
# (nu = sqrt(e S / I) = 0.254 here), coalesces with a fuselage mode over a band of Omega.
# With the values below: x-mode (10 rad/s) unstable for Omega in [9.3, 16.5] rad/s, y-mode
# (15.1 rad/s) for Omega in [16.8, 25.3] rad/s; nominal rotor speed 30 rad/s.
#
# The parameter is the rotor-speed drop Omega_drop = Omega_0 - Omega of a run-down from
# Omega_0 = 30 rad/s: the Hopf point is the upper edge of the y-band (Omega_drop = 4.690,
# Omega = 25.31 rad/s, omega = 15.96 rad/s); the x-mode then decays at 0.20 1/s.  (A run-up is the same matrices with Omega itself as the parameter.)
# NES: lateral, on the fuselage at the hub (A = B~ = (0, 1, 0, 0), Lagrangian); m_h is the
# helicopter's mass M_y + N m_b, so eps is the NES mass as a fraction of it.
name: helicopter_si
description: >
  Coleman ground-resonance model (fuselage x, y on the landing gear, 4-blade articulated rotor
  in multiblade coordinates) in SI units; rotor-speed drop of a run-down from 30 rad/s as the
  parameter; lateral NES at the hub.
parameter:
  name: Omega_drop       # Omega_0 - Omega [rad/s]
  range: [0.0, 12.0]
constants:
  Omega_0: 30.0          # nominal rotor speed [rad/s]
  N: 4                   # blades
  m_b: 80.0              # blade mass [kg]
  R_b: 7.0               # blade length outboard of the lag hinge [m] (uniform blade)
  e: 0.3                 # lag hinge offset [m]
  S: m_b*R_b/2           # first mass moment about the hinge [kg m]
  I: m_b*R_b**2/3        # second mass moment about the hinge [kg m^2]
  K_z: 0.0               # lag spring [N m/rad] (articulated rotor)
  C_z: 2000.0            # lag damper [N m s/rad]
  M_x: 3000.0            # fuselage mass, x [kg]
  M_y: 3000.0            # fuselage mass, y [kg]
  w_x: 2*pi*1.6          # fuselage-on-gear frequencies [rad/s]
  w_y: 2*pi*2.4
  z_g: 0.02              # landing-gear damping ratio
  M_t: M_y + N*m_b       # helicopter mass [kg]
  h: N/2
dofs: [x, y, zeta_c, zeta_s]
mass:
  - [M_x + N*m_b, 0,      0,    h*S]
  - [0,           M_t,    -h*S, 0]
  - [0,           -h*S,   h*I,  0]
  - [h*S,         0,      0,    h*I]
damping:
  - [2*z_g*(M_x + N*m_b)*w_x, 0,               0,                            0]
  - [0,                       2*z_g*M_t*w_y,   0,                            0]
  - [0,                       0,               h*C_z,                        2*h*I*(Omega_0 - Omega_drop)]
  - [0,                       0,               -2*h*I*(Omega_0 - Omega_drop), h*C_z]
stiffness:
  - [(M_x + N*m_b)*w_x**2, 0,            0,    0]
  - [0,                    M_t*w_y**2,   0,    0]
  - [0, 0, h*(K_z + (e*S - I)*(Omega_0 - Omega_drop)**2), h*C_z*(Omega_0 - Omega_drop)]
  - [0, 0, -h*C_z*(Omega_0 - Omega_drop), h*(K_z + (e*S - I)*(Omega_0 - Omega_drop)**2)]
nes:
  A: [0, 1, 0, 0]
  B_tilde: [0, 1, 0, 0]
  m_h: 3320.0            # = M_t
  xi_h: 1000.0           # k~_h / m_h [1/(m^2 s^2)]
