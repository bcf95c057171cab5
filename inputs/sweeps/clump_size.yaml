# Parametric study 8 (doc/parameter-sets.md): rigid clumps of growing stamp radius (m); 0 = plain disks.
study: clump_size
base: ldb-parametric
parameter: clump stamp radius (m)
values: [0.0, 1.0e-3, 2.0e-3, 3.0e-3]
vars: {p_clump_rad: "{v}"}
tests: [ucs, brazilian]
seeds: 10
