"""Synthetic parametric.json for the findings page test: every trend as doc/parameter-sets.md states it."""
def st(param, values, ratio, lat, sc, stt, seeds=3, extra=None):
    n=len(values)
    e={"parameter":param,"values":values,"seeds":seeds,"base":"ldb-parametric","width_mm":30,"height_mm":60,
       "platen_speed_m_s":0.2,"brazilian_speed_m_s":0.05,
       "ratio_t_c":{"mean":ratio,"sd":[0.01]*n},"lateral_strain_80":{"mean":[-x for x in lat],"sd":[1e-5]*n},
       "sigma_c_MPa":{"mean":sc,"sd":[1]*n},"sigma_t_MPa":{"mean":stt,"sd":[1]*n}}
    if extra: e.update(extra)
    return e
PAR = {"studies":{
 "plain_envelope": st("set",["ldb-parametric"],[0.22],[1e-4],[150],[33],extra={"peak_biaxial-10MPa_MPa":{"mean":[180],"sd":[1]},"peak_biaxial-30MPa_MPa":{"mean":[240],"sd":[1]}}),
 "friction": st("mu",[0,0.3,0.6,0.9],[0.2,0.21,0.2,0.19],[1e-4,9e-5,9e-5,8.5e-5],[150]*4,[30]*4),
 "stiffness_ratio": st("kn/ks",[1,2.5,5,10],[0.2]*4,[1e-4,2e-4,3e-4,4e-4],[150]*4,[30]*4),
 "strength_ratio": st("t",[1,3,10,30],[0.2]*4,[1e-4,2e-4,3e-4,3.1e-4],[150]*4,[30]*4),
 "particle_size": st("R",[0.45e-3,0.6e-3,0.8e-3,1e-3],[0.15,0.18,0.2,0.22],[1e-4,1.2e-4,1.4e-4,1.6e-4],[150]*4,[30]*4),
 "cluster_size": st("c",[0,1e-3,2e-3,3e-3],[0.2,0.18,0.15,0.12],[1e-4,2e-4,3e-4,4e-4],[150]*4,[30]*4),
 "clump_size": st("c",[0,1e-3,2e-3,3e-3],[0.2,0.15,0.1,0.07],[1e-4,3e-4,6e-4,1e-3],[150,400,1000,3000],[30,50,80,210]),
 "rotation_fixed": st("r",["no","yes"],[0.2,0.05],[1e-4,1e-5],[150,1500],[30,70]),
}}
