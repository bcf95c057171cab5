"""Checkpoint and resume of genesis (inputs/genesis.lmp): a genesis killed with SIGKILL after a
checkpoint and started again with the same runner.genesis call resumes from its last checkpoint
and makes the specimen of an uninterrupted run of that call: the same data file, restart and
clump files byte for byte, the same GENESIS values. The checkpoints fall at the ends of loop
iterations in every phase (growth, servo, floaters, settling, repeated servo, the last floater
rounds, settling after the release); an uninterrupted run goes through the same resume after each one (test_resume.py).

Small clumped specimen, checkpoints every 2000 steps: 10 x 20 mm of sulfaset-clumped take about
100000 steps, about 45 checkpoints on one rank."""
import re

import pytest

from rockdem_tools import runner
from test_resume import kill_after_checkpoint

W, H, SEED = 0.01, 0.02, 3
PSET = "sulfaset-clumped"
CKPT = 2000
VARS = "genesis-checkpoint.vars"
# the checkpoint sites (labels in inputs/genesis.lmp) in the order the deck reaches them
SITES = ("grow_next", "servo1", "float_next", "settle1_next", "reservo", "reservo_next",
         "float2_next", "settle2_next")
TIMING = ("seconds", "cpu_seconds")


def call(out, ranks, seed=SEED, checkpoint=CKPT, extra=""):
    return (f"runner.genesis({PSET!r}, {W!r}, {H!r}, {seed!r}, {str(out)!r}, "
            f"checkpoint={checkpoint}, np_ranks={ranks}, quiet=True{extra})")


def run_call(src):
    return eval(src, {"runner": runner})


def site(text):
    m = re.search(r"^variable gen_at string (\S+)", text, re.M)
    return m.group(1) if m else None


def past(first):
    """ready(): the vars file names a checkpoint at the site `first` or at a later one."""
    return lambda text: site(text) in SITES[SITES.index(first):]


def saved_sites(log):
    """The site of each checkpoint a run saved, from its log (the deck's echo)."""
    at, out = None, []
    for line in log.splitlines():
        m = re.match(r"\s*variable gen_at string (\S+)", line)
        if m:
            at = m.group(1)
        if re.match(r"rock/checkpoint: step \d+ saved", line):
            out.append(at)
    return out


def drop_timing(r):
    return {k: v for k, v in r.items() if k not in TIMING}


# the settling after the release is short (a quiet specimen): a checkpoint inside it needs a
# tolerance of 0 (all 50 of its 1000-step iterations) and an interval below 1000 steps
SHORT = 700
TIGHT = 0.0    # settle for the loops' 50 iterations


@pytest.mark.parametrize("ranks,first,delay,ckpt,extra", [
    (1, "grow_next", (0.05, 1.5), CKPT, ""),    # any time after the first checkpoint
    # after clumps and bonds: their restoration
    (1, "settle2_next", (0.0, 0.3), SHORT, f", deck_vars={{'ke_rel': {TIGHT}}}"),
    (2, "float_next", (0.05, 1.0), CKPT, ""),   # floaters, settling or repeated servo
])
def test_genesis_kill_and_resume_matches_uninterrupted(tmp_path, ranks, first, delay, ckpt,
                                                       extra):
    refdir, out = tmp_path / "ref", tmp_path / "killed"
    ref = run_call(call(refdir, ranks, checkpoint=ckpt, extra=extra))
    sites = saved_sites((refdir / "genesis.log").read_text())
    print(f"{ranks} rank(s): {len(sites)} checkpoints, at", {s: sites.count(s) for s in SITES})
    assert len(set(sites)) >= 5 and first in sites, "checkpoints in every phase"
    src = call(out, ranks, checkpoint=ckpt, extra=extra)
    ckpt = kill_after_checkpoint(src, out, seed=ranks * 11 + len(first), vars_name=VARS,
                                 done="specimen.data", ready=past(first), delay=delay)
    at = site((out / VARS).read_text())
    print(f"killed after the checkpoint of step {ckpt} at {at}")
    assert at in SITES[SITES.index(first):]
    res = run_call(src)
    assert (out / "genesis.log.1").exists(), "the runner keeps the killed run's log"
    assert f"genesis resuming from the checkpoint of step {ckpt}" in \
        (out / "genesis.log").read_text()
    for f in ("specimen.data", "specimen.restart", "specimen.restart.rigid", "clumps.rigid"):
        assert (out / f).read_bytes() == (refdir / f).read_bytes(), f"{f} differs"
    assert drop_timing(res) == drop_timing(ref)
    for d in (refdir, out):
        assert not list(d.glob("genesis-checkpoint*")), "a finished genesis removes its checkpoint"


def test_cluster_genesis_resumes_after_release(tmp_path):
    """Clusters (-var clumps cluster): no rigid bodies after the release, so a resume in the last
    settling sets up the integration of the disks alone."""
    def src(out):
        v = {"set": "ldb-parametric", "W": W, "H": H, "seed": 1, "out": str(out),
             "clumps": "cluster", "p_clump_rad": 1.0e-3, "checkpoint": SHORT, "ke_rel": TIGHT}
        return f"runner.run_deck('genesis.lmp', {v!r}, {str(out)!r}, 'genesis.log', quiet=True)"
    refdir, out = tmp_path / "ref", tmp_path / "killed"
    ref = run_call(src(refdir))
    assert ref["clumps"] == "cluster"
    assert "settle2_next" in saved_sites((refdir / "genesis.log").read_text())
    kill_after_checkpoint(src(out), out, seed=4, vars_name=VARS, done="specimen.data",
                          ready=past("settle2_next"), delay=(0.0, 0.3))
    res = run_call(src(out))
    for f in ("specimen.data", "specimen.restart"):
        assert (out / f).read_bytes() == (refdir / f).read_bytes(), f"{f} differs"
    assert drop_timing(res) == drop_timing(ref)


def test_genesis_checkpoint_zero_writes_none(tmp_path):
    r = runner.genesis(PSET, W, H, SEED, tmp_path, checkpoint=0, quiet=True)
    assert r["disks"] > 400 and abs(r["isotropic_stress_Pa"] / r["target_stress_Pa"] - 1) < 0.05
    log = (tmp_path / "genesis.log").read_text()
    assert "rock/checkpoint: step" not in log
    assert not re.search(r"^ROCKDEM: genesis resuming", log, re.M)
    assert not list(tmp_path.glob("genesis-checkpoint*"))


def test_genesis_resume_refuses_another_command(tmp_path):
    """A genesis checkpoint is resumed only by the same command: another seed is an error."""
    kill_after_checkpoint(call(tmp_path, 1), tmp_path, seed=2, vars_name=VARS,
                          done="specimen.data")
    with pytest.raises(runner.RunError, match=r"rock/checkpoint check: .*genesis-checkpoint"
                       r"\.vars was saved with seed = 3, this run has seed = 4"):
        runner.genesis(PSET, W, H, SEED + 1, tmp_path, checkpoint=CKPT, quiet=True)
    assert (tmp_path / VARS).exists(), "the checkpoint is kept"


REDEFINABLE_DECK = """
dimension 2
region box block 0 1 0 1 -0.5 0.5
create_box 1 box
mass 1 1
variable a equal 1/3
variable b string hello
variable c index 7
rock/checkpoint save ck c redefinable a b
clear
variable a delete
variable b delete
variable c delete
rock/checkpoint load ck
variable a0 equal 1/3
print "LOADED ${a} ${b} ${c} $(v_a == v_a0)"
variable a equal 2
variable b string world
print "REDEFINED ${a} ${b}"
"""


def test_redefinable_variables_come_back_in_their_style(lmp):
    """save ... redefinable: equal-style variables come back equal-style (17 digits in the file;
    ${a} and v_a in a formula read as those of the variable saved: LAMMPS passes v_name of an
    equal-style variable through its 15-digit string), the others as strings; both can be
    defined again."""
    res = lmp(REDEFINABLE_DECK)
    text = (res.dir / "ck.vars").read_text()
    assert "variable c index 7\n" in text
    assert "variable a equal 0.33333333333333331\n" in text
    assert "variable b string hello\n" in text
    assert "LOADED 0.333333333333333 hello 7 1\n" in res.stdout
    assert "REDEFINED 2 world\n" in res.stdout
