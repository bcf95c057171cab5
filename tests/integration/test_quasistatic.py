"""fix rock/quasistatic: the speed factor rises while a bonded block is loaded elastically
(in equilibrium) and stays within its bounds; the force ratio is the same on 1 and 2 ranks,
newton on and off; a restart continues the factor; bad input is a clear error."""
import math

import numpy as np
import pytest

from rockdem_tools.decks import header
from rockdem_tools.wall_decks import A, EC, R, bonded_hex_block

NX, NY = 8, 10


def deck(newton="on", steps=6000, qs="100 ratio 1e-2 max 8", extra_end=""):
    h = A * math.sqrt(3) / 2
    top = (NY - 1) * h + R
    right = (NX - 0.5) * A + R
    return header(newton=newton) + bonded_hex_block(NX, NY) + f"""
variable vb equal 0.01*f_qs
variable vt equal -0.01*f_qs
fix bot all rock/wall kn {2 * EC} ks 0 mu 0 points {-2 * A} {-R} {right + 2 * A} {-R} variable NULL v_vb
fix top all rock/wall kn {2 * EC} ks 0 mu 0 points {right + 2 * A} {top} {-2 * A} {top} variable NULL v_vt
fix qs all rock/quasistatic {qs}
fix damp all rock/damping 0.7
fix nve all nve/sphere disc
fix 2d all enforce2d
timestep 1e-7
thermo_style custom step f_qs f_qs[2] f_qs[3] f_top[10]
thermo_modify format float %.15g
thermo 100
run {steps}
{extra_end}"""


def test_factor_rises_in_equilibrium_within_its_bounds(lmp):
    th = lmp(deck(steps=15000)).thermo()
    f, ratio, checks = th["f_qs"], th["f_qs[2]"], th["f_qs[3]"]
    assert checks[-1] == 150
    assert f.min() >= 1.0 and f.max() <= 8.0
    # the first contact with the platens is violent (ratio near 1): the base speed
    assert f[1] == 1.0 and ratio[1] > 0.1
    # an elastic bonded block, once seated, is near equilibrium: the factor climbs to its cap
    # and the ratio keeps falling as the load builds
    assert f[-1] == 8.0, f
    assert (ratio[-10:] > 0).all() and (ratio[-10:] < 5e-3).all()
    # a factor change follows the rule: x up below ratio/2, x down above ratio
    for a, b, r in zip(f[:-1], f[1:], ratio[1:]):
        if r > 1e-2:
            assert math.isclose(b, max(1.0, 0.5 * a), rel_tol=1e-12)
        elif r < 5e-3:
            assert math.isclose(b, min(8.0, 1.25 * a), rel_tol=1e-12)
        else:
            assert math.isclose(b, a, rel_tol=1e-12)
    # the platens load the block: the axial stress grows
    assert th["f_top[10]"][-1] > 0


@pytest.mark.parametrize("newton,nranks", [("off", 1), ("on", 2), ("off", 2)])
def test_same_on_any_rank_count_and_newton(lmp, newton, nranks):
    # the same state on any layout: the first checks agree to round-off (later the net forces,
    # small differences of large ones, let the runs drift apart)
    ref = lmp(deck(steps=500), subdir="ref").thermo()
    got = lmp(deck(newton=newton, steps=500), np_ranks=nranks,
              subdir=f"{newton}{nranks}").thermo()
    assert (ref["f_qs[2]"][1:] > 0).all()
    assert np.allclose(got["f_qs[2]"], ref["f_qs[2]"], rtol=1e-6, atol=1e-12)
    assert (got["f_qs"] == ref["f_qs"]).all()


def test_restart_continues_the_factor(lmp, tmp_path):
    full = lmp(deck(steps=3000), subdir="full").thermo()
    first = lmp(deck(steps=1500, extra_end="write_restart qs.restart\n"), subdir="two")
    assert (first.dir / "qs.restart").is_file()
    cont = lmp("""
atom_modify map array
read_restart qs.restart
comm_modify vel yes
fix qs all rock/quasistatic 100 ratio 1e-2 max 8
thermo_style custom step f_qs f_qs[3]
thermo 100
run 0
""", subdir="two").thermo()
    k = int(np.where(full["Step"] == 1500)[0][0])
    assert cont["f_qs"][0] == full["f_qs"][k]
    assert cont["f_qs[3]"][0] == full["f_qs[3]"][k] == 15


@pytest.mark.parametrize("args,pattern", [
    ("0", r"Fix rock/quasistatic: N = 0 must be > 0"),
    ("100 ratio 1.5", r"Fix rock/quasistatic: ratio must be in \(0, 1\), got 1.5"),
    ("100 up 1", r"Fix rock/quasistatic: up must be in \(1, 10\], got 1"),
    ("100 down 1", r"Fix rock/quasistatic: down must be in \(0, 1\), got 1"),
    ("100 min 0", r"Fix rock/quasistatic: min must be > 0, got 0"),
    ("100 min 4 max 2", r"Fix rock/quasistatic: min 4 must not exceed max 2"),
    ("100 speed 2", r"Fix rock/quasistatic: unknown keyword 'speed' \(valid: ratio, up, down, min, max\)"),
    ("100 ratio", r"fix rock/quasistatic ratio"),
])
def test_bad_input(lmp, args, pattern):
    import re
    res = lmp(deck(steps=10, qs=args), check=False)
    assert res.returncode != 0
    assert re.search(pattern, res.output), res.output[-1500:]
