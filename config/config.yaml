# Parameters of every paper figure (Bergeot 2021, JSV 503:116109).
# Validated against workflow/schemas/config.schema.yaml before any job runs.

output_root: "."          # where every output goes: "." writes the published results (REPORT.md,
                          # figures/data/, docs/figures/); a side build sets its own root

wing:                     # eq:airfoilpar
  zeta_x: 0.01
  zeta_phi: 0.01
  s_phi: 0.2
  r_phi: 0.5
  Omega: 0.5
  eta: 0.4
  gamma: 0.2

model:                    # the wing's critical eigenvalue over Theta, stored with the reduction
  theta_min: 0.8
  theta_max: 1.6
  n_theta: 161

search:                   # mitigation-limit search of Fig. 6 and of the atlas: only what differs
                          # from the library's defaults (nes_repro.simulate.limit_search.LimitSettings,
                          # docs/engine.md; `nes-repro limit --help` prints them). Keys: any field
                          # of LimitSettings (rtol, n_scan, n_verify, t_end, bound_factor, r0, s0,
                          # verify_width, points_per_round, max_extend, seeded, seed_width, ...),
                          # and per system under `slow:` / `full:` (e.g. `slow: {dt: 0.25}`).
  {}

budget:                   # refused before any job starts: a configuration whose simulations are
  max_minutes: 30         # estimated above this wall time on this 2-core machine (the CLI's cost
  allow_over_budget: false  # model, nes_repro.pipeline.budget); true runs it anyway

nes:                      # eq:NESpar
  m_h: 1.0
  delta: -0.8
  xi_h: 5.0
  coupling: lagrangian    # B~ = A^T, docs/errata.md E1 ("paper_eq" keeps the printed sign)

fig01:                    # eq:RealCMa, Fig. 1
  mu: 0.25
  alpha: 5.0
  n_s: 600

fig02:                    # eq:slowRealSlow3 vs eq:q1vAi1, Fig. 2
  eps_hat: 0.01
  q0: -1.0
  v0: -0.5
  v_end: 0.15             # integrate past the singularity at 2.33811 eps_hat^(2/3) = 0.1085
  dt: 0.01                # RK4 step in the normal form's fast time v/eps_hat

fig04:                    # eq:airfiolnodim with cubic primary, Fig. 4
  eps: 0.01
  zeta_h: 0.3
  xi_h: 4.0
  xi_x: 4.0
  xi_phi: 8.0
  thetas: [0.94, 0.945, 0.97, 0.98]
  t_end: 12000.0          # dimensionless wing time t
  dt: 0.05
  x0: 0.01                # initial heave (rescaled), other states zero

fig05:                    # eq:slowRealSlow2 and eq:srAi1, Fig. 5
  zeta_h: 0.25
  eps: 0.005
  theta: 0.95
  s0: 0.15
  r0: 0.04
  delta0: 0.0             # initial phase difference (not given in the paper)
  tau_end: 6.0            # slow time
  dt: 0.02                # RK4 step in fast time T

fig06:                    # eq:laidNES, eq:defNewrhoml, eq:mitlimEps and simulations, Fig. 6
  eps: [0.001, 0.005, 0.02, 0.1]
  n_mu_analytic: 200
  n_mu_sim: 15
  mu_min_sim: 0.05        # simulated mu >> eps: the fast subsystem attracts at rate ~mu/2, the
                          # slow flow drifts at rate ~eps; below that the time scales do not separate
  mu_margin: 0.001        # grids stay in [1e-3, 1 - 1e-3] / sqrt(3)
  systems: [slow, full]

jump_scaling:             # the eps^(2/3) law of section 4 (LaTeX line 604), measured (not in the paper)
  zeta_h: 0.25
  rho: 1.8                # fixed rho (Fig. 5's Theta = 0.95 gives rho = 1.85 at eps = 0.005)
  eps: [0.0001, 0.0002, 0.0005, 0.001, 0.002, 0.005, 0.01]
  tau_end: 4.0            # slow time from (s, r) = (0.15, 0.04), past the first jump
  dt: 0.05                # RK4 step in fast time T (eq:slowRealSlow2)

claims_data:              # data for the claims only (nes_repro.claims.data, rule claims_data)
  fold_passage:           # s where the slow flow crosses r = r^LF: the eps^(1/3) law (LaTeX line 604)
    zeta_h: 0.25
    rho: 1.8
    eps: [0.0001, 0.0002, 0.0005, 0.001, 0.002, 0.005, 0.01]
    tau_end: 4.0          # slow time
    dt: 0.05              # RK4 step in fast time T
  fig04_xi_h: [4.0, 5.0]  # Fig. 4's caption (xi_h = 4) and eq:NESpar (xi_h = 5)
  paired:                 # slow flow against the demodulated full order (eq:slowcomplex2)
    eps: 0.005
    zeta_h: 0.25
    rho_periodic: 0.5     # a periodic regime
    rho_relax: 1.845      # relaxation oscillations (SMR), Fig. 5's Theta = 0.95
    tau_end: 60.0         # slow time
    dt: 0.05              # RK4 step of both runs, in their fast time (t for the full order, T for the slow flow)
  smr_bound:              # relaxation oscillations on either side of mu = 1/sqrt(3) (eq:rocond)
    eps: 0.01
    mu: [0.45, 0.5, 0.55, 0.6, 0.65, 0.7]
    rho: [0.5, 0.75, 1, 1.25, 1.5, 1.75, 2, 2.25, 2.5, 2.75, 3, 3.25, 3.5, 3.75, 4]
    tau_end: 30.0
    dt: 0.5               # RK4 step in fast time T
  eps_terms:              # O(eps) terms of eq:slowcomplexb kept vs dropped (footnote, LaTeX line 377)
    eps: [0.005, 0.02]      # Fig. 5's and Fig. 6c's; needs the slow-flow sweeps at these eps (fig06.eps)
    mu: [0.15, 0.3, 0.45]   # the simulated mu of the sweep nearest to these
    rho_factor: [0.85, 1.15]  # x the lower / upper end of the sweep's limit band
  se2_bound:                # s^e_2 > s^U stops the growth (LaTeX line 565): Fig. 6's slow-flow protocol
    eps: 0.001
    mu: [0.15, 0.3, 0.45]
    below: [0.5, 0.8]       # x min(rho*_0, rho^U_eps): s^e_2 > s^U and no fold delay deciding
    above: [1.2, 1.6]       # x rho*_0: s^e_2 < s^U or absent
  slow_parts:               # slow parts of Fig. 5 within O(eps) of M_0 (LaTeX line 991), Fig. 5's run
    eps: [0.00125, 0.0025, 0.005, 0.01]  # a factor 8, at Fig. 5's rho held fixed
  limit_regimes:            # SMR below, no mitigation above the full-order limit (LaTeX line 1003)
    eps: [0.005, 0.02]      # needs the full-order sweeps at these eps (fig06.eps); Fig. 4's run settings
    mu: [0.15, 0.3, 0.45]
    rho_factor: [0.95, 1.05]  # the limit search's verify_width

fig07:                    # eq:rhodef, Fig. 7, for the eps of Fig. 6 (fig06.eps)
  rho_max: 3.0             # rho(Theta) peaks at 3.28 near Theta = 2 for eps = 0.1
  n_rho: 200

fig08:                    # eq:muopt0, eq:drho1, eq:muoptEpsAs, Fig. 8
  eps_min: 0.0001
  eps_max: 0.1
  n_eps: 40

design_map:               # placement map of the design tool (docs/design.md, section 7): the command
                          # `nes-repro design --system SYSTEM --eps EPS --vary VARY --n-vary N_VARY`
  system: config/systems/wing.yaml
  eps: 0.01
  vary: delta=-1.5:1.5    # NAME=LO:HI, a placement parameter of the file and a part of its range
  n_vary: 13              # placements (delta steps of 0.25); 20, the command's default, takes ~1.6x longer
  search:                 # overrides of the map's search options (nes_repro.design.placement.MAP_OPTIONS)
    dt: 0.1               # the Fig. 6 searches' step (docs/engine.md), not the design rule's 0.05: every
                          # placement answered alike at 0.05 (benchmarks/design_map_step.py), at 2/3 the CPU

atlas:                    # validity atlas over (eps, mu), beyond the paper: `snakemake --cores 2 atlas`
  eps_min: 0.0005
  eps_max: 0.2
  n_eps: 24               # log-spaced, 3 significant digits (file-name tags are exact)
  mu_min: 0.05            # mu >> eps as in fig06 (time-scale separation)
  n_mu: 20                # equispaced up to (1 - mu_margin) / sqrt(3)
  mu_margin: 0.001
  systems: [slow, full]
  claims:                 # measured laws (config/claims_atlas.yaml)
    fit_mu: [0.15, 0.3, 0.45]   # fixed mu of the exponent fits (nearest grid point)
    fit_eps_max: 0.02           # asymptotic range: fit on the atlas eps up to this value
    tolerance: 0.05             # "within 5 %" of the solved law
