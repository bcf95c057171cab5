"""Local damping (fix rock/damping) and the critical time step (fix rock/timestep)."""
import math

import pytest

from rockdem_tools.decks import header, two_disks

R = 1.0e-3
RHO = 2650.0
MASS = RHO * math.pi * R * R


def test_local_damping_under_constant_force(lmp):
    """A free disk pushed by a constant force F along its velocity accelerates at
    (1 - alpha) F / m (the torque branch is covered by the kernel's unit tests)."""
    alpha, force, dt, steps = 0.7, 2.0e-3, 1.0e-5, 1000
    deck = header() + two_disks(R, gap=0.01) + f"""
pair_style rock/contact
pair_coeff * * 1e9 2.5 0.5
velocity d1 set 1e-3 0 0 units box
fix push d1 addforce {force} 0 0
fix damp all rock/damping {alpha}
fix nve all nve/sphere disc
fix 2d all enforce2d
compute v d1 reduce ave vx
timestep {dt}
thermo_style custom step c_v
thermo_modify format float %.15g
thermo {steps}
run {steps}
"""
    th = lmp(deck).thermo()
    t = steps * dt
    assert th["c_v"][-1] == pytest.approx(1e-3 + (1 - alpha) * force / MASS * t, rel=1e-9)


def test_damping_opposes_motion_and_spares_rest(lmp):
    """Force against the velocity is amplified by (1 + alpha); a disk at rest is not damped
    (upstream fix damping/cundall would damp it)."""
    alpha, force, dt = 0.5, 1.0e-3, 1.0e-6
    deck = header() + two_disks(R, gap=0.01) + f"""
pair_style rock/contact
pair_coeff * * 1e9 2.5 0.5
velocity d1 set 1.0 0 0 units box
velocity d2 set 0 0 0 units box
fix pull all addforce -{force} 0 0
fix damp all rock/damping {alpha}
fix nve all nve/sphere disc
fix 2d all enforce2d
compute v1 d1 reduce ave vx
compute v2 d2 reduce ave vx
timestep {dt}
thermo_style custom step c_v1 c_v2
thermo_modify format float %.15g
thermo 1
run 1
"""
    th = lmp(deck).thermo()
    # disk 1 moves against the force: dv = -(1 + alpha) F dt / m
    assert th["c_v1"][-1] == pytest.approx(1.0 - (1 + alpha) * force / MASS * dt, rel=1e-12)
    # disk 2 starts at rest: the first half-kick is undamped
    assert th["c_v2"][-1] < 0.0


def two_disk_dt_deck(factor):
    return header() + two_disks(R) + f"""
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
bond_style rock/pbond
bond_coeff 1 1.4e9 2.5 1.0 1e12 0 1e12 0
create_bonds single/bond 1 1 2
fix ts all rock/timestep safety 0.8
fix nve all nve/sphere disc
fix 2d all enforce2d
run 0
variable dt equal {factor}*f_ts[1]
timestep ${{dt}}
run 10
"""


def critical_dt_two_disks():
    # each disk has one bond; disks exactly 2R apart are not in contact
    kn_bond = 1.4e9          # kn_bar A = Ec t for lambda = 1, equal disks
    ks_bond = kn_bond / 2.5
    kt = kn_bond
    rbar = R
    kr = 1.4e9 / (2 * R) * (2.0 / 3.0) * rbar ** 3 + ks_bond * R * R
    inertia = 0.5 * MASS * R * R
    return min(math.sqrt(MASS / kt), math.sqrt(inertia / kr))


def test_critical_timestep_value_and_report(lmp):
    res = lmp(two_disk_dt_deck(0.5))
    m = [l for l in res.output.splitlines() if l.startswith("rock/timestep: critical time step")]
    assert m, "rock/timestep reports the critical step at setup"
    dtc = float(m[0].split("critical time step")[1].split()[0])
    assert dtc == pytest.approx(critical_dt_two_disks(), rel=1e-5)
    assert "WARNING: Fix rock/timestep" not in res.output


@pytest.mark.parametrize("factor,noted", [(0.9, True), (0.7, False)])
def test_timestep_above_safe_step_is_noted(lmp, factor, noted):
    """safety 0.8: 0.9 x critical is above the safe step and below the critical one: a line in
    the log of every run, not a warning."""
    # the deck's first run (run 0) is at the default step; then two runs at factor x critical
    res = lmp(two_disk_dt_deck(factor) + "run 5\n")
    assert res.output.count("rock/timestep: timestep above the safe step") == (2 if noted else 0)
    assert "WARNING: Fix rock/timestep" not in res.output


def test_timestep_above_critical_step_is_an_error(lmp):
    res = lmp(two_disk_dt_deck(1.1), check=False)
    assert res.returncode != 0
    assert "Fix rock/timestep: timestep" in res.error_message()
    assert "exceeds the critical step" in res.error_message()


def test_run_of_zero_steps_above_critical_is_no_error(lmp):
    """Decks probe f_ts with `run 0` before they set the timestep from it (the direct-shear
    deck after it has made its platen light): no step is taken, so a line, not an error; a
    run of steps at the same timestep is still refused."""
    res = lmp(two_disk_dt_deck(2.0).replace("run 10\n", "run 0\n"))
    assert "timestep above the critical step in a run of 0 steps" in res.output
    res = lmp(two_disk_dt_deck(2.0).replace("run 10\n", "run 0\nrun 1\n"), check=False)
    assert res.returncode != 0
    assert "exceeds the critical step" in res.error_message()


def clump_dt_deck(gap, newton="on"):
    """A rigid two-disk clump (disks 1, 2 at x = 0, 2R) bonded by disk 2 to a free disk 3
    at 4R + gap; rock/timestep on the clump alone (ts) and on all disks (tsall)."""
    return header(newton=newton) + f"""
region box block {-5 * R} {10 * R} {-5 * R} {5 * R} -0.5 0.5 units box
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
create_atoms 1 single 0.0 0.0 0.0 units box
create_atoms 1 single {2 * R} 0.0 0.0 units box
create_atoms 1 single {4 * R + gap} 0.0 0.0 units box
set type 1 diameter {2 * R}
set type 1 density/disc {RHO}
set atom 1*2 mol 1
set atom 3 mol 2
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
bond_style rock/pbond
bond_coeff 1 1.4e9 2.5 1.0 1e12 0 1e12 0
rock/clump all mode existing infile clumps.rigid group clumped
neighbor {0.5 * R} bin
rock/bonds all all 1 gap {2 * gap}
group free subtract all clumped
fix rb clumped rock/rigid damping 0.0 molecule infile clumps.rigid
fix nve free nve/sphere disc
fix 2d all enforce2d
fix ts clumped rock/timestep
fix tsall all rock/timestep
timestep 1e-9
thermo_style custom step f_ts[1] f_tsall[1]
thermo_modify format float %.17g
run 0
"""


def test_critical_timestep_of_a_rigid_clump(lmp):
    """The clump is timed as one body: mass 2m, disc inertia about its centroid 3 m R^2, the
    external bond's translational stiffness and its rotational stiffness about the centroid
    kn I + ks A (2R + gap/2)^2 (the bond's normal passes through the centroid), not per disk."""
    gap = 1e-3 * R
    for np_ranks, newton in ((1, "on"), (2, "on"), (2, "off")):
        th = lmp(clump_dt_deck(gap, newton), np_ranks=np_ranks,
                 subdir=f"clump{np_ranks}{newton}").thermo()
        kn_a = 1.4e9
        ks_a = kn_a / 2.5
        kbend = 1.4e9 / (2 * R) * (2.0 / 3.0) * R ** 3
        a2 = R + 0.5 * gap
        body = min(math.sqrt(2 * MASS / kn_a),
                   math.sqrt(3 * MASS * R * R / (kbend + ks_a * (R + a2) ** 2)))
        disk3 = min(math.sqrt(MASS / kn_a),
                    math.sqrt(0.5 * MASS * R * R / (kbend + ks_a * a2 ** 2)))
        assert th["f_ts[1]"][-1] == pytest.approx(body, rel=1e-12)
        assert th["f_tsall[1]"][-1] == pytest.approx(min(body, disk3), rel=1e-12)
        # the member disk alone would have given the free-disk value (about 2/3 of the body's)
        assert body > 1.3 * disk3


def damped_plate(split):
    """A bonded hex plate pulled apart with damping on every disk, run as one run or split
    in two runs (optionally through a restart file)."""
    from rockdem_tools.decks import bond_all, hex_lattice
    a = 0.002
    lat, h = hex_lattice(a, 16, 21)
    height = 20 * h
    runs = {"none": "run 6000\n",
            "two runs": "run 3000\nrun 3000\n",
            "restart": "run 3000\nwrite_restart mid.restart\n"}[split]
    return header(boundary="f f p") + lat + """
mass 1 1.0
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
bond_style rock/pbond seed 21
bond_coeff 1 1.4e9 2.5 1.0 6.8e6 1.7e6 6.8e6 1.7e6
""" + bond_all(0.999 * a, 1.001 * a) + f"""
region rb block INF INF INF {0.1 * a} INF INF units box
region rt block INF INF {height - 0.1 * a} INF INF INF units box
group bot region rb
group top region rt
group ends union bot top
velocity top set 0 0.2 0 units box
""" + DYN + runs


DYN = """
fix hold ends setforce 0 0 0
fix damp all rock/damping 0.7
fix nve all nve/sphere disc
fix 2d all enforce2d
fix cr all rock/crack
timestep 1e-7
thermo_style custom step f_cr[1] ebond evdwl ke
thermo_modify format float %.17g
thermo 3000
"""


def test_damped_run_continues_exactly(lmp):
    ref = lmp(damped_plate("none"), subdir="one").thermo()
    assert ref["f_cr[1]"][-1] > 0, "the plate must be cracking at the split"
    # a restart is read by a new LAMMPS process, as users do (upstream granular pair styles
    # name their history fix by instance count, so `clear` + read_restart in one process
    # would not find the contact history)
    lmp(damped_plate("restart"), subdir="restart")
    second = "atom_modify map array\nread_restart mid.restart\n" + DYN + "run 3000\n"
    for split, deck in (("two runs", damped_plate("two runs")), ("restart", second)):
        th = lmp(deck, subdir=split.replace(" ", "_")).thermo()
        assert th["f_cr[1]"][-1] == ref["f_cr[1]"][-1], f"{split}: crack count differs"
        # exact for two runs; a restart re-sorts atoms, so sums agree to round-off
        tol = 0.0 if split == "two runs" else 1e-12
        for col in ("E_bond", "E_vdwl", "KinEng"):
            assert th[col][-1] == pytest.approx(ref[col][-1], rel=tol, abs=0), f"{split}: {col}"


@pytest.mark.parametrize("newton,np_ranks", [("on", 1), ("off", 1), ("on", 2), ("off", 2)])
def test_critical_timestep_counts_wall_contacts(lmp, newton, np_ranks):
    """A disk pressed on a rock/wall by an overlap d and touching nothing else: the wall's
    springs set its critical step, sqrt(m / max(kn, ks)) or sqrt(I / (ks a^2)) with the
    contact point a = R - d/2 from the centre, kn and ks the wall's in series with the
    disk's ball stiffness 2 Ec t, (2 Ec t) / kratio (before, a wall contact did not count)."""
    kn, ks, d = 2.8e9, 1.1e9, 1e-6
    res = lmp(header(newton=newton) + f"""
region box block {-5 * R} {5 * R} {-5 * R} {5 * R} -0.5 0.5 units box
create_box 1 box
create_atoms 1 single 0.0 {R - d} 0.0 units box
set type 1 diameter {2 * R}
set type 1 density/disc {RHO}
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
fix w all rock/wall kn {kn} ks {ks} mu 0.5 points {-4 * R} 0 {4 * R} 0
fix nve all nve/sphere disc
fix 2d all enforce2d
fix ts all rock/timestep
timestep 1e-10
run 0
""", np_ranks=np_ranks)
    m = [l for l in res.output.splitlines() if l.startswith("rock/timestep: critical time step")]
    dtc = float(m[0].split("critical time step")[1].split()[0])
    a = R - 0.5 * d
    series = lambda p, q: p * q / (p + q)
    kne, kse = series(2 * 1.4e9, kn), series(2 * 1.4e9 / 2.5, ks)
    expect = min(math.sqrt(MASS / max(kne, kse)), math.sqrt(0.5 * MASS * R * R / (kse * a * a)))
    assert expect < 1e-5    # finite: without the wall the disk has no stiffness at all
    assert dtc == pytest.approx(expect, rel=1e-5)
