"""The parametric sweep driver (tools/rockdem sweep): sweep-file checks, a real sweep that is
killed (SIGKILL, process group) after its first finished run and started again with the same
command, which must finish without redoing any finished run or specimen."""
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
from rockdem_tools import ToolError, sweep  # noqa: E402

TINY = """study: tiny
base: ldb-parametric
parameter: mu
values: [0.0, 0.5]
test_vars: {p_mu: "{v}"}
tests: [ucs, brazilian]
seeds: 2
width_mm: 8
height_mm: 16
"""


def _cli(args, **kw):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "tools"))
    return subprocess.Popen([sys.executable, "-m", "rockdem_tools", "sweep"] + args, cwd=ROOT,
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, **kw)


@pytest.mark.parametrize("text, message", [
    (TINY.replace("ldb-parametric", "no-such-set"), "unknown parameter set 'no-such-set'"),
    (TINY.replace("study: tiny\n", ""), "missing key(s) study"),
    (TINY.replace("[ucs, brazilian]", "[ucs, shear]"), "unknown test 'shear'"),
    (TINY.replace("[ucs, brazilian]", "[brazilian]"), "must include ucs"),
    (TINY.replace("seeds: 2", "seeds: 0"), "seeds must be >= 1"),
    (TINY.replace("values: [0.0, 0.5]", "values: []"), "values must be a non-empty list"),
    (TINY + "colour: red\n", "unknown key(s) colour"),
    (TINY.replace("width_mm: 8", "width_mm: -8"), "width_mm must be > 0"),
    (TINY + "genesis_vars: {p_rmin: {0.0: 5.5e-4}}\n", "genesis_vars.p_rmin gives no setting "
     "for value(s) 0.5"),
])
def test_bad_sweep_file(tmp_path, text, message):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(ToolError) as e:
        sweep.load_spec(f)
    assert message in str(e.value)
    p = _cli([str(f), "-o", str(tmp_path / "out")])
    out = p.communicate(timeout=60)[0]
    assert p.returncode != 0 and message in out


def test_per_value_settings(tmp_path):
    # a {value: setting} mapping gives each point its own setting (keys as numbers)
    f = tmp_path / "map.yaml"
    f.write_text(TINY + "genesis_vars: {p_rmin: {0: 5.5e-4, 0.50: 3.9e-4}, clump_max: \"{v}\"}\n")
    s = sweep.load_spec(f)
    assert sweep._fill(s["genesis_vars"], 0.0) == {"p_rmin": "0.00055", "clump_max": "0.0"}
    assert sweep._fill(s["genesis_vars"], 0.5) == {"p_rmin": "0.00039", "clump_max": "0.5"}


def test_missing_sweep_file(tmp_path):
    p = _cli([str(tmp_path / "nope.yaml")])
    out = p.communicate(timeout=60)[0]
    assert p.returncode != 0 and "not found" in out


def _snapshot(out):
    """mtime and content of every completion marker."""
    snap = {}
    for pat in ("*/*/seed*/run.json", "*/*/seed*/*/test.done", "specimens/*/seed*/genesis.done"):
        for f in out.glob(pat):
            snap[str(f.relative_to(out))] = (f.stat().st_mtime_ns, f.read_text())
    return snap


def test_sweep_killed_and_resumed(lmp, tmp_path):
    spec = tmp_path / "tiny.yaml"
    spec.write_text(TINY)
    out = tmp_path / "out"
    collect = tmp_path / "parametric.json"
    args = [str(spec), "-o", str(out), "--collect", str(collect)]
    p = _cli(args, start_new_session=True)
    t0 = time.time()
    while not list(out.glob("tiny/*/seed*/run.json")):
        assert p.poll() is None, "the sweep ended before it could be killed: " + p.stdout.read()
        assert time.time() - t0 < 300, "no run finished within 300 s"
        time.sleep(0.2)
    os.killpg(p.pid, signal.SIGKILL)    # the driver and its LAMMPS children, mid-run
    p.wait()
    before = _snapshot(out)
    finished = [k for k in before if k.endswith("run.json")]
    assert 1 <= len(finished) < 4, finished
    assert not collect.exists()

    p = _cli(args)
    log = p.communicate(timeout=600)[0]
    assert p.returncode == 0, log
    assert f"{len(finished)} already finished, {4 - len(finished)} to do" in log
    after = _snapshot(out)
    for k, v in before.items():                  # nothing finished was redone
        assert after[k] == v, f"{k} was rewritten on resume"
    runs = sorted(k for k in after if k.endswith("run.json"))
    assert len(runs) == 4
    # two specimens (one per seed) shared by both friction values, each made once
    gen = [k for k in after if k.endswith("genesis.done")]
    assert len(gen) == 2
    assert sum(line.strip().startswith("genesis") for line in log.splitlines()) == \
        2 - sum(k.endswith("genesis.done") for k in before), log
    recs = [json.loads((out / k).read_text()) for k in runs]
    assert sorted((r["value"], r["seed"]) for r in recs) == [(0.0, 1), (0.0, 2), (0.5, 1), (0.5, 2)]
    for r in recs:
        d = r["derived"]
        assert d["sigma_c_MPa"] > 0 and d["sigma_t_MPa"] > 0
        assert d["ratio_t_c"] == pytest.approx(d["sigma_t_MPa"] / d["sigma_c_MPa"])
        assert 0.0 <= d["braz_crack_origin_r"] <= 1.1    # where the Brazilian disk began to break
    # the friction of the test decks is the swept one (pair_coeff re-issued on the specimen)
    for r in recs:
        for t in r["tests"].values():
            log = Path(t["dir"], "log.lammps").read_text()
            assert f"pair_coeff 1 1 49e9 1.0 {r['value']}\n" in log
    # every crack file of a resumed test is whole: the test that was cut off was rerun from
    # its start, not appended to
    for r in recs:
        for t in r["tests"].values():
            lines = Path(t["dir"], "cracks.txt").read_text().splitlines()
            rows = [l for l in lines if l and not l.startswith("#")]
            ids = [tuple(l.split()[3:5]) for l in rows]
            assert len(ids) == len(set(ids)), "a broken bond logged twice"
    study = json.loads(collect.read_text())["studies"]["tiny"]
    for key in ("parameter", "values", "ratio_t_c", "lateral_strain_80", "sigma_c_MPa",
                "sigma_t_MPa", "seeds"):
        assert key in study
    assert study["values"] == [0.0, 0.5] and study["seeds"] == 2
    assert all(n == 2 for n in study["ratio_t_c"]["n"])
    assert (out / "tiny" / "tiny.png").stat().st_size > 10000

    # a third start does nothing at all
    p = _cli(args)
    log = p.communicate(timeout=120)[0]
    assert p.returncode == 0 and "4 already finished, 0 to do" in log
    assert _snapshot(out) == after

    # a finished run's derived values follow the current rules: a stale record (here: one
    # without the crack origin, and a wrong sigma_t) is derived again from its outputs, and
    # no LAMMPS runs
    f = out / runs[0]
    rec = json.loads(f.read_text())
    good = rec["derived"]
    rec["derived"] = dict(good, sigma_t_MPa=1.0)
    del rec["derived"]["braz_crack_origin_r"]
    f.write_text(json.dumps(rec))
    p = _cli(args)
    log = p.communicate(timeout=120)[0]
    assert p.returncode == 0 and "4 already finished, 0 to do" in log
    assert json.loads(f.read_text())["derived"] == good
    again = _snapshot(out)
    assert {k: v for k, v in again.items() if not k.endswith("run.json")} == \
        {k: v for k, v in after.items() if not k.endswith("run.json")}

    # another specimen width: no finished run matches the new specification, so none is
    # reused (a stale run would give the old series under the new width)
    spec.write_text(TINY.replace("width_mm: 8", "width_mm: 7.5"))
    p = _cli(args)
    log = p.communicate(timeout=600)[0]
    assert p.returncode == 0 and "0 already finished, 4 to do" in log, log
    recs = [json.loads((out / k).read_text()) for k in runs]
    assert all(r["key"]["W"] == pytest.approx(0.0075) for r in recs)
    # each run's specimen was made anew at that width, and its tests read that specimen
    assert all(r["genesis"]["width_m"] == pytest.approx(0.0075) for r in recs)
    assert len(list(out.glob("specimens/*/seed*/genesis.done"))) == 4
    study = json.loads(collect.read_text())["studies"]["tiny"]
    assert study["width_mm"] == 7.5 and all(n == 2 for n in study["ratio_t_c"]["n"])


def test_findings_page_verdicts(tmp_path):
    """The findings page judges each finding by its stated rule: synthetic results with every
    trend of doc/parameter-sets.md are all reproduced; breaking one trend flips exactly that verdict."""
    import copy
    from findings_data import PAR, st
    from rockdem_tools import findings
    fs = findings.evaluate(PAR)
    assert [x["n"] for x in fs] == [1, 2, 3, 4, 5, 6, 7, 8]
    assert all(x["verdict"] == "reproduced" for x in fs), [x for x in fs if not x["ok"]]
    bad = copy.deepcopy(PAR)
    bad["studies"]["plain_envelope"]["ratio_t_c"]["mean"] = [0.40]          # finding 1
    bad["studies"]["stiffness_ratio"]["lateral_strain_80"]["mean"] = [-1e-4] * 4   # 3: flat
    bad["studies"]["clump_size"]["ratio_t_c"]["mean"][-1] = 0.15           # 8: ratio too high
    v = {x["n"]: x["verdict"] for x in findings.evaluate(bad)}
    assert v == {1: "**not reproduced**", 2: "reproduced", 3: "**not reproduced**",
                 4: "reproduced", 5: "reproduced", 6: "reproduced", 7: "reproduced",
                 8: "**not reproduced**"}
    # the headline study (more seeds at the two end points) decides finding 8 when present
    both = copy.deepcopy(PAR)
    both["studies"]["clump_headline"] = copy.deepcopy(PAR["studies"]["clump_size"])
    for q in ("values", "ratio_t_c", "lateral_strain_80", "sigma_c_MPa", "sigma_t_MPa"):
        h = both["studies"]["clump_headline"]
        h[q] = [h[q][0], h[q][-1]] if q == "values" else {
            k: [v[0], v[-1]] for k, v in h[q].items()}
    both["studies"]["clump_headline"]["seeds"] = 10
    f8 = [x for x in findings.evaluate(both) if x["n"] == 8][0]
    assert f8["verdict"] == "reproduced" and "headline (10 seeds)" in f8["got"]
    both["studies"]["clump_headline"]["ratio_t_c"]["mean"][-1] = 0.2
    f8 = [x for x in findings.evaluate(both) if x["n"] == 8][0]
    assert f8["verdict"] == "**not reproduced**"
    # 8b: the calibrated set against its plain-disk twins (needs the calibration ensemble)
    plain = copy.deepcopy(PAR)
    plain["studies"]["ldb_clumped_plain"] = st("clump", [0.0], [0.12], [8e-4], [9.0], [4.8], seeds=5)
    ldb = {"sigma_c_MPa": {"mean": 200.0}, "sigma_t_MPa": {"mean": 12.0},
           "lateral_strain_80": {"mean": -8e-3}}
    f8b = [x for x in findings.evaluate(plain, ldb) if x["n"] == "8b"][0]
    assert f8b["verdict"] == "reproduced", f8b
    assert "sigma_c x 22.2, sigma_t x 2.5, lateral strain at 80 % x 10.0" in f8b["got"]
    plain["studies"]["ldb_clumped_plain"]["sigma_c_MPa"]["mean"] = [40.0]   # only x 5
    f8b = [x for x in findings.evaluate(plain, ldb) if x["n"] == "8b"][0]
    assert f8b["verdict"] == "**not reproduced**"
    assert "8b" not in [x["n"] for x in findings.evaluate(plain)]        # no ensemble: no row
    # 7b: the same plain twins with rotations fixed
    plain["studies"]["ldb_clumped_plain_norotate"] = st("r", ["yes"], [None], [1e-3], [400.0],
                                                        [None], seeds=5)
    f7b = [x for x in findings.evaluate(plain) if x["n"] == "7b"][0]
    assert f7b["verdict"] == "reproduced" and "x 10.0" in f7b["got"], f7b
    plain["studies"]["ldb_clumped_plain_norotate"]["sigma_c_MPa"]["mean"] = [80.0]
    assert [x for x in findings.evaluate(plain) if x["n"] == "7b"][0]["verdict"] == \
        "**not reproduced**"
    # 1c: the headline points with curved jaws, against the flat-platen headline
    cj = copy.deepcopy(both)
    cj["studies"]["clump_headline_curved"] = st(
        "c", [0.0, 3e-3], [0.25, 0.09], [1e-4, 1e-3], [150, 3000], [37.5, 270], seeds=10,
        extra={"braz_crack_origin_r": {"mean": [0.2, 0.3], "sd": [0.1, 0.1]}})
    f1c = [x for x in findings.evaluate(cj) if x["n"] == "1c"][0]
    assert f1c["verdict"] == "reproduced", f1c
    assert "sigma_t 37.5 ± 1.0 MPa" in f1c["got"] and "curved x 1.25 and x 1.29" in f1c["got"]
    assert "curved 0.20 and 0.30, flat n/a and n/a" in f1c["got"]
    cj["studies"]["clump_headline_curved"]["ratio_t_c"]["mean"][-1] = 0.2
    assert [x for x in findings.evaluate(cj) if x["n"] == "1c"][0]["verdict"] == \
        "**not reproduced**"
    par = tmp_path / "parametric.json"
    par.write_text(json.dumps(PAR))
    md = tmp_path / "parametric.md"
    findings.write(par, None, md, sweep_seconds=3600)
    text = md.read_text()
    assert "| 8 |" in text and "60 min" in text
    with pytest.raises(ToolError):
        findings.write(tmp_path / "missing.json", None, md)


def test_sweep_paths_are_the_callers(tmp_path):
    """Run from another directory with relative paths: the sweep file is read and every output
    (the Python side's and LAMMPS's) is written under the caller's directory, none in the
    repository."""
    (tmp_path / "one.yaml").write_text(TINY.replace("values: [0.0, 0.5]", "values: [0.5]")
                                       .replace("seeds: 2", "seeds: 1"))
    env = dict(os.environ, PYTHONPATH=str(ROOT / "tools"))
    before = set(p.name for p in ROOT.iterdir())
    r = subprocess.run([sys.executable, "-m", "rockdem_tools", "sweep", "one.yaml", "-o", "rel/out"],
                       cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    runs = list((tmp_path / "rel" / "out").glob("tiny/*/seed1/run.json"))
    assert len(runs) == 1
    rec = json.loads(runs[0].read_text())
    for t in rec["tests"].values():
        d = Path(t["dir"])
        assert d.is_absolute() or (tmp_path / d).is_dir()
        assert ((tmp_path / d) / "log.lammps").exists() and ((tmp_path / d) / "timeseries.txt").exists()
    assert set(p.name for p in ROOT.iterdir()) == before, "nothing new in the repository"
    assert not (ROOT / "rel").exists()


def test_grain_studies_as_the_reference_built_them():
    """clump_grains (cap 1 = the plain twin, then caps on the disks per clump) and
    cluster_grains (caps only: its plain twin is clump_grains' cap 1) are judged by the rules
    of findings 8 and 6, with the ratio's standard error on the page."""
    import copy
    from findings_data import PAR, st
    from rockdem_tools import findings
    par = copy.deepcopy(PAR)
    par["studies"]["clump_grains"] = st("cap", [1, 2, 4], [0.17, 0.12, 0.08], [5e-4, 8e-4, 2e-3],
                                        [180, 600, 2000], [30, 60, 150], seeds=10,
                                        extra={"disks": {"mean": [888, 1650, 2740]}})
    par["studies"]["clump_grains"]["ratio_t_c"]["n"] = [10, 10, 10]
    par["studies"]["cluster_grains"] = st("cap", [2, 4], [0.15, 0.12], [6e-4, 9e-4], [200, 250],
                                          [30, 30], seeds=10)
    fs = {x["n"]: x for x in findings.evaluate(par)}
    g8, g6 = fs["8g"], fs["6g"]
    assert g8["verdict"] == "reproduced", g8
    # sd 0.01 over 10 runs: standard error 0.003
    assert "max 4: 0.080 ± 0.003 (2740 disks)" in g8["got"] and "plain: 0.170" in g8["got"]
    assert "sigma_c x 11.11, sigma_t x 5.00, lateral strain x 4.00" in g8["got"]
    assert g6["verdict"] == "reproduced", g6
    assert "plain: 0.170" in g6["got"] and "max 4: 0.120" in g6["got"]
    # the largest clumps' ratio above 0.10, or sigma_t rising more than sigma_c: not reproduced
    bad = copy.deepcopy(par)
    bad["studies"]["clump_grains"]["ratio_t_c"]["mean"][-1] = 0.15
    assert {x["n"]: x for x in findings.evaluate(bad)}["8g"]["verdict"] == "**not reproduced**"
    bad = copy.deepcopy(par)
    bad["studies"]["clump_grains"]["sigma_t_MPa"]["mean"][-1] = 3000
    assert {x["n"]: x for x in findings.evaluate(bad)}["8g"]["verdict"] == "**not reproduced**"
    # clusters whose ratio does not fall
    bad = copy.deepcopy(par)
    bad["studies"]["cluster_grains"]["ratio_t_c"]["mean"] = [0.18, 0.19]
    assert {x["n"]: x for x in findings.evaluate(bad)}["6g"]["verdict"] == "**not reproduced**"
    # without the plain twin the cluster study has no row
    del par["studies"]["clump_grains"]
    assert "6g" not in {x["n"] for x in findings.evaluate(par)}
