"""fix rock/wall: wall force bookkeeping, motion modes, contacts across a vertex, servo
control, MPI/newton/restart equivalence and bad input."""
import math

import numpy as np
import pytest

from rockdem_tools.decks import header
from rockdem_tools.wall_decks import (EC, R, confined_dynamics, confined_specimen,
                                      disks_between_platens)


def test_wall_force_equals_sum_of_contact_forces(lmp):
    th = lmp(disks_between_platens() + "run 1500\n").thermo()
    wall = np.column_stack([th["f_floor[1]"] + th["f_top[1]"], th["f_floor[2]"] + th["f_top[2]"]])
    disks = np.column_stack([th["c_fsum[1]"], th["c_fsum[2]"]])
    scale = np.abs(wall).max()
    # the small disk touches neither wall
    assert scale > 0 and th["f_top[9]"][-1] == 2 and th["f_floor[9]"][-1] == 2
    # the disks feel exactly the opposite of what the walls feel (pair forces cancel)
    err = np.abs(wall + disks).max() / scale
    print(f"wall force vs contact sum: {err:.2e}")
    assert err < 1e-12
    # the platen pushes down: force of the disks on it is upward, stress compression positive
    assert th["f_top[2]"][-1] > 0 and th["f_top[10]"][-1] > 0


def test_velocity_ramp_moves_the_wall_exactly(lmp):
    th = lmp(disks_between_platens() + "run 1000\n").thermo()
    dt, n, ramp = 2e-8, 1000, 100
    # ramp: v k / N on step k <= N, then v
    moved = dt * (sum(k / ramp for k in range(1, ramp + 1)) + (n - ramp))
    assert th["f_top[6]"][-1] == pytest.approx(-0.01 * moved, rel=1e-12)
    assert th["f_top[7]"][-1] == pytest.approx(0.003)
    assert th["f_top[8]"][-1] == pytest.approx(-0.01)
    assert th["Step"][1] == 100
    assert th["f_top[8]"][1] == pytest.approx(-0.01)


def test_variable_velocity(lmp):
    deck = disks_between_platens().replace(
        "velocity 0.003 -0.01 ramp 100", "variable v_vx v_vy") + """
variable vx equal 0.0
variable vy equal -2e4*time
run 1000
"""
    deck = deck.replace("fix top all", "variable vx equal 0.0\nvariable vy equal -2e4*time\nfix top all", 1)
    th = lmp(deck).thermo()
    t = 1000 * 2e-8
    # v = -2e4 t evaluated at step k (time k dt): displacement = -2e4 dt^2 sum(k)
    expected = -2e4 * 2e-8 * 2e-8 * sum(range(1, 1001))
    assert th["f_top[6]"][-1] == pytest.approx(expected, rel=1e-9)
    assert th["f_top[8]"][-1] == pytest.approx(-2e4 * t, rel=1e-9)


@pytest.mark.parametrize("bend_deg", [0.0, 5.0])
def test_sliding_across_a_vertex_is_continuous(lmp, bend_deg):
    """A disk slides at constant overlap along a two-segment wall (straight, or bent down by 5
    degrees: its centre follows the offset path, an arc around the vertex): one contact all
    the way, the force never jumps by more than 1 %."""
    th_ = math.radians(bend_deg)
    delta = 1.0e-6
    h = R - delta
    v = 5.0
    s0 = -0.00200013   # off the vertex: the joint is crossed between two steps
    c, s = math.cos(th_), math.sin(th_)
    hth = h * th_
    # path position relative to the start point (s0, h), as a function of time
    S = f"({s0}+{v}*time)"
    xs = (f"({S}<0)*{S} + ({S}>=0)*({S}<={hth})*({h}*sin({S}/{h})) + "
          f"({S}>{hth})*({h * s}+({S}-{hth})*{c})")
    ys = (f"({S}<0)*{h} + ({S}>=0)*({S}<={hth})*({h}*cos({S}/{h})) + "
          f"({S}>{hth})*({h * c}-({S}-{hth})*{s})")
    vxs = f"({S}<0)*{v} + ({S}>=0)*({S}<={hth})*({v}*cos({S}/{h})) + ({S}>{hth})*{v * c}"
    vys = f"({S}>=0)*({S}<={hth})*(-{v}*sin({S}/{h})) + ({S}>{hth})*{-v * s}"
    deck = header() + f"""
region box block -0.02 0.02 -0.02 0.02 -0.5 0.5
create_box 1 box
create_atoms 1 single {s0} {h} 0
set type 1 diameter {2 * R}
set type 1 density/disc 2650
pair_style rock/contact
pair_coeff * * {EC} 2.5 0.5
fix w all rock/wall kn {2 * EC} ks {EC} mu 0.5 points -0.01 0 0 0 {0.01 * c} {-0.01 * s}
variable dx equal "{xs} - {s0}"
variable dy equal "{ys} - {h}"
variable vx equal "{vxs}"
variable vy equal "{vys}"
fix mv all move variable v_dx v_dy NULL v_vx v_vy NULL
timestep 1e-7
variable fmag equal sqrt(f_w[1]^2+f_w[2]^2)
thermo_style custom step f_w[9] v_fmag
thermo_modify format float %.15g
thermo 1
run 8000
"""
    th = lmp(deck).thermo()
    nc, fm = th["f_w[9]"][5:], th["v_fmag"][5:]
    assert nc.min() == 1 and nc.max() == 1, "exactly one contact across the vertex"
    jump = np.abs(np.diff(fm)).max() / fm.mean()
    print(f"bend {bend_deg}: max force jump {jump:.2e} of the mean force")
    assert jump < 0.01




def test_servo_holds_confining_stress(lmp):
    sigma3, vmax = 1.0e6, 0.5
    th = lmp(confined_specimen(sigma3=sigma3, vmax=vmax)).thermo()
    sl, sr = th["f_left[10]"], th["f_right[10]"]
    axial = 0.5 * (th["f_top[10]"] + th["f_bot[10]"])
    assert axial[-1] > 3 * sigma3, "the axial load must well exceed the confinement"
    settled = th["Step"] >= 3000
    err = max(np.abs(sl[settled] / sigma3 - 1).max(), np.abs(sr[settled] / sigma3 - 1).max())
    first = np.argmax(sl >= sigma3)
    overshoot = max(sl[first:].max(), sr[first:].max()) / sigma3 - 1
    vm = max(np.abs(th["f_left[7]"]).max(), np.abs(th["f_right[7]"]).max())
    print(f"servo: max rel err after settling {err:.2e}, overshoot {overshoot:.2e}, "
          f"max |v| {vm:.3g} (vmax {vmax}), axial {axial[-1]:.3g}")
    assert err < 0.01
    assert overshoot < 0.05
    assert vm <= vmax * (1 + 1e-12)


def wall_forces(th):
    return np.column_stack([th[k] for k in ("f_left[1]", "f_right[1]", "f_top[2]", "f_bot[2]")])


@pytest.fixture(scope="module")
def wall_reference(tmp_path_factory):
    from conftest import run_lammps
    return run_lammps(confined_specimen(steps=1000), tmp_path_factory.mktemp("wallref")).thermo()


@pytest.mark.parametrize("newton,nranks", [("off", 1), ("on", 2), ("off", 2)])
def test_wall_forces_same_on_any_rank_count_and_newton(lmp, wall_reference, newton, nranks):
    th = lmp(confined_specimen(newton=newton, steps=1000), np_ranks=nranks).thermo()
    ref = wall_forces(wall_reference)
    assert np.abs(ref[-1]).min() > 0, "every wall carries load"
    np.testing.assert_allclose(wall_forces(th), ref, rtol=1e-8, atol=1e-8 * np.abs(ref).max())


@pytest.mark.parametrize("nranks", [1, 2])
def test_wall_restart_continues(lmp, wall_reference, nranks):
    first = confined_specimen(steps=500).replace("run 500\n", "run 500\nwrite_restart w.restart\n")
    lmp(first, np_ranks=nranks, subdir="wr")
    second = ("atom_modify map array\nread_restart w.restart\n"
              + confined_dynamics(1.0e6, 0.03, 0.5) + "run 500\n")
    th = lmp(second, np_ranks=nranks, subdir="wr").thermo()
    ref = wall_forces(wall_reference)
    np.testing.assert_allclose(wall_forces(th)[-1], ref[-1], rtol=1e-8)
    assert th["v_gap"][-1] == pytest.approx(wall_reference["v_gap"][-1], rel=1e-12)


WALL_ERRORS = [
    ("zero-length", "points 0 0 0 0", r"Fix rock/wall points: segment 1 has zero length"),
    ("one-point", "points 0 0", r"Fix rock/wall points: need at least 2 points"),
    ("no-points", "velocity 0 1", r"Fix rock/wall: the points keyword \(the polyline\) is required"),
    ("kn-negative", "points 0 0 1 0 kn -1", r"Fix rock/wall: kn must be > 0, got -1"),
    ("ks-negative", "points 0 0 1 0 ks -1", r"Fix rock/wall: ks must be >= 0, got -1"),
    ("mu-negative", "points 0 0 1 0 mu -0.1", r"Fix rock/wall: mu must be >= 0, got -0.1"),
    ("no-kn", "points 0 0 1 0", r"Fix rock/wall: the kn keyword is required"),
    ("servo-no-sigma", "points 0 0 1 0 servo vmax 1", r"Fix rock/wall servo: the target stress 'sigma' is required"),
    ("servo-no-vmax", "points 0 0 1 0 servo sigma 1e6", r"Fix rock/wall servo: 'vmax' \(> 0\) is required"),
    ("servo-vmax-zero", "points 0 0 1 0 servo sigma 1e6 vmax 0", r"Fix rock/wall servo: vmax must be > 0, got 0"),
    ("servo-alpha", "points 0 0 1 0 servo sigma 1e6 vmax 1 alpha 1.5", r"Fix rock/wall servo: alpha must be in \(0, 1\], got 1.5"),
    ("ramp-negative", "points 0 0 1 0 velocity 0 1 ramp -5", r"Fix rock/wall: ramp must be >= 0 steps, got -5"),
    ("ramp-no-velocity", "points 0 0 1 0 ramp 5", r"Fix rock/wall: ramp applies to the velocity mode only"),
    ("unknown-keyword", "points 0 0 1 0 wobble 3", r"Fix rock/wall: unknown keyword 'wobble'"),
    ("variable-bad", "points 0 0 1 0 variable vx NULL", r"Fix rock/wall variable: expected v_name or NULL, got 'vx'"),
    ("variable-missing", "points 0 0 1 0 variable v_nope NULL", r"Fix rock/wall variable: nope is not an equal-style variable"),
    ("inward-zero", "points 0 0 1 0 inward 0 0", r"Fix rock/wall: inward direction must not be zero"),
    ("length-zero", "points 0 0 1 0 length 0", r"Fix rock/wall: length must be > 0, got 0"),
]


@pytest.mark.parametrize("args,pattern", [(a, p) for _, a, p in WALL_ERRORS],
                         ids=[n for n, _, _ in WALL_ERRORS])
def test_wall_bad_input(lmp, args, pattern):
    import re
    kn = "" if "kn" in args or args.startswith("velocity") or args == "points 0 0 1 0" else "kn 1e9 "
    deck = header() + f"""
region box block -0.02 0.02 -0.02 0.02 -0.5 0.5
create_box 1 box
create_atoms 1 single 0 0.005 0
set type 1 diameter {2 * R}
set type 1 density/disc 2650
pair_style rock/contact
pair_coeff * * {EC} 2.5 0.5
fix w all rock/wall {kn}{args}
fix nve all nve/sphere disc
run 1
"""
    res = lmp(deck, check=False, timeout=60)
    assert res.returncode != 0
    msg = res.error_message()
    assert msg is not None and re.search(pattern, msg), msg


def test_ramp_is_not_restarted_by_a_second_run(lmp):
    th = lmp(disks_between_platens() + "run 50\nrun 50\n").thermo()
    # ramp of 100 steps from the first run: at step 100 the wall is at full speed
    assert th["f_top[8]"][-1] == pytest.approx(-0.01)
