# Headline of finding 8 (doc/parameter-sets.md) with the reference's 10 seeds: plain disks against the
# largest clumps of the clump_size study (3 mm stamps), same base set and tests.
study: clump_headline
base: ldb-parametric
parameter: clump stamp radius (m)
values: [0.0, 3.0e-3]
vars: {p_clump_rad: "{v}"}
tests: [ucs, brazilian]
seeds: 10
