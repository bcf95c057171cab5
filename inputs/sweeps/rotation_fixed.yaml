# Parametric study 7 (doc/parameter-sets.md): all particle rotations suppressed (fix rock/norotate) in the
# tests, on the same plain-disk specimens.
study: rotation_fixed
base: ldb-parametric
parameter: rotations fixed
values: ["no", "yes"]
test_vars: {norotate: "{v}"}
tests: [ucs, brazilian]
seeds: 10
