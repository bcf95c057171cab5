# Finding 6 as the reference built its grain study (doc/parameter-sets.md): bonded clusters (intra-
# cluster bonds 10 x stronger, disks free to rotate) capped at a maximum number of disks, their disks
# made smaller so that the mean group diameter stays the plain disks' 1.45 mm (the stamping and Rmin
# of clump_grains; its cap-1 point is the plain twin of both studies).
study: cluster_grains
base: ldb-parametric
parameter: max disks per cluster (group diameter held)
values: [2, 4, 8]
vars:
  p_rmin: {2: 0.4037e-3, 4: 0.3131e-3, 8: 0.2663e-3}
genesis_vars:
  clumps: cluster
  p_clump_rad: 3.0e-3
  cluster_factor: 10.0
  clump_max: {2: 2, 4: 4, 8: 8}
test_vars: {clumped_spec: "no"}
tests: [ucs, brazilian]
seeds: 10
