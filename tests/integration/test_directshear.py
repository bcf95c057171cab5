"""Direct shear box (inputs/directshear.lmp, rockdem_tools.directshear) on a small specimen:
12.7 mm wide (a quarter of the reference's 50.8 mm; gap scaled to 7 mm x 12.7/50.8 = 1.75 mm,
circle diameter W/5, platen 5 mm as in the reference), about 600 disks. The built geometry,
the run to the stop rule on 1 and 2 ranks with every output, the normal stress held while
shearing, the analysis and its contract keys, and bad input."""
import json
import math

import numpy as np
import pytest

from conftest import plots_of_run

from rockdem_tools import directshear as ds
from rockdem_tools import io as rio
from rockdem_tools import runner

SET = "sulfaset-clumped"
W = 0.0127
PL = 5e-3
SIGMA_N = 0.5e6


@pytest.fixture(scope="module")
def spec(tmp_path_factory):
    out = tmp_path_factory.mktemp("ds_spec")
    path, g = ds.make_specimen(SET, W, 2, out, PL, quiet=True)
    return path, g


def _run(spec, d, np_ranks=1, sigma_n=SIGMA_N, **extra):
    return ds.run_one(SET, spec[0], sigma_n, d, width=W, np_ranks=np_ranks, quiet=True,
                      extra=extra or None)


@pytest.fixture(scope="module")
def run1(spec, tmp_path_factory):
    d = tmp_path_factory.mktemp("ds_run1")
    return d, _run(spec, d)


def test_built_geometry(run1, spec):
    d, r = run1
    rmin = runner.read_parameters(SET)["rmin"]
    gap = 7e-3 * W / 0.0508
    lip = 0.1 * W
    x0, x1, y0 = r["x0_m"], r["x1_m"], r["y0_m"]
    ypl, ytop = r["platen_bottom_m"], r["platen_top_m"]
    assert r["width_m"] == pytest.approx(x1 - x0, abs=1e-12)
    assert r["width_m"] == pytest.approx(W, rel=0.01)
    # platen: the top 5 mm; the gap: 7 mm scaled, centred at mid-height below the platen
    assert ytop - ypl == pytest.approx(PL, rel=1e-9)
    assert r["gap_hi_m"] - r["gap_lo_m"] == pytest.approx(gap, rel=1e-9)
    ym = 0.5 * (y0 + ypl)
    assert 0.5 * (r["gap_lo_m"] + r["gap_hi_m"]) == pytest.approx(ym, abs=1e-12)
    assert r["specimen_height_m"] == pytest.approx(W, rel=0.01)
    # walls as built (create_shear_wall): lower box from its left lip, upper-left from above
    # the platen down to the gap, upper-right from its right lip
    assert (r["wall_low_first_x_m"], r["wall_low_first_y_m"]) == \
        pytest.approx((r["lower_x0_m"] - lip, ym - gap / 2), abs=1e-12)
    assert (r["wall_upl_first_x_m"], r["wall_upl_first_y_m"]) == \
        pytest.approx((r["upper_x0_m"], ytop + PL), abs=1e-12)
    assert (r["wall_upr_first_x_m"], r["wall_upr_first_y_m"]) == \
        pytest.approx((r["upper_x1_m"] + lip, ym + gap / 2), abs=1e-12)
    # each side touches the outermost disk of its half: within a disk radius of the extremes
    rmax = 1.5 * rmin
    for k in ("lower_x0_m", "upper_x0_m"):
        assert x0 <= r[k] < x0 + rmax, k
    for k in ("lower_x1_m", "upper_x1_m"):
        assert x1 - rmax < r[k] <= x1, k
    # the centre circle: diameter W/5 at the centre of the specimen below the platen
    assert r["circle_r_m"] == pytest.approx(W / 10, rel=1e-9)
    assert (r["circle_x_m"], r["circle_y_m"]) == pytest.approx((0.5 * (x0 + x1), ym), abs=1e-12)
    # the disks at step 0: platen = one molecule id, interface layer = type 2 without bonds
    snap = rio.read_dump(d / "dump.particles")[0]
    assert snap.step == 0
    a = snap.atoms
    inpl = a["y"] > ypl
    assert inpl.sum() == r["platen_disks"] > 20
    assert len(np.unique(a["mol"][inpl])) == 1
    assert not np.any(a["mol"][~inpl] == a["mol"][inpl][0])
    band = np.abs(a["y"] - ypl) < 1.25 * rmin
    assert band.sum() == r["interface_disks"] > 5
    assert np.all(a["type"][band] == 2) and np.all(a["type"][~band] == 1)
    assert np.all(a["c_nb"][band] == 0) and np.all(a["c_nb"][inpl] == 0)
    assert np.mean(a["c_nb"][~inpl & ~band]) > 1.5


def test_runs_to_stop_rule_with_every_output(run1):
    d, r = run1
    for f in ("log.lammps", "timeseries.txt", "cracks.txt", "dump.particles", "peak.dump",
              "final.dump", "clumps.rigid"):
        assert (d / f).exists() and (d / f).stat().st_size > 0, f
    assert r["stopped_by"] == "rule"
    assert r["final_shear_stress_MPa"] < 0.7 * r["peak_shear_MPa"]
    assert r["final_shear_disp_mm"] > 2 * r["shear_disp_at_peak_mm"] > 0
    assert r["peak_shear_MPa"] > SIGMA_N * 1e-6
    assert r["cracks_total"] > 0 and r["dilation_at_peak_mm"] > 0
    ser = rio.read_series(d / "timeseries.txt")
    for c in ("shear_disp_mm", "shear_stress_MPa", "normal_stress_MPa", "normal_applied_MPa",
              "dilation_mm", "cracks_total", "cracks_tension", "cracks_shear", "circle_sxx_MPa",
              "circle_syy_MPa", "circle_sxy_MPa", "circle_s1_MPa", "circle_s3_MPa",
              "circle_angle_deg", "box_normal_stress_MPa"):
        assert c in ser and np.all(np.isfinite(ser[c])), c
    log = (d / "log.lammps").read_text()
    assert "v_shear_stress_MPa" in log and "v_dilation_mm" in log    # named thermo columns
    # the lower box reaches v in 10 stages over 1000 steps
    sh = ser["step"] > r["shear_start_step"]
    v = ser["lowbox_vx"][sh]
    k = ser["step"][sh] - r["shear_start_step"]
    assert v[k <= 100] == pytest.approx(0.01)
    assert np.all(v[k > 1000] == pytest.approx(0.1))
    assert len(np.unique(np.round(v[k <= 1000], 6))) == 10


def test_normal_stress_held_while_shearing(run1):
    """The applied normal stress is the target exactly; the stress the platen's contacts
    carry (what the specimen gets) has a mean within 2 % of it up to the peak and over the
    whole shear. Its fluctuations during crack bursts are larger; they are printed and
    reported (doc/results/direct-shear.md), not asserted."""
    d, r = run1
    res, ser, _, _ = ds.analyse_run(d)
    raw = ds.shear_phase(rio.read_series(d / "timeseries.txt"), r["shear_start_step"])
    assert raw["normal_applied_MPa"] == pytest.approx(SIGMA_N * 1e-6, rel=1e-9)
    print(f"normal stress: mean dev to peak {res['normal_stress_mean_rel_dev_to_peak']:.4f}, "
          f"all {res['normal_stress_mean_rel_dev']:.4f}, rms {res['normal_stress_rms_rel_dev']:.4f}, "
          f"chunk max to peak {res['normal_stress_chunk_max_rel_dev_to_peak']:.4f}")
    assert res["normal_stress_mean_rel_dev_to_peak"] < 0.02
    assert res["normal_stress_mean_rel_dev"] < 0.02


def test_light_platen_holds_the_normal_stress(spec, run1, tmp_path):
    """The platen's mass is what shakes the normal stress (applied force less mass x
    acceleration): the default (pl_mass not given: sigma_n / 10 MPa = 0.05 here) keeps every
    500-step mean within 2 % of the target over the whole shear, where the reference's
    rock-density platen (pl_mass 1) does not; the masses are scaled exactly."""
    d, r = run1
    heavy = _run(spec, tmp_path, pl_mass=1.0)
    assert r["platen_mass_factor"] == pytest.approx(SIGMA_N / 1e7, rel=1e-12)
    assert heavy["platen_mass_factor"] == 1.0
    assert r["platen_mass_kg"] == pytest.approx(heavy["platen_mass_kg"] * SIGMA_N / 1e7, rel=1e-9)
    print(f"largest 500-step deviation: light platen {r['normal_stress_max_rel_dev']:.4f}, "
          f"rock-density platen {heavy['normal_stress_max_rel_dev']:.4f}")
    assert r["normal_stress_max_rel_dev"] < 0.02
    assert r["normal_stress_max_rel_dev"] < heavy["normal_stress_max_rel_dev"]


def test_chunk_um_sets_the_windows_in_shear(spec, run1, tmp_path):
    """-var chunk_um: the chunk (checks, normal-stress means) is the steps of chunk_um of shear
    at v, a multiple of 10, and nload a multiple of it, also through the deck's checkpoint
    reruns (every 3000 steps here); the means are then full windows (no empty chunk mean)."""
    d0, r0 = run1
    um = 1.7
    r = _run(spec, tmp_path, chunk_um=um, checkpoint=3000)
    steps = 10 * round(um * 1e-6 / (0.1 * r["timestep_s"]) / 10)
    assert steps != 500 and r["chunk_steps"] == steps
    assert r["chunk_shear_um"] == pytest.approx(um, abs=5 * 0.1 * r["timestep_s"] * 1e6)
    assert r["normal_settle_steps"] % steps == 0 and r["steps"] % steps == 0
    # full windows hold the normal stress up to the peak; after it the largest mean of a
    # 1.7 um window catches the dilation bursts (measured over 4 specimens: 1.3-2.1 % before the
    # rigid bodies kept the wall forces at run starts, 1.7-2.4 % since), so it is not bounded
    assert r["normal_stress_max_rel_dev_to_peak"] < 0.02
    assert r["peak_shear_MPa"] == pytest.approx(r0["peak_shear_MPa"], rel=0.1)
    # both RESULT values carry 6 significant digits
    assert r0["chunk_steps"] == 500 and r0["chunk_shear_um"] == pytest.approx(
        500 * 0.1 * r0["timestep_s"] * 1e6, rel=1e-5)


def test_analysis_contract(run1, tmp_path):
    d, r = run1
    s = ds.analyse_series([d], tmp_path, meta={"set": SET})
    doc = json.loads((tmp_path / "direct-shear.json").read_text())
    assert {"c_MPa", "phi_deg", "c_ge_0p1_MPa", "phi_ge_0p1_deg", "runs"} <= set(doc)
    run = doc["runs"][0]
    for k in ds.CONTRACT_RUN_KEYS:
        assert k in run, k
    assert set(run["fracture_sets_deg"]) == set("ABCD")
    assert all(len(v) == 3 for v in run["fracture_sets_deg"].values())
    assert set(run["sigma1_angle_deg"]) == set("ABCD")
    st = run["stage_steps"]
    assert st["A"] <= st["B"] <= st["C"] <= st["D"]
    # counts split at the peak add up to the cracks formed while shearing
    n = run["tension_cracks_pre_peak"] + run["shear_cracks_pre_peak"] + \
        run["tension_cracks_post_peak"] + run["shear_cracks_post_peak"]
    assert n == r["cracks_total"] - run["cracks_before_shear"]
    for f in ("report.md", "shear_dilation.png", "cracks_circle.png"):
        assert (tmp_path / f).exists(), f
    assert any(p.name.endswith("_roses.png") for p in tmp_path.iterdir())
    # the deck prints 6 significant digits: compare the tools' peak rounded so (rounding keeps
    # the order, so a tools' peak at or above the deck's stays so)
    assert float(f"{s['runs'][0]['peak_shear_MPa']:.6g}") >= r["peak_shear_MPa"]


def test_one_answer(run1):
    """The deck's peak (fix rock/peak on the rows of the series) is the tools' peak, and the
    series has each step once."""
    d, r = run1
    ser = rio.read_series(d / "timeseries.txt")
    assert len(set(ser["step"].tolist())) == ser["step"].size
    a = ds.analyse_run(d)[0]
    for k in ("peak_shear_MPa", "shear_disp_at_peak_mm", "dilation_at_peak_mm"):
        assert float(f"{a[k]:.6g}") == r[k], f"deck {k} = {r[k]}, tools {a[k]}"
    shear = ser["step"] >= r["shear_start_step"]
    kp = int(np.argmax(ser["shear_stress_MPa"][shear]))
    assert int(ser["step"][shear][kp]) == r["peak_step"]
    assert "WARNING" not in (d / "log.lammps").read_text()


def test_plot_writes_the_four_figures(run1, tmp_path, captured):
    plots_of_run(run1[0], tmp_path, captured)


def test_two_ranks(spec, run1, tmp_path):
    r2 = _run(spec, tmp_path, np_ranks=2)
    d, r1 = run1
    for f in ("timeseries.txt", "cracks.txt", "dump.particles", "final.dump"):
        assert (tmp_path / f).exists() and (tmp_path / f).stat().st_size > 0, f
    assert r2["stopped_by"] == "rule"
    assert r2["disks"] == r1["disks"] and r2["platen_disks"] == r1["platen_disks"]
    # the same specimen and control: before cracking the runs agree to round-off, after it
    # the failure path may differ; the peaks must still be close
    assert r2["peak_shear_MPa"] == pytest.approx(r1["peak_shear_MPa"], rel=0.15)
    print(f"peak 1 rank {r1['peak_shear_MPa']:.4f}, 2 ranks {r2['peak_shear_MPa']:.4f} MPa")


def test_envelope_and_stage_points():
    c, phi, r2 = ds.fit_envelope([0.1, 0.5, 1.0, 2.0], [1.1 + 0.1 * math.tan(math.radians(40)),
                                                        1.1 + 0.5 * math.tan(math.radians(40)),
                                                        1.1 + 1.0 * math.tan(math.radians(40)),
                                                        1.1 + 2.0 * math.tan(math.radians(40))])
    assert (c, phi, r2) == pytest.approx((1.1, 40.0, 1.0))
    steps = np.arange(0, 1000, 100)
    tau = np.array([0, 1, 2, 9.5, 10, 9.8, 8, 6, 5, 4.5])
    pts, kp = ds.stage_points(steps, tau)
    assert pts == {"A": 300, "B": 400, "C": 600, "D": 900} and kp == 4
    with pytest.raises(Exception, match="two or more"):
        ds.fit_envelope([1.0], [2.0])


def test_bad_input_is_a_clear_error(tmp_path, spec):
    with pytest.raises(runner.RunError, match="Cannot open input script .*granite-x.lmp"):
        ds.run_one("granite-x", spec[0], SIGMA_N, tmp_path / "a", width=W, quiet=True)
    for bad in (-1e6, 0.0):
        with pytest.raises(runner.RunError,
                           match=rf"ERROR: directshear: sigma_n = {bad} Pa must be > 0"):
            ds.run_one(SET, spec[0], bad, tmp_path / "b", width=W, quiet=True)
    for bad in ("0", "1.5"):
        with pytest.raises(runner.RunError,
                           match=rf"ERROR: directshear: pl_mass = {bad} must be > 0 and <= 1"):
            ds.run_one(SET, spec[0], SIGMA_N, tmp_path / "p", width=W, quiet=True,
                       extra={"pl_mass": bad})
    # misaligned averaging windows would read an empty chunk mean (a deviation of 1.0)
    for chunk, nload in (("505", "2020"), ("0", "2000")):
        with pytest.raises(runner.RunError, match=rf"ERROR: directshear: chunk = {chunk} steps "
                           "must be a positive multiple of 10"):
            ds.run_one(SET, spec[0], SIGMA_N, tmp_path / "k", width=W, quiet=True,
                       extra={"chunk": chunk, "nload": nload})
    with pytest.raises(runner.RunError, match=r"ERROR: directshear: nload = 2000 steps must be "
                       r"a positive multiple of chunk = 4000"):
        ds.run_one(SET, spec[0], SIGMA_N, tmp_path / "n", width=W, quiet=True,
                   extra={"chunk": "4000"})
    with pytest.raises(runner.RunError, match=r"ERROR: directshear: chunk_um = -2 must be >= 0"):
        ds.run_one(SET, spec[0], SIGMA_N, tmp_path / "u", width=W, quiet=True,
                   extra={"chunk_um": "-2"})
    with pytest.raises(runner.RunError, match="v = -0.1 m/s must be > 0"):
        ds.run_one(SET, spec[0], SIGMA_N, tmp_path / "c", width=W, speed=-0.1, quiet=True)


def test_cli_bad_series_options(tmp_path):
    """The series driver refuses a negative shear per chunk and a platen mass out of (0, 1]
    before it makes a specimen."""
    import subprocess
    import sys
    for args, msg in ((["--chunk-um", "-1"], "--chunk-um must be >= 0, got -1.0"),
                      (["--pl-mass", "0"], "--pl-mass must be > 0 and <= 1, got 0.0")):
        r = subprocess.run([sys.executable, "-m", "rockdem_tools", "directshear", *args,
                            "-o", str(tmp_path / "s")], capture_output=True, text=True,
                           timeout=120)
        assert r.returncode == 1 and msg in r.stderr, r.stderr
        assert not (tmp_path / "s" / "specimen").exists()
    with pytest.raises(Exception, match="chunk_um = -2 must be >= 0"):
        ds.run_series(chunk_um=-2, out=tmp_path / "t")
