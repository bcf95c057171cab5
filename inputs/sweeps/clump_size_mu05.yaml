# Check of finding 8 (investigation): the clump-size study with contact friction 0.5 in the
# tests (ldb-parametric has mu = 0): do rigid clumps need friction to raise sigma_c?
study: clump_size_mu05
base: ldb-parametric
parameter: clump stamp radius (m), mu 0.5
values: [0.0, 3.0e-3]
vars: {p_clump_rad: "{v}"}
test_vars: {p_mu: "0.5"}
tests: [ucs, brazilian]
seeds: 3
