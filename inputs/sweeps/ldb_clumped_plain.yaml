# Finding 8 (doc/parameter-sets.md) read as "the calibrated clumped model against plain disks with the
# same micro-parameters": ldb-clumped with its clumps (contract, doc/results/calibration-ldb-
# clumped.json) and without (p_clump_rad 0); the contract's specimen size, speeds and jaws.
study: ldb_clumped_plain
base: ldb-clumped
parameter: clump stamp radius (m)
values: [0.0]
vars: {p_clump_rad: "{v}"}
test_vars: {jaws: curved}
tests: [ucs, brazilian]
seeds: 5
width_mm: 15
height_mm: 30
speed_m_s: 0.025
braz_speed_m_s: 0.025
