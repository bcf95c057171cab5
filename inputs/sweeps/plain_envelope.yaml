# Finding 1 (doc/parameter-sets.md): plain disks: sigma_t/sigma_c and the peak envelope (biaxial peaks).
study: plain_envelope
base: ldb-parametric
parameter: set
values: ["ldb-parametric"]
tests: [ucs, brazilian, "biaxial:10", "biaxial:30"]
seeds: 10
