"""Axially compressed beam in four-point bending (inputs/beam.lmp, doc/lab-procedures.md section 4): the
built geometry, a small beam run to its stop rule on 1 and 2 ranks with every output, the load
ratio held within 2 % of R until failure, bad input, and the analysis of rockdem_tools.beam."""
import json

import numpy as np
import pytest

from conftest import plots_of_run

from rockdem_tools import beam, runner

L, H = 0.03, 0.008
NOTCH_H = 1e-3
RMIN = 0.25e-3                     # sulfaset-clumped
SMALL = {"L": L, "h": H, "notch_h": NOTCH_H, "dsig": 2e4, "chunk": 2000, "dumpevery": 20000,
         "maxsteps": 400000}


@pytest.fixture(scope="module")
def specimen(tmp_path_factory):
    out = tmp_path_factory.mktemp("beamspec")
    runner.genesis("sulfaset-clumped", L, H, 1, out, quiet=True)
    return out


def run_beam(spec, out, np_ranks=1, **extra):
    v = dict(SMALL, spec=spec, out=out, seed=1)
    v.update(extra)
    return runner.run_deck("beam.lmp", v, out, np_ranks=np_ranks, quiet=True)


@pytest.fixture(scope="module")
def run1(specimen, tmp_path_factory):
    out = tmp_path_factory.mktemp("beam1")
    return out, run_beam(specimen, out)


@pytest.fixture(scope="module")
def run2(specimen, tmp_path_factory):
    out = tmp_path_factory.mktemp("beam2")
    return out, run_beam(specimen, out, np_ranks=2)


def test_built_geometry(run1):
    out, res = run1
    g = beam.read_geometry(out / "geometry.txt")
    xc, yc, y0, y1 = g["xc"], g["yc"], g["y0"], g["y1"]
    assert g["L0"] == pytest.approx(L, rel=0.02) and g["H0"] == pytest.approx(H, rel=0.05)
    assert g["notch_w"] == pytest.approx(3 * RMIN) and g["notch_h"] == pytest.approx(NOTCH_H)
    assert g["notch_deleted"] >= 1
    # rollers: top pair 0.375 L apart, bottom pair 0.75 L apart, symmetric about mid-span
    t1, t2 = g["top_rollers_x"]
    b1, b2 = g["bottom_rollers_x"]
    assert t2 - t1 == pytest.approx(0.375 * L, abs=1e-9)
    assert b2 - b1 == pytest.approx(0.75 * L, abs=1e-9)
    assert 0.5 * (t1 + t2) == pytest.approx(xc, abs=1e-9)
    assert 0.5 * (b1 + b2) == pytest.approx(xc, abs=1e-9)
    assert g["roller_radius"] == pytest.approx(0.05 * L)
    # end platens 0.04 L thick with their interface layers; hinge balls at mid-height outside
    assert g["plthk"] == pytest.approx(0.04 * L) and g["iface"] == pytest.approx(2.5 * RMIN)
    assert g["platen_left_disks"] > 31 and g["platen_right_disks"] > 31   # disks + cup
    assert g["iface_left_disks"] > 0 and g["iface_right_disks"] > 0
    h1, h2 = g["hinge_x"]
    rh = g["hinge_radius"]
    assert rh == pytest.approx(0.02 * L)
    assert h1 == pytest.approx(g["x0"] - rh, abs=1e-6) and h2 == pytest.approx(g["x1"] + rh,
                                                                                 abs=1e-6)
    assert g["hinge_y"] == pytest.approx(yc)
    wl, wr = g["wall_x"]
    assert wl == pytest.approx(h1 - rh) and wr == pytest.approx(h2 + rh)
    # seven circles at the install_mcircle positions
    rc = g["circle_radius"]
    c = np.array(g["circles"]).reshape(7, 2)
    nw, nh, pl = g["notch_w"], g["notch_h"], g["plthk"]
    want = [(xc, y1 - nh - rc), (xc - rc - nw, y1 - rc), (xc + rc + nw, y1 - rc), (xc, yc),
            (xc, y0 + rc), (g["x0"] + 1.5 * pl + rc, yc), (g["x1"] - 1.5 * pl - rc, yc)]
    np.testing.assert_allclose(c, np.array(want), atol=1e-9)
    # gauges: the disks nearest the top-centre and bottom-centre points
    gid_top, gxt, gyt, gid_bot, gxb, gyb = g["gauges"]
    assert abs(gxt - xc) < 3 * nw and y1 - gyt < nh + 3 * RMIN
    assert abs(gxb - xc) < 4 * RMIN and gyb - y0 < 3 * RMIN


def test_contact_laws_of_the_parts(run1):
    """The laws in force during the run (write_coeff after the set-up): the interface layer's
    own shear stiffness and friction, frictionless platens, cups, rollers and hinge balls with
    no shear stiffness, and the rock's law. (A `pair_coeff * *` in the shared dynamics include
    once reset them all to the rock's: rollers with friction 0.75, no interface layer.)"""
    out, _ = run1
    p = runner.read_parameters("sulfaset-clumped")
    laws = {}
    for line in (out / "coeffs.txt").read_text().splitlines():
        w = line.split()
        if w[:1] == ["pair_coeff"]:
            laws[(int(w[1]), int(w[2]))] = tuple(float(x) for x in w[3:6])
    assert len(laws) == 10    # 4 types
    assert laws[(1, 1)] == pytest.approx((p["ec"], p["knks"], p["mu"]))
    assert laws[(2, 2)] == pytest.approx((p["ec"], 2 * p["ec"] / 1e3, 0.01))
    for t in (3, 4):
        assert laws[(t, t)][2] == 0.0 and laws[(t, t)][1] >= 1e9
        for o in (1, 2):    # a contact takes the smaller friction: none at platens and rollers
            assert laws[(o, t)][2] == 0.0
    assert laws[(1, 2)][2] == pytest.approx(0.01)


def test_own_genesis_keeps_the_beam_parameters(tmp_path):
    """Without a spec the deck runs genesis itself (included): genesis's own variables must not
    take the place of the beam's (its porosity-circle radius once became the beam's rc,
    8.75 mm circles at full size instead of 1 mm)."""
    r = runner.run_deck("beam.lmp", {"L": L, "h": H, "notch_h": NOTCH_H, "seed": 1,
                                     "out": tmp_path, "maxsteps": 200, "chunk": 100},
                        tmp_path, quiet=True)
    assert r["disks"] > 0 and (tmp_path / "specimen.data").exists()
    g = beam.read_geometry(tmp_path / "geometry.txt")
    assert g["circle_radius"] == pytest.approx(1e-3 * H / 0.022, rel=1e-12)


def test_wide_notch_releases_clumps(specimen, tmp_path):
    """A notch wider than a grain cuts clumps: their other members become free disks."""
    res = run_beam(specimen, tmp_path, notch_w=3e-3, maxsteps=1000, chunk=1000, dumpevery=0)
    g = beam.read_geometry(tmp_path / "geometry.txt")
    assert g["notch_deleted"] >= 4 and g["clump_disks_released"] >= 1
    assert res["stop"] == "maxsteps"
    import rockdem_tools.io as rio
    a = rio.read_dump(tmp_path / "final.dump")[-1].atoms
    inside = (np.abs(a["x"] - g["xc"]) < 1.5e-3 - 1e-5) & (a["y"] > g["y1"] - NOTCH_H + 1e-5) & \
        (a["type"] <= 2)
    assert not inside.any()
    mols, counts = np.unique(a["mol"][a["type"] == 1], return_counts=True)
    assert counts.max() > 1      # the grains away from the notch are still clumps


def _check_run(out, res):
    assert res["stop"] in ("force_drop", "stalled", "stress"), res["stop"]
    for f in ("beam.txt", "cracks.txt", "dump.particles", "final.dump", "geometry.txt",
              "log.lammps", "clumps.rigid"):
        assert (out / f).exists() and (out / f).stat().st_size > 0, f
    ser = beam.load_run(str(out))[0]
    for col in ("notch_stress_MPa", "fv_N", "fxx_N", "force_ratio", "defl_top_mm",
                "defl_bot_mm", "dilation_mm", "c1_s1_MPa", "c7_s3_MPa", "cracks_tension",
                "cracks_shear"):
        assert col in ser and np.all(np.isfinite(ser[col])), col
    log = (out / "log.lammps").read_text()
    for name in ("notch_stress", "force_ratio", "defl_top", "cracks_tension"):
        assert name in log
    s, _ = beam.analyse(str(out))
    # the load ratio held within 2 % of R = 3 from 5 % of the peak load up to the peak
    assert s["load_ratio_max_rel_dev"] < 0.02, s["load_ratio_window"]
    assert s["load_ratio_mean"] == pytest.approx(3.0, rel=0.005)
    assert s["tension_cracks_pre_peak"] + s["shear_cracks_pre_peak"] > 0
    assert 2.0 < s["peak_notch_stress_MPa"] < 40.0
    return s


def test_small_beam_runs_to_its_stop_rule(run1):
    out, res = run1
    s = _check_run(out, res)
    print(json.dumps({k: s[k] for k in ("peak_notch_stress_MPa", "dilation_onset_MPa",
                                        "load_ratio_max_rel_dev", "steps")}))
    # the required stress is stepped by dsig: the peak notch stress is a multiple of the
    # increment of the notch stress per step of sigma_req (beam theory)
    arm = 0.5 * (0.75 - 0.375) * L
    h = res["h_m"]
    per = 2e4 * (1 + 0.5 / 3 * arm * 0.5 * h / (h ** 3 / 12) * h)
    k = s["peak_notch_stress_MPa"] * 1e6 / per
    assert abs(k - round(k)) < 1e-6 and 0 < round(k) <= res["increments"]


def test_one_answer(run1):
    """The deck's peaks (fix rock/peak on the rows of beam.txt) are the tools', and the
    series has each step once."""
    out, res = run1
    s = beam.analyse(str(out))[0]
    ser = beam.load_run(str(out))[0]
    assert len(set(ser["step"].tolist())) == ser["step"].size
    for k in ("peak_notch_stress_MPa", "peak_notch_stress_meas_MPa", "peak_fv_N"):
        assert float(f"{s[k]:.6g}") == res[k], f"deck {k} = {res[k]}, tools {s[k]}"
    assert s["peak_step"] == res["peak_step"]
    assert "WARNING" not in (out / "log.lammps").read_text()


def test_plot_writes_the_four_figures(run1, tmp_path, captured):
    plots_of_run(run1[0], tmp_path, captured)


def test_small_beam_on_two_ranks(run2):
    out, res = run2
    _check_run(out, res)


def test_report_has_the_results_contract(run1, tmp_path):
    out, res = run1
    s = beam.report(str(out), str(tmp_path), seconds=res["seconds"])
    d = json.loads((tmp_path / "beam.json").read_text())
    for k in ("peak_notch_stress_MPa", "dilation_onset_MPa", "load_ratio_mean",
              "load_ratio_max_rel_dev", "tension_cracks_pre_peak", "shear_cracks_pre_peak",
              "tension_cracks_post_peak", "shear_cracks_post_peak", "disks", "seconds"):
        assert k in d
    for f in ("force_ratio.png", "notch_stress_deflection.png", "dilation.png",
              "stress_paths.png", "cracks_A.png", "cracks_D.png", "beam.md"):
        assert (tmp_path / f).exists(), f
    assert sum(v["tension"] + v["shear"] for v in s["stages"].values()) == \
        d["tension_cracks_pre_peak"] + d["shear_cracks_pre_peak"] + \
        d["tension_cracks_post_peak"] + d["shear_cracks_post_peak"]


@pytest.mark.parametrize("var,value,text", [
    ("R", -1, "R = -1 must be > 0"),
    ("tol", 1.5, "tol = 1.5 must be in (0, 1)"),
    ("dsig", 0, "dsig = 0 must be > 0"),
    ("td", 0.03, "td = 0.03 must be < bd"),
])
def test_bad_input_is_a_clear_error(specimen, tmp_path, var, value, text):
    with pytest.raises(runner.RunError) as e:
        run_beam(specimen, tmp_path, **{var: value})
    log = (tmp_path / "log.lammps").read_text()
    assert f"ERROR: beam.lmp: {text}" in log, str(e.value)


def test_dilation_onset_and_ratio_stats_on_synthetic_series():
    s = np.linspace(0, 10, 201)
    d = -0.001 * s + np.where(s > 7, 0.01 * (s - 7) ** 2, 0.0)
    onset, info = beam.dilation_onset(s, d)
    assert 7.0 < onset < 8.0 and info["slope_mm_per_MPa"] == pytest.approx(-0.001, rel=1e-6)
    assert beam.dilation_onset(s, -0.001 * s)[0] is None
    ser = {"notch_stress_MPa": s, "fv_req_N": s, "force_ratio": 3 + 0.03 * np.sin(s),
           "step": np.arange(s.size) * 100.0}
    st = beam.load_ratio_stats(ser, 3.0)
    assert st["max_rel_dev"] == pytest.approx(0.01, rel=1e-3)
    assert st["from_step"] == 1000    # first sample at >= 5 % of the peak force (s = 0.5)
