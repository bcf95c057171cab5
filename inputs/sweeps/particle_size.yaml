# Parametric study 5 (doc/parameter-sets.md): particle size (set ldb-size, Rmax/Rmin 1.66), Rmin in m.
study: particle_size
base: ldb-size
parameter: Rmin (m)
values: [0.45e-3, 0.6e-3, 0.8e-3, 1.0e-3]
vars: {p_rmin: "{v}"}
tests: [ucs, brazilian]
seeds: 10
