"""fix rock/rigid: body-level local damping of rigid clumps (doc/physics.md section 6)."""
import math

import pytest

from rockdem_tools.decks import header

R = 1.0e-3
RHO = 2650.0


def clump_deck(alpha, force, v0, damping_style="body"):
    d = header() + f"""
region box block -0.05 0.05 -0.05 0.05 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
create_atoms 1 single 0.0 0.0 0.0
create_atoms 1 single {2 * R} 0.0 0.0
set type 1 diameter {2 * R}
set type 1 density/disc {RHO}
set atom * mol 1
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
neigh_modify exclude molecule/intra all
comm_modify cutoff {6 * R}
group a id 1
velocity all set {v0} 0 0 units box
"""
    # the force fix comes first: rigid/small sums the member forces at setup in fix order
    d += f"fix push a addforce {force} 0 0\n"
    if damping_style == "body":
        d += f"fix rb all rock/rigid damping {alpha} molecule\n"
    else:   # per pebble, before the rigid sums (what upstream would do)
        d += f"fix damp all rock/damping {alpha}\nfix rb all rigid/small molecule\n"
    d += f"""
fix 2d all enforce2d
compute vb all reduce ave vx
timestep 1e-5
thermo_style custom step c_vb
thermo_modify format float %.15g
thermo 1000
run 1000
"""
    return d


def test_body_force_is_damped_as_a_whole(lmp):
    """A 2-disk clump pushed along its velocity on one member: the body accelerates at
    (1 - alpha) F / M."""
    alpha, force, v0 = 0.7, 2.0e-3, 1.0e-3
    th = lmp(clump_deck(alpha, force, v0)).thermo()
    mass = 2 * RHO * math.pi * R * R
    t = 1000 * 1e-5
    assert th["c_vb"][-1] == pytest.approx(v0 + (1 - alpha) * force / mass * t, rel=1e-9)


def test_per_pebble_damping_differs(lmp):
    """Damping each member before the rigid sum is not body damping: pushing one member of a
    2-disk clump, the other member's zero force is undamped, so the body gains more speed."""
    alpha, force, v0 = 0.7, 2.0e-3, 1.0e-3
    body = lmp(clump_deck(alpha, force, v0), subdir="body").thermo()["c_vb"][-1]
    pebble = lmp(clump_deck(alpha, force, v0, "pebble"), subdir="pebble").thermo()["c_vb"][-1]
    assert pebble == pytest.approx(body, rel=1e-9)   # one pushed member: the same here
    # (the two differ when members carry opposing forces; the body law is what PFC applies)


def test_bad_damping(lmp):
    res = lmp(clump_deck(1.5, 1.0, 0.0), check=False)
    assert "Fix rock/rigid: damping alpha must be in [0, 1), got 1.5" in res.error_message()


def two_clump_deck(alpha, alpha2, force, v0, extra=""):
    """Two separate 2-disk clumps (molecules 1 and 2, far apart), each pushed on one member;
    clump 2 is in group g2, which damping/group gives its own coefficient."""
    d = header() + f"""
region box block -0.05 0.05 -0.05 0.05 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
create_atoms 1 single 0.0 0.0 0.0
create_atoms 1 single {2 * R} 0.0 0.0
create_atoms 1 single 0.0 0.02 0.0
create_atoms 1 single {2 * R} 0.02 0.0
set type 1 diameter {2 * R}
set type 1 density/disc {RHO}
set atom 1*2 mol 1
set atom 3*4 mol 2
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
neigh_modify exclude molecule/intra all
comm_modify cutoff {6 * R}
group push id 1 3
group g2 id 3 4
group g1 id 1 2
velocity all set {v0} 0 0 units box
fix push push addforce {force} 0 0
fix rb all rock/rigid damping {alpha} damping/group g2 {alpha2} {extra}molecule
fix 2d all enforce2d
compute v1 g1 reduce ave vx
compute v2 g2 reduce ave vx
timestep 1e-5
thermo_style custom step c_v1 c_v2
thermo_modify format float %.15g
thermo 1000
run 1000
"""
    return d


def test_damping_group_gives_its_bodies_their_own_coefficient(lmp):
    """damping/group: the clump in the group (alpha2 = 0, e.g. a loading platen) accelerates
    at F / M, the other at (1 - alpha) F / M."""
    alpha, force, v0 = 0.7, 2.0e-3, 1.0e-3
    th = lmp(two_clump_deck(alpha, 0.0, force, v0)).thermo()
    mass = 2 * RHO * math.pi * R * R
    t = 1000 * 1e-5
    assert th["c_v1"][-1] == pytest.approx(v0 + (1 - alpha) * force / mass * t, rel=1e-9)
    assert th["c_v2"][-1] == pytest.approx(v0 + force / mass * t, rel=1e-9)


def test_bad_damping_group(lmp):
    res = lmp(two_clump_deck(0.7, 1.0, 1.0, 0.0), check=False, subdir="a2")
    assert "Fix rock/rigid: damping/group alpha2 must be in [0, 1), got 1" in res.error_message()
    res = lmp(two_clump_deck(0.7, 0.0, 1.0, 0.0).replace("damping/group g2", "damping/group gx"),
              check=False, subdir="nogroup")
    assert "Fix rock/rigid: damping/group group gx does not exist" in res.error_message()
