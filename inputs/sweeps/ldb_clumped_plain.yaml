# Finding 8 (doc/parameter-sets.md) read as "the calibrated clumped model against plain disks with the
# same micro-parameters": ldb-clumped with its clumps (contract, doc/results/calibration-ldb-
# clumped.json) and without (p_clump_rad 0); the contract's specimen size (30 x 60 mm), speeds
# (0.2 / 0.05 m/s) and flat platens.
study: ldb_clumped_plain
base: ldb-clumped
parameter: clump stamp radius (m)
values: [0.0]
vars: {p_clump_rad: "{v}"}
tests: [ucs, brazilian]
seeds: 5
width_mm: 30
height_mm: 60
speed_m_s: 0.2
braz_speed_m_s: 0.05
