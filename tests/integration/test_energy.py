"""Undamped bonded specimen: relative drift of the total energy (translational + rotational
kinetic, bond and contact elastic) below 1e-4 over 1e5 steps at 0.5 x the critical time step."""
import math

import pytest

from rockdem_tools.decks import bond_all, header

A = 0.002
NX, NY = 12, 14     # NY even: the hex lattice is periodic in y over NY rows
EC = 1.4e9


def deck(radius_factor, mu, steps):
    h = A * math.sqrt(3) / 2
    return header(boundary="p p p") + f"""
lattice hex {A} origin 0 0 0
region box block 0 {NX * A} 0 {NY * h} -0.5 0.5 units box
create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 8
create_atoms 1 box
set type 1 diameter {A * radius_factor}
set type 1 density/disc 2650
pair_style rock/contact
pair_coeff * * {EC} 2.5 {mu}
bond_style rock/pbond seed 9
bond_coeff 1 {EC} 2.5 1.0 1e15 0 1e15 0
""" + bond_all(0.999 * A, 1.001 * A) + f"""
fix nve all nve/sphere disc
fix 2d all enforce2d
fix ts all rock/timestep
# rotational energy with the disc inertia m R^2 / 2 (compute erotate/sphere assumes spheres)
compute pa all property/atom radius omegaz
variable erot atom 0.25*mass*c_pa[1]*c_pa[1]*c_pa[2]*c_pa[2]
compute er all reduce sum v_erot
variable etot equal ke+c_er+pe
thermo_style custom step ke c_er ebond evdwl pe v_etot
run 0
variable estatic equal pe
variable es equal ${{estatic}}
variable dt equal 0.5*f_ts[1]
timestep ${{dt}}
variable vx atom 1e-3*normal(0,1,4711)
variable vy atom 1e-3*normal(0,1,4712)
variable wz atom 1.0*normal(0,1,4713)
velocity all set v_vx v_vy NULL
set group all omega 0 0 v_wz
# block averages over every step: the Verlet energy fluctuates by O((omega dt)^2) around
# its shadow value, so the drift is read between averaged blocks, not single samples
fix eav all ave/time 1 {steps // 20} {steps // 20} v_etot
thermo_style custom step ke c_er ebond evdwl pe v_etot f_eav
thermo {steps // 20}
thermo_modify format float %.15g
run {steps}
print "ESTATIC ${{es}}"
"""


def drift(res):
    th = res.thermo()
    e = th["f_eav"][1:]       # block averages (the first row is the unaveraged start)
    estatic = float(res.stdout.rsplit("ESTATIC ", 1)[1].split()[0])
    evib = e - estatic        # relative to the vibrational energy, not the stored pre-stress
    d = abs(evib[-1] - evib[0]) / evib[0]
    return d, th


@pytest.mark.parametrize("case,radius_factor,mu", [("bonds only (gapped)", 0.999, 0.5),
                                                   ("precompressed, sticking contacts", 1.00001, 1.0)])
def test_energy_drift_undamped(lmp, case, radius_factor, mu):
    res = lmp(deck(radius_factor, mu, 100000))
    d, th = drift(res)
    print(f"{case}: relative energy drift {d:.2e}")
    assert th["E_bond"].max() > 0.0
    if radius_factor > 1.0:
        assert th["E_vdwl"].min() > 0.0, "contacts must stay closed and carry energy"
    assert d < 1e-4
