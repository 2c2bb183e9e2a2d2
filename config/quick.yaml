# Overrides merged over config/config.yaml by profiles/quick (CI): coarser, same code.
output_root: build/quick  # its own output root: the quick build never overwrites the published results
fig01:
  n_s: 300
fig06:
  n_mu_analytic: 60
  n_mu_sim: 4
fig07:
  n_rho: 60
fig08:
  n_eps: 16
atlas:                    # `snakemake --profile profiles/quick atlas`: 4 eps x 4 mu, same code
  eps_min: 0.002
  eps_max: 0.2
  n_eps: 4
  n_mu: 4
design_map:               # 5 placements instead of 13, same code
  n_vary: 5
