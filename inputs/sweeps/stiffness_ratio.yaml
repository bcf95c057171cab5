# Parametric study 3 (doc/parameter-sets.md): stiffness ratio kn/ks of contacts and bonds together, 1 -> 10.
study: stiffness_ratio
base: ldb-parametric
parameter: kn/ks
values: [1.0, 2.5, 5.0, 10.0]
vars: {p_knks: "{v}", p_kbknks: "{v}"}
tests: [ucs, brazilian]
seeds: 10
