"""Tests of the Python tools (tools/rockdem_tools): pure crack statistics, readers, CLI errors,
and one short run of examples/plate/in.plate through LAMMPS.

Only test_plate_example_runs needs LAMMPS (the `lmp` fixture of conftest.py).
"""
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]

from rockdem_tools import ToolError    # noqa: E402
from rockdem_tools import cracks as ck    # noqa: E402
from rockdem_tools import io as rio    # noqa: E402

HEADER = """# ROCKDEM crack log: one row per broken parallel bond
# mode: 1 = tension, 2 = shear; angle in degrees [0,180) ccw from +x
# step time mode id1 id2 x y angle size fn fs moment
"""
# step time mode id1 id2 x y angle size fn fs moment
ROWS = [
    (100, 1e-5, 1, 3, 7, 0.001, 0.002, 5.0, 5e-4, 10.0, 1.0, 0.1),
    (100, 1e-5, 2, 4, 9, 0.003, 0.002, 95.0, 6e-4, -2.0, 5.0, 0.0),
    (150, 1.5e-5, 1, 1, 2, 0.004, 0.001, 175.0, 5e-4, 11.0, 0.5, 0.2),
    (200, 2e-5, 1, 5, 6, 0.002, 0.003, 15.0, 7e-4, 12.0, 0.2, 0.3),
    (300, 3e-5, 2, 8, 11, 0.005, 0.004, 100.0, 5e-4, 0.0, 6.0, 0.0),
    (300, 3e-5, 1, 10, 12, 0.006, 0.005, 0.0, 6e-4, 9.0, 0.1, 0.0),
]


def write_cracks(path, rows=ROWS, header=HEADER):
    with open(path, "w") as f:
        f.write(header)
        for r in rows:
            f.write(" ".join(str(v) for v in r) + "\n")
    return path


@pytest.fixture
def crackfile(tmp_path):
    return write_cracks(tmp_path / "cracks.txt")


def run_cli(*args, env_extra=None, cwd=None):
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT / "tools") + os.pathsep + env.get("PYTHONPATH", "")
    env.update(env_extra or {})
    for k, v in list(env.items()):
        if v is None:
            del env[k]
    return subprocess.run([sys.executable, "-m", "rockdem_tools", *map(str, args)],
                          capture_output=True, text=True, env=env, cwd=cwd or ROOT,
                          timeout=300)


# ---------------------------------------------------------------------------- pure functions

def test_fold_angles():
    a = ck.fold_angles([-10.0, 0.0, 179.9, 180.0, 190.0, 360.0, -180.0, 540.5, -1e-14])
    np.testing.assert_allclose(a, [170.0, 0.0, 179.9, 0.0, 10.0, 0.0, 0.0, 0.5, 0.0],
                               atol=1e-9)
    assert np.all((a >= 0.0) & (a < 180.0))


def test_counts_by_mode(crackfile):
    cr = rio.read_cracks(crackfile)
    assert ck.counts_by_mode(cr) == {"total": 6, "tension": 4, "shear": 2}
    empty = cr[:0]
    assert ck.counts_by_mode(empty) == {"total": 0, "tension": 0, "shear": 0}


def test_counts_by_mode_unknown_mode_reported(crackfile):
    cr = rio.read_cracks(crackfile)
    cr["mode"][0] = 3
    c = ck.counts_by_mode(cr)
    assert c["total"] == 6 and c["tension"] == 3 and c["shear"] == 2 and c["mode3"] == 1


def test_counts_vs_step(crackfile):
    cr = rio.read_cracks(crackfile)
    steps, cum = ck.counts_vs_step(cr)
    assert steps.tolist() == [100, 150, 200, 300]
    assert cum["total"].tolist() == [2, 3, 4, 6]
    assert cum["tension"].tolist() == [1, 2, 3, 4]
    assert cum["shear"].tolist() == [1, 1, 1, 2]
    steps, cum = ck.counts_vs_step(cr, [0, 99, 100, 250, 1000])
    assert cum["total"].tolist() == [0, 0, 2, 4, 6]
    assert cum["shear"].tolist() == [0, 0, 1, 1, 2]


def test_rose_bins_per_mode(crackfile):
    cr = rio.read_cracks(crackfile)
    edges, rose = ck.rose_bins(cr, nbins=18)
    assert edges[0] == 0.0 and edges[-1] == 180.0 and len(edges) == 19
    # tension angles 5, 175, 15, 0 -> bins 0, 17, 1, 0
    expect_t = np.zeros(18, int)
    for b in (0, 17, 1, 0):
        expect_t[b] += 1
    # shear angles 95, 100 -> bins 9, 10
    expect_s = np.zeros(18, int)
    expect_s[9] += 1
    expect_s[10] += 1
    assert rose["tension"].tolist() == expect_t.tolist()
    assert rose["shear"].tolist() == expect_s.tolist()
    assert rose["total"].tolist() == (expect_t + expect_s).tolist()


def test_rose_bins_fold_out_of_range_angles(crackfile):
    cr = rio.read_cracks(crackfile)
    cr["angle"] = [185.0, -5.0, 360.0, 90.0, 270.0, 179.999]
    _, rose = ck.rose_bins(cr, nbins=4)    # 45-degree bins
    # folded: 5 -> 0, 175 -> 3, 0 -> 0, 90 -> 2, 90 -> 2, 179.999 -> 3
    assert rose["total"].tolist() == [2, 0, 2, 2]
    _, wrose = ck.rose_bins(cr, nbins=4, weights="size")
    np.testing.assert_allclose(wrose["total"].sum(), cr["size"].sum())


def test_rose_bins_rejects_zero_bins(crackfile):
    with pytest.raises(ValueError):
        ck.rose_bins(rio.read_cracks(crackfile), nbins=0)


def test_summary_json_ready(crackfile):
    s = ck.summary(rio.read_cracks(crackfile), nbins=6)
    json.dumps(s)
    assert s["counts"]["total"] == 6
    assert s["first_step"] == 100 and s["last_step"] == 300
    assert sum(s["rose"]["tension"]) == 4 and sum(s["rose"]["shear"]) == 2


# ---------------------------------------------------------------------------- readers

def test_read_cracks_columns_and_types(crackfile):
    cr = rio.read_cracks(crackfile)
    assert cr.dtype.names == rio.CRACK_COLUMNS
    assert len(cr) == 6
    assert cr["step"].dtype.kind == "i" and cr["mode"].dtype.kind == "i"
    assert cr["id1"].tolist() == [3, 4, 1, 5, 8, 10]
    assert cr["angle"][2] == 175.0 and cr["size"][3] == 7e-4


def test_read_cracks_header_only_is_empty(tmp_path):
    cr = rio.read_cracks(write_cracks(tmp_path / "c.txt", rows=[]))
    assert len(cr) == 0 and cr.dtype.names == rio.CRACK_COLUMNS


def test_read_cracks_without_header_uses_standard_columns(tmp_path):
    cr = rio.read_cracks(write_cracks(tmp_path / "c.txt", header=""))
    assert len(cr) == 6 and cr["mode"].tolist() == [1, 2, 1, 1, 2, 1]


@pytest.mark.parametrize("content, message", [
    ("", "empty"),
    (HEADER + "100 1e-5 1 3 7 0.001\n", "expected 12 columns"),
    (HEADER + "100 1e-5 1 3 7 0.001 0.002 abc 5e-4 10 1 0.1\n", "not a number"),
    ("# step time mode id1 id2 fn\n1 0 1 1 2 3\n", "lacks column"),
])
def test_read_cracks_bad_files(tmp_path, content, message):
    p = tmp_path / "bad.txt"
    p.write_text(content)
    with pytest.raises(ToolError, match=message):
        rio.read_cracks(p)


def test_read_cracks_missing_file(tmp_path):
    with pytest.raises(ToolError, match="does not exist"):
        rio.read_cracks(tmp_path / "nope.txt")


LOG = """LAMMPS (4 Feb 2025)
units si
Per MPI rank memory allocation (min/avg/max) = 1 | 1 | 1 Mbytes
   Step          Time           v_F         f_crk[1]
         0   0              0              0
       100   1e-05          5.5            0
WARNING: Fix rock/timestep: something (file.cpp:1)
       200   2e-05          7.25           3
Loop time of 0.1 on 1 procs for 200 steps with 10 atoms
   Step          Atoms
       200   10
Loop time of 0.0 on 1 procs for 0 steps with 10 atoms
"""


def test_read_log(tmp_path):
    p = tmp_path / "log.lammps"
    p.write_text(LOG)
    runs = rio.read_log(p)
    assert len(runs) == 2
    assert runs[0]["Step"].tolist() == [0, 100, 200]
    assert runs[0]["v_F"].tolist() == [0.0, 5.5, 7.25]
    assert runs[0]["f_crk[1]"][-1] == 3
    th = rio.thermo_with(runs, "v_F")
    assert th["Step"].tolist() == [0, 100, 200]
    assert rio.thermo_with(runs, "v_nothing") is None


def test_read_log_fallback_parser_matches(tmp_path):
    p = tmp_path / "log.lammps"
    p.write_text(LOG + "   Step          v_F\n       300   1.0\n")    # cut-short last run
    runs = rio._parse_log_fallback(p)
    assert len(runs) == 3
    assert runs[0]["v_F"] == [0.0, 5.5, 7.25]
    assert runs[2]["v_F"] == [1.0]


def test_read_log_empty_and_missing(tmp_path):
    p = tmp_path / "log.lammps"
    p.write_text("LAMMPS (4 Feb 2025)\nERROR: Unknown command: foo\n")
    with pytest.raises(ToolError, match="no thermo"):
        rio.read_log(p)
    with pytest.raises(ToolError, match="does not exist"):
        rio.read_log(tmp_path / "missing.log")


def dump_text(step, rows):
    out = [f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(rows)}\n",
           "ITEM: BOX BOUNDS ff ff pp\n0 0.01\n0 0.01\n-0.5 0.5\n",
           "ITEM: ATOMS id type x y radius vx vy omegaz\n"]
    out += [" ".join(str(v) for v in r) + "\n" for r in rows]
    return "".join(out)


DISKS = [(1, 1, 0.001, 0.001, 3e-4, 0, 0, 0), (2, 1, 0.0016, 0.001, 3e-4, 0.1, 0, 2.0),
         (3, 1, 0.003, 0.002, 3.5e-4, 0, -0.1, 0)]


def test_read_dump(tmp_path):
    p = tmp_path / "dump.txt"
    p.write_text(dump_text(0, DISKS) + dump_text(500, DISKS[:2]))
    snaps = rio.read_dump(p)
    assert [s.step for s in snaps] == [0, 500]
    assert len(snaps[0]) == 3 and len(snaps[1]) == 2
    a = snaps[0].atoms
    assert a["id"].dtype.kind == "i" and a["id"].tolist() == [1, 2, 3]
    assert a["radius"][2] == 3.5e-4 and a["omegaz"][1] == 2.0
    assert snaps[0].box[0] == (0.0, 0.01)
    last = rio.read_dump(p, last_only=True)
    assert len(last) == 1 and last[0].step == 500


def test_read_dump_truncated_and_empty(tmp_path):
    p = tmp_path / "dump.txt"
    p.write_text(dump_text(0, DISKS)[:-40])
    with pytest.raises(ToolError, match="truncated"):
        rio.read_dump(p)
    p.write_text("")
    with pytest.raises(ToolError, match="no snapshot"):
        rio.read_dump(p)


def test_crack_segments_geometry(crackfile):
    from rockdem_tools import plots
    cr = rio.read_cracks(crackfile)
    seg = plots.crack_segments(cr)
    assert seg.shape == (6, 2, 2)
    length = np.hypot(*(seg[:, 1] - seg[:, 0]).T)
    np.testing.assert_allclose(length, cr["size"])
    mid = seg.mean(axis=1)
    np.testing.assert_allclose(mid[:, 0], cr["x"])
    np.testing.assert_allclose(mid[:, 1], cr["y"])
    # row 0: angle 5 deg -> direction (cos 5, sin 5)
    d = seg[0, 1] - seg[0, 0]
    np.testing.assert_allclose(np.degrees(np.arctan2(d[1], d[0])), 5.0)


# ---------------------------------------------------------------------------- command line

def test_cli_cracks_summary(crackfile):
    r = run_cli("cracks", crackfile)
    assert r.returncode == 0, r.stderr
    assert "6 cracks (tension 4, shear 2)" in r.stdout
    r = run_cli("cracks", crackfile, "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["counts"] == {"total": 6, "tension": 4, "shear": 2}


def test_cli_cracks_missing_file(tmp_path):
    r = run_cli("cracks", tmp_path / "nope.txt")
    assert r.returncode != 0
    assert "does not exist" in r.stderr and "nope.txt" in r.stderr
    assert "Traceback" not in r.stderr


def test_cli_cracks_empty_file(tmp_path):
    p = tmp_path / "empty.txt"
    p.write_text("")
    r = run_cli("cracks", p)
    assert r.returncode != 0 and "empty" in r.stderr and "Traceback" not in r.stderr


def test_cli_plot_cracks(tmp_path, crackfile):
    d = tmp_path / "dump.txt"
    d.write_text(dump_text(0, DISKS))
    png = tmp_path / "map.png"
    r = run_cli("plot-cracks", crackfile, d, "-o", png)
    assert r.returncode == 0, r.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_cli_plot_cracks_errors(tmp_path, crackfile):
    png = tmp_path / "map.png"
    r = run_cli("plot-cracks", crackfile, tmp_path / "nodump", "-o", png)
    assert r.returncode != 0 and "dump file" in r.stderr and "does not exist" in r.stderr
    d = tmp_path / "dump.txt"
    d.write_text(dump_text(0, DISKS))
    r = run_cli("plot-cracks", crackfile, d, "-o", png, "--step", 77)
    assert r.returncode != 0 and "no snapshot at step 77" in r.stderr
    r = run_cli("plot-cracks", crackfile, d)    # -o is required
    assert r.returncode != 0
    assert not png.exists()


def test_cli_demo_without_lammps(tmp_path):
    r = run_cli("plate", "--outdir", tmp_path / "demo", env_extra={"ROCKDEM_LMP": None})
    assert r.returncode != 0 and "ROCKDEM_LMP is not set" in r.stderr


def test_cli_demo_lammps_fails(tmp_path):
    fake = tmp_path / "lmp"
    fake.write_text("#!/bin/sh\necho 'ERROR: Unknown command: boom (src/input.cpp:1)'\nexit 3\n")
    fake.chmod(0o755)
    r = run_cli("plate", "--outdir", tmp_path / "demo", env_extra={"ROCKDEM_LMP": str(fake)})
    assert r.returncode != 0
    assert "LAMMPS failed (exit status 3)" in r.stderr and "boom" in r.stderr


def test_cli_demo_missing_outputs(tmp_path):
    fake = tmp_path / "lmp"
    fake.write_text("#!/bin/sh\necho 'LAMMPS (4 Feb 2025)'\nexit 0\n")
    fake.chmod(0o755)
    r = run_cli("plate", "--outdir", tmp_path / "demo", env_extra={"ROCKDEM_LMP": str(fake)})
    assert r.returncode != 0 and "is missing" in r.stderr


def test_cli_usage_errors():
    r = run_cli()
    assert r.returncode != 0 and "COMMAND" in r.stderr
    r = run_cli("frobnicate")
    assert r.returncode != 0


# ---------------------------------------------------------------------------- LAMMPS

def test_plate_example_runs(lmp):
    """The plate example, reduced (15 mm plate, about 600 disks), breaks with cracks logged."""
    deck = (ROOT / "examples/plate/in.plate").read_text()
    res = lmp(deck, variables={"outdir": "out", "W": 0.015, "H": 0.015, "speed": 0.2,
                               "nmax": 10000, "dumpevery": 500}, timeout=300)
    out = res.dir / "out"
    for name in ("cracks.txt", "dump.plate", "final.dump"):
        assert (out / name).is_file(), name
    cr = rio.read_cracks(out / "cracks.txt")
    c = ck.counts_by_mode(cr)
    assert c["total"] > 20, c
    assert c["tension"] > 0
    assert c["tension"] + c["shear"] == c["total"]    # every record is one of the two modes
    th = res.thermo(run_index=-2)    # the tension run (the last run is the 1000-step tail)
    assert th["f_crk[1]"][-1] <= c["total"]
    assert th["f_crk[2]"][-1] + th["f_crk[3]"][-1] == th["f_crk[1]"][-1]
    F = th["v_F"]
    assert F.max() > 0 and F[-1] < 0.1 * F.max()    # stopped by the force-drop rule
    snap = rio.read_dump(out / "final.dump")[-1]
    assert 400 < len(snap) < 800
    assert np.all(snap.atoms["radius"] >= 2.5e-4 * (1 - 1e-9))
    assert np.all(snap.atoms["radius"] <= 3.75e-4 * (1 + 1e-9))
    # the tools read the outputs and draw the crack map
    r = run_cli("cracks", out / "cracks.txt", "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["counts"] == c
    r = run_cli("plot-cracks", out / "cracks.txt", out / "dump.plate", "-o", out / "map.png")
    assert r.returncode == 0, r.stderr
    assert (out / "map.png").stat().st_size > 10000


# ------------------------------------------------------------- bad arguments: messages, not tracebacks

@pytest.mark.parametrize("args, message", [
    (["cracks", "{cracks}", "--bins", "0"], "--bins: 0 must be >= 1"),
    (["calibrate", "--set", "nosuchset", "-o", "{tmp}/cal"], "unknown parameter set 'nosuchset'"),
    (["calibrate", "--set", "sulfaset-clumped", "--seeds", "abc", "-o", "{tmp}/cal"],
     "'abc' is not a comma-separated list of integers"),
    (["calibrate", "--set", "sulfaset-clumped", "--width", "-0.01", "-o", "{tmp}/cal"],
     "-0.01 must be a finite number > 0"),
    (["calibrate", "--set", "sulfaset-clumped", "--sigma3", "0,x", "-o", "{tmp}/cal"],
     "'0,x' is not a comma-separated list of numbers"),
    (["calibrate", "--set", "sulfaset-clumped", "--jobs", "0", "-o", "{tmp}/cal"],
     "0 must be >= 1"),
    (["derive", "brazilian", "{tmp}/ts.txt", "--log", "{tmp}/nothere.log"],
     "--log '{tmp}/nothere.log' not found"),
    (["derive", "brazilian", "{tmp}/ts.txt", "--diameter", "0.03", "--thickness", "0"],
     "--thickness: 0 must be a finite number > 0"),
    (["derive", "compression", "{tmp}/nothere.txt"], "nothere.txt"),
    (["findings", "--parametric", "{tmp}/empty.json", "-o", "{tmp}/f.md"],
     "is not a parametric summary (not valid JSON"),
    (["findings", "--parametric", "{tmp}/nostudies.json", "-o", "{tmp}/f.md"], "holds no studies"),
    (["sweep", "{tmp}/bad.yaml", "-o", "{tmp}/sw"], "is not valid YAML"),
    (["report", "{tmp}/nothere.json", "-o", "{tmp}/rep"], "nothere.json"),
])
def test_cli_bad_arguments_are_messages(tmp_path, crackfile, args, message):
    (tmp_path / "empty.json").write_text("")
    (tmp_path / "nostudies.json").write_text("{}")
    (tmp_path / "bad.yaml").write_text("study: [unclosed\n  base: x: y\n")
    (tmp_path / "ts.txt").write_text("# step force_N_per_m\n0 0\n100 1\n")
    fill = {"tmp": str(tmp_path), "cracks": str(crackfile)}
    r = run_cli(*[a.format(**fill) for a in args])
    assert r.returncode in (1, 2), (r.returncode, r.stderr)
    assert "Traceback" not in r.stderr + r.stdout, r.stderr
    assert message.format(**fill) in r.stderr, r.stderr
    assert not (tmp_path / "cal" / "report.md").exists()


def test_cli_plot_cracks_into_a_new_folder(tmp_path, crackfile):
    """-o into a folder that does not exist yet: the folder is made."""
    d = tmp_path / "dump.txt"
    d.write_text(dump_text(0, DISKS))
    png = tmp_path / "new" / "deeper" / "map.png"
    r = run_cli("plot-cracks", crackfile, d, "-o", png)
    assert r.returncode == 0, r.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_calibrate_refuses_a_folder_of_other_settings(tmp_path):
    """A folder holds one calibration: other seeds are refused (the old report and seed folders
    would be mixed with the new), --force replaces them, the same settings go on."""
    from rockdem_tools import calibrate as cal
    out = tmp_path / "cal"
    settings = {"set": "sulfaset-clumped", "seeds": [1, 2]}
    out.mkdir()
    cal._guard_folder(out, settings, force=False)
    (out / "seed1").mkdir()
    (out / "report.md").write_text("old")
    cal._guard_folder(out, settings, force=False)        # the same settings: resume
    assert (out / "seed1").is_dir()
    with pytest.raises(ToolError, match=r"holds the results of other settings \(seeds \[1, 2\] "
                                        r"-> \[2, 3\]\); choose another folder, or --force"):
        cal._guard_folder(out, dict(settings, seeds=[2, 3]), force=False)
    assert (out / "seed1").is_dir() and (out / "report.md").read_text() == "old"
    cal._guard_folder(out, dict(settings, seeds=[2, 3]), force=True)
    assert not (out / "seed1").exists() and not (out / "report.md").exists()
    assert json.loads((out / cal.SETTINGS).read_text())["seeds"] == [2, 3]
    # results from before the settings record are not overwritten silently either
    old = tmp_path / "old"
    (old / "seed4").mkdir(parents=True)
    with pytest.raises(ToolError, match="results without a settings record"):
        cal._guard_folder(old, settings, force=False)
    r = run_cli("calibrate", "--set", "sulfaset-clumped", "--seeds", "7", "-o", old)
    assert r.returncode == 1 and "holds the results of other settings" in r.stderr
    assert "Traceback" not in r.stderr


# ------------------------------------------------------------- what the figures show

def test_crack_map_shows_every_crack_and_disk(tmp_path, crackfile, captured):
    from matplotlib.collections import EllipseCollection, LineCollection
    from rockdem_tools import plots
    cr = rio.read_cracks(crackfile)
    d = tmp_path / "dump.txt"
    d.write_text(dump_text(0, DISKS))
    plots.plot_crack_map(cr, rio.read_dump(d)[-1], tmp_path / "map.png")
    ax = captured[-1].axes[0]
    assert ax.get_xlabel() == "x (mm)" and ax.get_ylabel() == "y (mm)"
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["tension (4)", "shear (2)"]
    segs = [c for c in ax.collections if isinstance(c, LineCollection)]
    assert sorted(len(c.get_segments()) for c in segs) == [2, 4]
    disks = [c for c in ax.collections if isinstance(c, EllipseCollection)]
    assert len(disks) == 1 and len(disks[0].get_offsets()) == len(DISKS)
    # every disk centre (mm) inside the axes
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    for _, _, x, y, *_ in DISKS:
        assert x0 < x * 1e3 < x1 and y0 < y * 1e3 < y1
    # and every crack midpoint
    for c in segs:
        for s in c.get_segments():
            mx, my = np.mean(s, axis=0)
            assert x0 < mx < x1 and y0 < my < y1


def test_rose_counts_every_crack_twice(tmp_path, crackfile, captured):
    """Folded to [0, 180) and mirrored: each crack is one bar height in each half."""
    from rockdem_tools import plots
    cr = rio.read_cracks(crackfile)
    plots.plot_rose(cr, tmp_path / "rose.png", nbins=6)
    ax = captured[-1].axes[0]
    heights = sum(p.get_height() for p in ax.patches)
    assert heights == pytest.approx(2 * len(cr))
    assert "6 cracks" in ax.get_title() and "30 deg bins" in ax.get_title()
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["tension", "shear"]


def test_front_door_runs_the_tools(crackfile, tmp_path):
    """tools/rockdem <tool> runs rockdem_tools with the interpreter it installed the libraries
    for, in the caller's directory, whatever python3 comes first on PATH."""
    fake = tmp_path / "bin"
    fake.mkdir()
    (fake / "python3").write_text("#!/bin/sh\necho 'not this python' >&2\nexit 3\n")
    (fake / "python3").chmod(0o755)
    env = dict(os.environ, PATH=f"{fake}:{os.environ['PATH']}")
    r = subprocess.run([str(ROOT / "tools" / "rockdem"), "cracks", crackfile.name],
                       cwd=crackfile.parent, env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    assert "6 cracks (tension 4, shear 2)" in r.stdout


def test_demo_writes_only_into_its_folder(tmp_path, monkeypatch):
    """The main job's record (demo.json) goes to its output folder; the repository's tracked
    files are as they were (bench/demo.py keeps the committed record)."""
    import json as _json
    import subprocess as _sp
    from rockdem_tools import calibrate as cal
    from rockdem_tools import report as rep
    root = cal.ROOT

    def status():
        return _sp.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                       capture_output=True, text=True).stdout

    before = status()
    seen = {}

    def fake_calibrate(pset, seeds, width, height, out, **kw):
        seen["out"] = Path(out)
        Path(out).mkdir(parents=True, exist_ok=True)
        return {"disks": 1216}, 1.0

    monkeypatch.setattr(cal, "calibrate", fake_calibrate)
    monkeypatch.setattr(rep, "format_table", lambda s: "table")
    monkeypatch.chdir(tmp_path)
    cal.demo()
    assert seen["out"] == Path("results") / "demo"      # the caller's directory
    rec = _json.loads((tmp_path / "results" / "demo" / "demo.json").read_text())
    assert rec["disks"] == 1216 and rec["seconds"] >= 0
    assert status() == before


def test_calibration_targets_come_from_their_data_file(tmp_path):
    from rockdem_tools import report
    assert report.TARGETS["sulfaset-clumped"]["reference"]["sigma_c_MPa"] == 12.27
    assert report.TARGETS["sulfaset-clumped"]["acceptance"]["phi_deg"] == ["abs", 3.0, "reference"]
    bad = tmp_path / "targets.yaml"
    bad.write_text("myset:\n  lab: {}\n  reference: {}\n  notes: ''\n"
                   "  acceptance:\n    sigma_c_MPa: [within, 0.1, lab]\n")
    with pytest.raises(ToolError, match=r"set myset, sigma_c_MPa: acceptance must be"):
        report.load_targets(bad)
    bad.write_text("myset:\n  lab: {}\n")
    with pytest.raises(ToolError, match=r"set myset lacks 'reference'"):
        report.load_targets(bad)
