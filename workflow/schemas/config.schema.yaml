$schema: "https://json-schema.org/draft/2020-12/schema"
description: nes-repro pipeline configuration (config/config.yaml)
type: object
additionalProperties: false
definitions:
  pos: {type: number, exclusiveMinimum: 0}
  nonneg: {type: number, minimum: 0}
  eps: {type: number, exclusiveMinimum: 0, maximum: 0.5}
  epslist:
    type: array
    uniqueItems: true
    minItems: 1
    items: {$ref: "#/definitions/eps"}
  mu: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5773502691896258}
  bracket_points:  # rho = rho_factor x the ends of a simulated limit band, at the simulated mu nearest to mu
    type: object
    additionalProperties: false
    required: [eps, mu, rho_factor]
    properties:
      eps: {$ref: "#/definitions/epslist"}
      mu: {type: array, uniqueItems: true, minItems: 1, items: {$ref: "#/definitions/mu"}}
      rho_factor:
        type: array
        minItems: 2
        maxItems: 2
        items: {$ref: "#/definitions/pos"}
properties:
  output_root: {type: string, minLength: 1}
  model:
    type: object
    additionalProperties: false
    required: [theta_min, theta_max, n_theta]
    properties:
      theta_min: {$ref: "#/definitions/pos"}
      theta_max: {$ref: "#/definitions/pos"}
      n_theta: {type: integer, minimum: 2}
  search:
    # Generated from nes_repro.simulate.limit_search.LimitSettings when the workflow starts
    # (nes_repro.pipeline.config.search_schema): every field optional, plus slow:/full: blocks.
    type: object
  budget:
    type: object
    additionalProperties: false
    required: [max_minutes, allow_over_budget]
    properties:
      max_minutes: {$ref: "#/definitions/pos"}
      allow_over_budget: {type: boolean}
  wing:
    type: object
    additionalProperties: false
    required: [zeta_x, zeta_phi, s_phi, r_phi, Omega, eta, gamma]
    properties:
      zeta_x: {$ref: "#/definitions/nonneg"}
      zeta_phi: {$ref: "#/definitions/nonneg"}
      s_phi: {type: number}
      r_phi: {$ref: "#/definitions/pos"}
      Omega: {$ref: "#/definitions/pos"}
      eta: {type: number}
      gamma: {$ref: "#/definitions/pos"}
  nes:
    type: object
    additionalProperties: false
    required: [m_h, delta, xi_h, coupling]
    properties:
      m_h: {$ref: "#/definitions/pos"}
      delta: {type: number}
      xi_h: {$ref: "#/definitions/pos"}
      coupling: {enum: [lagrangian, paper_eq]}
  fig01:
    type: object
    additionalProperties: false
    required: [mu, alpha, n_s]
    properties:
      mu: {$ref: "#/definitions/mu"}
      alpha: {$ref: "#/definitions/pos"}
      n_s: {type: integer, minimum: 10}
  fig02:
    type: object
    additionalProperties: false
    required: [eps_hat, q0, v0, v_end, dt]
    properties:
      eps_hat: {$ref: "#/definitions/pos"}
      q0: {type: number}
      v0: {type: number, exclusiveMaximum: 0}
      v_end: {type: number}
      dt: {$ref: "#/definitions/pos"}
  fig04:
    type: object
    additionalProperties: false
    required: [eps, zeta_h, xi_h, xi_x, xi_phi, thetas, t_end, dt, x0]
    properties:
      eps: {$ref: "#/definitions/eps"}
      zeta_h: {$ref: "#/definitions/nonneg"}
      xi_h: {$ref: "#/definitions/pos"}
      xi_x: {$ref: "#/definitions/nonneg"}
      xi_phi: {$ref: "#/definitions/nonneg"}
      thetas: {type: array, uniqueItems: true, minItems: 1, items: {$ref: "#/definitions/pos"}}
      t_end: {$ref: "#/definitions/pos"}
      dt: {$ref: "#/definitions/pos"}
      x0: {$ref: "#/definitions/pos"}
  fig05:
    type: object
    additionalProperties: false
    required: [zeta_h, eps, theta, s0, r0, delta0, tau_end, dt]
    properties:
      zeta_h: {$ref: "#/definitions/pos"}
      eps: {$ref: "#/definitions/eps"}
      theta: {$ref: "#/definitions/pos"}
      s0: {$ref: "#/definitions/pos"}
      r0: {$ref: "#/definitions/pos"}
      delta0: {type: number}
      tau_end: {$ref: "#/definitions/pos"}
      dt: {$ref: "#/definitions/pos"}
  fig06:
    type: object
    additionalProperties: false
    properties:
      eps: {$ref: "#/definitions/epslist"}
      n_mu_analytic: {type: integer, minimum: 2}
      n_mu_sim: {type: integer, minimum: 1}
      mu_min_sim: {$ref: "#/definitions/mu"}
      mu_margin: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5}
      systems:
        type: array
        uniqueItems: true
        minItems: 1
        items: {enum: [slow, full]}
  jump_scaling:
    type: object
    additionalProperties: false
    required: [zeta_h, rho, eps, tau_end, dt]
    properties:
      zeta_h: {$ref: "#/definitions/pos"}
      rho: {type: number}
      eps:
        type: array
        uniqueItems: true
        minItems: 3
        items: {$ref: "#/definitions/eps"}
      tau_end: {$ref: "#/definitions/pos"}
      dt: {$ref: "#/definitions/pos"}
  claims_data:
    type: object
    additionalProperties: false
    required: [fold_passage, fig04_xi_h, paired, smr_bound, eps_terms, se2_bound, slow_parts, limit_regimes]
    properties:
      fold_passage:
        type: object
        additionalProperties: false
        required: [zeta_h, rho, eps, tau_end, dt]
        properties:
          zeta_h: {$ref: "#/definitions/pos"}
          rho: {type: number}
          eps:
            type: array
            uniqueItems: true
            minItems: 6
            items: {$ref: "#/definitions/eps"}
          tau_end: {$ref: "#/definitions/pos"}
          dt: {$ref: "#/definitions/pos"}
      fig04_xi_h:
        type: array
        uniqueItems: true
        minItems: 1
        items: {$ref: "#/definitions/pos"}
      paired:
        type: object
        additionalProperties: false
        required: [eps, zeta_h, rho_periodic, rho_relax, tau_end, dt]
        properties:
          eps: {$ref: "#/definitions/eps"}
          zeta_h: {$ref: "#/definitions/pos"}
          rho_periodic: {type: number}
          rho_relax: {type: number}
          tau_end: {$ref: "#/definitions/pos"}
          dt: {$ref: "#/definitions/pos"}
      smr_bound:
        type: object
        additionalProperties: false
        required: [eps, mu, rho, tau_end, dt]
        properties:
          eps: {$ref: "#/definitions/eps"}
          mu: {type: array, uniqueItems: true, minItems: 2, items: {$ref: "#/definitions/pos"}}
          rho: {type: array, uniqueItems: true, minItems: 2, items: {type: number}}
          tau_end: {$ref: "#/definitions/pos"}
          dt: {$ref: "#/definitions/pos"}
      eps_terms: {$ref: "#/definitions/bracket_points"}
      limit_regimes: {$ref: "#/definitions/bracket_points"}
      se2_bound:
        type: object
        additionalProperties: false
        required: [eps, mu, below, above]
        properties:
          eps: {$ref: "#/definitions/eps"}
          mu: {type: array, uniqueItems: true, minItems: 1, items: {$ref: "#/definitions/mu"}}
          below: {type: array, uniqueItems: true, minItems: 1, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}}
          above: {type: array, uniqueItems: true, minItems: 1, items: {type: number, exclusiveMinimum: 1}}
      slow_parts:
        type: object
        additionalProperties: false
        required: [eps]
        properties:
          eps:
            type: array
            uniqueItems: true
            minItems: 3
            items: {$ref: "#/definitions/eps"}
  fig07:
    type: object
    additionalProperties: false
    required: [rho_max, n_rho]
    properties:
      rho_max: {$ref: "#/definitions/pos"}
      n_rho: {type: integer, minimum: 2}
  fig08:
    type: object
    additionalProperties: false
    required: [eps_min, eps_max, n_eps]
    properties:
      eps_min: {$ref: "#/definitions/eps"}
      eps_max: {$ref: "#/definitions/eps"}
      n_eps: {type: integer, minimum: 2}
  design_map:
    type: object
    additionalProperties: false
    required: [system, eps, vary, n_vary, search]
    properties:
      system: {type: string, pattern: "\\.ya?ml$"}
      eps: {$ref: "#/definitions/eps"}
      vary: {type: string, pattern: "^[A-Za-z_][A-Za-z0-9_]*=[^:]+:[^:]+$"}
      n_vary: {type: integer, minimum: 2, maximum: 200}
      search:
        # keys of MAP_OPTIONS (rtol, n_verify, mu_tolerance, n_limits_max) or any other
        # LimitSettings field; checked by name when the map runs
        type: object
  atlas:
    type: object
    additionalProperties: false
    required: [eps_min, eps_max, n_eps, mu_min, n_mu, mu_margin, systems, claims]
    properties:
      eps_min: {$ref: "#/definitions/eps"}
      eps_max: {$ref: "#/definitions/eps"}
      n_eps: {type: integer, minimum: 2}
      mu_min: {$ref: "#/definitions/mu"}
      n_mu: {type: integer, minimum: 3}
      mu_margin: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5}
      systems:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [slow, full]}
      claims:
        type: object
        additionalProperties: false
        required: [fit_mu, fit_eps_max, tolerance]
        properties:
          fit_mu:
            type: array
            uniqueItems: true
            minItems: 1
            items: {$ref: "#/definitions/mu"}
          fit_eps_max: {$ref: "#/definitions/eps"}
          tolerance: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
required: [output_root, model, search, budget, wing, nes, fig01, fig02, fig04, fig05, fig06, jump_scaling, claims_data, fig07, fig08, design_map, atlas]
