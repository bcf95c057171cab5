"""Closed-form checks of laws that the lattice tests do not isolate: the bond moment acting on
free disks (a sign error there makes the bending mode grow instead of oscillate), Coulomb slip
between two disks (|Fs| <= mu Fn, and the sliding acceleration), the disk-wall normal
stiffness (two springs in series) and the servo gain of a wall (PFC's rule)."""
import math

import numpy as np
import pytest

from rockdem_tools.decks import header, two_disks

R = 1.0e-3
RHO = 2650.0
MASS = RHO * math.pi * R * R
EC = 1.4e9


def test_bond_bending_mode_of_free_disks(lmp):
    """Two free bonded disks spun in opposite senses (no shear at the bond: the contact point
    does not slide) are two rotors on the bond's bending spring kb = kn_bar I_bar: the relative
    rotation oscillates at Omega = sqrt(2 kb / I) with I = m R^2 / 2, and disk 1's spin is
    omega0 cos(Omega t). A moment of the wrong sign would make it grow as cosh."""
    ebar, omega0 = EC, 10.0
    kn_bar = ebar / (2 * R)                 # bond normal stiffness per area, lambda = 1
    i_bar = 2.0 / 3.0 * R ** 3              # 2D second moment of the bond (thickness 1)
    kb = kn_bar * i_bar
    inertia = 0.5 * MASS * R * R
    big_omega = math.sqrt(2 * kb / inertia)
    dt = 0.02 / big_omega
    steps = int(round(2 * math.pi / big_omega / dt))    # one period
    deck = header() + two_disks(R) + f"""
pair_style rock/contact
pair_coeff * * {EC} 2.5 0.5
bond_style rock/pbond seed 3
bond_coeff 1 {ebar} 2.5 1.0 1e30 0 1e30 0
create_bonds single/bond 1 1 2
velocity d1 set 0 0 0
set atom 1 omega 0 0 {omega0}
set atom 2 omega 0 0 {-omega0}
fix nve all nve/sphere disc
fix 2d all enforce2d
compute om all property/atom omegaz
compute w1 d1 reduce ave c_om
compute x1 d1 reduce ave x
timestep {dt}
thermo_style custom step c_w1 c_x1
thermo_modify format float %.15g
thermo 1
run {steps}
"""
    th = lmp(deck).thermo()
    t = th["Step"] * dt
    expected = omega0 * np.cos(big_omega * t)
    # Verlet's phase error over one period is O((Omega dt)^2) = 4e-4 of omega0
    np.testing.assert_allclose(th["c_w1"], expected, atol=2e-3 * omega0)
    assert abs(th["c_w1"]).max() <= omega0 * 1.001, "bounded: the moment turns the disks back"
    # equal and opposite spins: no shear at the bond point, the centres do not move
    assert abs(th["c_x1"]).max() < 1e-12


@pytest.mark.parametrize("ratio", [2.0, 0.4])
def test_coulomb_slip_between_two_disks(lmp, ratio):
    """Disk 2 pressed on a fixed disk 1 by Fn (placed at the equilibrium overlap Fn / Kn) and
    pushed along the contact plane by Ft = ratio mu Fn, the spins of both locked (else the
    friction rolls them and the contact does not slide). Sliding (ratio 2):
    once slipping, it accelerates at (Ft - mu Fn) / m exactly. Sticking (ratio 0.4): the
    shear spring holds it: u = (Ft / Ks)(1 - cos(w t)), never more than 2 Ft / Ks."""
    mu, fn = 0.5, 1000.0
    ft = ratio * mu * fn
    kn = EC            # equal balls of 2 t Ec in series (thickness 1)
    ks = kn / 2.5
    delta = fn / kn
    dt = 0.02 * math.sqrt(MASS / kn)
    # 200 steps: 2.5 periods of the shear spring (slip begins at a sixth of one), and the slide
    # stays below 0.005 R (the contact normal turns by < 0.0025 rad: Fn's share along y stays
    # below 0.5 % of Ft - mu Fn)
    steps = 200
    deck = header() + two_disks(R, gap=-delta) + f"""
pair_style rock/contact
pair_coeff * * {EC} 2.5 {mu}
fix hold d1 setforce 0 0 0
fix nrot all rock/norotate
fix press d2 addforce {-fn} {ft} 0
fix nve all nve/sphere disc
fix 2d all enforce2d
compute vy d2 reduce ave vy
compute y2 d2 reduce ave y
timestep {dt}
thermo_style custom step c_vy c_y2
thermo_modify format float %.15g
thermo 5
run {steps}
"""
    th = lmp(deck).thermo()
    t, vy, y = th["Step"] * dt, th["c_vy"], th["c_y2"]
    assert abs(y).max() < 0.005 * R
    if ratio > 1:
        # the slope over the last 40 % (well into the slip)
        half = t > 0.6 * t[-1]
        slope = np.polyfit(t[half], vy[half], 1)[0]
        assert slope == pytest.approx((ft - mu * fn) / MASS, rel=1e-2)
        # a friction force above mu Fn would slow it more: the velocity at the end
        assert vy[-1] > 0.99 * (ft - mu * fn) / MASS * t[-1]
    else:
        # sticking: the shear spring alone, u = (Ft / Ks)(1 - cos(w t)), w = sqrt(Ks / m)
        w = math.sqrt(ks / MASS)
        np.testing.assert_allclose(y, ft / ks * (1 - np.cos(w * t)), atol=0.01 * ft / ks)
        assert abs(y).max() <= 2 * ft / ks * 1.01


def one_disk_on_wall(delta, wall_args, steps=0, extra=""):
    return header() + f"""
region box block -0.01 0.01 -0.01 0.01 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
create_atoms 1 single 0.0 0.0 0.0
set type 1 diameter {2 * R}
set type 1 density/disc {RHO}
pair_style rock/contact
pair_coeff * * {EC} 2.5 0.5
fix w all rock/wall {wall_args} points -0.005 {-(R - delta)} 0.005 {-(R - delta)}
fix hold all setforce 0 0 0
fix nve all nve/sphere disc
fix 2d all enforce2d
timestep 1e-8
thermo_style custom step f_w[2] f_w[8] f_w[9] f_w[10]
thermo_modify format float %.15g
{extra}
run {steps}
"""


def test_disk_wall_normal_stiffness(lmp):
    """A disk overlapping a wall by delta: the wall force is the series stiffness of the
    disk's ball (2 t Ec) and the wall's kn times delta, pointing from the disk into the wall."""
    delta, kw = 1e-6, 5e9
    th = lmp(one_disk_on_wall(delta, f"kn {kw} ks 0 mu 0")).thermo()
    kball = 2 * EC
    kser = kball * kw / (kball + kw)
    assert th["f_w[9]"][-1] == 1
    assert th["f_w[2]"][-1] == pytest.approx(-kser * delta, rel=1e-9)


@pytest.mark.parametrize("alpha,target_over_sigma", [(0.5, 2.0), (0.25, 0.5)])
def test_servo_gain(lmp, alpha, target_over_sigma):
    """PFC's servo: u = alpha L t (sigma_t - sigma) / (dt sum Kn). With one contact,
    sigma L t = Kn delta, so u = alpha delta (sigma_t / sigma - 1) / dt along inward."""
    delta, kw, length, dt = 1e-6, 5e9, 0.002, 1e-8
    kball = 2 * EC
    kser = kball * kw / (kball + kw)
    sigma = kser * delta / length
    deck = one_disk_on_wall(
        delta, f"kn {kw} ks 0 mu 0 length {length} inward 0 1 servo sigma "
        f"{target_over_sigma * sigma} alpha {alpha} vmax 100 every 1", steps=1)
    th = lmp(deck).thermo()
    assert th["f_w[10]"][0] == pytest.approx(sigma, rel=1e-9)
    assert th["f_w[10]"][-1] == pytest.approx(sigma, rel=1e-9), "the disk is held in place"
    u = alpha * delta * (target_over_sigma - 1) / dt
    assert th["f_w[8]"][-1] == pytest.approx(u, rel=1e-6)
