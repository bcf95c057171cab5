"""Crack analytics of rockdem_tools.cracks (loading stages A-D, per-stage roses, fracture sets,
before/after-peak counts) against a hand-made crack file with known answers, the stage rose
plots, and one run of examples/gauges/in.gauges (LVDT-like gauges and wall strains).

Only test_gauges_example needs LAMMPS (the `lmp` fixture of conftest.py).
"""
import json
import math
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]

from rockdem_tools import ToolError    # noqa: E402
from rockdem_tools import cracks as ck    # noqa: E402
from rockdem_tools import io as rio    # noqa: E402

HEADER = "# step time mode id1 id2 x y angle size fn fs moment\n"

# the stress series: peak 100 at step 600; with the defaults (0.9, 0.9, 0.7):
#   b1 = 500 (first >= 90), b2 = 800 (first < 90 after the peak; 92 at 700 is not),
#   b3 = 900 (first < 70 from b2 on)  ->  A (0,500], B (500,800], C (800,900], D (900,1000]
STEPS = np.arange(0, 1001, 100)
STRESS = np.array([0, 20, 40, 60, 80, 95, 100, 92, 85, 60, 50], dtype=float)

# (step, mode, angle): mode 1 tension, 2 shear
CRACKS = [
    (0, 1, 20.0),       # at the first sample: before loading, in no stage
    (100, 1, 10.0),     # A
    (300, 1, 30.0),     # A
    (500, 2, 100.0),    # A (on the boundary b1: a stage is (lo, hi])
    (501, 1, 20.0),     # B
    (600, 2, 50.0),     # B, at the peak step (counts as before the peak)
    (700, 1, 170.0),    # B
    (850, 2, 60.0),     # C
    (900, 2, 120.0),    # C
    (950, 1, 150.0),    # D
    (1000, 2, 70.0),    # D
    (1200, 1, 20.0),    # after the last sample: in no stage
]


def write_cracks(path, rows=CRACKS):
    with open(path, "w") as f:
        f.write(HEADER)
        for k, (step, mode, ang) in enumerate(rows):
            f.write(f"{step} {step * 1e-7:g} {mode} {k + 1} {k + 100} {0.001 * k:g} 0.002 "
                    f"{ang} 5e-4 1.0 0.5 0.0\n")
    return path


@pytest.fixture
def cr(tmp_path):
    return rio.read_cracks(write_cracks(tmp_path / "cracks.txt"))


@pytest.fixture
def stages():
    return ck.stage_bounds(STEPS, STRESS)


def steps_of(a):
    return np.asarray(a["step"]).tolist()


# ------------------------------------------------------------------------------- stages

def test_stage_bounds_defaults(stages):
    assert stages["peak"] == 100.0 and stages["peak_step"] == 600 and stages["peak_index"] == 6
    assert stages["boundaries"] == [500, 800, 900]
    assert stages["ranges"] == {"A": [0, 500], "B": [500, 800], "C": [800, 900],
                                "D": [900, 1000]}
    assert stages["levels"] == pytest.approx({"pre": 90.0, "post": 90.0, "residual": 70.0})
    assert all(stages["reached"].values())
    json.dumps(stages)


def test_stage_bounds_fractions_and_base():
    s = ck.stage_bounds(STEPS, STRESS, pre=0.8, post=0.95, residual=0.55)
    # >= 80 first at 400; < 95 after the peak first at 700; < 55 from there first at 1000
    assert s["boundaries"] == [400, 700, 1000]
    # levels on the increase over base 40: pre/post 94, residual 82
    s = ck.stage_bounds(STEPS, STRESS, base=40.0)
    assert s["levels"]["pre"] == pytest.approx(94.0)
    assert s["boundaries"] == [500, 700, 900]


def test_stage_bounds_displacement_condition():
    x = STEPS.astype(float)    # displacement proportional to step; x at the peak = 600
    assert ck.stage_bounds(STEPS, STRESS, x=x, x_factor=1.5)["boundaries"][2] == 900
    assert ck.stage_bounds(STEPS, STRESS, x=x, x_factor=1.6)["boundaries"][2] == 1000
    s = ck.stage_bounds(STEPS, STRESS, x=x, x_factor=2.0)    # never past 1200
    assert s["reached"]["residual"] is False
    assert s["ranges"]["C"] == [800, 1000] and s["ranges"]["D"] == [1000, 1000]


def test_stage_bounds_without_post_peak():
    s = ck.stage_bounds(STEPS[:7], STRESS[:7])    # rising to the peak, then stopped
    assert s["reached"] == {"pre": True, "post": False, "residual": False}
    assert s["ranges"] == {"A": [0, 500], "B": [500, 600], "C": [600, 600], "D": [600, 600]}


def test_stage_bounds_overrides(cr):
    s = ck.stage_bounds(STEPS, STRESS, overrides={"A": (None, 500), "D": (900, None)})
    assert s["ranges"]["A"] == [None, 500] and s["ranges"]["D"] == [900, None]
    parts = ck.split_stages(cr, s)
    assert steps_of(parts["A"]) == [0, 100, 300, 500]
    assert steps_of(parts["D"]) == [950, 1000, 1200]


@pytest.mark.parametrize("kwargs, match", [
    ({"pre": 0.0}, "pre must be in"),
    ({"pre": 1.2}, "pre must be in"),
    ({"residual": 0.95}, "residual <= post"),
    ({"post": 1.5}, "residual <= post"),
])
def test_stage_bounds_bad_fractions(kwargs, match):
    with pytest.raises(ValueError, match=match):
        ck.stage_bounds(STEPS, STRESS, **kwargs)


def test_stage_bounds_bad_series():
    with pytest.raises(ValueError, match="one length"):
        ck.stage_bounds(STEPS, STRESS[:-1])
    with pytest.raises(ValueError, match="no peak"):
        ck.stage_bounds(STEPS, -STRESS - 1.0)


def test_stage_ranges_explicit():
    r = ck.stage_ranges([500, 800, 900], first=0, last=1000)
    assert r == {"A": (0, 500), "B": (500, 800), "C": (800, 900), "D": (900, 1000)}
    r = ck.stage_ranges([300], names=("pre", "post"))
    assert r == {"pre": (None, 300), "post": (300, None)}
    with pytest.raises(ValueError, match="need 4 stage names"):
        ck.stage_ranges([1, 2, 3], names=("A", "B"))
    with pytest.raises(ValueError, match="non-decreasing"):
        ck.stage_ranges([500, 400, 900])


def test_split_stages(cr, stages):
    parts = ck.split_stages(cr, stages)
    assert steps_of(parts["A"]) == [100, 300, 500]
    assert steps_of(parts["B"]) == [501, 600, 700]
    assert steps_of(parts["C"]) == [850, 900]
    assert steps_of(parts["D"]) == [950, 1000]
    # a plain mapping of step ranges works the same
    parts2 = ck.split_stages(cr, stages["ranges"])
    assert all(steps_of(parts[k]) == steps_of(parts2[k]) for k in parts)


def test_split_stages_cumulative(cr, stages):
    parts = ck.split_stages(cr, stages, cumulative=True)
    assert [len(parts[k]) for k in "ABCD"] == [3, 6, 8, 10]
    assert steps_of(parts["D"]) == [c[0] for c in CRACKS[1:-1]]


# ------------------------------------------------------------------------------- roses

def test_stage_roses_per_mode(cr, stages):
    edges, roses = ck.stage_roses(cr, stages, nbins=18)
    assert len(edges) == 19 and edges[-1] == 180.0

    def expect(bins):
        e = np.zeros(18, int)
        for b in bins:
            e[b] += 1
        return e.tolist()

    # 10-degree bins: angle // 10
    assert roses["A"]["tension"].tolist() == expect([1, 3])      # 10, 30
    assert roses["A"]["shear"].tolist() == expect([10])          # 100
    assert roses["B"]["tension"].tolist() == expect([2, 17])     # 20, 170
    assert roses["B"]["shear"].tolist() == expect([5])           # 50
    assert roses["C"]["tension"].tolist() == expect([])
    assert roses["C"]["shear"].tolist() == expect([6, 12])       # 60, 120
    assert roses["D"]["tension"].tolist() == expect([15])        # 150
    assert roses["D"]["shear"].tolist() == expect([7])           # 70
    for k in "ABCD":
        assert (roses[k]["total"] == roses[k]["tension"] + roses[k]["shear"]).all()
    _, cum = ck.stage_roses(cr, stages, nbins=18, cumulative=True)
    total = sum(roses[k]["total"] for k in "ABCD")
    assert cum["D"]["total"].tolist() == total.tolist()
    _, four = ck.stage_roses(cr, stages, nbins=4)    # 45-degree bins
    assert four["A"]["total"].tolist() == [2, 0, 1, 0]


def test_stage_roses_empty_stage(cr):
    s = ck.stage_bounds(STEPS[:7], STRESS[:7])
    edges, roses = ck.stage_roses(cr, s, nbins=6)
    assert roses["C"]["total"].tolist() == [0] * 6 and len(edges) == 7


# ------------------------------------------------------------------------------- sets

def test_axial_mean_known_answers():
    # doubled angles 60, 60, 180: resultant (0, sqrt 3) -> 90 / 2 = 45, R = sqrt(3) / 3
    m, r = ck.axial_mean([30.0, 30.0, 90.0])
    assert m == pytest.approx(45.0, abs=1e-9) and r == pytest.approx(math.sqrt(3) / 3)
    # 170 and 10 are 20 degrees apart across 0/180: mean orientation 0 (the arithmetic
    # mean, 90, is perpendicular to both)
    m, r = ck.axial_mean([170.0, 10.0])
    assert min(m, 180.0 - m) == pytest.approx(0.0, abs=1e-9)
    assert r == pytest.approx(math.cos(math.radians(20.0)))
    # orthogonal pair: no preferred orientation
    assert ck.axial_mean([0.0, 90.0])[1] == pytest.approx(0.0, abs=1e-12)
    # axial: theta and theta + 180 are the same line; weights
    assert ck.axial_mean([200.0, 20.0])[0] == pytest.approx(20.0)
    m, _ = ck.axial_mean([30.0, 90.0], weights=[2.0, 1.0])
    assert m == pytest.approx(45.0)
    assert all(math.isnan(v) for v in ck.axial_mean([]))


def test_fracture_sets(cr):
    sets = ck.fracture_sets(cr)
    assert list(sets) == ["0-45", "45-90", "90-180"]
    s1, s2, s3 = sets.values()
    # [0,45): 20 10 30 20 20, all tension, symmetric about 20
    assert (s1["count"], s1["tension"], s1["shear"]) == (5, 5, 0)
    assert s1["mean_deg"] == pytest.approx(20.0) and s1["arith_mean_deg"] == pytest.approx(20.0)
    # [45,90): 50 60 70, all shear
    assert (s2["count"], s2["tension"], s2["shear"]) == (3, 0, 3)
    assert s2["mean_deg"] == pytest.approx(60.0)
    # [90,180): 100 170 120 150 = 135 -+ 35, 135 -+ 15
    assert (s3["count"], s3["tension"], s3["shear"]) == (4, 2, 2)
    assert s3["mean_deg"] == pytest.approx(135.0) and s3["arith_mean_deg"] == pytest.approx(135.0)
    assert s3["range_deg"] == [90.0, 180.0]
    json.dumps(sets)


def test_fracture_sets_axial_vs_arithmetic(cr):
    sub = cr[:3].copy()
    sub["angle"] = [30.0, 30.0, 90.0]
    d = ck.fracture_sets(sub, sets=[(0.0, 180.0), (100.0, 120.0)])
    assert d["0-180"]["mean_deg"] == pytest.approx(45.0)
    assert d["0-180"]["arith_mean_deg"] == pytest.approx(50.0)
    assert d["0-180"]["R"] == pytest.approx(math.sqrt(3) / 3)
    assert d["100-120"]["count"] == 0 and d["100-120"]["mean_deg"] is None
    with pytest.raises(ValueError, match="orientation set"):
        ck.fracture_sets(sub, sets=[(45.0, 10.0)])


def test_fracture_sets_fold_angles(cr):
    sub = cr[:2].copy()
    sub["angle"] = [-10.0, 190.0]    # 170 and 10
    d = ck.fracture_sets(sub)
    assert d["0-45"]["count"] == 1 and d["90-180"]["count"] == 1


# ------------------------------------------------------------------------------- peak split

def test_peak_split_counts(cr, stages):
    p = ck.peak_split_counts(cr, stages["peak_step"])
    # before (step <= 600): tension 0 100 300 501, shear 500 600
    assert p["before"] == {"total": 6, "tension": 4, "shear": 2}
    assert p["after"] == {"total": 6, "tension": 3, "shear": 3}
    assert p["tension_per_shear_before"] == pytest.approx(2.0)
    assert p["tension_per_shear_after"] == pytest.approx(1.0)
    q = ck.peak_split_counts(cr[cr["mode"] == 1], 600)
    assert q["tension_per_shear_before"] is None
    json.dumps(q)


def test_stage_summary(cr, stages):
    s = ck.stage_summary(cr, stages, nbins=18)
    text = json.dumps(s)
    assert "NaN" not in text and "Infinity" not in text
    assert [s["stages"][k]["counts"]["total"] for k in "ABCD"] == [3, 3, 2, 2]
    assert s["stages"]["B"]["steps"] == [500, 800]
    assert s["stages"]["C"]["sets"]["45-90"]["count"] == 1
    assert s["peak_split"]["after"]["shear"] == 3
    assert s["sets"]["0-45"]["count"] == 5
    assert s["peak"]["peak_step"] == 600
    assert sum(s["stages"]["A"]["rose"]["total"]) == 3


# --------------------------------------------------------------------------- crack origin

def test_origin_radius(tmp_path):
    # x = 0.001 k, y = 0.002: with the centre at (0, 0.002) the k-th crack lies at 1 mm k;
    # rows out of step order: the median of the 3 earliest (k = 1, 2, 4 at steps 5, 7, 9) is 2 mm
    rows = [(30, 1, 0.0), (5, 1, 0.0), (7, 2, 0.0), (40, 1, 0.0), (9, 1, 0.0)]
    c = rio.read_cracks(write_cracks(tmp_path / "c.txt", rows))
    assert ck.origin_radius(c, (0.0, 0.002), 0.01, n=3) == pytest.approx(0.2)
    assert ck.origin_radius(c, (0.0, 0.002), 0.01, n=1) == pytest.approx(0.1)
    # more than there are: all five (0, 1, 2, 3, 4 mm), median 2 mm
    assert ck.origin_radius(c, (0.0, 0.002), 0.004, n=50) == pytest.approx(0.5)
    assert ck.origin_radius(c[:0], (0.0, 0.0), 0.01) is None
    for bad in ({"radius": 0.0}, {"radius": -0.01}, {"radius": 0.01, "n": 0}):
        with pytest.raises(ValueError):
            ck.origin_radius(c, (0.0, 0.0), **dict({"n": 5}, **bad))


def test_logged_value(tmp_path):
    """The disk centre of Brazilian logs older than its RESULT lines: the last echoed
    `variable NAME equal <number>`; the unexpanded $(...) line and other names do not count."""
    log = tmp_path / "log.lammps"
    log.write_text("variable xc equal $(0.5*(c_cxl+c_cxr))\nvariable xc equal 0.0150000001\n"
                   "variable xcc equal 9\nvariable yc equal 0.03 # note\n"
                   "variable yc equal 0.0300000002\n")
    assert rio.logged_value(log, "xc") == pytest.approx(0.0150000001, rel=1e-12)
    assert rio.logged_value(log, "yc") == pytest.approx(0.0300000002, rel=1e-12)
    assert rio.logged_value(log, "D") is None
    with pytest.raises(ToolError, match="does not exist"):
        rio.logged_value(tmp_path / "missing.log", "xc")


# ------------------------------------------------------------------------------- plots

@pytest.mark.parametrize("by_mode, cumulative", [(False, False), (True, True)])
def test_plot_stage_roses(tmp_path, cr, stages, by_mode, cumulative):
    from rockdem_tools import plots
    png = tmp_path / "roses.png"
    plots.plot_stage_roses(cr, stages, png, nbins=18, by_mode=by_mode, cumulative=cumulative)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20000


def test_plot_stage_curve(tmp_path, stages):
    from rockdem_tools import plots
    png = tmp_path / "curve.png"
    plots.plot_stage_curve(STEPS, STRESS, stages, png, ylabel="shear stress (MPa)")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# ------------------------------------------------------------------------------- gauges (LAMMPS)

def results(text):
    from rockdem_tools.io import results_of
    return results_of(text.splitlines())


def test_gauges_example(lmp):
    """examples/gauges/in.gauges: the gauges pick the disks nearest the top- and bottom-centre
    points and read their displacement; the wall strains follow the prescribed platen motion.

    Closed forms checked (static states at the end of each hold, elastic bonds):
    - platen displacement D = speed x nload x dt and axial strain 2 D / H0 (exact);
    - a disk touching a platen moves with it less its contact overlap: gauge = platen
      displacement -+ F / Kn, with F the mean wall force per contact and Kn = series(2 t Ec,
      kn_wall) = t Ec here. The mean force understates the force on the centre disk by a few %
      (the jagged free edges of a hex plate are softer), so this holds to 2.5 % of D;
    - calibration: both platens then translate the loaded plate rigidly by S; the gauges must
      read S within 1 % (they do to round-off: the static state is unique)."""
    nx, ny, R, speed, nload, nhold, nshift, shift, dt = 10, 11, 1e-3, 0.01, 5000, 4000, 2000, \
        0.005, 2e-7
    Ec, sigma3 = 1.4e9, 2e5
    deck = (ROOT / "examples/gauges/in.gauges").read_text()
    res = lmp(deck, variables={"outdir": "out", "nshift": nshift, "shift": shift,
                               "sigma3": sigma3}, timeout=120)
    r = results(res.stdout)
    a, h = 2 * R, 2 * R * math.sqrt(3) / 2
    # gauge selection: the lattice site nearest each point (brute force over the lattice)
    sites = np.array([((i + 0.5 * (j % 2)) * a, j * h) for j in range(ny) for i in range(nx)])
    xl, xr, yb, yt = -R, (nx - 0.5) * a + R, -R, (ny - 1) * h + R
    for name, p in (("top", ((xl + xr) / 2, yt)), ("bot", ((xl + xr) / 2, yb))):
        d = np.hypot(sites[:, 0] - p[0], sites[:, 1] - p[1])
        near = sites[np.argmin(d)]
        assert np.sort(d)[1] - d.min() > 0.1 * a    # unique nearest disk
        assert r[f"gauge_{name}_x0"] == pytest.approx(near[0], abs=1e-12)
        assert r[f"gauge_{name}_y0"] == pytest.approx(near[1], abs=1e-12)
    assert r["gauge_length"] == pytest.approx((ny - 1) * h, rel=1e-12)
    assert r["H0"] == pytest.approx(yt - yb) and r["W0"] == pytest.approx(xr - xl)

    ts = rio.read_series(res.dir / "out" / "gauges.txt")
    t1, t2 = nload + nhold, nload + nhold + nshift
    k1 = int(np.nonzero(ts["step"] == t1)[0][0])
    D = speed * nload * dt
    assert ts["top_disp"][k1] == pytest.approx(-D, rel=1e-8)
    assert ts["bot_disp"][k1] == pytest.approx(D, rel=1e-8)
    assert ts["eps_a"][k1] == pytest.approx(2 * D / r["H0"], rel=1e-8)
    assert ts["eps_v"][k1] == pytest.approx(ts["eps_a"][k1] + ts["eps_l"][k1], rel=1e-9)
    assert ts["eps_gauge"][k1] == pytest.approx(
        (ts["gauge_bot"][k1] - ts["gauge_top"][k1]) / r["gauge_length"], rel=1e-8)
    # side walls held sigma3; the plate bulges (lateral strain negative = extension)
    assert ts["sigma_lateral"][k1] == pytest.approx(sigma3, rel=0.01)
    assert ts["eps_l"][k1] < 0.0
    # contact overlap at the platens (the end state is the t1 state shifted: same forces)
    Kn = (2 * Ec) * (2 * Ec) / (2 * Ec + 2 * Ec)
    delta = r["top_force"] / r["top_contacts"] / Kn
    assert r["top_contacts"] == nx and r["bot_contacts"] == nx
    assert 0.1 * D < delta < 0.6 * D
    print(f"gauge top {ts['gauge_top'][k1]:.6e}, platen + overlap {-D + delta:.6e}")
    assert abs(ts["gauge_top"][k1] - (-D + delta)) < 0.025 * D
    assert abs(ts["gauge_bot"][k1] - (D - delta)) < 0.025 * D
    # rigid calibration shift S: both gauges read it
    S = shift * nshift * dt
    assert ts["step"][-1] == t2 + nhold
    for g in ("gauge_top", "gauge_bot"):
        moved = ts[g][-1] - ts[g][k1]
        print(f"{g}: shift read {moved:.9e} of {S:.9e}")
        assert abs(moved - S) < 0.01 * S
    assert ts["eps_a"][-1] == pytest.approx(ts["eps_a"][k1], rel=1e-8)
    assert r["gauge_top"] == pytest.approx(ts["gauge_top"][-1], rel=1e-8)
