# Parametric study 6 (doc/parameter-sets.md): bonded clusters (stamped like clumps, intra-cluster bonds 10 x
# stronger, disks free to rotate) of growing stamp radius (m); 0 = plain disks.
study: cluster_size
base: ldb-parametric
parameter: cluster stamp radius (m)
values: [0.0, 1.0e-3, 2.0e-3, 3.0e-3]
genesis_vars: {clumps: cluster, p_clump_rad: "{v}", cluster_factor: 10.0}
test_vars: {clumped_spec: "no"}
tests: [ucs, brazilian]
seeds: 10
