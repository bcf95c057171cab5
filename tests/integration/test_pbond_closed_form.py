"""Two bonded disks under prescribed motion against the closed forms of doc/physics.md section 3:
break in pure tension at Fn = sigma_c 2 Rbar t, in pure shear at Fs = tau_c 2 Rbar t, in pure
bending at |M| = (2/3) sigma_c Rbar^2 t / beta (each within 0.5 %, right mode); elastic
F = kn A delta and M = kn I theta within 0.5 %."""
import numpy as np
import pytest

from rockdem_tools.decks import header, two_disks

R = 1.0e-3
EC = 1.4e9          # bond and contact modulus
KRATIO = 2.5
SIGC = 6.8e6
TAUC = 5.1e6
BIG = 1.0e12        # a strength that never fails
DT = 1.0e-8


def deck(sigc, tauc, v2=(0.0, 0.0), w1=0.0, w2=0.0, beta=1.0, lam=1.0, newton="on", steps=200000,
         extra_coeff=""):
    return header(newton=newton) + two_disks(R) + f"""
pair_style rock/contact
pair_coeff * * {EC} {KRATIO} 0.5
bond_style rock/pbond seed 11
bond_coeff 1 {EC} {KRATIO} {lam} {sigc} 0 {tauc} 0 beta {beta} {extra_coeff}
create_bonds single/bond 1 1 2
fix cr all rock/crack file cracks.txt every 1
# prescribed motion: no force or torque reaches the disks, so v and omega stay as set
fix fr all freeze
velocity d1 set 0 0 0
velocity d2 set {v2[0]} {v2[1]} 0
set atom 1 omega 0 0 {w1}
set atom 2 omega 0 0 {w2}
fix nve all nve/sphere disc
compute bl all bond/local engpot force
compute be all reduce sum c_bl[1] inputs local
compute bf all reduce sum c_bl[2] inputs local
timestep {DT}
thermo_style custom step c_be c_bf f_cr[1] f_cr[2] f_cr[3]
thermo 100
variable nc equal f_cr[1]
fix stop all halt 1 v_nc > 0 error continue
run {steps}
"""


def read_cracks(path):
    rows = np.loadtxt(path, comments="#", ndmin=2)
    return rows


def geometry(lam=1.0):
    rbar = lam * R
    area = 2 * rbar
    inertia = 2.0 / 3.0 * rbar ** 3
    kn = EC / (2 * R)
    return rbar, area, inertia, kn, kn / KRATIO


@pytest.mark.parametrize("newton", ["on", "off"])
def test_pure_tension_breaks_at_sigma_c_area(lmp, newton):
    v = 0.05
    res = lmp(deck(SIGC, BIG, v2=(v, 0.0), newton=newton))
    c = read_cracks(res.dir / "cracks.txt")
    assert c.shape[0] == 1
    step, mode, fn = c[0, 0], c[0, 2], c[0, 9]
    rbar, area, inertia, kn, ks = geometry()
    assert mode == 1, "pure tension must record a tensile crack"
    assert fn == pytest.approx(SIGC * area, rel=5e-3)
    # elastic: Fn = kn A delta with delta = v t exactly (prescribed motion)
    assert fn == pytest.approx(kn * area * v * step * DT, rel=5e-3)
    # crack geometry: between the disks, perpendicular to the x axis, size 2 Rbar
    assert c[0, 5] == pytest.approx(R + 0.5 * v * step * DT, rel=1e-6)
    assert c[0, 7] == pytest.approx(90.0)
    assert c[0, 8] == pytest.approx(2 * rbar)


def test_elastic_normal_force_and_energy_before_failure(lmp):
    v = 0.05
    res = lmp(deck(SIGC, BIG, v2=(v, 0.0), steps=5000))
    th = res.thermo()
    rbar, area, inertia, kn, ks = geometry()
    k = kn * area
    step = th["Step"][-1]
    delta = v * step * DT
    # compute bond/local force is the signed radial force (negative in tension)
    assert abs(th["c_bf"][-1]) == pytest.approx(k * delta, rel=5e-3)
    assert th["c_be"][-1] == pytest.approx(0.5 * k * delta ** 2, rel=5e-3)


def test_pure_shear_breaks_at_tau_c_area(lmp):
    v = 0.05
    res = lmp(deck(BIG, TAUC, v2=(0.0, v)))
    c = read_cracks(res.dir / "cracks.txt")
    assert c.shape[0] == 1
    step, mode, fs = c[0, 0], c[0, 2], c[0, 10]
    rbar, area, inertia, kn, ks = geometry()
    assert mode == 2, "pure shear must record a shear crack"
    assert abs(fs) == pytest.approx(TAUC * area, rel=5e-3)
    # elastic shear: |Fs| = ks A u_s (u_s = v t, small rotation of the bond axis)
    assert abs(fs) == pytest.approx(ks * area * v * step * DT, rel=5e-3)
    # disk 2 moved +y relative to disk 1: the bond pulls it back along -t (t = +y)
    assert fs < 0


@pytest.mark.parametrize("beta", [1.0, 0.5])
def test_pure_bending_breaks_at_closed_form_moment(lmp, beta):
    w = 20.0   # opposite spins: no shear at the contact point, relative rotation 2 w t
    res = lmp(deck(SIGC, BIG, w1=-w, w2=w, beta=beta))
    c = read_cracks(res.dir / "cracks.txt")
    assert c.shape[0] == 1
    step, mode, fs, m = c[0, 0], c[0, 2], c[0, 10], c[0, 11]
    rbar, area, inertia, kn, ks = geometry()
    assert mode == 1, "bending fails the bond in tension at its periphery"
    assert abs(m) == pytest.approx(2.0 / 3.0 * SIGC * rbar ** 2 / beta, rel=5e-3)
    # elastic: M = kn I theta, theta = 2 w t
    assert abs(m) == pytest.approx(kn * inertia * 2 * w * step * DT, rel=5e-3)
    assert abs(fs) < 1e-9 * abs(m) / R
    assert m < 0, "disk 2 spun ccw relative to disk 1: the bond moment on it is cw"


def test_lambda_scales_bond_radius(lmp):
    v = 0.05
    lam = 0.5
    res = lmp(deck(SIGC, BIG, v2=(v, 0.0), lam=lam))
    c = read_cracks(res.dir / "cracks.txt")
    rbar, area, inertia, kn, ks = geometry(lam)
    assert c[0, 9] == pytest.approx(SIGC * area, rel=5e-3)
    assert c[0, 8] == pytest.approx(2 * rbar)


def test_mohr_coulomb_compression_raises_shear_strength(lmp):
    """phi > 0: a bond sheared while compressed fails at tau_c + |sigma_avg| tan(phi)."""
    # disk 2 moves diagonally: compression grows with shear; check the failure record
    v = 0.05
    phi = 30.0
    res = lmp(deck(BIG, TAUC, v2=(-0.2 * v, v), extra_coeff=f"phi {phi}"))
    c = read_cracks(res.dir / "cracks.txt")
    rbar, area, inertia, kn, ks = geometry()
    fn, fs = c[0, 9], c[0, 10]
    assert c[0, 2] == 2
    assert fn < 0
    strength = TAUC - fn / area * np.tan(np.radians(phi))
    assert abs(fs) / area == pytest.approx(strength, rel=5e-3)
    assert abs(fs) / area > 1.05 * TAUC
