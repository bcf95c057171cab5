# Finding 8 as the reference built its grain study (doc/parameter-sets.md): rigid clumps capped at a
# maximum number of disks (the stamp radius, 3 mm, is never the limit), their disks made smaller so
# that the mean group diameter (area-equivalent, one-disk groups included) stays the plain disks'
# 1.45 mm; value = the cap, 1 = the plain twin (Rmin 0.55 mm, no clumps). Rmin per cap from a pilot
# stamping of seed 1 at 0.55 mm (mean group diameter 1.448, 1.973, 2.544, 2.991 mm for caps 1, 2, 4, 8):
# Rmin = 0.55 mm x 1.448 / D(cap).
study: clump_grains
base: ldb-parametric
parameter: max disks per clump (group diameter held)
values: [1, 2, 4, 8]
vars:
  p_rmin: {1: 0.55e-3, 2: 0.4037e-3, 4: 0.3131e-3, 8: 0.2663e-3}
  p_clump_rad: {1: 0.0, 2: 3.0e-3, 4: 3.0e-3, 8: 3.0e-3}
genesis_vars:
  clump_max: {1: 0, 2: 2, 4: 4, 8: 8}
tests: [ucs, brazilian]
seeds: 10
