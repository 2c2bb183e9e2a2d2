# The reproduction check (scripts/check_reproduction.py, nes_repro.pipeline.reproduction):
# what a committed tree (HEAD of the checkout) must share with a fresh `snakemake --cores 2`
# (+ `atlas`) build, and how closely. Each tolerance is written once, for one quantity, with
# its reason; `*_from` takes the value from config/config.yaml (times `factor`) so that a
# search tolerance lives in one place.

reports:                       # compared where committed, line by line
  files:
    - REPORT.md
    - results/atlas/REPORT_atlas.md
  digits: 3
  rtol_from: search.rtol
  factor: 2.0
  reason: >
    Each line is split into numbers and the text between them. The text (every word, verdict
    (reproduced / partly / not_reproduced / not evaluated), point status (holds / fails /
    undecided), mark "(!)" and identifier) and the count and places of the numbers are
    compared exactly. A number may differ by one unit of its last printed digit (the report
    prints 3 significant digits, and a value on a rounding edge prints either way) plus 2
    search.rtol relative: a number computed from simulated limits by products and ratios
    moves relatively by at most the two cells the limit-band rule allows (the fresh limit in
    the committed band, one cell wide, widened by one cell). A number computed as a
    difference of such numbers (a relative error, its growth, a distance to a threshold)
    moves by the same absolute amount, which can be many times its own relative digits; in
    a row of a point table its band is that image of the limits' bands, so the value, band,
    margin and inputs ("numbers") of the row, and the closest-decided-point line that names
    the row, may also differ by twice the wider of the two printed bands of the row (the
    band, plus one cell on either side of it). The atlas report prints its measured numbers
    in full (JSON); they are held to the same 3 digits.
  counts:
    patterns:
      - '^\*\*The paper: \d+ sentences judged .*$'
      - '^\*\*The project.s extensions\*\* .*$'
      - '\(\d+ / \d+ / \d+\)'
      - 'Regression check: \d+ of the \d+'
      - '\| \d+ / \d+ / \d+ \|'
      - '(?:holds|fails) at \d+ of \d+ decided points'
      - '\(\d+ points\)'
      - '^\d+ points; the \d+ with'
      - '^\| (?:\d+|all) \|(?: \d+ \|){5}$'
      - '\d+(?:\.\d+)*, l\. \d+'
      - 'tex line \d+'
      - '^\*\*\d+ of \d+ verdicts match'
    reason: >
      Tallies of sentences and claims (evaluated, per verdict, matching the registry, the
      project's extensions), of a claim's points
      (holds / fails / undecided, decided, in a range of exceptions, listed) and the coverage
      table are compared exactly, as are sections and tex line numbers (identifiers). A
      point's status is a pass/fail mark, compared exactly, and these counts are its tallies.
      Under the limit-band rule the two bands of a limit overlap, and so do the bands of a
      point computed from them: no point can go from holds to fails. It can go between
      decided and undecided where its band ends within about one cell of its threshold; the
      report then says something else about that point, its status word and its claim's
      counts change with it, and that is reported, for a look, not allowed for.
  status_moves:
    allowed: true
    reason: >
      A point is decided where its band, widened by what another machine may move it (one
      search cell, or CELLS_FLAGGED = 100 cells for a flagged limit:
      nes_repro.simulate.local_check.reproducible_band), lies on one side of its
      threshold. Rebuilt in another environment (docs/reproduction.md), zones of flagged
      limits moved by up to 84 cells and a limit's flag itself flipped (201 of 2880 atlas
      points), so a point near its threshold moved between decided and undecided (16 lines
      of REPORT.md), while no verdict changed. Such lines (a point row, the summary after a
      verdict, a claim's tallies and exceptions, its closest decided point) are compared in
      what names the point and its test; a point's status may move between decided and
      undecided, never between holds and fails; every verdict is compared exactly.
  exact_lines:
    containing: [configuration hash]
    reason: >
      The configuration line names the hash of the merged configuration: compared exactly
      (what a hash may differ by is not this check's to decide).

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
      Closed forms, grids and root solves (nes_repro.model.rootfind.refine_root at xtol
      1e-12 to 1e-14, optima as roots of their slope): the same numbers on any machine up
      to floating-point round-off; the CSVs carry 10 significant digits. Measured across
      environments (docs/reproduction.md): at most 2.4e-10 relative.
  series_derivative:
    rtol: 1.0e-7
    atol: 1.0e-8
    reason: >
      The asymptotic series eq:mitlimEps (Fig. 6, atlas) and eq:muoptEpsAs (Fig. 8, atlas)
      are built from finite differences (fourth-order centred, steps 1e-5 and 1e-3) of
      quantities that are themselves root solves, so round-off is amplified: under a 1e-15
      change of the coefficients a and b eq:muoptEpsAs moves by up to 1.6e-8 relative
      (tests/test_scaling.py). Measured across environments (docs/reproduction.md):
      eq:muoptEpsAs 3.3e-8 relative, eq:mitlimEps 3e-9 absolute (1.4e-8 relative, the
      series crosses zero at large eps); the bound is three times that.
  integration:
    rtol: 1.0e-6
    atol: 1.0e-8
    reason: >
      Fixed-step RK4 trajectories (Figs. 2, 4, 5): the same steps in the same order, so
      only round-off differs, amplified by the flow over the horizon; rebuilds on one
      machine are identical, the bound leaves room for another machine's libm. Measured
      across environments (docs/reproduction.md): at most 9e-9 relative, 1e-10 absolute.
  limit_band:
    kind: band
    cell_from: search.rtol
    zone_cells: 100
    roundoff_cells: 2.5
    reason: >
      A simulated mitigation limit is the last harmless rho of a search on a geometric grid
      of ratio 1 + search.rtol, stopped when its bracket (limit, first harmful rho) is one
      cell wide; its band low <= limit < harmful <= high is the bracket widened to every
      harmless/harmful interleaving found by a dense local check. Two runs whose oracles
      disagree only by round-off at the boundary differ by one cell. So, with W the band
      widened by one cell (search.rtol |x|) on each side, a limit reproduces when (a) the
      fresh value lies in W(committed band), (b) the committed value in W(fresh band),
      (c) the two bands overlap (they touch when the runs disagree at one grid point) and
      (d) each end of either band lies in W of the other: the ends are published (Fig. 6
      draws them, the design map's upper end is the harmful rho), and in the monotone case
      both are bracket ends, moving by one cell at most. A non-monotone band found elsewhere
      is a difference to look at. A limit flagged on either side is judged by its zone
      instead: each value in its own band, each end of either zone within zone_cells =
      100 cells of the other for an interleaving (non_monotone; the zone's cap,
      nes_repro.simulate.local_check.MAX_ZONE_CELLS), within roundoff_cells = 2.5 for an
      end whose verdict flips under round-off (roundoff_sensitive only: its band moves by
      two grid cells of ratio 1 + rtol, 2.001 rtol |x|, plus the tables' 10-digit
      rounding). Measured across environments (docs/reproduction.md): unflagged limits
      moved by at most 1.0 cell, round-off-sensitive ones by 2.0, the ends of interleaving
      zones by up to 84.
  atlas_error_band:
    kind: band
    cell_from: search.rtol
    slack: 1.0e-7
    zone_cells: 100
    roundoff_cells: 2.5
    offset: 100.0
    reason: >
      Relative error of a prediction in percent, x = 100 (prediction / limit - 1), with its
      band from the limit's band: x + 100 = 100 prediction / limit changes relatively as
      much as the limit does, so one cell of the limit is search.rtol |x + 100| percentage
      points, and the limit-band rule (a)-(d), or the zone rule of a flagged limit, applies
      with that cell, every end widened by the prediction's own tolerance (slack 1e-7 of
      |x + 100|: the asymptotic series moves by up to 1e-7 relative, series_derivative;
      measured, a limit one cell away and its series 1.4e-8 away put an end 8e-9 beyond the
      bare cell, and two touching bands 1e-9 apart).
  follows_limit:
    kind: follows
    rtol: 1.0e-9
    atol: 1.0e-12
    reason: >
      The limit in Theta of a simulated limit rho (eq:rhodef), a column with no band of its
      own: rho = lambda_R(Theta) / (eps omega), and along the Fig. 7 curves (eps up to 0.1,
      rho up to 3) the log-slope d ln Theta / d ln rho is at most 0.67, so Theta changes
      relatively less than rho. It may therefore move, relative to its value, at most as
      much as its limit moved in that row (which the limit-band rule judges), plus its own
      round-off (a root solve; 10 significant digits).
  follows_margin:
    kind: follows
    offset: 100.0
    rtol: 1.0e-9
    atol: 1.0e-12
    reason: >
      The design map's margin over the Hopf point in percent, x = 100 (Theta_limit /
      Theta_H - 1), with Theta_H fixed by the structure: x + 100 = 100 Theta_limit / Theta_H
      changes relatively as Theta_limit does, i.e. at most as much as its limit (see
      follows_limit). The margin itself can change relatively more (the log-slope of
      Theta - Theta_H in rho reaches 1.5 on Fig. 7 at eps rho = 0.3), hence the offset.
  argmax_mu_grid:
    atol: 0.03
    reason: >
      Maximiser over the atlas mu grid of a simulated limit (parabolic refinement
      through the best grid point): limits within one bracket can move the best grid
      point to its neighbour, so the maximiser agrees to one grid step,
      ((1 - 1e-3) / sqrt(3) - 0.05) / 19 = 0.028.
  design_map_band:
    kind: band
    cell_from: design_map.search.rtol
    zone_cells: 100
    roundoff_cells: 2.5
    reason: >
      A simulated limit of the design map comes from a limit search stopped at the map's
      own tolerance (nes_repro.design.placement.MAP_OPTIONS rtol, with config
      design_map.search): as limit_band, one cell of that search. The table holds the limit
      (its band's low end) and the upper end of its uncertainty (the bracket's harmful end,
      or the top of a non-monotone band). A cell answered by the theory has no bracket: its
      band is its value, analytic and well inside one cell. A flagged limit is judged by the
      zone rule of limit_band (zone_cells, roundoff_cells; measured on the map: docs/reproduction.md).
  design_map_mu:
    atol_from: design_map.search.mu_tolerance
    reason: >
      The mu of a placement's optimum follows from the theory's optimum (the seed) and from
      comparisons of simulated limits; rebuilds on one machine are identical. Where two
      compared limits lie within one search tolerance the comparison may fall the other way
      on another machine, and the search then stops on another point of its final bracket,
      whose width is at most the map's mu tolerance (MAP_OPTIONS mu_tolerance).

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
      - {series: [parameters], columns: ["eps [-]", "zeta_h [-]", "xi_h [-]", "m_h [-]", "xi_x [-]", "xi_phi [-]"], tolerance: analytic}
  fig05_slow_flow_scaling_law:
    key: [panel, series]
    quantities:
      - {series: ["slow flow (eq:slowRealSlow2)", "s(tau)", "r(tau)"], columns: ["s [-]", "r [-]"], tolerance: integration}
      - {columns: ["s [-]", "r [-]", "tau [-]"], tolerance: analytic}
      - {series: [parameters], columns: ["eps [-]", "zeta_h [-]", "Theta [-]", "rho [-]", "mu [-]", "alpha [-]"], tolerance: analytic}
  fig06_mitigation_limits:
    key: [series, "eps [-]", "mu [-]"]
    quantities:
      - {series: ["rho^U_eps asymptotic (eq:mitlimEps)"], columns: ["rho [-]"], tolerance: series_derivative}
      - {series: [full order, slow flow], band: {value: "rho [-]", lo: "rho_lo [-]", hi: "rho_hi [-]", flags: ["non_monotone [bool]"], roundoff_flags: ["roundoff_sensitive [bool]"]}, tolerance: limit_band}
      - {columns: ["rho [-]"], tolerance: analytic}
      - {series: [parameters], columns: ["a_re [-]", "a_im [-]", "b_re [-]", "b_im [-]", "alpha [-]"], tolerance: analytic}
  fig07_theta_vs_rho:
    key: [series, "eps [-]"]
    quantities:
      - {columns: ["rho [-]", "Theta [-]"], tolerance: analytic}
  fig08_optimal_damping:
    key: [series]
    quantities:
      - {series: ["mu^opt_eps asymptotic (eq:muoptEpsAs)"], columns: ["mu_opt [-]"], tolerance: series_derivative}
      - {columns: ["eps [-]", "mu_opt [-]"], tolerance: analytic}
      - {columns: ["maximum_branch [-]"], tolerance: analytic}
      - {series: [parameters], columns: ["a_re [-]", "a_im [-]", "b_re [-]", "b_im [-]", "alpha [-]"], tolerance: analytic}
  atlas_error_maps:
    key: [law, reference, "eps [-]", "mu [-]"]
    series_column: law
    quantities:
      - {series: [asymptotic], columns: ["rho_predicted [-]"], tolerance: series_derivative}
      - {columns: ["rho_predicted [-]"], tolerance: analytic}
      - {band: {value: "rho_simulated [-]", lo: "rho_simulated_lo [-]", hi: "rho_simulated_hi [-]", flags: ["non_monotone [bool]"], roundoff_flags: ["roundoff_sensitive [bool]"]}, tolerance: limit_band}
      - {band: {value: "rel_error [%]", lo: "rel_error_lo [%]", hi: "rel_error_hi [%]", flags: ["non_monotone [bool]"], roundoff_flags: ["roundoff_sensitive [bool]"]}, tolerance: atlas_error_band}
  atlas_limits:
    key: [series, "eps [-]"]
    quantities:
      - {series: [full_order_limit], columns: ["mu [-]"], tolerance: analytic}
      - {series: [full_order_limit], band: {value: "rho_limit [-]", lo: "rho_lo [-]", hi: "rho_hi [-]", flags: ["non_monotone [bool]"], roundoff_flags: ["roundoff_sensitive [bool]"]}, tolerance: limit_band}
      - {series: [full_order_limit], columns: ["Theta_limit [-]"], follows: "rho_limit [-]", tolerance: follows_limit}
      - {series: [mu_opt_sim_full, mu_opt_sim_slow], columns: ["mu [-]"], tolerance: argmax_mu_grid}
      - {series: [mu_opt_asym], columns: ["mu [-]"], tolerance: series_derivative}
      - {columns: ["mu [-]"], tolerance: analytic}
  design_map_wing:
    key: [series, "delta [-]"]
    search_points:
      series: simulated
      by: "mu [-]"
      reason: >
        The simulated points of a placement are the path of its search over mu: rows are
        matched by mu (to 10 digits), not by their order. Where a comparison of two limits
        within one cell falls the other way, the search goes another way and the two sides
        hold other points (and another number of them). A point at the same mu on both
        sides is judged by the limit-band rule; a point on one side only is reported only
        if it contradicts the other side's points: its band, widened by one cell, lies
        wholly above every band of the other search (which then missed a better mu), or
        wholly below both neighbouring points of the other search (the limit over mu has
        one maximum, which the search finds). Each placement's optimum and the
        recommended placement (series optimum, best) are one row each and must match.
    not_compared:
      columns: ["n_limits [-]", "n_simulations [-]"]
      reason: >
        Numbers of limit searches and of simulations of a placement: the cost of its search,
        not a result. They follow the search path, which a comparison of two limits within
        one cell can change on another machine without changing the optimum beyond its
        tolerances.
    quantities:
      - {columns: ["eps [-]"], tolerance: analytic}
      - {series: [theory], columns: ["mu [-]", "rho [-]"], tolerance: analytic}
      - {series: [optimum, best], columns: ["mu [-]"], tolerance: design_map_mu}
      - {series: [simulated, optimum, best], band: {value: "rho [-]", hi: "rho_upper [-]", flags: ["non_monotone [bool]"], roundoff_flags: ["roundoff_sensitive [bool]"]}, tolerance: design_map_band}
      - {series: [optimum, best], columns: ["Theta_limit [-]"], follows: "rho [-]", tolerance: follows_limit}
      - {series: [optimum, best], columns: ["margin [%]"], follows: "rho [-]", tolerance: follows_margin}
