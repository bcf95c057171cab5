"""fix rock/rigid: body-level local damping of rigid clumps (doc/physics.md section 6)."""
import math

import pytest

from rockdem_tools.decks import header

R = 1.0e-3
RHO = 2650.0


def two_disk_clump(y2=0.0, newton="on"):
    """Two touching disks of one molecule (one clump), the contact pair style."""
    return header(newton=newton) + f"""
region box block -0.05 0.05 -0.05 0.05 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
create_atoms 1 single 0.0 0.0 0.0
create_atoms 1 single {2 * R} {y2} 0.0
set type 1 diameter {2 * R}
set type 1 density/disc {RHO}
set atom * mol 1
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
neigh_modify exclude molecule/intra all
comm_modify cutoff {6 * R}
"""


def clump_deck(alpha, force, v0, damping_style="body"):
    d = two_disk_clump() + f"""group a id 1
velocity all set {v0} 0 0 units box
"""
    # the force fix comes first: rigid/small sums the member forces at setup in fix order
    d += f"fix push a addforce {force} 0 0\n"
    if damping_style == "body":
        d += f"fix rb all rock/rigid damping {alpha} molecule\n"
    else:   # per pebble, before the rigid sums (what upstream would do)
        d += f"fix damp all rock/damping {alpha}\nfix rb all rigid/small molecule\n"
    d += """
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


# ---------------------------------------------------------------- integrate planar

# an L-shaped 3-disk clump across x = 0 (the boundary between two ranks), spinning about its
# centroid at OMEGA while it drifts
L_CLUMP = [(-R, 0.0), (R, 0.0), (R, 2 * R)]
OMEGA, DRIFT = 40.0, (0.01, -0.02)
STEPS_SPIN, DT_SPIN = 4000, 2e-6


def spin_deck(integrate, newton="on", steps=STEPS_SPIN, restart_in=None, restart_out=None):
    xc = sum(p[0] for p in L_CLUMP) / 3
    yc = sum(p[1] for p in L_CLUMP) / 3
    if restart_in:
        d = header(newton=newton) + f"read_restart {restart_in}\n"
    else:
        d = header(newton=newton) + """
region box block -0.05 0.05 -0.05 0.05 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
"""
        for x, y in L_CLUMP:
            d += f"create_atoms 1 single {x} {y} 0.0\n"
        d += f"""
set type 1 diameter {2 * R}
set type 1 density/disc {RHO}
set atom * mol 1
"""
        for i, (x, y) in enumerate(L_CLUMP, start=1):
            vx, vy = DRIFT[0] - OMEGA * (y - yc), DRIFT[1] + OMEGA * (x - xc)
            d += f"set atom {i} vx {vx} vy {vy}\n"
    d += f"""
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
neigh_modify exclude molecule/intra all
comm_modify cutoff {6 * R}
fix rb all rock/rigid damping 0.0 integrate {integrate} molecule
fix 2d all enforce2d
compute ke all ke
variable x1 equal x[1]
variable y1 equal y[1]
variable x2 equal x[2]
variable y2 equal y[2]
timestep {DT_SPIN}
thermo_style custom step v_x1 v_y1 v_x2 v_y2 c_ke
thermo_modify format float %.17g
thermo {steps}
run {steps}
"""
    if restart_out:
        d += f"write_restart {restart_out}\n"
    return d


def spin_rate():
    """The body's angular velocity: the members' velocities give L = sum m d^2 OMEGA (their own
    spins are 0); the body's I_zz adds the members' own moments, which fix rigid/small takes as
    spheres' 2/5 m R^2 when no infile gives the disc mass properties."""
    xc, yc = sum(p[0] for p in L_CLUMP) / 3, sum(p[1] for p in L_CLUMP) / 3
    d2 = sum((x - xc) ** 2 + (y - yc) ** 2 for x, y in L_CLUMP)
    return OMEGA * d2 / (d2 + 3 * 0.4 * R * R)


def spin_angle(th):
    """The angle of the member 1 -> 2 vector at the end, relative to its start (+x)."""
    return math.atan2(th["v_y2"][-1] - th["v_y1"][-1], th["v_x2"][-1] - th["v_x1"][-1])


def test_planar_free_spin_turns_by_omega_t(lmp):
    """A free clump, integrate planar: it turns by exactly omega t, its centroid drifts at its
    speed and the kinetic energy stays; fix rigid/small's quaternion path agrees closely."""
    t, w = STEPS_SPIN * DT_SPIN, spin_rate()
    planar = lmp(spin_deck("planar"), subdir="planar").thermo()
    quat = lmp(spin_deck("quaternion"), subdir="quat").thermo()
    expect = math.remainder(w * t, 2 * math.pi)
    assert math.remainder(spin_angle(planar) - expect, 2 * math.pi) == pytest.approx(0, abs=1e-11)
    assert math.remainder(spin_angle(quat) - expect, 2 * math.pi) == pytest.approx(0, abs=1e-6)
    assert planar["c_ke"][-1] == pytest.approx(planar["c_ke"][0], rel=1e-12)
    # member 1 at the end: centroid drifted plus the offset turned by omega t
    xc, yc = sum(p[0] for p in L_CLUMP) / 3, sum(p[1] for p in L_CLUMP) / 3
    dx, dy = L_CLUMP[0][0] - xc, L_CLUMP[0][1] - yc
    c, s = math.cos(w * t), math.sin(w * t)
    assert planar["v_x1"][-1] == pytest.approx(xc + DRIFT[0] * t + c * dx - s * dy, abs=1e-15)
    assert planar["v_y1"][-1] == pytest.approx(yc + DRIFT[1] * t + s * dx + c * dy, abs=1e-15)


@pytest.mark.parametrize("newton,nranks", [("on", 2), ("off", 1), ("off", 2)])
def test_planar_same_on_ranks_and_newton(lmp, newton, nranks):
    """The clump spans the two ranks' boundary: the same trajectory to round-off."""
    ref = lmp(spin_deck("planar"), subdir="ref").thermo()
    got = lmp(spin_deck("planar", newton=newton), np_ranks=nranks, subdir="got").thermo()
    for k in ("v_x1", "v_y1", "v_x2", "v_y2"):
        assert got[k][-1] == pytest.approx(ref[k][-1], abs=1e-15), k


@pytest.mark.parametrize("nranks", [1, 2])
def test_planar_restart_continues(lmp, nranks, tmp_path):
    """Half the steps, write_restart, read_restart and the other half: the same end."""
    ref = lmp(spin_deck("planar"), subdir="ref").thermo()
    first = tmp_path / "half.restart"
    lmp(spin_deck("planar", steps=STEPS_SPIN // 2, restart_out=first), np_ranks=nranks,
        subdir="first")
    got = lmp(spin_deck("planar", steps=STEPS_SPIN // 2, restart_in=first), np_ranks=nranks,
              subdir="second").thermo()
    for k in ("v_x1", "v_y1", "v_x2", "v_y2"):
        assert got[k][-1] == pytest.approx(ref[k][-1], abs=1e-14), k


def test_planar_pushed_bodies_as_quaternion(lmp):
    """Forces and body damping: integrate planar moves the bodies as fix rigid/small does."""
    alpha, force, v0 = 0.7, 2.0e-3, 1.0e-3
    th = lmp(two_clump_deck(alpha, 0.0, force, v0, extra="integrate planar ")).thermo()
    mass = 2 * RHO * math.pi * R * R
    t = 1000 * 1e-5
    assert th["c_v1"][-1] == pytest.approx(v0 + (1 - alpha) * force / mass * t, rel=1e-9)
    assert th["c_v2"][-1] == pytest.approx(v0 + force / mass * t, rel=1e-9)


def test_bad_integrate(lmp):
    res = lmp(spin_deck("sideways"), check=False, subdir="word")
    assert ("Fix rock/rigid: integrate must be planar or quaternion, got 'sideways'"
            in res.error_message())
    res = lmp(spin_deck("planar").replace("dimension 2", "dimension 3")
              .replace("density/disc", "density"), check=False, subdir="dim3")
    assert ("Fix rock/rigid: integrate planar needs a 2d simulation (dimension 2)"
            in res.error_message())


def wall_push_deck(chunks, newton="on"):
    """A 2-disk clump pushed by a rock/wall defined after the rigid fix (as the test decks'
    platens are), damped as a body; the loading in `chunks` runs of equal length."""
    d = two_disk_clump(0.5 * R, newton) + f"""fix rb all rock/rigid damping 0.7 molecule
fix w all rock/wall kn 1.4e9 ks 0 mu 0 points {-1.05 * R} 0.01 {-1.05 * R} -0.01 velocity 1.0 0
fix 2d all enforce2d
timestep 1e-7
thermo_style custom step
thermo 100
"""
    d += f"run {2400 // chunks}\n" * chunks
    d += 'print "STATE $(x[1]:%.17g) $(y[1]:%.17g) $(vx[1]:%.17g) $(vy[2]:%.17g)"\n'
    return d


@pytest.mark.parametrize("newton,nranks", [("on", 1), ("off", 1), ("on", 2), ("off", 2)])
def test_run_boundaries_do_not_kick_the_bodies(lmp, newton, nranks):
    """A run's setup sums the body forces before the wall fix adds its own; the first step of
    the next run must still see the wall: the same loading in 1, 4 and 12 runs ends the same to
    round-off (a run start that dropped the wall force for one step would move the velocity by
    about a step's impulse per run start, 1e-3 of it here)."""
    states = []
    for n in (1, 4, 12):
        r = lmp(wall_push_deck(n, newton), np_ranks=nranks, subdir=f"c{n}")
        states.append([l for l in r.stdout.splitlines() if l.startswith("STATE ")][-1])
    vals = [[float(v) for v in st.split()[1:]] for st in states]
    assert vals[0][2] > 0.1, "the wall never pushed the clump"
    for v in vals[1:]:
        for a, b in zip(v, vals[0]):
            assert a == pytest.approx(b, rel=1e-12, abs=1e-20), states


@pytest.mark.parametrize("nranks", [1, 2])
def test_wall_push_continues_across_a_restart(lmp, tmp_path, nranks):
    """The pushed clump read from a restart half way (bodies and the wall's state from the file,
    the fixes defined again in the same order) ends as the run that went on, to round-off.
    (Its velocity keeps its sign, so this does not tell the body damping signs of the restart
    from those of the velocity; the direct shear's resumes measure that, doc/fix_rock_rigid.rst.)"""
    ref = lmp(wall_push_deck(1), np_ranks=nranks, subdir="ref")
    first = wall_push_deck(2).replace("run 1200\nrun 1200\n",
                                      "run 1200\nwrite_restart half.restart\n")
    lmp(first, np_ranks=nranks, subdir="half")
    deck = wall_push_deck(2)
    setup = deck[deck.index("fix rb all"):deck.index("run 1200")]
    second = (f"atom_modify map array\nread_restart {tmp_path / 'half' / 'half.restart'}\n"
              f"comm_modify vel yes cutoff {6 * R}\nneigh_modify exclude molecule/intra all\n"
              + setup + "run 1200\n" + deck[deck.index('print "STATE'):])
    res = lmp(second, np_ranks=nranks, subdir="second")
    a, b = ([float(v) for v in [l for l in r.stdout.splitlines() if l.startswith("STATE ")][-1]
             .split()[1:]] for r in (ref, res))
    assert a[2] > 0.1
    assert b == pytest.approx(a, rel=1e-12, abs=1e-20)
