# Finding 7 (doc/parameter-sets.md) at the calibrated micro-parameters: the plain-disk twins of the
# ldb-clumped specimens (ldb_clumped_plain's specimens) with all rotations fixed.
study: ldb_clumped_plain_norotate
base: ldb-clumped
parameter: rotations fixed
values: ["yes"]
vars: {p_clump_rad: "0.0"}
test_vars: {norotate: "{v}"}
tests: [ucs]
seeds: 5
width_mm: 30
height_mm: 60
speed_m_s: 0.2
braz_speed_m_s: 0.05
