"""bench/time-to-answer.py without LAMMPS: the lever names, the choice of the "new" lever and
the Modify share of a lever's logs."""
import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("tta", ROOT / "bench" / "time-to-answer.py")
tta = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(tta)


def test_lever_names():
    assert tta.parse_lever("reference", 0.025, 0.05, 4.0, 1e-3) == ("reference", 0.00625, 0.0125,
                                                                    None)
    assert tta.parse_lever("default", 0.025, 0.05, 4.0, 1e-3)[1:] == (0.025, 0.05, None)
    name, v, bv, var = tta.parse_lever("planar+qs8+stop", 0.025, 0.05, 4.0, 1e-3)
    assert (v, bv) == (0.00625, 0.0125)
    assert var == {"rigid_integrate": "planar", "postfac": 1.0, "loading": "quasistatic",
                   "qs_max": 8.0, "qs_ratio": 1e-3}
    assert tta.parse_lever("quasistatic-16", 0.025, 0.05, 4.0, 1e-3)[3]["qs_max"] == 16.0
    for bad in ("fast", "planar+qsx"):
        with pytest.raises(ValueError, match="lever part"):
            tta.parse_lever(bad, 0.025, 0.05, 4.0, 1e-3)
    for n in tta.DEFAULT_LEVERS.split(","):
        tta.parse_lever(n, 0.025, 0.05, 4.0, 1e-3)


def test_new_lever_is_the_cheapest_within_one_percent():
    L = {"reference": {"cpu_s": 100, "max_rel_err": 0.0},
         "default": {"cpu_s": 25, "max_rel_err": 0.004},
         "planar": {"cpu_s": 18, "max_rel_err": 0.02},
         "stop": {"cpu_s": 20, "max_rel_err": 0.004}}
    assert tta.pick_new(L) is L["stop"]            # planar is cheaper but 2 % off
    L["stop"]["max_rel_err"] = 0.03
    assert tta.pick_new(L) is L["planar"]          # none within 1 %: the cheapest other
    assert tta.pick_new(L, "stop") is L["stop"]


def test_modify_share_sums_the_logs_of_each_test():
    rows = [{"timing": {"ucs": {"Pair": 2.0, "Modify": 2.0}, "brazilian": {"Modify": 1.0,
                                                                        "Bond": 3.0}}},
            {"timing": {"ucs": {"Pair": 5.0, "Modify": 1.0},
                        "biaxial": {"Modify": 3.0, "Pair": 1.0}}}]
    share = tta.modify_share(rows)
    assert share == {"ucs": pytest.approx(0.3), "biaxial": pytest.approx(0.75),
                     "brazilian": pytest.approx(0.25)}


def test_timing_breakdown_sums_every_run_of_a_log(tmp_path):
    from rockdem_tools import ToolError
    from rockdem_tools import io as rio
    table = """Loop time of {t} on 1 procs for 1000 steps with 10 atoms

MPI task timing breakdown:
Section |  min time  |  avg time  |  max time  |%varavg| %total
---------------------------------------------------------------
Pair    | {p}    | {p}    | {p}    |   0.0 | 50.00
Bond    | 0          | 0          | 0          |   0.0 |  0.00
Modify  | {m}    | {m}    | {m}    |   0.0 | 40.00
Other   |            | {o}    |            |       | 10.00
"""
    log = tmp_path / "log.lammps"
    log.write_text(table.format(t=1.0, p=0.5, m=0.4, o=0.1) + "Step ...\n"
                   + table.format(t=3.0, p=1.0, m=2.0, o=0.0))
    b = rio.timing_breakdown(log)
    assert b["loop_s"] == pytest.approx(4.0)
    assert b["sections_s"] == pytest.approx({"Pair": 1.5, "Bond": 0.0, "Modify": 2.4,
                                             "Other": 0.1})
    assert b["share"]["Modify"] == pytest.approx(0.6)
    log.write_text("no table here\n")
    with pytest.raises(ToolError, match="no timing breakdown"):
        rio.timing_breakdown(log)
