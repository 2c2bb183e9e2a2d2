# Claims registry: every checkable statement of Sections 3-6 and of the figure captions of
# Bergeot (2021), JSV 503:116109.
#
# The paper is numbered: 1 Introduction, 2 Equations of the model, 3 zeroth-order approximation,
# 4 scaling law, 5 application to the wing, 6 conclusion. Each claim gives its section, the
# equation/figure labels it speaks of and the line of the sentence in the paper's LaTeX source
# (found by nes_repro.claims.paper: $NES_REPRO_PAPER, else ../shared/paper/ next to the
# repository; tests/test_claims_registry.py checks that the line lies in that section and that
# the labels occur in the LaTeX).
#
# Fields: statement (the paper's words), measure (function of src/nes_repro/claims/ and what it
# reads), evidence (keys of nes_repro.claims.registry.INPUT_FILES), criterion (the test made at
# every point), band (the numerical uncertainty of the measured quantity at a point), why (the
# reason for the threshold, fixed from physics and numerics before measuring), verdict_rule (the
# one rule below, repeated next to each claim), expected_verdict (what the full configuration
# gives; the CI guard `nes-repro check-claims` fails when a verdict differs), and where the quick
# profile (4 simulated mu, coarser analytic grids) decides differently, expected_verdict_quick
# with the reason in `note`. A sentence that makes several assertions (or names several eps)
# is judged by several claims: the further ones carry part_of (the first claim's id), and the
# sentence has one verdict, the rule over the points of all of them (nes_repro.claims.sentences;
# the coverage table of REPORT.md counts statements as the claims without part_of). Where a
# sentence allows two readings, the second reading is a claim with reading_of (the claim it
# reads otherwise) and the sentence's verdict is given under each. phrase: words of the cited
# line, verbatim (tests/test_claims_registry.py checks that the line holds them). kind:
# extension for the project's own questions beside a sentence (tallied apart from the paper's
# sentences; paper otherwise). errata: the entries of docs/errata.md whose corrected formula
# the verdict rests on.
#
# Expected verdicts of claims that existed before the pointwise judgement changed only
# where the pointwise criterion changes them; the note says so. Claims added by the
# sentence-by-sentence pass record the verdict their first full-config measurement gave, with
# the criterion fixed before that measurement.
#
# A point "holds" when the whole uncertainty band of the measured quantity satisfies the
# criterion, "fails" when the whole band violates it, and is "undecided" otherwise.
verdict_rule: &rule >-
  judged at every point, each measured number with its uncertainty band; a point counts for or
  against only where the band lies entirely on one side of the threshold, otherwise it is
  undecided. reproduced = holds at every decided point; partly = holds at a strict majority of
  the decided points, the exceptions listed; not_reproduced = fails at half or more of the
  decided points; undecided = no decided point. A sentence that names several eps or makes several
  assertions is judged by several claims (the further ones part_of the first), and its verdict
  is this rule applied to the points of all of them; where a sentence allows two readings, each
  is a claim (reading_of) and the sentence's verdict is given under each reading.

claims:
  # ---------------------------------------------------------------- Section 3: zeroth order
  - id: attracting_where_H_increasing
    section: "3.2"
    labels: "eq:fastsubsys, eq:RealCM, fig:CM0"
    tex_line: 479
    phrase: 'is stable if $d_sH(s)> 0$ and unstable if $d_sH(s) < 0$'
    statement: "a fixed point of (eq:fastsubsys) is stable if d_sH(s) > 0 and unstable if d_sH(s) < 0 [...] the fold points connect attracting parts to repelling part of the critical manifold"
    measure: "attracting_where_H_increasing: eigenvalues of the fast-subsystem Jacobian (centred differences of g1, g2 in s and Delta, step 1e-7) at 300 points of M_0 for each of 11 mu in [0.05, 0.55], alpha of the wing, against the sign of d_sH"
    evidence: [model, limits]
    criterion: "attracting (both eigenvalues Re < 0) exactly where d_sH > 0, at every sample with |d_sH| >= 1e-3"
    band: "categorical; samples with |d_sH| < 1e-3 (the folds) are left out, where the finite-difference Jacobian cannot decide"
    why: "exact statement; the printed follow-up 'd_sH < 0 defines the attracting zone' is reversed (docs/errata.md E6), so the first sentence is the one checked"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: folds_eq_rNrm
    section: "3.2"
    labels: "eq:rNrm, eq:rocond"
    tex_line: 481
    phrase: 'the local extrema of $H$ (i.e $d_sH(s)=0$) occur at'
    statement: "the local extrema of H (i.e. d_sH(s) = 0) occur at s^LF = 2/(3 sqrt alpha) sqrt(2 - sqrt(1 - 3 mu^2)) and s^RF = 2/(3 sqrt alpha) sqrt(2 + sqrt(1 - 3 mu^2)) [...] s^LF and s^RF are the abscissa of a maximum and the minimum of H"
    measure: "folds_eq_rNrm: zeros of d_sH by scan (4001 points) and Brent (xtol 1e-15), type from the sign change of d_sH, for alpha in {5, alpha of the wing} and 11 mu in [0.05, 0.55]"
    evidence: [model, limits]
    criterion: "exactly two extrema, a maximum then a minimum, each within 1e-9 (relative to s^LF) of eq:rNrm"
    band: "none: Brent to 1e-15, 6 orders below the threshold"
    why: "exact closed form; 1e-9 is far above round-off and far below any formula error"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: no_extrema_beyond_bound
    section: "3.2"
    labels: "eq:rocond"
    tex_line: 495
    phrase: 'is not satisfied the function'
    statement: "When the condition (eq:rocond) [mu < 1/sqrt(3)] is not satisfied the function H no longer has local extrema"
    measure: "no_extrema_beyond_bound: minimum of d_sH over 4001 s in (0, 2/sqrt alpha] for mu in {1.001/sqrt 3, 0.6, 0.7, 0.8, 1.0, 1.5}"
    evidence: [model, limits]
    criterion: "min_s d_sH > 0 at every mu (H strictly increasing)"
    band: "none: closed-form derivative"
    why: "no extremum <=> d_sH keeps its sign; d_sH(0) = sqrt(1 + mu^2) > 0"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: projections_eq_N2
    section: "3.2"
    labels: "eq:N2, fig:CM0"
    tex_line: 497
    phrase: 'which are the horizontal projection of the fold points on the critical manifold, are defined by'
    statement: "The two scalars s^D and s^U, which are the horizontal projection of the fold points on the critical manifold, are defined by H(s^RF) = H(s^D) and H(s^LF) = H(s^U) [...] (eq:N2)"
    measure: "projections_eq_N2: the printed eq:N2 (tex lines 500-503, typed in the measure) against the roots of its defining equations H(s) = r^RF on (0, s^LF) and H(s) = r^LF beyond s^RF (Brent, xtol 1e-15), and the order s^D < s^LF < s^RF < s^U, 11 mu in [0.05, 0.55]"
    evidence: [model, limits]
    criterion: "|eq:N2 - root| <= 1e-9 s^LF for s^D and s^U, with the order s^D < s^LF < s^RF < s^U, at every mu"
    band: "none: Brent to 1e-15"
    why: "exact closed forms of the defining equations"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fixed_points_closed_form
    section: "3.3"
    labels: "eqPFSF, eqPFSFb, eq:SysAsAno12"
    tex_line: 526
    phrase: 'gives two fixed points (in addition to the trivial solution)'
    statement: "Solving f_s(s) = 0 gives two fixed points (in addition to the trivial solution) whose analytical expressions are [eqPFSF] with s^e_1 < s^e_2"
    measure: "fixed_points_closed_form: nonzero roots of f(H(s), s, Delta(s)) by scan (6001 points) and Brent against eqPFSF, 11 mu x 3 rho below rho^S"
    evidence: [model, limits]
    criterion: "exactly two nonzero roots, each within 1e-9 (relative) of eqPFSF"
    band: "none: Brent to 1e-15"
    why: "exact closed form"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: rho_S_existence
    section: "3.3"
    labels: "eq:exPF"
    tex_line: 538
    phrase: 'no longer exist when they become complex for'
    statement: "Both fixed points s^e_1 and s^e_2 no longer exist when they become complex for rho^S = (2 mu a_R + sqrt(b_I^2 + b_R^2) - b_R)/(2 mu)"
    measure: "rho_S_existence: number of nonzero roots of f on M_0 (scan + Brent) at rho^S (1 -+ 1e-3 (1 + |rho^S|)) for 11 mu"
    evidence: [model, limits]
    criterion: "two roots just below rho^S, none just above, at every mu"
    band: "categorical; the offset 1e-3 (1 + |rho^S|) keeps the merging roots apart on the scan"
    why: "the statement is existence on either side of rho^S"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: complete_suppression_negligible
    section: "3.4"
    labels: "sec:respregimes, eq:slowReal"
    tex_line: 551
    phrase: 'In general, because a light mass and a small damping are considered for the NES, this stabilization effect'
    statement: "In general, because a light mass and a small damping are considered for the NES, this stabilization effect [complete suppression] is negligible, in term of bifurcation parameter range, compared to the mitigation effects"
    measure: "complete_suppression_negligible: rho_T, the largest rho at which the trivial solution of eq:slowcomplex2 is linearly stable (bisection to 1e-10), against the full-order mitigation limit, at every simulated (eps, mu) of Fig. 6"
    evidence: [model, sweeps]
    criterion: "rho_T / rho_limit < 0.1 (the suppressed range is under a tenth of the mitigated range; rho is linear in Theta near Theta_Hopf, so the ratio is the same in Theta)"
    band: "rho_limit in its sweep band [rho_lo, rho_hi]; rho_T to 1e-10"
    why: "'negligible compared to' = an order of magnitude smaller; the remark is hedged ('In general'), which the rule's partly admits for a minority of exceptions"
    note: "rho_T tends to a_R - Re(b/(mu + j)) = O(1) as eps -> 0, comparable with the limit for the wing's mu (0.05-0.58 is not a small NES damping). Cross-check with Fig. 4 (eps = 0.01, zeta_h = 0.3): rho_T = 0.408 is Theta = 0.9406, between the complete suppression seen at 0.94 and the periodic regime at 0.945, i.e. 16-21 % of the mitigated Theta range (the limit lies between 0.97 and 0.98). Over the Fig. 6 points rho_T/limit is 0.08-0.64; it is below 0.1 only at the smallest mu. The general statement does not hold for this wing."
    verdict_rule: *rule
    expected_verdict: not_reproduced

  - id: rho10_closed_form
    section: "3.5"
    labels: "eq:rho10, eq:N2, eqPFSFb"
    tex_line: 567
    phrase: 'the solution of $s^e_2=s^\text{U}$ is derived as'
    statement: "From eq:N2, eqPFSFb the solution of s^e_2 = s^U is derived as [eq:rho10]"
    measure: "rho10_closed_form: eq:rho10 against rho0_U_numeric (Brent to 1e-13 on s^e_2(rho) = s^U), 10 mu in [0.05, 0.95 mu*]"
    evidence: [model, limits]
    criterion: "relative deviation <= 1e-8 at every mu"
    band: "none: Brent to 1e-13"
    why: "exact closed form"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: mu_star_below_bound
    section: "3.5"
    labels: "eq:laidNES"
    tex_line: 580
    phrase: 'which is in general smaller than'
    statement: "mu* the special value of mu solution of rho^U_0 = rho^S which is in general smaller than 1/sqrt(3)"
    measure: "mu_star_below_bound: mu_star of the analytic dataset (double root, docs/errata.md E11) and the residual there"
    evidence: [model, limits]
    criterion: "0 < mu* < 1/sqrt(3), and |rho^U_0(mu*) - rho^S(mu*)| <= 1e-6"
    band: "none: the touching point is located to 1e-12"
    why: "the curves touch: the residual at the touching point is at root-finder accuracy"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: zeroth_order_alpha_independent
    section: "3.5"
    labels: "eq:laidNES"
    tex_line: 582
    phrase: 'within the zeroth-order approximation, the mitigation limit does not depend on the nonlinear parameter'
    statement: "within the zeroth-order approximation, the mitigation limit does not depend on the nonlinear parameter alpha of the NES"
    measure: "zeroth_order_alpha_independent: rho^U_0 by root finding on s^e_2 = s^U for alpha in {1, 7.27, 40} at 5 mu in [0.05, 0.45]"
    evidence: [model]
    criterion: "relative spread over alpha <= 1e-9 at every mu"
    band: "none: Brent to 1e-13"
    why: "exact statement"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: muopt0_closed_form
    section: "3.5"
    labels: "eq:muopt0, eq:rho10"
    tex_line: 582
    phrase: 'Solving the latter equation yields'
    statement: "assuming that mu_0^opt < mu*, mu_0^opt is the solution of d_mu rho^U_0 = 0. Solving the latter equation yields [eq:muopt0]"
    measure: "muopt0_closed_form: eq:muopt0 (nes_repro.theory.zeroth_order.mu0_opt) against the numeric maximiser of rho^U_0, and mu* - mu0_opt"
    evidence: [model, limits]
    criterion: "|eq:muopt0 - argmax| <= 1e-6 and mu0_opt < mu*"
    band: "none: bounded Brent to 1e-9"
    why: "exact closed form (valid for b_I > 0, docs/errata.md E14; the wing has b_I > 0)"
    verdict_rule: *rule
    expected_verdict: reproduced

  # ---------------------------------------------------------------- Section 4: scaling law
  - id: eps23_exponent
    section: "4"
    labels: "sec:scallaw, eq:srAi1, eq:rinfty"
    tex_line: 604
    phrase: 'the trajectory still passes through the region near these fold points but with a nontrivial scaling behavior involving the fractional exponents'
    statement: "the trajectory still passes through the region near these fold points but with a nontrivial scaling behavior involving the fractional exponents 1/3 and 2/3 [2/3: the jump ordinate; 1/3 is eps13_exponent]"
    measure: "eps23_exponent: log-log slope of (r_jump - r^LF) over eps in [1e-4, 1e-2] (7 slow-flow runs at rho = 1.8) from the jump-scaling dataset, with its standard error"
    evidence: [jump_scaling]
    criterion: "|exponent - 2/3| <= 0.05"
    band: "the fit's +-2 standard errors"
    why: "a log-log fit over two decades; 0.05 separates 2/3 from 1/2 and 1 (the regular-perturbation exponents)"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fold_jacobian_eigenvalues
    section: "4.1"
    labels: "eq:Jacf"
    tex_line: 634
    phrase: 'which has two real eigenvalues $\lambda_a=0$ and $\lambda_b=-\mu$'
    statement: "[the Jacobian at the left fold] has two real eigenvalues lambda_a = 0 and lambda_b = -mu"
    measure: "fold_jacobian_eigenvalues: eigenvalues of nes_repro.theory.centre_manifold.fold_jacobian (own derivatives) on 25 mu in (0, 1/sqrt 3), alpha of the wing"
    evidence: [model, limits]
    criterion: "max |lambda - {0, -mu}| <= 1e-10 at every mu"
    band: "none: round-off (1e-15)"
    why: "exact result; 1e-10 is far above round-off and far below any formula error"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: aa_closed_form
    section: "4.1"
    labels: "eq:aa, eq:slowRealSlow3"
    tex_line: 687
    phrase: 'only terms of order 2 in $q_a$ and of order 1 in $u$ are kept in $G_1$'
    statement: "G_1 ~ a1 q_a^2 + a2 u with a1 = [...] and a2 = [...] (eq:aa)"
    measure: "aa_closed_form: eq:aa against the independent numeric tangent-space reduction (centre_manifold_coefficients_numeric, r_a = (., 1), docs/errata.md E8), Richardson-extrapolated over the difference steps h = 1e-4 and 5e-5, 11 mu"
    evidence: [model, limits]
    criterion: "relative deviation of a1 and a2 <= 1e-4 at every mu"
    band: "the size of the Richardson correction (the error estimate of the h = 5e-5 second differences)"
    why: "a formula error is O(1); second differences are accurate to ~1e-6 (truncation h^2 against round-off 1e-16/h^2), so 1e-4 is above the numerics and far below any formula error"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig2_numerical_matches_airy
    section: "4.2"
    labels: "eq:q1vAi1, eq:slowRealSlow3, fig:NormSNBifEx"
    tex_line: 740
    phrase: 'no asymptotic approach has been used'
    statement: "Note that from (eq:slowRealSlow3) to (eq:q1vAi1) no asymptotic approach has been used [Fig. 2: the direct numerical integration of eq:slowRealSlow3 compared to the analytical solution q_a*]"
    measure: "fig2_numerical_matches_airy: the RK4 run of the normal form (dt = 0.01 in v/eps_hat) at 25 samples of v from v0 + 0.1 to halfway between the first zero and the singularity, against eq:q1vAi1 evaluated there"
    evidence: [normal_form]
    criterion: "|q - q*| / max(|q*|, eps_hat^(1/3)) <= 1e-3 at every sample"
    band: "none: the samples are RK4 nodes (no interpolation); RK4 error at this step is ~1e-7"
    why: "an exact solution must match the integration to its accuracy once the transient from q0 = -1 (decay e^-14 by v0 + 0.1) is gone; 1e-3 is a visible tenth of a line width"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: airy_zeros
    section: "4.2"
    labels: "eq:0Aip, eq:0Ai"
    tex_line: 742
    phrase: 'the first singularity by the first zero of $\mathrm{Ai}$'
    statement: "q_a*(v) = 0 for v = 1.01879 eps_hat^(2/3) and q_a* -> infinity for v = 2.33810 eps_hat^(2/3)"
    measure: "airy_zeros: first zeros of Ai' and Ai from scipy.special.ai_zeros"
    evidence: []
    criterion: "|computed - printed| <= 1e-5 for both"
    band: "none: tabulated to 1e-15"
    why: "one unit of the last printed digit (the paper truncates 2.338107 to 2.33810)"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig2_first_zero
    section: "4.2"
    labels: "eq:0Aip, fig:NormSNBifEx"
    tex_line: 744
    phrase: 'v=1.01879 \times \hat{\epsilon}^{2/3}'
    statement: "q_a*(v) = 0 for v = 1.01879 x eps_hat^(2/3) [Fig. 2: the first zero of q_a*(v), against the numerical integration]"
    measure: "fig2_first_zero: first upward zero crossing of the integrated q (linear interpolation between output samples) against 1.01879 eps_hat^(2/3)"
    evidence: [normal_form]
    criterion: "relative error <= 1e-3"
    band: "the interpolation error bound dv^2 |q''| / (8 |q'|) of the crossing"
    why: "the numerical solution is the exact one to RK4 accuracy (previous claim), so the zero must sit at the Airy value to within the sampling"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig2_singularity
    section: "4.2"
    labels: "eq:0Ai, fig:NormSNBifEx"
    tex_line: 749
    phrase: 'v=2.33810 \times \hat{\epsilon}^{2/3}'
    statement: "q_a*(v) -> infinity for v = 2.33810 x eps_hat^(2/3) [Fig. 2: the first singularity, against the numerical integration]"
    measure: "fig2_singularity: v at which the integration stops on |q| > 50 (status attribute), against 2.33810 eps_hat^(2/3)"
    evidence: [normal_form]
    criterion: "the run escapes and 0 < (v_sing - v_escape)/v_sing < 0.01"
    band: "|q| = 50 is crossed between the last two output samples: [v(-2), v(-1)]"
    why: "q ~ eps_hat/(v_sing - v) near the pole, so |q| = 50 is reached eps_hat/50 = 0.2 % before it; 1 % leaves room for the sampling"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: r0_crossing
    section: "4.2"
    labels: "eq:srAi1, eq:0Aip"
    tex_line: 771
    phrase: 'the value at which $s^\star(r)=s^\text{LF}$, denoted $r^0$'
    statement: "Two particular values of r can be deduced from (eq:srAi1): the value at which s*(r) = s^LF, denoted r^0 [...] r^0 = r^LF + K^0 eps^(2/3)"
    measure: "r0_crossing: r where the slow-flow trajectory crosses s = s^LF on its first approach (r_jump of the jump-scaling runs) against r^0 (r0_pred), 7 eps in [1e-4, 1e-2]"
    evidence: [jump_scaling]
    criterion: "|r_cross - r^0| <= 0.05 (r^0 - r^LF) at every eps"
    band: "none recorded: the crossing is interpolated between output samples of a smooth approach (dt as in the dataset)"
    why: "the law predicts the O(eps^(2/3)) offset; 5 % of that offset is a sharp test of its coefficient K^0"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: landing_after_rinf
    section: "4.3"
    labels: "defNewrhoml, eq:rinfty"
    tex_line: 797
    phrase: 'one can assume that when the trajectory reaches the right attracting par of'
    statement: "one can assume that when the trajectory reaches the right attracting par of M_0, the limit value r^inf has already been reached"
    measure: "landing_after_rinf: r on reaching the right branch (r_land) against r^inf, for the 5 jumps of the Fig. 5 run and the 7 jump-scaling runs"
    evidence: [fig05, law05, jump_scaling]
    criterion: "(r_land - r^inf)/(r^inf - r^LF) > 0 at every jump"
    band: "none recorded (landing interpolated between output samples)"
    why: "the assumption is an inequality"
    note: "The trajectory lands below r^inf at every eps (r_land - r^LF is 68-91 % of r^inf - r^LF, the fraction falling as eps grows): the assumption behind eq:defNewrhoml does not hold literally; r^inf is still the better of the two ordinates (fig5_rinf_better_than_rLF). The same seven jump-scaling landings once also made a claim of their own, K^inf measured as (r_land - r^LF)/eps^(2/3): 0.574 (95 % interval 0.517-0.631) against 0.722, one failure of this sentence counted twice, so they are points of this claim only. Whether the landing offset follows a power law of another exponent is the project's question landing_exponent."
    verdict_rule: *rule
    expected_verdict: not_reproduced

  - id: fig6_limit_is_rho_eps_U
    section: "4.3"
    labels: "defNewrhoml, eq:exPF, eq:rocond"
    tex_line: 807
    phrase: 'Therefore, we consider here that the mitigation limit is directly'
    statement: "Except for very small values of eps for which rho^U_eps ~ rho^U_0 [...], the special value of mu solution of rho^U_eps = rho^S is in general larger than 1/sqrt(3) [...] Therefore, we consider here that the mitigation limit is directly rho^U_eps"
    measure: "fig6_limit_is_rho_eps_U: min over the analytic mu grid of (rho^S - rho^U_eps)/rho^S, at each eps of Fig. 6"
    evidence: [limits]
    criterion: "> 1e-8 at every eps (rho^U_eps stays below rho^S on (0, 1/sqrt 3): no crossing inside the interval)"
    band: "none: root tolerance 1e-12; the solver caps rho^U_eps at rho^S (1 - 1e-10), which this threshold counts as a crossing"
    why: "mu*_eps > 1/sqrt 3 <=> no crossing in the interval; judged on the grid points (n_mu_analytic)"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: mitlimEps_first_order
    section: "4.3"
    labels: "eq:mitlimEps, eq:powerser, eq:MethNaive1"
    tex_line: 843
    phrase: 'Finally, to a first approximation, one has the following asymptotic expression for'
    statement: "Finally, to a first approximation, one has the following asymptotic expression for rho^U_eps [eq:mitlimEps]"
    measure: "mitlimEps_first_order: at eps = 1e-6, |eq:mitlimEps - solved eq:defNewrhoml| relative to the correction |solved - rho^U_0|, 8 mu in [0.05, mu* - 0.05]"
    evidence: [model, limits]
    criterion: "<= 0.05 at every mu (the first-order term captures 95 % of the correction as eps -> 0)"
    band: "none: root tolerance 1e-12 against corrections of ~1e-4"
    why: "a first-order expansion must capture the correction to O(nu) relative as nu = eps^(2/3) -> 0 (here 1e-4); mu < mu* - 0.05 keeps clear of the divergence at mu* and of the branch mu > mu* where rho^U_0 is not the limit"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: rho_eps_eps23
    section: "4.3"
    labels: "eq:mitlimEps, eq:powerser"
    tex_line: 849
    phrase: 'and for sufficiently small values of'
    statement: "except at mu = mu* and for sufficiently small values of eps, the expression (eq:mitlimEps) shows again a nontrivial eps-dependence stating that rho^U_eps is a O(eps^(2/3))-perturbation of rho^U_0"
    measure: "rho_eps_eps23: log-log slope of |rho^U_eps - rho^U_0| (solved eq:defNewrhoml) over eps in {1e-7, 1e-6, 1e-5}, 8 mu in [0.05, mu* - 0.05]"
    evidence: [model, limits]
    criterion: "|slope - 2/3| <= 0.05 at every mu"
    band: "none: root tolerance 1e-12 against differences >= 1e-5"
    why: "as eps_23_exponent; 'sufficiently small' eps: three decades below 1e-4"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig8_eps23
    section: "4.3"
    labels: "eq:muoptEpsAs, eq:muopt0"
    tex_line: 856
    phrase: 'is a $O(\epsilon^{2/3})$-perturbation of $\mu^\text{opt}_0$'
    statement: "if eps is sufficiently small, mu^opt_eps is a O(eps^(2/3))-perturbation of mu^opt_0"
    measure: "fig8_eps23: log-log slope of mu^opt_eps - mu^opt_0 over the Fig. 8 eps <= 1e-3 (optimal-damping dataset), with its standard error"
    evidence: [optimal_damping]
    criterion: "|slope - 2/3| <= 0.1"
    band: "the fit's +-2 standard errors"
    why: "a fit over one decade of a maximiser located to 1e-9: looser than the two-decade jump fit"
    verdict_rule: *rule
    expected_verdict: reproduced

  # ---------------------------------------------------------------- Section 5: the wing
  - id: hopf_point
    section: "5.1"
    labels: "eq:airfoilpar, eq:airfiolnodim2a"
    tex_line: 962
    phrase: 'the aircraft wing model undergoes an Hopf bifurcation at'
    statement: "With the parameters (eq:airfoilpar), the aircraft wing model undergoes an Hopf bifurcation at Theta^wo_Hopf = 0.933"
    measure: "hopf_point: sigma_hopf of the model dataset (root of Re lambda_1, xtol 1e-13)"
    evidence: [model]
    criterion: "|Theta_Hopf - 0.933| < 5e-4"
    band: "none: root to 1e-13"
    why: "half a unit of the last printed digit"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: hopf_transversal
    section: "5.1"
    labels: "eq:airfiolnodim2a, eq:rhodef"
    tex_line: 962
    phrase: 'the real part of the first eigenvalue of'
    part_of: hopf_point
    statement: "[at Theta_Hopf] the real part of the first eigenvalue of (eq:airfiolnodim2a) vanishes, i.e. Re(lambda_1) = 0, and then becomes positive"
    measure: "hopf_transversal: lambda1_re of the model dataset at every grid Theta within 0.1 of Theta_Hopf"
    evidence: [model]
    criterion: "sign(Theta - Theta_Hopf) Re lambda_1 > 0 at every grid Theta"
    band: "none: eigenvalues to round-off"
    why: "the statement is a sign change"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig4_regimes
    section: "5.1"
    labels: "fig:pFlutterExSimu, eq:airfiolnodim"
    tex_line: 981
    phrase: 'corresponding respectively to complete suppression, mitigation through a periodic regime, mitigation through a SMR and finally no mitigation'
    statement: "Theta = 0.94, 0.945, 0.97 and 0.98 corresponding respectively to complete suppression, mitigation through a periodic regime, mitigation through a SMR and finally no mitigation"
    measure: "fig4_regimes: regime of each full-order run of the Fig. 4 dataset (nes_repro.simulate.regimes, criteria in docs/regimes.md)"
    evidence: [fig04]
    criterion: "detected regime = stated regime at each Theta"
    band: "categorical"
    why: "categorical claim; each Theta is a point"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig5_relaxation_oscillations
    section: "5.2"
    labels: "fig:pExAirfoil, eq:slowRealSlow2"
    tex_line: 991
    phrase: 'shows a relaxation oscillations scenario in'
    statement: "The numerical integration of the slow flow shows a relaxation oscillations scenario in (s, r)-plane"
    measure: "fig5_relaxation_oscillations: jumps of the Fig. 5 run (nes_repro.simulate.jumps.detect_jumps)"
    evidence: [fig05]
    criterion: "every detected jump is a fast left -> right jump, and there are >= 3 of them"
    band: "categorical"
    why: "relaxation oscillations = repeated jumps; three rule out a single transient jump"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig5_first_fast_part
    section: "5.2"
    labels: "fig:pExAirfoil, eq:slowRealSlow2"
    tex_line: 991
    phrase: 'the trajectory of undergoes a succession of almost horizontal fast parts'
    statement: "the trajectory of undergoes a succession of almost horizontal fast parts [...] The first horizontal fast part is from the initial condition (s(0) = 0.15, r(0) = 0.04) to the left attracting part of M_0 and the other are fast jumps between the left and right attracting parts"
    measure: "fig5_first_fast_part: every fast part of the Fig. 5 run: the first (initial condition to its first landing on the left branch, where s stops decreasing), each left -> right jump (r_jump to r_land of the dataset) and each right -> left jump after the first cycle (samples with ds/dtau < -5); the relative change of r across each, and where the first lands against s^LF"
    evidence: [fig05]
    criterion: "|r_end - r_start| / r_start < 0.1 for every fast part (horizontal), and the first lands at s < s^LF (on the left attracting part)"
    band: "none: 20000 output samples over tau = 6, the ends of a fast part are exact to one sample"
    why: "'almost horizontal' = r changes by less than a tenth while s moves by O(1) (0.15 to the branch)"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig5_airy_agreement
    section: "5.2"
    labels: "fig:pExAirfoil, eq:srAi1"
    tex_line: 993
    phrase: 'The figure reveals a good agreement between the numerical simulation of the slow flow and its analytical scaling law in the neighborhood of the left fold point'
    statement: "The figure reveals a good agreement between the numerical simulation of the slow flow and its analytical scaling law in the neighborhood of the left fold point"
    measure: "fig5_airy_agreement: on the first approach to the left fold, s of the trajectory interpolated at 30 r in [r^LF - 0.03, r^0] against s*(r) of the Fig. 5 scaling-law dataset"
    evidence: [fig05, law05]
    criterion: "|s_traj - s*| <= 0.05 s^LF at every r"
    band: "none: 20000 output samples, interpolation error << 1e-4 s^LF"
    why: "'good' = within 5 % of the fold abscissa, well below the O(eps^(1/3)) = 17 % departure of the trajectory from M_0 that the law is meant to capture"
    note: "Judged at each r since the pointwise judgement (before: the maximum over r against the same threshold); verdict unchanged."
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig5_rinf_better_than_rLF
    section: "5.2"
    labels: "fig:pExAirfoil, eq:rinfty"
    tex_line: 993
    phrase: 'as the ordinate of the point of intersection between the trajectory of the slow flow and the right attracting branch of'
    statement: "choosing r^inf as the ordinate of the point of intersection between the trajectory of the slow flow and the right attracting branch of M_0 is a more accurate approximation than choosing r^LF"
    measure: "fig5_rinf_better_than_rLF: landing r of each left -> right jump of the Fig. 5 run against r^inf and r^LF"
    evidence: [fig05, law05]
    criterion: "|r_land - r^inf| - |r_land - r^LF| < 0 at every jump"
    band: "none recorded (landing interpolated between output samples)"
    why: "the statement is a comparison; every jump of Fig. 5 is a point (before the pointwise judgement: the first only)"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig7_monotone
    section: "5.2"
    labels: "fig:prho, eq:rhodef"
    tex_line: 1003
    phrase: 'To relate these results to the physical bifurcation parameter $\Theta$'
    kind: extension
    statement: "[Fig. 7 relates the limits in rho to Theta: the map rho -> Theta is one to one over the plotted range]"
    measure: "fig7_monotone: smallest increment of Theta along each Fig. 7 curve (rho in [0, rho_max])"
    evidence: [theta_rho]
    criterion: "min d Theta > 0 at every eps"
    band: "none: roots to 1e-13"
    why: "a limit in rho maps to a single Theta only if Theta(rho) is monotone"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig6_zeroth_order_inaccurate
    section: "5.2"
    labels: "fig:MitigLim, eq:laidNES"
    tex_line: 1005
    phrase: 'one can see that the zeroth-order approximation gives an inaccurate prediction, even for the smallest value of'
    statement: "First, in Fig. 6, one can see that the zeroth-order approximation gives an inaccurate prediction, even for the smallest value of eps = 0.001"
    measure: "fig6_zeroth_order_inaccurate: rho^*_0 (eq:laidNES) at each simulated mu against the slow-flow and the full-order limit at eps = 0.001"
    evidence: [model, limits, sweeps]
    criterion: "relative error > 3 % at every (system, mu)"
    band: "each simulated limit lies in [rho_lo, rho_hi] of its sweep (search bracket widened to the non-monotone band); the relative error's band is its range over that interval; rho^*_0 is a closed form"
    why: "3 % is the accuracy called 'very good' in the next sentence (three times the 1e-3 search tolerance plus the slow-flow/full-order gap)"
    note: "Verdict changed by the pointwise criterion: the mean error over mu (7.2 % against the full order) passed; point by point the zeroth order is within 3 % where it switches to rho^S (mu > mu*: 0.50-0.58 on the slow flow, 0.54-0.58 on the full order) and at mu = 0.05 on the slow flow."
    verdict_rule: *rule
    expected_verdict: partly

  - id: fig6_solved_very_good_eps0001
    section: "5.2"
    labels: "fig:MitigLim, defNewrhoml"
    tex_line: 1005
    phrase: 'provides a very good prediction of the mitigation limits measured on numerical simulations'
    statement: "Moreover, one observes that, on the contrary, solving (eq:defNewrhoml) provides a very good prediction of the mitigation limits measured on numerical simulations [eps = 0.001]"
    measure: "fig6_solved_very_good_eps0001: rho^U_eps evaluated at each simulated mu against the slow-flow and the full-order limit at eps = 0.001"
    evidence: [model, limits, sweeps]
    criterion: "relative error < 3 % at every (system, mu)"
    band: "as fig6_zeroth_order_inaccurate; rho^U_eps to 1e-12"
    why: "'very good' = within the same 3 % used to call the zeroth order inaccurate"
    note: "The closest point is the full order at mu = 0.05 (2.57 %, margin 0.43 percentage points)."
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig6_closer_to_full_eps0005
    section: "5.2"
    labels: "fig:MitigLim, defNewrhoml, eq:airfiolnodim, eq:slowRealSlow2"
    tex_line: 1005
    phrase: 'these theoretical prediction is closer to the mitigation limits obtained from numerical simulations of the full order system'
    statement: "For the two following values of eps (0.005 and 0.02), these theoretical prediction is closer to the mitigation limits obtained from numerical simulations of the full order system than to those measured on numerical integrations of the approximated slow flow [eps = 0.005]"
    measure: "fig6_closer_to_full_eps0005: d_full - d_slow at each simulated mu, d = |rho^U_eps - rho_sim|, eps = 0.005"
    evidence: [model, limits, sweeps]
    criterion: "d_full - d_slow < 0 at every mu"
    band: "d over the limit's band: from the distance to the interval (0 inside it) to the distance to its far end; the difference's band combines both"
    why: "the statement is a comparison"
    note: "Replaces fig6_closer_to_full_mid_eps, which was decided on the mean distance over mu at both eps together (0.034 vs 0.065 at eps = 0.005: reproduced). Judged per eps and per mu the prediction is closer to the slow flow at the smallest mu (0.05-0.125): partly."
    verdict_rule: *rule
    expected_verdict: partly

  - id: fig6_closer_to_full_eps002
    section: "5.2"
    labels: "fig:MitigLim, defNewrhoml, eq:airfiolnodim, eq:slowRealSlow2"
    tex_line: 1005
    phrase: 'these theoretical prediction is closer to the mitigation limits obtained from numerical simulations of the full order system'
    part_of: fig6_closer_to_full_eps0005
    statement: "For the two following values of eps (0.005 and 0.02), these theoretical prediction is closer to the mitigation limits obtained from numerical simulations of the full order system than to those measured on numerical integrations of the approximated slow flow [eps = 0.02]"
    measure: "fig6_closer_to_full_eps002: as fig6_closer_to_full_eps0005 at eps = 0.02"
    evidence: [model, limits, sweeps]
    criterion: "d_full - d_slow < 0 at every mu"
    band: "as fig6_closer_to_full_eps0005"
    why: "the statement is a comparison"
    note: "Replaces fig6_closer_to_full_mid_eps (mean distance, reproduced). Per mu it fails at the smallest mu and next to 1/sqrt(3): partly."
    verdict_rule: *rule
    expected_verdict: partly
    expected_verdict_quick: reproduced

  - id: fig6_full_below_slow
    section: "5.2"
    labels: "fig:MitigLim, eq:airfiolnodim, eq:slowRealSlow2"
    tex_line: 1005
    phrase: 'in general, in these kind of unstable systems coupled to NES, the mitigation limits measured on the full order system are slightly smaller than those measured on the slow flow'
    statement: "in general, in these kind of unstable systems coupled to NES, the mitigation limits measured on the full order system are slightly smaller than those measured on the slow flow [smaller]"
    measure: "fig6_full_below_slow: full-order minus slow-flow limit at each simulated (eps, mu)"
    evidence: [sweeps]
    criterion: "full - slow < 0 at every (eps, mu)"
    band: "full in its band, slow in its band: [full_lo - slow_hi, full_hi - slow_lo]"
    why: "'smaller' is a comparison at each point; 'slightly' is the next claim"
    note: "Before the pointwise judgement one claim with 'full < slow at >= 70 % of the points and median gap in (0, 15 %]'; now the direction and the size are judged separately at every point. This half holds everywhere."
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig6_full_slightly_below_slow
    section: "5.2"
    labels: "fig:MitigLim, eq:airfiolnodim, eq:slowRealSlow2"
    tex_line: 1005
    phrase: 'in general, in these kind of unstable systems coupled to NES, the mitigation limits measured on the full order system are slightly smaller than those measured on the slow flow'
    part_of: fig6_full_below_slow
    statement: "in general, in these kind of unstable systems coupled to NES, the mitigation limits measured on the full order system are slightly smaller than those measured on the slow flow [slightly]"
    measure: "fig6_full_slightly_below_slow: (slow - full)/slow at each simulated (eps, mu)"
    evidence: [sweeps]
    criterion: "(slow - full)/slow < 0.15 at every (eps, mu)"
    band: "range of (s - f)/s over f and s in their bands"
    why: "'slightly' = a gap small against the limit itself (the registry's 15 % since before the pointwise judgement)"
    note: "Split from fig6_full_below_slow by the pointwise judgement (its median gap passed). Point by point the gap exceeds 15 % at every mu of eps = 0.1 (up to 43 %) and next to 1/sqrt(3) at eps = 0.02: partly."
    verdict_rule: *rule
    expected_verdict: partly

  - id: fig6_below_slow_as_eps_grows
    section: "5.2"
    labels: "fig:MitigLim, defNewrhoml, eq:slowRealSlow2"
    tex_line: 1005
    phrase: 'increases the prediction depreciates becoming smaller than mitigation limits obtained from numerical simulations of'
    part_of: fig6_depreciates_with_eps
    statement: "Here, when eps increases the prediction depreciates becoming smaller than mitigation limits obtained from numerical simulations of (eq:slowRealSlow2) [...]"
    measure: "fig6_below_slow_as_eps_grows: rho^U_eps minus the slow-flow limit at each simulated mu, eps = 0.005 and 0.02 (the eps after 0.001; eps = 0.1 is the next sentence)"
    evidence: [model, limits, sweeps]
    criterion: "pred - slow < 0 at every (eps, mu)"
    band: "[pred - slow_hi, pred - slow_lo]"
    why: "the statement is a comparison"
    note: "Added by the sentence-by-sentence pass. The prediction is above the slow-flow limit at eps = 0.005, mu = 0.05 only."
    verdict_rule: *rule
    expected_verdict: partly

  - id: fig6_depreciates_with_eps
    section: "5.2"
    labels: "fig:MitigLim, defNewrhoml, eq:slowRealSlow2"
    tex_line: 1005
    phrase: 'increases the prediction depreciates'
    statement: "Here, when eps increases the prediction depreciates [...]"
    measure: "fig6_depreciates_with_eps: growth of |rho^U_eps - sim|/sim from eps = 0.001 to 0.005 and from 0.005 to 0.02, at each simulated mu, against each simulated system (the sentence names no reference)"
    evidence: [model, limits, sweeps]
    criterion: "error(eps_2) - error(eps_1) > 0 at every (system, step, mu)"
    band: "both errors over their limits' bands"
    why: "'depreciates' = the prediction's error grows"
    note: "Judged against the slow flow only before (an interpretation the sentence does not make), which gave partly with the one exception mu = 0.088 from eps = 0.001 to 0.005. Against both systems: 50 of 57 decided points hold; the error to the slow flow shrinks at mu = 0.088 and the error to the full order shrinks from eps = 0.001 to 0.005 at mu = 0.20-0.35 and 0.58: partly, expectation unchanged."
    verdict_rule: *rule
    expected_verdict: partly

  - id: fig6_closer_to_full_as_eps_grows
    section: "5.2"
    labels: "fig:MitigLim, defNewrhoml, eq:airfiolnodim"
    tex_line: 1005
    phrase: 'getting closer to those measured on full order system'
    part_of: fig6_depreciates_with_eps
    statement: "Here, when eps increases the prediction [...] getting closer to those measured on full order system (eq:airfiolnodim)"
    measure: "fig6_closer_to_full_as_eps_grows: position t = (slow - pred)/(slow - full) of rho^U_eps between the two simulated limits (0 on the slow flow, 1 on the full order), its growth from eps = 0.001 to 0.005 and from 0.005 to 0.02, at each mu"
    evidence: [model, limits, sweeps]
    criterion: "t(eps_2) - t(eps_1) > 0 at every (step, mu)"
    band: "t over the corners of the slow and full bands"
    why: "'getting closer' = moving from the slow-flow limits toward the full-order ones"
    note: "Added by the sentence-by-sentence pass. From eps = 0.005 to 0.02 the position t of the prediction between the slow-flow (t = 0) and the full-order (t = 1) limit falls for mu >= 0.35 (0.73 -> 0.69 at mu = 0.35, 0.61 -> 0.46 at mu = 0.54)."
    verdict_rule: *rule
    expected_verdict: partly

  - id: fig6_closer_to_full_absolute
    section: "5.2"
    labels: "fig:MitigLim, defNewrhoml, eq:airfiolnodim"
    tex_line: 1005
    phrase: 'getting closer to those measured on full order system'
    part_of: fig6_depreciates_with_eps
    reading_of: fig6_closer_to_full_as_eps_grows
    statement: "Here, when eps increases the prediction [...] getting closer to those measured on full order system (eq:airfiolnodim) [in distance: |rho^U_eps - full| / full shrinks]"
    measure: "fig6_closer_to_full_absolute: change of |rho^U_eps - full|/full from eps = 0.001 to 0.005 and from 0.005 to 0.02, at each simulated mu"
    evidence: [model, limits, sweeps]
    criterion: "error(eps_2) - error(eps_1) < 0 at every (step, mu), the error to the full-order limit"
    band: "both errors over the full-order limits' bands"
    why: "'getting closer' read as a distance: the prediction's relative distance to the full-order limit shrinks as eps grows (the other reading, fig6_closer_to_full_as_eps_grows, is the position between the two simulated limits)"
    note: "Added with the criterion above fixed before measuring. First measurement: holds at 4 of 18 decided points. The distance shrinks from eps = 0.001 to 0.005 only at mu = 0.24-0.31 and 0.58, and grows from 0.005 to 0.02 at every decided mu (for mu >= 0.24 from 1.2-2.7 % to 2.2-10.3 %): in absolute terms the prediction moves away from the full-order limits, while its position between the two simulated limits moves toward them (the other reading, partly). The sentence's verdict depends on the reading."
    verdict_rule: *rule
    expected_verdict: not_reproduced

  - id: fig6_eps01_depreciates_again
    section: "5.2"
    labels: "fig:MitigLim, defNewrhoml"
    tex_line: 1005
    phrase: 'For the largest value'
    statement: "For the largest value eps = 0.1, the theoretical mitigation limit obtained solving (eq:defNewrhoml) (in green on the figure) depreciates again"
    measure: "fig6_eps01_depreciates_again: growth of |rho^U_eps - sim|/sim from eps = 0.02 to 0.1 at each (system, mu)"
    evidence: [model, limits, sweeps]
    criterion: "error(0.1) - error(0.02) > 0 at every (system, mu)"
    band: "both errors over their limits' bands (the eps = 0.1 limits carry wide non-monotone bands)"
    why: "as fig6_depreciates_with_eps, against both simulated systems of the figure"
    note: "Added by the sentence-by-sentence pass. Against the slow flow the error shrinks from eps = 0.02 to 0.1 at mu = 0.13, 0.16, 0.54 and 0.58 (to 0.4 % at mu = 0.58); against the full order it grows at every mu."
    verdict_rule: *rule
    expected_verdict: partly

  - id: fig6_eps01_qualitative
    section: "5.2"
    labels: "fig:MitigLim, defNewrhoml"
    tex_line: 1005
    phrase: 'depreciates again but it is still satisfactory in a qualitative point of view'
    part_of: fig6_eps01_depreciates_again
    statement: "[at eps = 0.1 the prediction] depreciates again but it is still satisfactory in a qualitative point of view"
    measure: "fig6_eps01_qualitative: between consecutive simulated mu, the sign of the slope of rho^U_eps against the change of the simulated limit, eps = 0.1, both systems"
    evidence: [model, limits, sweeps]
    criterion: "sign(d pred) x d sim > 0 on every mu interval (the prediction rises and falls with the simulations)"
    band: "d sim over the two limits' bands: [lo_2 - hi_1, hi_2 - lo_1]"
    why: "'qualitatively' = the same trend in mu, whatever the size of the error"
    note: "Added by the sentence-by-sentence pass. The prediction keeps rising with mu where both simulated limits fall (mu > 0.39 on the slow flow, mu > 0.31 on the full order): the trend holds at small mu only, where every limit at eps = 0.1 is an interleaving zone known only to about 10 % across machines: those points are undecided, the failures at large mu are certain, so the verdict is not_reproduced."
    verdict_rule: *rule
    expected_verdict: not_reproduced
    expected_verdict_quick: partly

  - id: fig6_no_interior_max_eps01
    section: "5.2"
    labels: "fig:MitigLim, defNewrhoml, eq:rocond"
    tex_line: 1005
    phrase: 'no longer has a local maximum and the optimal value of'
    statement: "Moreover one can see that the theoretical prediction (in green) no longer has a local maximum and the optimal value of mu is equal to 1/sqrt(3)"
    measure: "fig6_no_interior_max_eps01: increments of rho^U_eps along the analytic mu grid at eps = 0.1"
    evidence: [limits]
    criterion: "d rho^U_eps > 0 on every grid interval (increasing up to the last point, (1 - 1e-3)/sqrt 3)"
    band: "none: root tolerance 1e-12 against increments >= 1e-3"
    why: "no local maximum and argmax at the end <=> increasing on the whole grid; the grid stops 1e-3 short of 1/sqrt(3), where the folds merge"
    note: "Judged on every grid interval since the pointwise judgement (before: the last 10 % and the argmax); verdict unchanged."
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig6_interior_max_smaller_eps
    section: "5.2"
    labels: "fig:MitigLim, defNewrhoml"
    tex_line: 1005
    phrase: 'no longer has a local maximum'
    part_of: fig6_no_interior_max_eps01
    statement: "[eps = 0.1:] the theoretical prediction (in green) no longer has a local maximum [i.e. at the smaller eps of Fig. 6 it has one]"
    measure: "fig6_interior_max_smaller_eps: maximum of rho^U_eps over the analytic grid minus the larger of its end values, eps = 0.001, 0.005, 0.02"
    evidence: [limits]
    criterion: "> 0 at every eps (an interior maximum)"
    band: "none: root tolerance 1e-12"
    why: "'no longer' says the curves at smaller eps have a local maximum"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig6_asymptotic_deteriorates
    section: "5.2"
    labels: "fig:MitigLim, eq:mitlimEps, eq:powerser"
    tex_line: 1007
    phrase: 'deteriorates enormously for large values of'
    statement: "Finally, the prediction provided by (eq:mitlimEps) deteriorates enormously for large values of eps"
    measure: "fig6_asymptotic_deteriorates: |eq:mitlimEps - solved eq:defNewrhoml| / solved at each analytic grid mu <= 0.45, eps = 0.001 (reference) and 0.1"
    evidence: [limits]
    criterion: "< 3 % at every mu for eps = 0.001 and > 50 % at every mu for eps = 0.1"
    band: "none: both analytic (root tolerance 1e-12, centred difference 1e-6)"
    why: "'enormously' = an error an order of magnitude beyond the 3 % accuracy scale. The expansion has two singular points: mu* (series divergent, Section 4.3) and mu -> 1/sqrt(3), where K^inf ~ (a1 a2)^(-1/3) diverges as the folds merge (docs/errata.md E13); the comparison is made on mu <= 0.45, clear of both."
    note: "Verdict changed by the pointwise criterion: the maximum over mu passed (>= 50 % somewhere); at eps = 0.1 the deviation is below 50 % for mu < 0.1 (11 % at mu = 0.05): partly."
    verdict_rule: *rule
    expected_verdict: partly

  - id: fig8_asymptotic_qualitative
    section: "5.2"
    labels: "fig:pmuOpt, eq:muoptEpsAs, eq:drho1"
    tex_line: 1023
    phrase: 'We can also see that the asymptotic expression is here able to describe qualitatively the evolution of'
    errata: "E10"
    statement: "We can also see that the asymptotic expression is here able to describe qualitatively the evolution of mu^opt with respect to the perturbation parameter eps for eps <~ 0.04"
    measure: "fig8_asymptotic_qualitative: mu_eps_opt and mu_eps_opt_asym of the optimal-damping dataset at every eps <= 0.04: their distance, and the growth of each between consecutive eps"
    evidence: [optimal_damping]
    criterion: "|asym - numeric| < 0.05 at every eps, and both increase between consecutive eps"
    band: "none: maximiser to 1e-9, asymptotic formula by differences of step 1e-4 (error ~1e-8)"
    why: "'qualitatively' = same trend, within 13 % of mu^opt_0 ~ 0.38"
    note: "Judged at every eps since the pointwise judgement (before: the maximum and the end values); verdict unchanged."
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig8_numeric_to_bound
    section: "5.2"
    labels: "fig:pmuOpt, eq:drho1, defNewrhomlc, eq:muoptEpsAs"
    tex_line: 1023
    phrase: 'continues to grow'
    errata: "E10"
    statement: "For eps >~ 0.04, the prediction obtained from (eq:drho1, defNewrhomlc) tends to 1/sqrt(3) whereas the prediction given by (eq:muoptEpsAs) continues to grow"
    measure: "fig8_numeric_to_bound: the same dataset at every eps >= 0.06"
    evidence: [optimal_damping]
    criterion: "numeric mu^opt_eps within 2e-3 of 1/sqrt(3) at every eps >= 0.06; the asymptotic one increasing between consecutive eps and beyond 1/sqrt(3) at eps = 0.1"
    band: "none: maximiser to 1e-9"
    why: "2e-3 = the grid margin (1e-3 of 1/sqrt 3) plus the optimiser's tolerance; 0.06 leaves room for the '~' in 0.04"
    verdict_rule: *rule
    expected_verdict: reproduced

  # ---------------------------------------------------------------- the paper's algebra, checked on its own formulas
  - id: averaged_ab_demodulated
    section: "3.1"
    labels: "eq:slowcomplex2, eq:slowcomplex, eq:SlowFastPart"
    tex_line: 377
    phrase: 'ignoring the terms of the order of magnitude of'
    errata: "E3, E4"
    statement: "ignoring the terms of the order of magnitude of eps in (eq:slowcomplexb), (eq:slowcomplex) reduces to (eq:slowcomplex2) with the complex coefficients a and b [the averaged slow flow describes the envelope of the full-order motion]"
    measure: "averaged_ab_demodulated: the wing with the NES of Fig. 5 (eps = 0.005, zeta_h = 0.25) at rho = 0.5, full order eq:airfiolnodim2a demodulated into (phi1, phi2) (FullOrderSystem.slow_flow_phases) against eq:slowcomplex2 with the model's a, b from the same initial phases, 60 slow-time units; mean r and s over the last third (claims_data.paired, results/claims/paired_runs.nc)"
    evidence: [paired_runs]
    criterion: "|full / slow - 1| < 0.03 for the mean r and the mean s"
    band: "none recorded: a steady periodic envelope sampled once per period 2 pi eps (its ripple < 1 %)"
    why: "the dropped terms are O(eps) = 0.5 % and the averaging error O(eps); 3 % leaves room for both while a wrong a or b (an O(1) change of the coefficients) moves the envelope by tens of percent"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: polar_form_f_g
    section: "3.1"
    labels: "eq:slowReal, eq:slowcomplex2"
    tex_line: 393
    phrase: 'new equations of motion for the real amplitudes $r$ and $s$'
    statement: "substituting phi1 and phi2 by their polar coordinates [...] new equations of motion for r, s and Delta can be obtained as (eq:slowReal) with f, g~1 and g~2 [as printed]"
    measure: "polar_form_f_g: at 200 random states (r, s in [0.05, 0.6], phases, mu in [0.05, 0.55], rho in [-1, 3], seeded), eq:slowcomplex2 (eps = 0.01) converted to r', s', Delta' against the printed f, g~1, g~2 of tex lines 396-400, the O(eps) bracket of g~2 separately"
    evidence: [model, limits]
    criterion: "max relative deviation <= 1e-9 for each of f, g~1, the eps = 0 part of g~2 and the O(eps) bracket of g~2"
    band: "none: round-off (1e-14)"
    why: "an exact change of variables"
    note: "Judged as written, two of the four terms fail. The eps = 0 part of g~2: the conversion of the printed eq:slowcomplex2b gives -3 alpha s^2/8 where g~2 has +3 alpha s^2/8 (the printed cubic sign, docs/errata.md E4; eq:slowReal is right with the corrected sign). The O(eps) bracket of g~2: printed b_I cos(Delta)/r + b_R sin(Delta)/r, the conversion gives (b_I cos Delta + b_R sin Delta) s/r (E5). f and g~1 hold to 1e-14."
    verdict_rule: *rule
    expected_verdict: not_reproduced

  - id: critical_manifold_eq_RealCM
    section: "3.2"
    labels: "eq:RealCM, eq:RealCMa, eq:slowsubsys"
    tex_line: 470
    phrase: 'leads to the following modulus and argument equations'
    statement: "Combining (eq:slowsubsysa, eq:slowsubsysb) leads to the following modulus and argument equations r = s sqrt(mu^2 + (1 - 3 alpha s^2/4)^2) = H(s), tan Delta = (3 alpha s^2 - 4)/(4 mu)"
    measure: "critical_manifold_eq_RealCM: at 60 s in (0, 2/sqrt alpha] for 5 mu, the printed g~1, g~2 (eps = 0) evaluated at r = H(s) and at the Delta of the printed tan Delta (of its two branches, the better)"
    evidence: [model, limits]
    criterion: "max(|g~1|, |g~2|)/r <= 1e-12 at every mu"
    band: "none: round-off"
    why: "an exact elimination"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: smr_is_relaxation
    section: "3.4"
    labels: "sec:respregimes, eq:fastsubsys, eq:slowsubsys"
    tex_line: 553
    phrase: 'one recalls here briefly what relaxation oscillations of the slow flow are'
    statement: "we are particularly interested in the transition from SMR to no mitigation [...] one recalls here briefly what relaxation oscillations of the slow flow are [the SMR of the full system is a relaxation oscillation of its slow flow]"
    measure: "smr_is_relaxation: the paired runs at rho = 1.845 (Fig. 5's Theta = 0.95, eps = 0.005): jumps of the demodulated full order and of the slow flow (detect_jumps), their number, mean period and mean jump and landing ordinates after the first"
    evidence: [paired_runs]
    criterion: "the full order jumps at least 3 times, and |full / slow - 1| < 0.07 for the period, r_jump and r_land"
    band: "none recorded: means over about 50 jumps"
    why: "relaxation oscillations are repeated jumps; 7 % allows the O(eps^(1/3)) = 17 % fold-passage differences to average out while rejecting a different cycle"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fold_jacobian_entries
    section: "4.1"
    labels: "eq:Jacf, eq:slowRealSlow2"
    tex_line: 624
    phrase: 'evaluated at the fold point $(r^\text{LF},s^\text{LF},\Delta^\text{LF})$ is computed as'
    statement: "the Jacobian matrix J_g of (eq:slowRealSlow2a, eq:slowRealSlow2b) evaluated at the fold point is computed as (eq:Jacf) [the printed entries]"
    measure: "fold_jacobian_entries: the printed entries of eq:Jacf (nes_repro.theory.centre_manifold.fold_jacobian_printed) against centred differences (h = 1e-6) of the printed g~1, g~2 at the left fold, 5 mu"
    evidence: [model, limits]
    criterion: "max |printed - numeric| / max |J| <= 1e-7 at every mu"
    band: "the centred difference's error, h^2 |g'''| ~ 1e-11, plus round-off 1e-16/h = 1e-10"
    why: "a formula error is O(1) in an entry"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: normal_form_rescaling
    section: "4.1"
    labels: "eq:slowRealSlow3, eq:vepsh"
    tex_line: 712
    phrase: 'the following time switching $\tau \rightarrow \frac{a_2 f^\text{LF}}{a_1} \tau$'
    statement: "v = (a_2/a_1) u, eps_hat = eps f^LF a_2/a_1^2 and the time switching tau -> (a_2 f^LF/a_1) tau [turn eps q_a' = a_1 q_a^2 + a_2 u, u' = f^LF into the normal form eq:slowRealSlow3]"
    measure: "normal_form_rescaling: eps q_a' = a_1 q_a^2 + a_2 u, u' = f^LF integrated in the original variables (LSODA, rtol 1e-10) from the attracting branch; the first zero of q_a, mapped by v = (a_2/a_1) u, against the normal form's 1.01879 eps_hat^(2/3) with the printed eps_hat; a_1, a_2, f^LF of the wing at rho = 1.8, 4 mu x 3 eps"
    evidence: [model, limits]
    criterion: "|(a_2/a_1) u_zero / (1.01879 eps_hat^(2/3)) - 1| <= 1e-3 at every point"
    band: "none: integration error ~1e-9; the printed 1.01879 truncates 1.0187930 (3e-6)"
    why: "a wrong power of a_1 or a_2 in eps_hat or v changes the zero by a factor a_1^(2/3) or so (a_1 = 2 to 5 here)"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: normal_form_branches
    section: "4.1"
    labels: "eq:slowRealSlow3"
    tex_line: 716
    phrase: 'consists of an attracting branch'
    statement: "The critical manifold M_0 of (eq:slowRealSlow3) consists of an attracting branch M_0,a = {x = -sqrt(-y), x < 0, y < 0} and a repelling branch M_0,r = {x = sqrt(-y), x > 0, y < 0}"
    measure: "normal_form_branches: points of the wing's M_0 next to the left fold (s = s^LF -+ 1e-3, r = H(s)), mapped to the normal form's (x, y) = ((s - s^LF)/r_a1, (a_2/a_1)(r - r^LF)) (tangent space, eq:binormtrans2); the attracting side (left branch, d_sH > 0) and the repelling side, 5 mu"
    evidence: [model, limits]
    criterion: "the attracting side maps to x < 0, y < 0 and the repelling side to x > 0, y < 0"
    band: "categorical"
    why: "h = q^2 + v attracts where dh/dq = 2q < 0 by construction; what can fail is that its attracting branch is the image of M_0's (the signs of r_a1 and a_2/a_1)"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: normal_form_parabola
    section: "4.1"
    labels: "eq:slowRealSlow3, eq:RealCMa, eq:aa"
    tex_line: 716
    phrase: 'it may be noted that the center manifold reduction amounts to stating that locally the critical manifold is approximated by a parabolic function'
    part_of: normal_form_branches
    statement: "it may be noted that the center manifold reduction amounts to stating that locally the critical manifold is approximated by a parabolic function"
    measure: "normal_form_parabola: the curvature (H(s) - r^LF)/(s - s^LF)^2 of the wing's M_0 at the left fold (symmetric in ds = +-5e-4) against the normal form's parabola u = -(a_1/a_2) q_a^2, i.e. -a_1/(a_2 r_a1^2), 5 mu"
    evidence: [model, limits]
    criterion: "|curvature / (-a_1/(a_2 r_a1^2)) - 1| <= 1e-4 at every mu"
    band: "the O(ds^2) = 1e-7 truncation of the symmetric quotient"
    why: "the parabola must be the osculating one: a_1, a_2 or r_a1 off by any O(1) factor fails"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: K0_relation
    section: "4.2"
    labels: "eq:srAi1, eq:0Aip"
    tex_line: 775
    phrase: 'where $K^0=1.01879 \times \frac{a_1}{a_2}'
    statement: "r^0 = r^LF + K^0 eps^(2/3) where K^0 = 1.01879 x (a_1/a_2)(f^LF a_2/a_1^2)^(2/3)"
    measure: "K0_relation: the zero of Ai' at the argument of eq:srAi1, located in r by Brent (xtol 1e-15 of its scale), against the printed K^0, 3 mu x 3 eps at rho = 1.8"
    evidence: [model, limits]
    criterion: "|K^0 from eq:srAi1 / printed K^0 - 1| <= 1e-5 at every point"
    band: "none; the printed 1.01879 truncates the zero 1.0187930 (3e-6)"
    why: "one unit of the last printed digit"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: Kinf_relation
    section: "4.2"
    labels: "eq:rinfty, eq:0Ai, eq:srAi1"
    tex_line: 781
    phrase: 'where $K^\infty=2.33810 \times \frac{a_1}{a_2}'
    statement: "r^inf = r^LF + K^inf eps^(2/3) where K^inf = 2.33810 x (a_1/a_2)(f^LF a_2/a_1^2)^(2/3)"
    measure: "Kinf_relation: the zero of Ai (the pole of s*) at the argument of eq:srAi1, by Brent, against the printed K^inf, 3 mu x 3 eps at rho = 1.8"
    evidence: [model, limits]
    criterion: "|K^inf from eq:srAi1 / printed K^inf - 1| <= 1e-5 at every point"
    band: "none; the printed 2.33810 truncates 2.3381074 (3e-6)"
    why: "one unit of the last printed digit"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: drho1_printed
    section: "4.3"
    labels: "eq:drho1, defNewrhoml"
    tex_line: 809
    phrase: 'denoting $H\left(s^e_2(\rho)\right)=f_1(\rho,\mu)$'
    statement: "denoting H(s^e_2(rho)) = f_1(rho, mu), H(s^LF) = f_2(mu) and K^inf(rho) eps^(2/3) = f_3(rho, mu) one has d rho_mu = (d_mu f_2 + d_mu f_3 - d_mu f_1)/(d_mu f_1 - d_mu f_3)"
    measure: "drho1_printed: eq:drho1 as printed (partial derivatives by centred differences, h = 1e-6, at the solved rho^U_eps) against a centred difference (h = 1e-5) of the solved rho^U_eps(mu), 3 eps x 3 mu"
    evidence: [model, limits]
    criterion: "relative deviation < 1e-3 at every point"
    band: "none: differences accurate to ~1e-6 relative"
    why: "the slope of a function is exact; 1e-3 is far above the differencing error"
    note: "Fails at every point: the printed denominator has d_mu where implicit differentiation gives d_rho (docs/errata.md E9; the printed value even has the wrong sign). Its numerator is right, so its zero is the optimum: drho1_zero_gives_optimum."
    verdict_rule: *rule
    expected_verdict: not_reproduced

  - id: drho1_zero_gives_optimum
    section: "4.3"
    labels: "eq:drho1, defNewrhomlc"
    tex_line: 815
    phrase: 'optimal value of the NES damping coefficient'
    statement: "Therefore solving d_mu rho = 0 together with (defNewrhomlc) gives the coordinates of the maxima of rho^U_eps(mu) and then the optimal value of the NES damping coefficient mu^opt_eps"
    measure: "drho1_zero_gives_optimum: the zero of eq:drho1's numerator in mu (scan of 36 mu in [0.2, 0.55], Brent to 1e-9) against the maximiser of the solved rho^U_eps (bounded Brent, xatol 1e-8), eps = 0.001, 0.005, 0.02"
    evidence: [model, limits]
    criterion: "|zero - argmax| < 1e-4 at every eps"
    band: "none: both located to 1e-8"
    why: "the optimum is a point: 1e-4 is far above both tolerances and far below the grid spacing of Fig. 8"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: se2_infinite_derivative
    section: "4.3"
    labels: "eqPFSFb, eq:exPF, eq:powerser"
    tex_line: 849
    phrase: 'has an infinite derivative at'
    statement: "Unfortunately s_2^e(rho) has an infinite derivative at rho = rho^S (see eq:exPF)"
    measure: "se2_infinite_derivative: d s^e_2 / d rho by centred differences (step a tenth of the offset) at rho^S - delta, delta = 1e-2 ... 1e-6 of |rho^S|, and the log-log slope of |d s^e_2/d rho| against delta, 5 mu"
    evidence: [model, limits]
    criterion: "|slope + 1/2| < 0.05 at every mu (a square-root branch point: the derivative diverges as delta^(-1/2))"
    band: "none: closed-form s^e_2"
    why: "an infinite derivative at the end of the existence interval of a root pair is the square-root singularity; a finite derivative would give slope 0"
    verdict_rule: *rule
    expected_verdict: reproduced

  # ---------------------------------------------------------------- the scaling law measured on the runs
  - id: eps13_exponent
    section: "4"
    labels: "sec:scallaw, eq:srAi1"
    tex_line: 604
    phrase: 'the trajectory still passes through the region near these fold points but with a nontrivial scaling behavior involving the fractional exponents'
    part_of: eps23_exponent
    statement: "the trajectory still passes through the region near these fold points but with a nontrivial scaling behavior involving the fractional exponents 1/3 and 2/3 [1/3: the distance in s from the fold]"
    measure: "eps13_exponent: s^LF - s where the slow-flow trajectory first crosses r = r^LF (results/claims/fold_passage.nc: claims_data.fold_passage, 7 eps in [1e-4, 1e-2], rho = 1.8), log-log fit against eps with its 95 % Student-t interval and log residuals"
    evidence: [fold_passage]
    criterion: "|exponent - 1/3| <= 0.05, the whole 95 % interval inside"
    band: "the fit's 95 % interval"
    why: "eq:srAi1 at r = r^LF gives s - s^LF = r_a1 eps_hat^(1/3) Ai'(0)/Ai(0); 0.05 separates 1/3 from 1/2 and from 0"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: K0_measured
    section: "4.2"
    labels: "eq:srAi1, eq:0Aip"
    tex_line: 773
    phrase: 'r=r^0=r^\text{LF}+K^0\epsilon^{2/3}'
    part_of: r0_crossing
    statement: "s*(r) = s^LF for r = r^0 = r^LF + K^0 eps^(2/3) [K^0 measured]"
    measure: "K0_measured: (r_cross - r^LF)/eps^(2/3) over the 7 jump-scaling runs (r_cross: s crosses s^LF), its mean and 95 % Student-t interval, against K^0 of eq:rinfty at the runs' rho, mu, alpha"
    evidence: [model, jump_scaling]
    criterion: "|K^0 measured / K^0 - 1| < 0.05, the whole interval inside"
    band: "the 95 % interval of the mean over eps"
    why: "as r0_crossing: 5 % of the offset is a sharp test of the constant"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: landing_exponent
    section: "4.3"
    labels: "defNewrhoml, eq:rinfty"
    tex_line: 797
    phrase: 'one can assume that when the trajectory reaches the right attracting par'
    kind: extension
    statement: "[the paper assumes (l. 797) that the trajectory lands on the right attracting part of M_0 at r^inf = r^LF + K^inf eps^(2/3); the project asks whether the landing offset r_land - r^LF scales as eps^(2/3) at all]"
    measure: "landing_exponent: log-log fit of r_land - r^LF against eps over the jump-scaling runs (7 eps, 2 decades, at least 6 eps over 1.5 decades required), 95 % Student-t interval of the exponent, log residuals"
    evidence: [jump_scaling]
    criterion: "|exponent - 2/3| <= 0.05, the whole 95 % interval inside"
    band: "the fit's 95 % interval"
    why: "as eps23_exponent; the assumption makes the landing offset r^inf - r^LF = K^inf eps^(2/3)"
    note: "First measurement: exponent 0.602 (95 % interval 0.597-0.607, log residuals within 0.01): the landing offset grows more slowly than eps^(2/3), which is why landing_after_rinf finds r_land below r^inf by more at larger eps. The law is a clean power law, but not the assumed one."
    verdict_rule: *rule
    expected_verdict: not_reproduced

  # ---------------------------------------------------------------- Fig. 4 from the theory, and at eq:NESpar's xi_h
  - id: fig4_sequence_predicted
    section: "5.1"
    labels: "fig:pFlutterExSimu, sec:respregimes, eq:exPF, defNewrhoml"
    tex_line: 981
    phrase: 'corresponding respectively to complete suppression, mitigation through a periodic regime, mitigation through a SMR and finally no mitigation'
    kind: extension
    statement: "The several response regimes described in (sec:respregimes) are illustrated [...] Theta = 0.94, 0.945, 0.97 and 0.98 corresponding respectively to complete suppression, mitigation through a periodic regime, mitigation through a SMR and finally no mitigation [as the theory of sec:respregimes predicts them]"
    measure: "fig4_sequence_predicted: at Fig. 4's parameters (eps = 0.01, zeta_h = 0.3, xi_h = 4), rho of each Theta (eq:rhodef) against the thresholds of section 3: rho_T (the trivial solution of eq:slowcomplex2 loses stability), rho_P (the stable fixed point s^e_1 reaches s^LF: the end of the periodic range), rho_U = rho^U_eps (defNewrhoml); results/claims/fig04_theory.nc"
    evidence: [fig04_theory]
    criterion: "rho_T < rho_P < rho_U, and the regime predicted at each Theta (below rho_T suppression, then periodic, SMR, no mitigation) is the stated one"
    band: "categorical; thresholds to 1e-10 (bisection) and 1e-12 (Brent)"
    why: "the section's account of the regimes is a prediction that can be made at each Theta"
    note: "The margin at Theta = 0.97 is small: rho = 2.061 against rho^U_eps = 2.118."
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig4_sequence_nespar
    section: "5.1"
    labels: "fig:pFlutterExSimu, eq:NESpar"
    tex_line: 977
    phrase: '$\xi_h=4$'
    kind: extension
    statement: "[Fig. 4 caption] with, in addition to (eq:airfoilpar) and (eq:NESpar), eps = 0.01, zeta_h = 0.3, xi_h = 4 [...] [eq:NESpar sets xi_h = 5: the sequence of regimes with xi_h = 5]"
    measure: "fig4_sequence_nespar: the four full-order runs of Fig. 4 repeated with eq:NESpar's xi_h = 5 (results/claims/fig04_nespar.nc, regimes by nes_repro.simulate.regimes) and the theory's prediction at xi_h = 5 (as fig4_sequence_predicted)"
    evidence: [fig04_nespar, fig04_theory]
    criterion: "simulated and predicted regime = the stated one at each Theta, thresholds ordered"
    band: "categorical"
    why: "the caption's xi_h = 4 contradicts eq:NESpar; if the sequence holds at both, the figure does not depend on which was meant"
    note: "The theory's thresholds do not depend on xi_h (rho^U_eps, rho_T and rho_P are alpha-independent at this order); the full-order runs at xi_h = 5 give the same four regimes."
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig4_no_nes_lco
    section: "5.1"
    labels: "fig:pFlutterExSimu, eq:airfiolnodim"
    tex_line: 977
    phrase: 'no mitigation of the harmful limit cycle oscillations of the primary structure. For comparison purposes, for each situation, a direct numerical integration of the wing system without NES is also shown'
    statement: "[Fig. 4 caption] no mitigation of the harmful limit cycle oscillations of the primary structure. For comparison purposes, for each situation, a direct numerical integration of the wing system without NES is also shown [the wing without NES is on a limit cycle at the four Theta]"
    measure: "fig4_no_nes_lco: the no-NES runs of the Fig. 4 dataset (x_bare): peak |x| over the third and the fourth quarter of the run, and against the initial heave x0 = 0.01"
    evidence: [fig04]
    criterion: "|A_4/A_3 - 1| < 0.02 (steady) and A_4/x0 > 10 (grown from the perturbation) at every Theta"
    band: "none: 6000 samples over t = 12000, the peak is sampled within a period's 1/40"
    why: "an LCO is a steady oscillation of finite amplitude; Theta > Theta_Hopf = 0.933 at all four"
    verdict_rule: *rule
    expected_verdict: reproduced

  # ---------------------------------------------------------------- Section 5.2 and the conclusion
  - id: smr_limit_value
    section: "5.2"
    labels: "eq:rocond, fig:MitigLim"
    tex_line: 1005
    phrase: 'its limit value for the existence of the SMR regimes'
    statement: "the optimal value of mu is equal to 1/sqrt(3), its limit value for the existence of the SMR regimes (see eq:rocond)"
    measure: "smr_limit_value: slow flow eq:slowRealSlow2 (eps = 0.01, 30 slow-time units) over 6 mu around 1/sqrt(3) x 15 rho in [0.5, 4]; a run relaxes when it stays bounded, its mean r is steady (third against fourth quarter, within 20 %) and r varies by more than 20 % of its mean in each (results/claims/smr_bound.nc)"
    evidence: [smr_bound]
    criterion: "for mu > 1/sqrt(3): no rho relaxes; for mu < 1/sqrt(3): some rho relaxes (the detector sees SMR where the folds exist)"
    band: "categorical"
    why: "relaxation oscillations need the two folds of H, which exist for mu < 1/sqrt(3) only (no_extrema_beyond_bound)"
    note: "First measurement: no relaxation for mu = 0.6, 0.65, 0.7; relaxation at mu = 0.45 and 0.5; none at mu = 0.55 on this rho grid (nor on a 0.1-step grid at eps = 0.01): at finite eps the SMR window closes before the zeroth-order bound. partly."
    verdict_rule: *rule
    expected_verdict: partly

  - id: series_next_term
    section: "5.2"
    labels: "eq:powerser, eq:mitlimEps, fig:MitigLim"
    tex_line: 1007
    phrase: 'This may be due to the non-convergent nature of the series'
    statement: "This may be due to the non-convergent nature of the series (eq:powerser), as already mentioned above"
    measure: "series_next_term: rho_2 of eq:powerser from the solved eq:defNewrhoml at eps = 1e-5, (rho^U_eps - rho^U_0 - nu rho_1)/nu^2 (its value at 1e-4 gives the band), rho_1 from eq:mitlimEps; at eps = 0.1 the ratio |nu rho_2| / |rho_1| of the second term to the first, at the analytic mu <= 0.45 where eq:mitlimEps misses by more than 50 %"
    evidence: [model, limits]
    criterion: "|nu rho_2| / |rho_1| > 0.5 at every such mu (the next term is not small: the truncated series is outside its range)"
    band: "rho_2 at eps = 1e-5 and 1e-4"
    why: "a series that converges usefully at nu = 0.1^(2/3) = 0.22 has terms decreasing well before the second; a second term above half the first cannot be neglected"
    note: "The deterioration sits at the mu where the first-order correction is large (mu >= 0.15), not only near mu*; there the second term exceeds the first (ratio 1.8 and more)."
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fig8_premise_optimum
    section: "5.2"
    labels: "fig:pmuOpt, fig:MitigLim, defNewrhoml"
    tex_line: 1023
    phrase: 'Assuming a good agreement between the theoretical prediction of the mitigation limit obtained solving'
    statement: "Assuming a good agreement between the theoretical prediction of the mitigation limit obtained solving (defNewrhoml) and the actual value (as shown by Fig. 6), only theoretical values are presented in Fig. 8 [the theoretical optimum mu^opt_eps is the simulated one]"
    measure: "fig8_premise_optimum: at each eps of Fig. 6 the argmax over the simulated mu of the full-order limit against mu^opt_eps (maximiser of the solved eq:defNewrhoml, nes_repro.theory.scaling_law.mu_eps_opt)"
    evidence: [model, limits, sweeps]
    criterion: "|mu^opt_eps - argmax| < 0.05 at every eps"
    band: "the argmax is known to the grid: every simulated mu whose band reaches the top limit's band, widened by half a grid step"
    why: "0.05 as fig8_asymptotic_qualitative (13 % of mu^opt_0)"
    note: "Needs the full grid (15 mu, step 0.038): the quick profile's 4 mu (step 0.18) cannot place an argmax within 0.05 at eps = 0.001-0.02 (undecided there) and decides only eps = 0.1, which fails: not_reproduced in the quick profile. Full: holds at eps = 0.001 and 0.005, undecided at 0.02, fails at 0.1 (mu^opt_eps = 1/sqrt(3), the simulated limits peak at mu = 0.39): partly."
    verdict_rule: *rule
    expected_verdict: partly
    expected_verdict_quick: not_reproduced

  - id: ccl_zeroth_limit_depreciates
    section: "6"
    labels: "sec:ccl, eq:laidNES"
    tex_line: 1040
    phrase: 'depreciate for the largest values of the perturbation parameter'
    statement: "The results obtained within the zeroth-order approximation (both phase trajectory and mitigation limit) depreciate for the largest values of the perturbation parameter [mitigation limit]"
    measure: "ccl_zeroth_limit_depreciates: relative error of rho*_0 (eq:laidNES) against the full-order limit, its growth from each eps of Fig. 6 to the next, at each simulated mu"
    evidence: [model, limits, sweeps]
    criterion: "error(eps_2) - error(eps_1) > 0 at every (step, mu)"
    band: "both errors over their limits' bands"
    why: "'depreciate' = the error grows with eps"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: ccl_zeroth_trajectory_depreciates
    section: "6"
    labels: "sec:ccl, eq:rinfty"
    tex_line: 1040
    phrase: 'depreciate for the largest values of the perturbation parameter'
    part_of: ccl_zeroth_limit_depreciates
    statement: "The results obtained within the zeroth-order approximation (both phase trajectory and mitigation limit) depreciate for the largest values of the perturbation parameter [phase trajectory]"
    measure: "ccl_zeroth_trajectory_depreciates: the zeroth-order trajectory jumps and lands at r^LF; the measured jump and landing ordinates' offset (r - r^LF)/r^LF, its growth from each jump-scaling eps to the next"
    evidence: [jump_scaling]
    criterion: "offset(eps_2) - offset(eps_1) > 0 at every step, for the jump and the landing"
    band: "none recorded (crossings interpolated between output samples of a smooth trajectory)"
    why: "as the previous claim, for the trajectory"
    verdict_rule: *rule
    expected_verdict: reproduced

  # ---------------- statements first listed as not checkable
  - id: eps_terms_same_regime
    section: "3.1"
    labels: "eq:slowcomplexb, eq:slowcomplex2"
    tex_line: 377
    phrase: "These terms do not affect qualitatively the dynamic behavior of the slow flow"
    statement: "[footnote] These terms [O(eps) in eq:slowcomplexb] do not affect qualitatively the dynamic behavior of the slow flow"
    measure: "eps_terms_same_regime: the slow flow eq:slowcomplex keeping the O(eps) terms of eq:slowcomplexb (derived in nes_repro.theory.first_order_terms, integrated as eq:slowcomplex2 with the equivalent coefficients) against eq:slowcomplex2 (complex form, errata E4), both from the limit search's initial state, horizon, step and amplitude bound, regime by nes_repro.simulate.regimes; at eps = 0.005 (Fig. 5) and 0.02 (Fig. 6c), the simulated mu of the slow-flow sweep nearest to 0.15, 0.3, 0.45, and rho = 0.85 x the lower and 1.15 x the upper end of that sweep's limit band (results/claims/eps_terms.nc)"
    evidence: [eps_terms]
    criterion: "the same regime label (complete_suppression, periodic, smr, no_mitigation) for both flows at every (eps, mu, rho)"
    band: "categorical; both flows are run again at half the step: a point whose label changes with the step is undecided"
    why: "'qualitatively' = the regime of section 3.4, the dynamic behaviour the paper studies (harmless or not, and which attractor); the O(eps) terms change the coefficients by eps |kappa_e/kappa| ~ 2.5 eps and mu by ~5.4 eps (11 % at eps = 0.02), so they may move the limit by that much: 15 % away from the band the regime is decided by their qualitative effect, not by that shift"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: fixed_points_near_M0
    section: "3.3"
    labels: "eq:slowReal, eq:slowsubsys, eqPFSF"
    tex_line: 515
    phrase: "can be approximated by those of the slow subsystem"
    statement: "the fixed points of the slow flow (eq:slowReal) [...] can be approximated by those of the slow subsystem (eq:slowsubsys) [...] within this approximation, the fixed points are necessarily located on the critical manifold"
    measure: "fixed_points_near_M0: the two nonzero fixed points (r, s, Delta) of eq:slowReal with its eps-bracket (errata E5), Newton from the zeroth-order points (s^e_i of eqPFSF, r = H(s^e_i), Delta on M_0; scipy fsolve, xtol 1e-13, a root accepted at residual < 1e-12), at eps = 0.0025, 0.005, 0.01, 0.02, for mu = 0.15, 0.3, 0.45 and rho = 0.3 and 0.7 x rho^S; distance d = |(s, r) - (s^e_i, H(s^e_i))|, power-law exponent of d over the 4 eps"
    evidence: [model, limits]
    criterion: "|p - 1| < 0.2 for the fitted exponent p of d(eps), at every (mu, rho, fixed point)"
    band: "the exponent between the range of its three local values (consecutive eps pairs); the roots are solved to a residual below 1e-12, far below d >= 1e-4"
    why: "'approximated by' with an error O(eps): d proportional to eps as eps -> 0; 0.2 leaves room for the O(eps^2) curvature over a factor 8 in eps, and rejects sqrt(eps) (0.5) or no convergence (0)"
    verdict_rule: *rule
    expected_verdict: reproduced

  - id: se2_stops_growth
    section: "3.5"
    labels: "eq:N2, eq:exPF, eqPFSFb"
    tex_line: 565
    phrase: "it prevents the phase trajectory to grow to infinity"
    statement: "when the largest unstable fixed exists (with, in addition, s^e_2 > s^U), it prevents the phase trajectory to grow to infinity on the right branch of the critical manifold"
    measure: "se2_stops_growth: slow flow eq:slowRealSlow2 (as the Fig. 6 slow-flow searches: radial form, their initial state, step, horizon 100 and amplitude bound 5 r^LF) at eps = 0.001 (Fig. 6a), mu = 0.15, 0.3, 0.45, rho = 0.5 and 0.8 x min(rho*_0, rho^U_eps) and 1.2 and 1.6 x rho*_0 (eq:laidNES); at each rho the zeroth-order condition (s^e_2 exists and s^e_2 > s^U, eqPFSFb, eq:N2) predicts bounded or growing (results/claims/se2_bound.nc)"
    evidence: [se2_bound]
    criterion: "where the condition holds: the run stays below the bound and its largest s in the second half of the run is below s^e_2; where it fails: the run reaches the bound"
    band: "categorical; the runs are repeated at half the step: a point whose outcome changes is undecided"
    why: "the mechanism as stated: s^e_2 beyond the landing point s^U stops r from growing on the right branch, so the trajectory never passes s^e_2; below min(rho*_0, rho^U_eps) so that the fold delay of section 4 (which moves the limit by K eps^(2/3)) does not decide instead of s^e_2; factors 0.5-1.6 keep every point far from the limit"
    note: "First full-configuration measurement (criterion kept as fixed before it): the growth half holds at all 12 points at both steps (bounded at the 6 points where s^e_2 > s^U, the bound reached at the 6 others). The largest late s stays below s^e_2 at mu = 0.45 but exceeds it at mu = 0.15 and 0.3 (0.620 against 0.524 at mu = 0.15, rho = 0.845): that maximum is the overshoot of the horizontal jump onto the right branch, at r = 0.168 where H(s) = 0.695, i.e. a fast part off M_0, not the slow motion on the right branch, whose largest s within 0.005 of M_0 is 0.492 < s^e_2 there (checked once, not rebuilt). The criterion counts the fast overshoot; it was not redefined after the measurement, so the verdict is partly, the exceptions being those 4 points."
    verdict_rule: *rule
    expected_verdict: partly

  - id: slow_parts_near_M0
    section: "5.2"
    labels: "fig:pExAirfoila, eq:CM00, eq:slowRealSlow2"
    tex_line: 991
    phrase: "slow parts evolving in the"
    statement: "the trajectory undergoes a succession of almost horizontal fast parts and slow parts evolving in the O(eps)-vicinity of the critical manifold M_0 (here, at the scale of the figure and apart from the fold points, the trajectory and M_0 seem superimposed)"
    measure: "slow_parts_near_M0: eq:slowRealSlow2 from Fig. 5's initial state at Fig. 5's rho (Theta = 0.95 at eps = 0.005, held fixed) and eps = 0.00125, 0.0025, 0.005, 0.01 (a factor 8), Fig. 5's step and horizon; slow parts = samples in the middle half of the left attracting branch between s^D and s^LF moving right (ds/dtau > 0), and in the middle half of the right branch between s^RF and s^U moving left (ds/dtau < 0): the slow directions, which the jumps cross the other way; distance = max |r - H(s)| over them, per branch; its power-law exponent over the 4 eps (results/claims/slow_parts.nc)"
    evidence: [slow_parts]
    criterion: "|p - 1| < 0.2 for the exponent p of the distance, on each attracting branch"
    band: "the exponent between the range of its three local values (consecutive eps pairs); the distance itself moves by < 1 % when the step is halved (checked once, not rebuilt)"
    why: "O(eps)-vicinity = a distance proportional to eps (Fenichel's M_eps); the middle halves keep away from the folds (eps^(2/3), the other claim) and from the landing points where the fast relaxation is not over; 0.2 as fixed_points_near_M0, excluding 2/3"
    note: "Criterion, windows and eps fixed before any distance was computed (the earlier entry had been left unchecked because the distances had been looked at first). First full-configuration measurement: left branch p = 0.87 (local 0.83-0.90), holds; right branch distance 0.031, 0.034, 0.037, 0.042 for eps = 0.00125 ... 0.01, p = 0.14, fails. The right-branch maximum lies at s = 0.46, r = 0.187-0.190: the damped swing of the fast landing after the jump onto the right branch, which comes back into the middle half of the branch moving left while still off M_0; its size does not shrink with eps, while the median distance over the same samples does (0.0007 at eps = 0.00125, 0.0021 at 0.005; checked once, not rebuilt). The windows do not exclude the landing's fast relaxation as the why intended; they were not changed after the measurement: not_reproduced reflects that selection of the slow parts, and no measured slow part fails to approach M_0 as eps."
    verdict_rule: *rule
    expected_verdict: not_reproduced

  - id: limit_is_smr_to_no_mitigation
    section: "5.2"
    labels: "fig:MitigLim, fig:pFlutterExSimu, eq:airfiolnodim"
    tex_line: 1003
    phrase: "In general one observes at this value the transition from a SMR"
    statement: "In general one observes at this value [the mitigation limit] the transition from a SMR to a 'no mitigation regime'"
    measure: "limit_is_smr_to_no_mitigation: full-order wing with Fig. 4's run settings (cubic primary xi_x = 4, xi_phi = 8, heave x0 = 0.01, RK4 step 0.05, t_end = 12000, no-NES reference run for the LCO test) and eq:NESpar's xi_h, regime by nes_repro.simulate.regimes, at rho = 0.95 x the lower and 1.05 x the upper end of the full-order limit band of Fig. 6 (results/sweeps/limits_full_eps*.nc), eps = 0.005 and 0.02, the simulated mu nearest to 0.15, 0.3, 0.45 (results/claims/limit_regimes.nc)"
    evidence: [limit_regimes]
    criterion: "at each (eps, mu): smr just below the band and no_mitigation just above"
    band: "categorical; 5 % is the limit search's verification width (verify_width), where harmless and harmful were confirmed; the 12 labels are the same at half the step and over a 1.5 x longer horizon (checked once, not rebuilt)"
    why: "the statement names the two regimes on either side of the limit; 'in general' admits exceptions: under the uniform rule exceptions at fewer than half of the points make the verdict partly (listed), at half or more not_reproduced"
    verdict_rule: *rule
    expected_verdict: reproduced

unchecked:
  - section: "3"
    tex_line: 326
    phrase: 'therefore the latter are evaluated at $\sigma_\text{Hopf}$'
    statement: "the coefficients are evaluated at sigma_Hopf, except lambda_R; lambda_R/omega is O(eps)"
    reason: "a modelling assumption, not a result; its consequences are in the slow-flow against full-order comparisons of Fig. 6"
  - section: "3.1"
    tex_line: 339
    phrase: 'resonance between two nonlinear modes'
    statement: "TET appears in the vicinity of the 1:1 resonance between two nonlinear modes [...] called 1:1 resonance capture"
    reason: "a result of the cited literature; the pipeline does not compute nonlinear modes"
  - section: "3.1"
    tex_line: 413
    phrase: 'appears as a $(2, 1)$-fast-slow system where $s$ and $\Delta$ are the fast variables'
    statement: "eq:slowReal appears as a (2, 1)-fast-slow system where s and Delta are the fast variables and r the slow variable"
    reason: "a structural description of the equations (the eps in front of r'), not a measurable statement"
  - section: "3.3"
    tex_line: 545
    phrase: 'Folded singularities are hints of particular solutions of such fast-slow systems, called canard cycles'
    statement: "Folded singularities are hints of particular solutions of such fast-slow systems, called canard cycles [...] not investigated in this paper"
    reason: "not investigated in the paper"
  - section: "3.4"
    tex_line: 551
    phrase: 'a limit cycle with an amplitude close to that of the system without NES'
    statement: "four scenarios are possible [...] harmful situation [...] a limit cycle with an amplitude close to that of the system without NES"
    reason: "classification from the literature; the occurrence of the four regimes on the wing is fig4_regimes, the amplitude criterion of 'no mitigation' is docs/regimes.md"
  - section: "3.4"
    tex_line: 553
    phrase: 'evolves rapidly and horizontally to the left attracting branch'
    statement: "[eps = 0] the trajectory evolves rapidly and horizontally to the left attracting branch [...] jump to (s^U, r^LF) [...] second horizontal jump from (s^RF, r^RF) to (s^D, r^RF)"
    reason: "a statement about the limit eps = 0, which no simulation reaches; its eps > 0 counterparts are fig5_relaxation_oscillations, r0_crossing and eps23_exponent (the jump point tends to r^LF as eps^(2/3))"
  - section: "4"
    tex_line: 600
    phrase: 'guarantees the persistence of the relaxation oscillations scenario'
    statement: "The Fenichel theory guarantees the persistence of the relaxation oscillations scenario [...] invariant manifold M_eps in the O(eps)-vicinity of M_0"
    reason: "a theorem quoted from the literature; the persistence on the wing at eps = 0.005 is fig5_relaxation_oscillations"
  - section: "4.1"
    tex_line: 683
    phrase: 'For sake of simplicity one chooses the'
    statement: "For sake of simplicity one chooses the tangent space approximation, i.e. q_b = l(q_a) = 0"
    reason: "a choice of method, not a result; its accuracy shows in fig5_airy_agreement and r0_crossing"
  - section: "4.2"
    tex_line: 735
    phrase: 'only the contribution of'
    statement: "Assuming that x(-inf) = -sqrt(-y), only the contribution of Ai(s) is kept (this is not proved here)"
    reason: "not proved in the paper; the numerical solution from q0 = -1 converging onto the Ai-only solution (fig2_numerical_matches_airy) supports it but is one initial condition"
  - section: "4.3"
    tex_line: 849
    phrase: 'is equal to zero but the following terms grow to infinity making the series divergent'
    statement: "at mu = mu* where rho^U_0 = rho^S the term rho^U_{eps,1} in the series (eq:powerser) is equal to zero but the following terms grow to infinity making the series divergent"
    reason: "needs the higher-order terms of eq:powerser, which are not derived; d_rho s^e_2 is infinite at rho^S so a finite-difference rho_1 at mu* is not meaningful"
  - section: "5.2"
    tex_line: 1003
    phrase: 'is plotted with respect to the generalized bifurcation parameter'
    statement: "[Fig. 7] the latter [Theta] is plotted with respect to the generalized bifurcation parameter rho: each curve starts at Theta_Hopf (rho = 0)"
    reason: "true by definition: by eq:rhodef rho = 0 is Re lambda_1 = 0, i.e. Theta_Hopf (what can fail, that Theta(rho) is one to one, is fig7_monotone)"
  - section: "5.2"
    tex_line: 1003
    phrase: 'for the same values of $\epsilon$ as in \cref{fig:MitigLim}'
    statement: "[Fig. 7] for the same values of eps as in Fig. 6: at larger eps the same rho is a larger Theta"
    reason: "follows from eq:rhodef and fig7_monotone: Theta depends on eps rho only (rho = lambda_R/(eps omega) with omega fixed at the Hopf point), so the order of the curves in eps is the monotonicity of Theta(rho) again"
  - section: "5.2"
    tex_line: 1023
    phrase: 'The figure highlights the relevance of the proposed results especially for large values of the parameter'
    statement: "The figure highlights the relevance of the proposed results especially for large values of the parameter eps"
    reason: "a value judgement with no threshold; its measurable content is fig8_numeric_to_bound (mu^opt_eps departs from mu^opt_0 and reaches 1/sqrt(3))"
