# Overrides merged over config/config.yaml by profiles/quick (CI): coarser, same code.
fig01:
  n_s: 300
fig06:
  n_mu_analytic: 60
  n_mu_sim: 4
fig07:
  n_rho: 60
fig08:
  n_eps: 16
