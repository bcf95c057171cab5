# Check of finding 7 (investigation): rotations fixed with contact friction 0.5 in the tests.
study: rotation_fixed_mu05
base: ldb-parametric
parameter: rotations fixed, mu 0.5
values: ["no", "yes"]
test_vars: {norotate: "{v}", p_mu: "0.5"}
tests: [ucs, brazilian]
seeds: 3
