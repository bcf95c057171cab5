"""tools/rockdem fit: the targets files, the search (on stand-in ensembles with known answers),
kill-and-resume, the fitted parameter file, and bad input."""
import json
import math
import re
import subprocess

import pytest

from conftest import ROOT
from rockdem_tools import fit, runner

SULFASET = ROOT / "inputs" / "targets" / "sulfaset-lab.yaml"
LDB = ROOT / "inputs" / "targets" / "ldb-granite.yaml"


def stand_in(spec, noise=0.0):
    """Ensemble means of a smooth made-up rock: E ~ Ec, strengths ~ sigma_bar_c (the known
    laws), the tau ratio, the grain size and the friction move sigma_c, sigma_t, c and phi
    differently; its exact answer is reachable inside the bounds."""
    groups = list(spec["free"])

    def evaluate(k, x, params):
        v = dict(zip(groups, x))
        e, s, t = v.get("modulus", 0), v.get("strength", 0), v.get("tau_ratio", 0)
        g, f = v.get("grain", 0), v.get("friction", 0)
        wobble = noise * math.sin(7.3 * k) if noise and k != "validation" else 0.0
        m = {"E_GPa": 2.23 * math.exp(e),
             "sigma_c_MPa": 12.26 * math.exp(s + 0.5 * t + 0.4 * g + 0.3 * f),
             "sigma_t_MPa": 1.78 * math.exp(s + 0.1 * t - 0.6 * g + wobble),
             "c_MPa": 2.93 * math.exp(s + 0.45 * t + 0.1 * g + 0.1 * f),
             "phi_deg": 35.8 + 4 * g - 1 * t + 6 * f}
        return {q: {"mean": m.get(q, 1.0), "se": 0.01} for q in fit.PROPERTIES}

    return evaluate


def test_shipped_targets_files_load():
    for path in (SULFASET, LDB):
        s = fit.load_spec(path)
        assert s["start"] in runner.parameter_sets()
        assert not set(s["seeds"]["fit"]) & set(s["seeds"]["validation"])
        assert s["targets"] and s["free"]
    s = fit.load_spec(SULFASET)
    # the laboratory values of doc/parameter-sets.md
    assert s["targets"]["sigma_c_MPa"] == {"value": 11.6, "tol": 1.0, "given": {"sd": 1.0}}
    assert s["targets"]["sigma_t_MPa"]["tol"] == 0.3 and s["targets"]["E_GPa"]["tol"] == 0.5
    assert s["targets"]["c_MPa"]["tol"] == pytest.approx(0.295)
    assert s["targets"]["phi_deg"] == {"value": 35.1, "tol": 2.0, "given": {"tol": 2.0}}
    assert s["results_json"] == "fit-sulfaset.json"
    assert fit.load_spec(LDB)["results_json"] == "fit-ldb.json"


def test_prior_jacobian_holds_the_known_laws():
    s = fit.load_spec(SULFASET)
    J = fit.prior_jacobian(s)
    keys, groups = list(s["targets"]), list(s["free"])
    e, st = groups.index("modulus"), groups.index("strength")
    for i, k in enumerate(keys):
        t = s["targets"][k]
        unit = 1 / math.log1p(t["tol"] / t["value"])
        assert J[i, e] == pytest.approx(unit if k == "E_GPa" else 0.0)
        assert J[i, st] == pytest.approx(unit if k in fit.STRENGTHS else 0.0)
    for g, f in s["free"].items():
        if f["law"] == "probe":
            assert not J[:, groups.index(g)].any()


def test_search_reaches_the_targets_of_a_known_rock(tmp_path):
    s = fit.load_spec(SULFASET)
    rec = fit.fit(s, tmp_path / "fit", evaluate=stand_in(s), params_dir=tmp_path)
    assert all(a["within"] for k, a in rec["achieved"].items() if a["target"] is not None), \
        rec["achieved"]
    assert rec["ensembles"] <= s["search"]["max_evaluations"] + 1
    # the misfit of the chosen candidate is the lowest of all
    its = rec["iterations"]
    assert its[rec["best_candidate"]]["misfit"] == min(i["misfit"] for i in its)
    # every iteration logged with its parameters, means, standard errors and misfit
    log = [json.loads(l) for l in (tmp_path / "fit" / fit.LOG).read_text().splitlines()]
    assert [r["k"] for r in log] == list(range(len(its)))
    for r in log:
        assert set(r["params"]) == {p for f in s["free"].values() for p in f["scales"]}
        assert set(r["means"]) == set(s["targets"]) and "misfit" in r and "stats" in r
    assert (tmp_path / "fit" / "convergence.png").stat().st_size > 10000
    md = (tmp_path / "fit" / "report.md").read_text()
    assert "| UCS sigma_c (MPa) |" in md and "convergence.png" in md


def test_only_the_known_laws_need_no_probe(tmp_path):
    # E and the strengths alone: the prior columns are exact, one step lands on the target
    s = fit.load_spec(SULFASET)
    s["free"] = {g: f for g, f in s["free"].items() if f["law"] != "probe"}
    s["targets"] = {k: s["targets"][k] for k in ("E_GPa", "sigma_c_MPa")}
    rec = fit.fit(s, tmp_path / "fit", evaluate=stand_in(s), params_dir=tmp_path,
                  validate=False)
    assert len(rec["iterations"]) == 2
    last = rec["iterations"][-1]["means"]
    assert last["E_GPa"] == pytest.approx(2.5, rel=1e-4)
    assert last["sigma_c_MPa"] == pytest.approx(11.6, rel=1e-4)


def test_kill_and_resume_gives_the_same_end_point(tmp_path):
    s = fit.load_spec(SULFASET)
    whole = fit.fit(s, tmp_path / "whole", evaluate=stand_in(s, noise=0.05),
                    params_dir=tmp_path / "p1", validate=False)
    calls = []
    inner = stand_in(s, noise=0.05)

    def dies_after_three(k, x, p):
        if len(calls) == 3:
            raise KeyboardInterrupt    # the kill
        calls.append(k)
        return inner(k, x, p)

    with pytest.raises(KeyboardInterrupt):
        fit.fit(s, tmp_path / "cut", evaluate=dies_after_three, params_dir=tmp_path / "p2",
                validate=False)
    again = []

    def counts(k, x, p):
        again.append(k)
        return inner(k, x, p)

    resumed = fit.fit(s, tmp_path / "cut", evaluate=counts, params_dir=tmp_path / "p2",
                      validate=False)
    assert again and min(again) == 3, "the resumed fit re-ran logged candidates"
    assert resumed["params"] == whole["params"]
    assert resumed["best_candidate"] == whole["best_candidate"]
    assert [i["params"] for i in resumed["iterations"]] == \
        [i["params"] for i in whole["iterations"]]


def test_fitted_parameter_file(tmp_path):
    s = fit.load_spec(SULFASET)
    rec = fit.fit(s, tmp_path / "fit", evaluate=stand_in(s), params_dir=tmp_path)
    text = (tmp_path / "sulfaset-lab.lmp").read_text()
    assert text.startswith("# ROCKDEM parameter set sulfaset-lab: fitted by `tools/rockdem fit")
    assert "Fit seeds [1, 2, 3, 4, 5]" in text and "validation seeds" in text
    vals = dict(re.findall(r"variable\s+p_(\w+)\s+index\s+(\S+)", text))
    start = runner.read_parameters("sulfaset-clumped")
    assert set(vals) == set(start)
    assert vals["set"] == "sulfaset-lab"
    for p, v in rec["params"].items():
        assert float(vals[p]) == pytest.approx(v, rel=1e-12)
    for p in s["fixed"]:
        assert float(vals[p]) == start[p]
    # the values the candidates ran with are the values the file shows (5 digits)
    for v in rec["params"].values():
        assert float(f"{v:.5g}") == v


def test_folder_of_other_settings_is_refused(tmp_path):
    s = fit.load_spec(SULFASET)
    fit.fit(s, tmp_path / "fit", evaluate=stand_in(s), params_dir=tmp_path, validate=False)
    s2 = fit.load_spec(SULFASET)
    s2["targets"]["sigma_c_MPa"]["value"] = 12.0
    with pytest.raises(fit.FitError, match="other settings.*targets"):
        fit.fit(s2, tmp_path / "fit", evaluate=stand_in(s2), params_dir=tmp_path)
    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "x.txt").write_text("mine")
    with pytest.raises(fit.FitError, match="not empty"):
        fit.fit(s, tmp_path / "busy", evaluate=stand_in(s), params_dir=tmp_path)
    assert (tmp_path / "busy" / "x.txt").read_text() == "mine"


def _with(tmp_path, change):
    import yaml
    doc = yaml.safe_load(SULFASET.read_text())
    change(doc)
    p = tmp_path / "t.yaml"
    p.write_text(yaml.safe_dump(doc))
    return p


@pytest.mark.parametrize("change,message", [
    (lambda d: d.pop("targets"), "lacks 'targets'"),
    (lambda d: d.update(start="no-such-set"), "unknown parameter set 'no-such-set'"),
    (lambda d: d.update(name="Bad Name"), "name 'Bad Name'"),
    (lambda d: d.update(name="sulfaset-clumped"), "name must differ from start"),
    (lambda d: d["targets"].update(UCS={"value": 1, "sd": 1}), r"targets.UCS: unknown property"),
    (lambda d: d["targets"]["sigma_c_MPa"].update(tol=0.5), "exactly one of sd"),
    (lambda d: d["targets"]["sigma_c_MPa"].update(value=-3), r"sigma_c_MPa.value.*> 0"),
    (lambda d: d["seeds"].update(validation=[5, 6]), "fresh seeds"),
    (lambda d: d["seeds"].update(fit=[1, 1]), "distinct positive integers"),
    (lambda d: d["free"]["modulus"].update(bounds=[1.2, 2.0]), "must hold the start"),
    (lambda d: d["free"]["modulus"].update(scales=["ec", "nope"]),
     "'nope' is not a positive micro-parameter"),
    (lambda d: d["free"]["modulus"].update(law="guess"), "law must be one of"),
    (lambda d: d["free"]["tau_ratio"].update(scales=["ec"]), "scaled by two free groups"),
    (lambda d: d.update(fixed=["ec"]), "both fixed and free"),
    (lambda d: d["tests"].update(sigma3_MPa=[2, 3]), "needs 0"),
    (lambda d: d.update(search={"max_evaluations": 2}), "max_evaluations must allow"),
    (lambda d: d.update(search={"tries": 2}), "search.tries: unknown"),
    (lambda d: d.update(colour="red"), "unknown key"),
])
def test_bad_targets_file_is_refused(tmp_path, change, message):
    with pytest.raises(runner.RunError if "parameter set" in message else fit.FitError,
                       match=message):
        fit.load_spec(_with(tmp_path, change))


def test_unknown_micro_parameter_override_is_refused():
    with pytest.raises(runner.RunError, match="'ecc' is not a micro-parameter"):
        runner.parameter_vars("sulfaset-clumped", {"ecc": 1e9})
    with pytest.raises(runner.RunError, match="finite number"):
        runner.parameter_vars("sulfaset-clumped", {"ec": float("nan")})
    assert runner.parameter_vars("sulfaset-clumped", {"ec": 1.5e9}) == {"p_ec": "1500000000.0"}


def test_front_door_errors(tmp_path):
    front = ROOT / "tools" / "rockdem"
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed\n")
    for args, msg in ((["fit", str(tmp_path / "missing.yaml")], "cannot be read"),
                      (["fit", str(bad)], "is not YAML"),
                      (["predict", "--set", "no-such-set"], "unknown parameter set"),
                      (["predict", "--set", "sulfaset-clumped", "--sigmas", "0.1"],
                       "at least two normal stresses")):
        r = subprocess.run([str(front), *args], cwd=tmp_path, capture_output=True, text=True,
                           timeout=120)
        assert r.returncode == 1 and msg in r.stderr and "Traceback" not in r.stderr, \
            (args, r.stderr)


def test_a_fit_goes_on_with_more_evaluations(tmp_path):
    s = fit.load_spec(SULFASET)
    s["search"]["max_evaluations"] = 8
    whole = fit.fit(s, tmp_path / "whole", evaluate=stand_in(s, noise=0.05),
                    params_dir=tmp_path / "p1", validate=False)
    short = fit.load_spec(SULFASET)
    short["search"]["max_evaluations"] = 4
    first = fit.fit(short, tmp_path / "on", evaluate=stand_in(s, noise=0.05),
                    params_dir=tmp_path / "p2", validate=False)
    assert len(first["iterations"]) == 4
    more = fit.fit(s, tmp_path / "on", evaluate=stand_in(s, noise=0.05),
                   params_dir=tmp_path / "p2", validate=False)
    assert [i["params"] for i in more["iterations"]] == [i["params"] for i in whole["iterations"]]
