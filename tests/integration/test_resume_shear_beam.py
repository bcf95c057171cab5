"""Checkpoint and resume of the direct shear and beam decks, as
test_resume.py does for compression and Brazilian: the run is killed with SIGKILL after its
first checkpoint, started again with the same command, and must end exactly as an
uninterrupted run of that command on as many ranks (every output file byte for byte, the same
RESULT lines). The direct shear checkpoints during the shear, the beam during its loading."""
import shutil
import time

import numpy as np
import pytest

from rockdem_tools import directshear as ds
from rockdem_tools import io as rio
from rockdem_tools import runner
from test_resume import kill_after_checkpoint, rows, span_delay

SET = "sulfaset-clumped"
DS_W = 0.0127
BEAM = {"L": 0.03, "h": 0.008, "notch_h": 1e-3, "dsig": 2e4, "chunk": 2000,
        "dumpevery": 10000, "maxsteps": 400000, "seed": 1}
TIMING = ("seconds", "cpu_seconds")


@pytest.fixture(scope="module")
def ds_spec(tmp_path_factory):
    out = tmp_path_factory.mktemp("ds_spec")
    path, _ = ds.make_specimen(SET, DS_W, 2, out, 5e-3, quiet=True)
    return out, path


@pytest.fixture(scope="module")
def beam_spec(tmp_path_factory):
    out = tmp_path_factory.mktemp("beam_spec")
    runner.genesis(SET, BEAM["L"], BEAM["h"], 1, out, quiet=True)
    return out


def ds_call(spec, out, ranks, checkpoint, chunk_um=0):
    v = {"set": SET, "spec": str(spec), "W": DS_W, "sigma_n": 0.5e6, "out": str(out),
         "checkpoint": checkpoint, "dumpevery": 5000, "chunk_um": chunk_um}
    if chunk_um:
        v["printevery"] = 10     # the chunk (a multiple of 10) is no multiple of 100 now
    return f"runner.run_deck('directshear.lmp', {v!r}, {str(out)!r}, np_ranks={ranks}, quiet=True)"


def beam_call(spec, out, ranks, checkpoint):
    v = dict(BEAM, spec=str(spec), out=str(out), checkpoint=checkpoint)
    return f"runner.run_deck('beam.lmp', {v!r}, {str(out)!r}, np_ranks={ranks}, quiet=True)"


def prepare(specdir, out):
    out.mkdir(parents=True, exist_ok=True)
    shutil.copy(specdir / "clumps.rigid", out / "clumps.rigid")


def kill_and_resume(tmp_path, specdir, call, seed):
    """An uninterrupted run of call(folder), then the same call killed after its first
    checkpoint and run again; returns both results, both folders and the checkpoint step."""
    refdir, out = tmp_path / "ref", tmp_path / "killed"
    prepare(specdir, refdir)
    prepare(specdir, out)
    env = {"runner": runner}
    t0 = time.time()
    ref = eval(call(refdir), env)
    span = time.time() - t0
    ckpt = kill_after_checkpoint(call(out), out, seed=seed, delay=span_delay(span))
    res = eval(call(out), env)
    assert f"resuming from the checkpoint of step {ckpt}" in (out / "log.lammps").read_text()
    return res, ref, out, refdir, ckpt


def check_same(res, ref, out, refdir, files, series, ckpt_step, every):
    assert {k: v for k, v in res.items() if k not in TIMING} == \
        {k: v for k, v in ref.items() if k not in TIMING}
    for f in files:
        assert (out / f).read_bytes() == (refdir / f).read_bytes(), f"{f} differs"
    steps = rows(out / series)[:, 0]
    # continuous: each step once, but for the chunk boundaries that every run's setup writes
    assert np.all(np.diff(steps) >= 0) and set(np.diff(steps)) <= {0.0, float(every)}
    assert ckpt_step in steps and steps[-1] > ckpt_step
    assert "# continued_from_checkpoint" in (out / series).read_text()
    assert "step" in rio.read_series(out / series)
    keys = [(int(r[0]), int(r[3]), int(r[4])) for r in rows(out / "cracks.txt")]
    assert len(keys) == len(set(keys)), "no crack recorded twice"
    assert not (out / "checkpoint.vars").exists() and not list(out.glob("checkpoint-*")), \
        "a finished run removes its checkpoint"


@pytest.mark.parametrize("ranks,chunk_um", [(1, 0), (2, 0), (1, 1.7), (2, 1.7)])
def test_direct_shear_kill_and_resume(tmp_path, ds_spec, ranks, chunk_um):
    """Also with chunk_um: the resumed process computes its chunk again from the restart's
    time step, and gets the one of the uninterrupted run."""
    specdir, spec = ds_spec
    res, ref, out, refdir, ckpt = kill_and_resume(
        tmp_path, specdir, lambda d: ds_call(spec, d, ranks, 3000, chunk_um), seed=11 * ranks)
    assert ckpt > res["shear_start_step"], "the checkpoint falls in the shear"
    assert (res["chunk_steps"] == 500) == (chunk_um == 0)
    check_same(res, ref, out, refdir,
               ("cracks.txt", "timeseries.txt", "final.dump", "peak.dump", "dump.particles"),
               "timeseries.txt", ckpt, 10 if chunk_um else 100)
    # the geometry is that of the set-up, not of the walls at the resume
    assert res["wall_low_first_x_m"] == pytest.approx(res["lower_x0_m"] - 0.1 * DS_W, abs=1e-12)


@pytest.mark.parametrize("ranks", [1, 2])
def test_beam_kill_and_resume(tmp_path, beam_spec, ranks):
    res, ref, out, refdir, ckpt = kill_and_resume(
        tmp_path, beam_spec, lambda d: beam_call(beam_spec, d, ranks, 10000), seed=5 + ranks)
    assert res["stop"] != "maxsteps"
    check_same(res, ref, out, refdir,
               ("cracks.txt", "beam.txt", "final.dump", "dump.particles", "geometry.txt",
                "coeffs.txt"), "beam.txt", ckpt, 100)
