# Targets file of `tools/rockdem fit` (doc/fit.md): the synthetic weak rock "Sulfaset"
# (doc/parameter-sets.md, laboratory properties), fitted from the reference's micro-parameters.
name: sulfaset-lab                 # writes inputs/params/sulfaset-lab.lmp
start: sulfaset-clumped            # the search starts from this set (multipliers 1)
description: >
  Laboratory uniaxial, Brazilian and Hoek-cell triaxial (2, 3 MPa) properties of the
  synthetic rock; c and phi are the Mohr-Coulomb equivalent of the Hoek-Brown fit.
specimen: {width_mm: 15, height_mm: 30}   # the Brazilian disk has D = width
tests:
  sigma3_MPa: [0, 2, 3]            # the laboratory's confinements
  platen_speed_m_s: 0.025          # quasi-static (bench quasistatic, time-to-answer)
  brazilian_speed_m_s: 0.05
  brazilian_jaws: flat             # the reference's platens
seeds:
  fit: [1, 2, 3, 4, 5]             # common seeds of every candidate
  validation: [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]   # fresh: the end point
targets:                           # value and one of sd (lab standard deviation), tol, rel
  sigma_c_MPa: {value: 11.6, sd: 1.0}
  sigma_t_MPa: {value: 2.6, sd: 0.3}
  E_GPa: {value: 2.5, sd: 0.5}
  c_MPa: {value: 2.95, rel: 0.10}
  phi_deg: {value: 35.1, tol: 2.0}
# kept as in the start set: particle size and spread, grain (stamp) size, stiffness ratios,
# bond radius, density, porosity, installation stress
fixed: [rmin, rratio, clump_rad, clump_sd, knks, kbknks, lambda, density, porosity, sigma0]
free:
  modulus:                         # E scales with Ec at fixed ratios (known column)
    scales: [ec, ebar]
    law: stiffness
    bounds: [0.5, 2.0]
  strength:                        # strengths scale with sigma_bar_c (known column)
    scales: [sigc, sigc_sd]
    law: strength
    bounds: [0.4, 2.5]
  tau_ratio:                       # shear / normal bond strength: sigma_t / sigma_c
    scales: [tau_ratio]
    law: probe
    bounds: [0.3, 3.0]
  friction:                        # contact friction: phi and sigma_c, hardly sigma_t
    scales: [mu]
    law: probe
    bounds: [0.3, 1.3]
search: {max_evaluations: 8, converged: 0.5, probe_step: 0.2, max_step: 0.5}
results_json: fit-sulfaset.json
