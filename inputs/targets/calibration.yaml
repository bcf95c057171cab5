# What the calibration report (tools/rockdem calibrate / report) compares an ensemble with:
# per parameter set, the laboratory values, the reference model's values (the reference
# study's tables) and the acceptance rules. Values and their sources: doc/parameter-sets.md.
#
# acceptance: quantity: [kind, tolerance, against]
#   kind rel: |mean / target - 1| <= tolerance;  abs: |mean - target| <= tolerance;
#   max: mean <= tolerance;  min: mean >= tolerance (against: null, no target value)
#   against: lab or reference (the section the target value comes from)

sulfaset-clumped:
  lab: {sigma_c_MPa: 11.6, sigma_c_MPa_sd: 1.0, sigma_t_MPa: 2.6, sigma_t_MPa_sd: 0.3,
        E_GPa: 2.5, E_GPa_sd: 0.5, nu: 0.31, c_MPa: 2.95, phi_deg: 35.1, m_b: 5.07}
  reference: {sigma_c_MPa: 12.27, sigma_t_MPa: 2.24, E_GPa: 2.51, c_MPa: 2.9, phi_deg: 36.1,
              m_b: 5.48}
  # the ensemble mean against the reference model
  acceptance:
    sigma_c_MPa: [rel, 0.10, reference]
    sigma_t_MPa: [rel, 0.15, reference]
    E_GPa: [rel, 0.10, reference]
    c_MPa: [rel, 0.15, reference]
    phi_deg: [abs, 3.0, reference]
  notes: "lab nu 0.31 is an estimate; lab triaxial data at sigma3 = 0, 2, 3 MPa"

# sulfaset-clumped recalibrated to the laboratory values (the laboratory targets)
sulfaset-recal:
  lab: {sigma_c_MPa: 11.6, sigma_c_MPa_sd: 1.0, sigma_t_MPa: 2.6, sigma_t_MPa_sd: 0.3,
        E_GPa: 2.5, E_GPa_sd: 0.5, nu: 0.31, c_MPa: 2.95, phi_deg: 35.1, m_b: 5.07}
  reference: {}
  acceptance:
    sigma_c_MPa: [abs, 1.0, lab]
    sigma_t_MPa: [abs, 0.3, lab]
    E_GPa: [abs, 0.5, lab]
  notes: "ensemble means against the laboratory mean +- sd of doc/parameter-sets.md"

# sulfaset-clumped fitted to the laboratory values by tools/rockdem fit
# (inputs/targets/sulfaset-lab.yaml): the acceptance of the fit, against the laboratory
sulfaset-lab:
  lab: {sigma_c_MPa: 11.6, sigma_c_MPa_sd: 1.0, sigma_t_MPa: 2.6, sigma_t_MPa_sd: 0.3,
        E_GPa: 2.5, E_GPa_sd: 0.5, nu: 0.31, c_MPa: 2.95, phi_deg: 35.1, m_b: 5.07}
  reference: {}
  acceptance:
    sigma_c_MPa: [abs, 1.0, lab]
    sigma_t_MPa: [abs, 0.3, lab]
    E_GPa: [abs, 0.5, lab]
    c_MPa: [rel, 0.10, lab]
    phi_deg: [abs, 2.0, lab]
  notes: "fitted set (doc/fit.md): ensemble means against the laboratory mean +- sd, c within 10 %, phi within 2 deg"

ldb-clumped:
  lab: {sigma_c_MPa: 200.0, sigma_t_MPa: 9.5, phi_deg: 50.0, sigma_t_over_sigma_c: 0.05}
  reference: {}
  acceptance:
    sigma_t_over_sigma_c: [max, 0.08, null]
    phi_low_deg: [min, 45.0, null]
  notes: "Lac du Bonnet granite (literature): UCS about 200 MPa, Brazilian 9-10 MPa, friction angle above 50 deg, non-linear (Hoek-Brown) envelope"
