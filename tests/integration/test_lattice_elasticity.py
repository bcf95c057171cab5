"""Bonded hexagonal lattice of equal just-touching disks: measured 2D E and nu against
E = 2 sqrt(3) kn (kn + ks) / [t (3 kn + ks)], nu = (kn - ks) / (3 kn + ks), where kn, ks are
the summed contact and bond springs in compression (kn = Kn + kn_bar A, ks = Ks + ks_bar A)
and the bond springs alone in tension (the contacts open). Within 2 %.

Set-up: periodic in x, the top and bottom rows move rigidly in y (free in x), so the lattice is
in the homogeneous state eps_xx = 0, eps_yy = eps; the stress is read in the middle third from
compute stress/atom. Then C11 = sig_yy / eps, C12 = sig_xx / eps and, for a 2D isotropic body,
nu = C12 / C11, E = C11 (1 - nu^2).
"""
import math

import pytest

from rockdem_tools.decks import bond_all, header, hex_lattice

A = 0.002            # disk diameter = lattice spacing
NX, NY = 24, 37
EC = 1.4e9
KRATIO = 2.5
DT = 1.0e-7
STRAIN = 2.0e-4


def run_lattice(lmp, sign, newton="on", nranks=1):
    lat, h = hex_lattice(A, NX, NY)
    height = (NY - 1) * h
    rate = sign * STRAIN / (20000 * DT)
    deck = header(newton=newton, boundary="p f p") + lat + f"""
pair_style rock/contact
pair_coeff * * {EC} {KRATIO} 10.0
bond_style rock/pbond seed 3
bond_coeff 1 {EC} {KRATIO} 1.0 1e15 0 1e15 0
""" + bond_all(0.999 * A, 1.001 * A) + f"""region rbot block INF INF INF {0.1 * A} INF INF units box
region rtop block INF INF {height - 0.1 * A} INF INF INF units box
region rmid block INF INF {height / 3} {2 * height / 3} INF INF units box
group bot region rbot
group top region rtop
group mid region rmid
fix nve all nve/sphere disc
fix 2d all enforce2d
fix damp all rock/damping 0.7
fix sb bot setforce NULL 0 NULL
fix st top setforce NULL 0 NULL
fix ts all rock/timestep
variable vy atom {rate}*y
velocity all set NULL v_vy NULL units box
velocity bot set NULL 0 NULL units box
compute s all stress/atom NULL virial
compute smid mid reduce sum c_s[1] c_s[2]
compute ytop top reduce ave y
compute ybot bot reduce ave y
variable nmid equal count(mid)
variable gap equal c_ytop-c_ybot
timestep {DT}
thermo_style custom step v_gap c_smid[1] c_smid[2] v_nmid f_st[2] f_ts[2]
thermo 1000
run 20000
velocity top set NULL 0 NULL units box
run 15000
"""
    res = lmp(deck, np_ranks=nranks, subdir=f"lat{sign}{newton}{nranks}")
    th = res.thermo()
    gap0 = height
    eps = (th["v_gap"][-1] - gap0) / gap0
    cell = A * A * math.sqrt(3) / 2
    area = th["v_nmid"][-1] * cell
    sxx = th["c_smid[1]"][-1] / area
    syy = th["c_smid[2]"][-1] / area
    sb = -th["f_st[2]"][-1] / (NX * A)     # boundary check, tension positive
    return eps, sxx, syy, sb


def expected(kn, ks, t=1.0):
    e = 2 * math.sqrt(3) * kn * (kn + ks) / (t * (3 * kn + ks))
    nu = (kn - ks) / (3 * kn + ks)
    return e, nu


@pytest.mark.parametrize("sign", [-1, 1], ids=["compression", "tension"])
def test_hex_lattice_modulus_and_poisson(lmp, sign):
    eps, sxx, syy, sb = run_lattice(lmp, sign)
    assert eps == pytest.approx(sign * STRAIN, rel=0.02)
    c11 = syy / eps
    c12 = sxx / eps
    nu = c12 / c11
    e = c11 * (1 - nu * nu)
    kbond = EC * 1.0      # kn_bar A = Ec / (2R) * 2 R t
    kcont = EC * 1.0      # Kn = t Ec for equal balls
    kn = kbond + (kcont if sign < 0 else 0.0)
    e_exp, nu_exp = expected(kn, kn / KRATIO)
    assert e == pytest.approx(e_exp, rel=0.02), f"E {e:.4g} vs {e_exp:.4g}"
    assert nu == pytest.approx(nu_exp, rel=0.02), f"nu {nu:.4f} vs {nu_exp:.4f}"
    print(f"lattice {sign:+d}: E {e:.5g} (exp {e_exp:.5g}, {e / e_exp - 1:+.2%}), nu {nu:.5f} (exp {nu_exp:.5f}, {nu / nu_exp - 1:+.2%})")
    # the boundary force agrees with the interior stress
    assert sb == pytest.approx(syy, rel=0.02)
