"""Generated bad input (bench/robustness.py): every numeric argument of every ROCKDEM style
and command, each in turn 0, -1, nan, inf, 1e308 and left out. Out of its documented range a
value must give a LAMMPS ERROR naming the style, never a crash, a hang or a normal end; in
range it must run. And the fault injection: a compression test killed at five random moments
and resumed each time ends with the bytes of an uninterrupted run."""
import collections
import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("robustness", ROOT / "bench" / "robustness.py")
R = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(R)

CASES = R.cases()


def test_every_numeric_argument_is_covered():
    styles = {c[1] for c in CASES}
    for s in ("Pair style rock/contact", "Bond style rock/pbond", "Fix rock/timestep",
              "Fix rock/damping", "Fix rock/crack", "Compute rock/circle", "Fix rock/wall",
              "Fix rock/rigid", "Fix rock/loadratio", "rock/clump", "rock/floaters",
              "rock/bonds"):
        assert s in styles, s
    kinds = collections.Counter(c[0].rsplit("=", 1)[1] for c in CASES)
    assert set(kinds) == {"0", "-1", "nan", "inf", "1e308", "missing"}
    assert len(CASES) >= 300


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_bad_numeric_argument(tmp_path, case):
    r = R.run_case(case, tmp_path)
    want = "ran" if case[3] else "clear_error"
    assert r["verdict"] == want, r


def test_kills_at_random_moments_resume_to_the_same_bytes(tmp_path):
    f = R.faults(tmp_path, kills=5)
    assert f["faults_injected"] == 5, f
    assert f["resumes_identical"], f
    # a kill that lands before LAMMPS has opened its log leaves no log to keep
    assert 1 <= f["killed_logs_kept"] <= 5, f
