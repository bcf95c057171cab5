# Parametric study 2 (doc/parameter-sets.md): contact friction mu 0 -> 0.9 on plain disks. mu acts in the
# tests only (pair_coeff re-issued by inputs/specimen_dynamics.lmp), so one specimen per seed.
study: friction
base: ldb-parametric
parameter: mu
values: [0.0, 0.3, 0.6, 0.9]
test_vars: {p_mu: "{v}"}
tests: [ucs, brazilian]
seeds: 10
