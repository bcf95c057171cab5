"""Checkpoint and resume: a compression or Brazilian test killed with SIGKILL
part way, after at least one checkpoint, and started again with the same command resumes from
its last checkpoint and ends exactly as an uninterrupted run of the same command on as many
ranks: the same crack log, time series, final particle dump and RESULT lines, byte for byte.

Why exact: an uninterrupted run that saves a checkpoint and runs on first makes its state
what a restart gives (inputs/checkpoint_run.lmp: run 0, clumps derived again, the time series
opened again, the shrink-wrap margin and the rank grid as read_restart sets them), so both
execute the same steps on the same state; the restart holds every double in binary and the
deck variables are written with 17 digits. (Round-off differences would be amplified by the
fracture: 1e-4 in sigma_c within 5000 steps on this specimen.)

The runs go through rockdem_tools.runner, so "the same command" is the Python driver's call;
the killed call runs in its own process group and is killed with everything it started."""
import os
import random
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from rockdem_tools import runner

W, H = 0.008, 0.016
PSET = "sulfaset-clumped"


@pytest.fixture(scope="module")
def specimen(tmp_path_factory):
    out = tmp_path_factory.mktemp("spec")
    runner.genesis(PSET, W, H, 3, out, quiet=True)
    return out


def call(kind, spec, out, ranks, speed, checkpoint, sigma3=0.0, dumpevery=0):
    """The Python source of the runner call (the 'command' that is killed and re-run)."""
    if kind == "compression":
        dv = {"dumpevery": dumpevery} if dumpevery else None
        return (f"runner.compression({PSET!r}, {str(spec)!r}, {sigma3!r}, {speed!r}, "
                f"{str(out)!r}, checkpoint={checkpoint}, np_ranks={ranks}, quiet=True, "
                f"deck_vars={dv!r})")
    jaws = "curved" if kind == "brazilian-curved" else "flat"
    return (f"runner.brazilian({PSET!r}, {str(spec)!r}, {speed!r}, {str(out)!r}, "
            f"checkpoint={checkpoint}, np_ranks={ranks}, quiet=True, jaws={jaws!r})")


def run_call(src):
    return eval(src, {"runner": runner})


def timed_call(src):
    """The call's result and its wall time: the kill's delay is a share of it, so that the kill
    lands mid-run on a fast machine as on a slow one (a fixed delay outlasted a 1 s run)."""
    t0 = time.time()
    res = run_call(src)
    return res, time.time() - t0


def span_delay(span):
    """Kill delays after the first checkpoint: 2-25 % of an uninterrupted run's wall time
    (that run starts up, which takes longer than the first checkpoint)."""
    return (0.02 * span, 0.25 * span)


def prepare(spec, out):
    out.mkdir(parents=True, exist_ok=True)
    (out / "clumps.rigid").write_bytes((spec / "clumps.rigid").read_bytes())


def job_processes(out):
    pids = []
    for p in Path("/proc").iterdir():
        if not p.name.isdigit():
            continue
        try:
            cmd = (p / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        if str(out) in cmd and "lmp" in cmd:
            pids.append(int(p.name))
    return pids


def kill_after_checkpoint(src, out, seed, timeout=300, vars_name="checkpoint.vars",
                          done="final.dump", ready=None, delay=(0.05, 0.8)):
    """Start the call in its own process group; once a checkpoint exists (and ready(text of the
    vars file) holds), wait a random-ish while and SIGKILL the group. Returns the step of the
    checkpoint seen at the kill. vars_name: the deck's vars file; done: a file only a finished
    run writes."""
    vars_file = out / vars_name
    proc = subprocess.Popen([sys.executable, "-c", f"from rockdem_tools import runner\n{src}"],
                            start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    t0 = time.time()

    def seen():
        try:
            return ready is None or ready(vars_file.read_text())
        except OSError:    # not there yet (or renamed over just now)
            return False

    while not (vars_file.exists() and seen()):
        assert proc.poll() is None, "the run ended before the checkpoint awaited"
        assert time.time() - t0 < timeout, "no checkpoint within the timeout"
        time.sleep(0.02)
    time.sleep(random.Random(seed).uniform(*delay))
    assert proc.poll() is None, "the run ended before the kill: lengthen it"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    # Open MPI puts its ranks in process groups of their own: kill the job's ranks as well
    # (found by the run folder on their command line, unique to this test)
    for _ in range(100):
        left = job_processes(out)
        if not left:
            break
        for pid in left:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        time.sleep(0.05)
    assert not job_processes(out), "every process of the killed run is gone"
    m = re.search(r"ckpt_step index (\d+)", vars_file.read_text())
    assert m and not (out / done).exists(), "killed mid-run, checkpoint left behind"
    return int(m.group(1))


def rows(path):
    return np.loadtxt(path, comments="#", ndmin=2)


def compare(res, ref, out, refdir, ckpt_step):
    timing = ("seconds", "cpu_seconds")    # of the process, not of the run
    assert {k: v for k, v in res.items() if k not in timing} == \
        {k: v for k, v in ref.items() if k not in timing}
    for f in ("cracks.txt", "timeseries.txt", "final.dump"):
        assert (out / f).read_bytes() == (refdir / f).read_bytes(), f"{f} differs"
    ts = rows(out / "timeseries.txt")
    # continuous: a row every printevery steps, each step once
    steps = ts[:, 0]
    assert set(np.diff(steps)) == {100.0}
    assert ckpt_step in steps and steps[-1] > ckpt_step
    # the tools read it with its header (the continuation comment is one word, never a header)
    from rockdem_tools import io
    cols = io.read_series(out / "timeseries.txt")
    assert "step" in cols and len(cols["step"]) == ts.shape[0]
    assert "# continued_from_checkpoint" in (out / "timeseries.txt").read_text()
    c = rows(out / "cracks.txt")
    keys = [(int(r[0]), int(r[3]), int(r[4])) for r in c]
    assert len(keys) == len(set(keys)), "no crack recorded twice"
    assert not (out / "checkpoint.vars").exists() and not list(out.glob("checkpoint-*")), \
        "a finished run removes its checkpoint"


@pytest.mark.parametrize("kind,ranks,speed,checkpoint", [
    ("compression", 1, 0.05, 3000),
    ("compression", 2, 0.2, 2000),
    ("brazilian", 1, 0.01, 2000),
    # curved jaws: their places (computed from the disks at the start) come back from the
    # checkpoint, not from the disks at the resume
    ("brazilian-curved", 2, 0.01, 2000),
])
def test_kill_and_resume_matches_uninterrupted(tmp_path, specimen, kind, ranks, speed,
                                               checkpoint):
    spec = specimen / "specimen.restart"
    refdir, out = tmp_path / "ref", tmp_path / "killed"
    prepare(specimen, refdir)
    prepare(specimen, out)
    ref, span = timed_call(call(kind, spec, refdir, ranks, speed, checkpoint))
    assert ref["steps"] > 0
    src = call(kind, spec, out, ranks, speed, checkpoint)
    ckpt = kill_after_checkpoint(src, out, seed=ranks * 7 + len(kind), delay=span_delay(span))
    res = run_call(src)
    assert (out / "log.lammps.1").exists(), "the runner keeps the killed run's log"
    log = (out / "log.lammps").read_text()
    assert f"resuming from the checkpoint of step {ckpt}" in log
    compare(res, ref, out, refdir, ckpt)
    if kind == "compression":
        c = rows(out / "cracks.txt")
        assert c.shape[0] > 10 and c[:, 0].max() > ckpt, "cracks form after the checkpoint"


def test_dump_series_resume_matches(tmp_path, specimen):
    """-var dumpevery: the particle dump, the crack dump local and the bond dump local of a
    killed and resumed run are those of the uninterrupted one, byte for byte; the crack dump
    holds every crack of the log once."""
    spec = specimen / "specimen.restart"
    refdir, out = tmp_path / "ref", tmp_path / "killed"
    prepare(specimen, refdir)
    prepare(specimen, out)
    ref, span = timed_call(call("compression", spec, refdir, 1, 0.1, 3000, dumpevery=1000))
    src = call("compression", spec, out, 1, 0.1, 3000, dumpevery=1000)
    ckpt = kill_after_checkpoint(src, out, seed=11, delay=span_delay(span))
    res = run_call(src)
    compare(res, ref, out, refdir, ckpt)
    for f in ("dump.particles", "cracks.local", "bonds.local", "peak.dump"):
        assert (out / f).read_bytes() == (refdir / f).read_bytes(), f"{f} differs"
    local = read_local(out / "cracks.local")
    log = rows(out / "cracks.txt")
    assert sum(len(r) for r in local.values()) == log.shape[0] > 10
    # one frame per output step (no empty frame of the checkpoint step written again)
    assert (out / "cracks.local").read_text().count("ITEM: TIMESTEP") == len(local)
    assert all(s % 1000 == 0 for s in local)
    ids = {(int(r[1]), int(r[4]), int(r[5])) for rr in local.values() for r in rr}
    assert ids == {(int(r[0]), int(r[3]), int(r[4])) for r in log}


def read_local(path):
    """A LAMMPS dump local in ten lines: {step: rows (lists of floats)}."""
    frames, lines = {}, Path(path).read_text().splitlines()
    for k, line in enumerate(lines):
        if line == "ITEM: TIMESTEP":
            step, n = int(lines[k + 1]), int(lines[k + 3])
            head = next(j for j in range(k, len(lines)) if lines[j].startswith("ITEM: ENTRIES"))
            frames[step] = [list(map(float, r.split())) for r in lines[head + 1:head + 1 + n]]
    return frames


def test_biaxial_resume_matches(tmp_path, specimen):
    """sigma3 > 0: the servo side walls and the isotropic phase are restored too."""
    spec = specimen / "specimen.restart"
    refdir, out = tmp_path / "ref", tmp_path / "killed"
    prepare(specimen, refdir)
    prepare(specimen, out)
    ref, span = timed_call(call("compression", spec, refdir, 1, 0.1, 3000, sigma3=1e6))
    src = call("compression", spec, out, 1, 0.1, 3000, sigma3=1e6)
    ckpt = kill_after_checkpoint(src, out, seed=5, delay=span_delay(span))
    res = run_call(src)
    assert "isotropic_steps" in res
    compare(res, ref, out, refdir, ckpt)


def test_resume_refuses_another_command(tmp_path, specimen):
    """A checkpoint left by one command is not resumed by a different one."""
    spec = specimen / "specimen.restart"
    out = tmp_path / "killed"
    prepare(specimen, out)
    src = call("compression", spec, out, 1, 0.05, 3000)
    kill_after_checkpoint(src, out, seed=1, delay=(0.02, 0.2))   # the run takes about 2 s
    with pytest.raises(runner.RunError, match=r"saved with speed = 0.05, this run has speed = 0.1"):
        runner.compression(PSET, spec, 0.0, 0.1, out, checkpoint=3000, quiet=True)


def test_resume_refuses_another_material_value(tmp_path, specimen):
    """Every value of the parameter set is matched (p_*), the ones given by -var too: a kill
    and a rerun with another friction is an error, not a run that mixes two materials."""
    spec = specimen / "specimen.restart"
    out = tmp_path / "killed"
    prepare(specimen, out)
    src = call("compression", spec, out, 1, 0.05, 3000)
    kill_after_checkpoint(src, out, seed=3, delay=(0.02, 0.2))
    v = {"set": PSET, "spec": spec, "sigma3": 0.0, "speed": 0.05, "out": out,
         "checkpoint": 3000}
    with pytest.raises(runner.RunError, match=r"saved with p_mu = 0.75, this run has p_mu = 0.3"):
        runner.run_deck("compression.lmp", dict(v, p_mu=0.3), out, quiet=True)
    # a value the set does not have, added on the command line
    with pytest.raises(runner.RunError, match=r"saved without p_extra, this run has p_extra = 1"):
        runner.run_deck("compression.lmp", dict(v, p_extra=1), out, quiet=True)
    assert (out / "checkpoint.vars").exists(), "the checkpoint is kept"
    res = runner.run_deck("compression.lmp", v, out, quiet=True)    # the same command resumes
    assert res["peak_stress_MPa"] > 0
    assert "resuming from the checkpoint" in (out / "log.lammps").read_text()


def test_checkpoint_zero_writes_none(tmp_path, specimen):
    out = tmp_path / "nock"
    prepare(specimen, out)
    r = runner.compression(PSET, specimen / "specimen.restart", 0.0, 0.2, out, checkpoint=0,
                           quiet=True)
    assert r["steps"] > 0
    assert "rock/checkpoint: step" not in (out / "log.lammps").read_text()
    assert not list(out.glob("checkpoint*"))


TRUNC_DECK = """
dimension 2
region box block 0 1 0 1 -0.5 0.5
create_box 1 box
mass 1 1
reset_timestep 300
rock/checkpoint truncate cracks.txt
rock/checkpoint truncate/setup ts.txt
rock/checkpoint truncate/dump dump.txt
rock/checkpoint truncate missing.txt
"""


def test_truncate_rules(lmp, tmp_path):
    d = tmp_path / "trunc"
    d.mkdir()
    (d / "cracks.txt").write_text("# header\n# cols\n100 a\n300 b\n300 c\n301 d\n400 e\n")
    # a resumed fix print file: the killed run's comment line after its checkpoint goes with
    # the rows after it; a comment line followed by a kept row stays
    (d / "ts.txt").write_text("# title\n100 x\n200 x\n# continued\n200 x\n300 x\n# continued\n"
                              "300 x\n400 x\n")
    frame = "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id\n1\n"
    (d / "dump.txt").write_text("".join(frame.format(s) for s in (100, 200, 300, 400)))
    res = lmp(TRUNC_DECK, subdir="trunc")
    assert res.returncode == 0
    assert (d / "cracks.txt").read_text() == "# header\n# cols\n100 a\n300 b\n300 c\n"
    assert (d / "ts.txt").read_text() == "# title\n100 x\n200 x\n# continued\n200 x\n"
    assert (d / "dump.txt").read_text() == "".join(frame.format(s) for s in (100, 200))
    assert "missing.txt does not exist" in res.output


@pytest.mark.parametrize("line,msg", [
    ("rock/checkpoint frobnicate x", "unknown action 'frobnicate'"),
    ("rock/checkpoint save ck nosuchvar", "variable nosuchvar does not exist"),
    ("rock/checkpoint load nosuchbase", "cannot read nosuchbase.vars"),
    ("rock/checkpoint clear", "missing argument"),
])
def test_checkpoint_errors(lmp, line, msg):
    res = lmp("dimension 2\nregion box block 0 1 0 1 -0.5 0.5\ncreate_box 1 box\nmass 1 1\n"
              + line + "\n", check=False)
    assert res.returncode != 0 and msg in (res.error_message() or ""), res.output[-500:]


def test_resume_on_other_ranks_is_refused(lmp, tmp_path):
    """A checkpoint names its rank grid; check on another number of ranks stops with an error
    naming both counts (LAMMPS's own processors error would name neither the checkpoint nor
    the fix)."""
    d = tmp_path / "ranks"
    d.mkdir()
    (d / "ck.vars").write_text('variable ckpt_step index 100\nvariable ckpt_restart index '
                               'ck-100.restart\nvariable ckpt_procs string "1 2 1"\n')
    res = lmp("rock/checkpoint check ck\n", subdir="ranks", check=False)
    assert res.returncode != 0
    assert "ck.vars was saved on 2 ranks (grid 1 2 1), this run has 1: a resume must run on " \
        "2 ranks" in (res.error_message() or ""), res.output[-500:]
    res = lmp("rock/checkpoint check ck\n", subdir="ranks", np_ranks=2)
    assert res.returncode == 0


def test_clear_removes_every_checkpoint_restart(lmp, tmp_path):
    d = tmp_path / "clear"
    d.mkdir()
    for name in ("ck.vars", "ck-100.restart", "ck-100.restart.rigid", "ck-200.restart",
                 "ck-x.restart", "ck-300.restartx", "other-100.restart"):
        (d / name).write_text("x")
    res = lmp("rock/checkpoint clear ck\n", subdir="clear")
    assert res.returncode == 0
    assert sorted(p.name for p in d.iterdir() if p.name != "in.deck") == \
        ["ck-300.restartx", "ck-x.restart", "other-100.restart"]


def test_a_users_fix_sees_the_whole_loading_through_checkpoints(tmp_path, specimen, lmp):
    """A fix print a user adds to the compression deck writes every row of the loading although
    the run saves checkpoints on the way (the loading is one run that saves and goes on), and
    it changes nothing: the RESULT lines are those of the deck without it."""
    from conftest import ROOT
    deck = (ROOT / "inputs" / "compression.lmp").read_text()
    hook = "include ${root}/inputs/checkpoint_run.lmp\n"
    assert deck.count(hook) == 1
    mine = 'fix mine all print 500 "$(step) $(v_sa:%.10g)" file ${out}/mine.txt screen no\n'
    variables = {"set": PSET, "spec": str(specimen / "specimen.restart"), "speed": 0.2,
                 "checkpoint": 2000, "out": "out"}
    results = []
    for name, text in (("plain", deck), ("user", deck.replace(hook, mine + hook))):
        prepare(specimen, tmp_path / name / "out")
        r = lmp(text, variables=variables, subdir=name)
        assert r.stdout.count("rock/checkpoint: step") >= 2, "the run saved checkpoints"
        results.append([l for l in r.stdout.splitlines() if l.startswith("RESULT ")])
    assert results[0] == results[1]
    got = np.loadtxt(tmp_path / "user" / "out" / "mine.txt", comments="#", ndmin=2)
    # fix print writes the first step of every run again (LAMMPS's own rule): the steps where
    # the loading saved and went on come more than once, with the same value
    steps = np.unique(got[:, 0])
    ts = rows(tmp_path / "user" / "out" / "timeseries.txt")
    assert steps[0] <= ts[0, 0] + 500 and steps[-1] == ts[-1, 0]
    assert set(np.diff(steps)) == {500.0}
    for s in steps:
        assert len(set(got[got[:, 0] == s, 1])) == 1
