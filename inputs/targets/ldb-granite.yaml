# Targets file of `tools/rockdem fit` (doc/fit.md): Lac du Bonnet granite (literature values the
# reference calibrated its granite set to, doc/parameter-sets.md), from the reference's
# ldb-clumped micro-parameters.
name: ldb-granite                  # writes inputs/params/ldb-granite.lmp
start: ldb-clumped
description: >
  Uniaxial strength about 200 MPa, Brazilian 9-10 MPa (sigma_t / sigma_c about 0.05), friction
  angle above 50 deg at low confinement, non-linear (Hoek-Brown) peak envelope.
specimen: {width_mm: 15, height_mm: 30}
tests:
  sigma3_MPa: [0, 5, 15, 30]       # the reference's granite confinements
  platen_speed_m_s: 0.025
  brazilian_speed_m_s: 0.05
  brazilian_jaws: flat
seeds:
  fit: [1, 2, 3, 4, 5]
  validation: [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]
targets:
  sigma_c_MPa: {value: 200, rel: 0.10}
  sigma_t_MPa: {value: 9.5, tol: 0.5}
  phi_low_deg: {value: 53, tol: 3}   # above 50 deg
# no laboratory modulus is given: the moduli stay the start set's
fixed: [rmin, rratio, ec, knks, ebar, kbknks, lambda, density, porosity, sigma0]
free:
  strength:
    scales: [sigc, sigc_sd]
    law: strength
    bounds: [0.3, 4.0]
  grain:                           # stamp radius: sigma_t / sigma_c and phi
    scales: [clump_rad, clump_sd]
    law: probe
    bounds: [0.6, 1.6]
  friction:                        # contact friction: phi at low confinement
    scales: [mu]
    law: probe
    bounds: [0.5, 8.0]
search: {max_evaluations: 8, converged: 0.5, probe_step: 0.2, max_step: 0.5}
results_json: fit-ldb.json
