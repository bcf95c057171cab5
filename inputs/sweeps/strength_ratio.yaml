# Parametric study 4 (doc/parameter-sets.md): bond strength ratio tau_c / sigma_c, 1 -> 30 (the spread of
# tau_c stays proportional: tau_sd = ratio x sigma_sd).
study: strength_ratio
base: ldb-parametric
parameter: tau_c/sigma_c
values: [1.0, 3.0, 10.0, 30.0]
vars: {p_tau_ratio: "{v}"}
tests: [ucs, brazilian]
seeds: 10
