# The reproduction check (scripts/check_reproduction.py, nes_repro.pipeline.reproduction):
# what a committed tree must share with a fresh `snakemake --cores 2` (+ `atlas`) build,
# and how closely. Each tolerance is written once, for one quantity, with its reason;
# `*_from` takes the value from config/config.yaml (times `factor`) so that a search
# tolerance lives in one place.

texts:                         # compared exactly, line by line, where committed
  - REPORT.md
  - results/atlas/REPORT_atlas.md

previews:                      # the README previews, drawn from the tables below
  pattern: docs/figures/*.png
  rms: 1.0
  reason: >
    A preview records the SHA-256 of the table (figures/data/<name>.csv as written) and of
    the figure code it was drawn from; the committed preview must record those of the
    committed tree, so it is checked as closely as its table is. A fresh preview of the
    same hash (same table, same code) must have the same size and an RMS difference of
    the 8-bit RGB channels of at most 1 (of 255): the locked matplotlib wheel brings its
    own FreeType and Agg, and rebuilds on one machine are byte-identical, so this only
    leaves room for a platform's rounding in anti-aliasing. Pixels alone could not be the
    criterion: moving every simulated point of Fig. 6 by its search tolerance (1e-3)
    changes the preview by an RMS of 2.7, one changed digit of a title by 1.5.

tolerances:
  analytic:
    rtol: 1.0e-9
    atol: 1.0e-12
    reason: >
      Closed forms, grids and root solves (brentq at xtol 1e-12 to 1e-14): the same
      numbers on any machine up to floating-point round-off, far below 1e-9; the CSVs
      carry 10 significant digits.
  integration:
    rtol: 1.0e-6
    atol: 1.0e-8
    reason: >
      Fixed-step RK4 trajectories (Figs. 2, 4, 5): the same steps in the same order, so
      only round-off differs, amplified by the flow over the horizon; rebuilds on one
      machine are identical, the bound leaves room for another machine's libm.
  limit_search:
    rtol_from: search.rtol
    reason: >
      A simulated mitigation limit is the last harmless rho of a bisection stopped when
      its bracket is narrower than search.rtol * rho; two runs whose oracles disagree
      only by round-off at the boundary end in brackets that overlap, so their limits
      (and bracket ends) differ by at most one bracket width.
  atlas_limit:
    rtol_from: search.rtol
    reason: >
      As limit_search (the atlas uses the same search block); the limit in Theta follows
      rho through eq:rhodef, whose slope keeps the relative change below that of rho.
  atlas_error_points:
    atol_from: search.rtol
    factor: 200.0
    reason: >
      Relative error in percent, 100 (prediction / limit - 1): a limit moved by one
      bracket (rtol) moves it by 100 rtol (1 + error), i.e. at most 200 rtol percentage
      points for errors under 100 %.
  argmax_mu_grid:
    atol: 0.03
    reason: >
      Maximiser over the atlas mu grid of a simulated limit (parabolic refinement
      through the best grid point): limits within one bracket can move the best grid
      point to its neighbour, so the maximiser agrees to one grid step,
      ((1 - 1e-3) / sqrt(3) - 0.05) / 19 = 0.028.
  design_map_limit:
    rtol_from: design_map.search.rtol
    reason: >
      A simulated limit of the design map (and the upper end of its uncertainty, the
      bracket's harmful end) comes from a limit search stopped at the map's own tolerance
      (nes_repro.design.placement.MAP_OPTIONS rtol, with config design_map.search): as
      limit_search, two runs whose oracles differ by round-off end within one bracket.
      The parameter limit (Theta) follows rho through eq:rhodef, whose slope keeps its
      relative change below that of rho. A cell answered by the theory is analytic and
      well inside this bound.
  design_map_margin:
    atol_from: design_map.search.rtol
    factor: 200.0
    reason: >
      Margin in percent over the Hopf point, 100 (Theta_limit / Theta_H - 1): a limit moved
      by one bracket (rtol) moves it by 100 rtol (1 + margin / 100), at most 200 rtol
      percentage points for margins under 100 %.
  design_map_mu:
    atol_from: design_map.search.mu_tolerance
    reason: >
      The mu of a simulated point and of a placement's optimum follow from the theory's
      optimum (the seed) and from comparisons of simulated limits; rebuilds on one machine
      are identical. Where two compared limits lie within one search tolerance the
      comparison may fall the other way on another machine, and the search then stops on
      another point of its final bracket, whose width is at most the map's mu tolerance
      (MAP_OPTIONS mu_tolerance). A changed search path also changes the number of points,
      reported as rows on one side only.
  exact_count:
    atol: 0.5
    reason: >
      Numbers of limit searches and simulations: integers fixed by the search path, so
      compared exactly (two integers within 0.5 are equal); a different count means the
      search went another way, which is to be looked at.

tables:                        # figures/data/<name>.csv: row key, then a tolerance per quantity
  fig01_critical_manifold:
    key: [series]
    quantities:
      - {columns: ["s [-]", "r [-]", "mu [-]", "alpha [-]"], tolerance: analytic}
  fig02_normal_form:
    key: [series]
    quantities:
      - {series: [integration], columns: ["q_a [-]", "v [-]"], tolerance: integration}
      - {columns: ["q_a [-]", "v [-]", "eps_hat [-]", "q_a(0) [-]", "v(0) [-]"], tolerance: analytic}
  fig03_wing_sketch:
    key: [series, label]
    quantities:
      - {columns: ["x [b]", "y [b]"], tolerance: analytic}
  fig04_full_system_regimes:
    key: [series, "Theta [-]"]
    quantities:
      - {columns: ["x [-]"], tolerance: integration}
      - {columns: ["t [-]"], tolerance: analytic}
  fig05_slow_flow_scaling_law:
    key: [panel, series]
    quantities:
      - {series: ["slow flow (eq:slowRealSlow2)", "s(tau)", "r(tau)"], columns: ["s [-]", "r [-]"], tolerance: integration}
      - {columns: ["s [-]", "r [-]", "tau [-]"], tolerance: analytic}
  fig06_mitigation_limits:
    key: [series, "eps [-]", "mu [-]"]
    quantities:
      - {series: [full order, slow flow], columns: ["rho [-]", "rho_lo [-]", "rho_hi [-]"], tolerance: limit_search}
      - {columns: ["rho [-]"], tolerance: analytic}
  fig07_theta_vs_rho:
    key: [series, "eps [-]"]
    quantities:
      - {columns: ["rho [-]", "Theta [-]"], tolerance: analytic}
  fig08_optimal_damping:
    key: [series]
    quantities:
      - {columns: ["eps [-]", "mu_opt [-]"], tolerance: analytic}
  atlas_error_maps:
    key: [law, reference, "eps [-]", "mu [-]"]
    quantities:
      - {columns: ["rho_predicted [-]"], tolerance: analytic}
      - {columns: ["rho_simulated [-]", "rho_simulated_lo [-]", "rho_simulated_hi [-]"], tolerance: atlas_limit}
      - {columns: ["rel_error [%]", "rel_error_lo [%]", "rel_error_hi [%]"], tolerance: atlas_error_points}
  atlas_limits:
    key: [series, "eps [-]"]
    quantities:
      - {series: [full_order_limit], columns: ["mu [-]"], tolerance: analytic}
      - {series: [full_order_limit], columns: ["rho_limit [-]", "rho_lo [-]", "rho_hi [-]", "Theta_limit [-]"], tolerance: atlas_limit}
      - {series: [mu_opt_sim_full, mu_opt_sim_slow], columns: ["mu [-]"], tolerance: argmax_mu_grid}
      - {columns: ["mu [-]"], tolerance: analytic}
  design_map_wing:
    key: [series, "delta [-]"]
    quantities:
      - {columns: ["eps [-]"], tolerance: analytic}
      - {series: [theory], columns: ["mu [-]", "rho [-]"], tolerance: analytic}
      - {series: [simulated, optimum, best], columns: ["mu [-]"], tolerance: design_map_mu}
      - {series: [simulated, optimum, best], columns: ["rho [-]", "rho_upper [-]", "Theta_limit [-]"], tolerance: design_map_limit}
      - {series: [optimum, best], columns: ["margin [%]"], tolerance: design_map_margin}
      - {series: [optimum, best], columns: ["n_limits [-]", "n_simulations [-]"], tolerance: exact_count}
