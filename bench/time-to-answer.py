#!/usr/bin/env python3
"""bench time-to-answer: CPU-seconds against the error they cost, per lever, for the lab-test
answers sigma_c, E (UCS) and sigma_t (Brazilian) of parameter-set ensembles. Writes
bench/results/time-to-answer.json and time-to-answer.png (a Pareto plot).

For each set and seed one specimen (genesis, shared by every lever: its CPU is counted once,
apart), then the UCS and the Brazilian under each lever (--levers):
  reference  constant speed, --slow x slower than the decks' default (the slow reference)
  default    the decks' constant default speeds
  and parts joined by '+' on the default:
  planar     the clump bodies integrated about z only (-var rigid_integrate planar: fix
             rock/rigid's integrate planar)
  stop       the compression tests stopped at the drop below frac x peak (-var postfac 1: not
             run on to twice the strain at the peak; the answers are the default's to the bit)
  qsN        the slow speed as the base, up to N x it while fix rock/quasistatic finds the
             specimen in equilibrium (-var loading quasistatic -var qs_max N)
Each lever's error: the largest relative shift of the ensemble means of sigma_c, E and
sigma_t from the reference's. Seed 1 also runs a 2 MPa biaxial test per lever; the UCS logs of
every seed and that biaxial give each lever's Modify share of the loop (LAMMPS's timing
breakdown). The "new" lever of the contract: --new, else the cheapest lever within 1 % of the
reference, else the cheapest other than the reference and the default. Resumable: a finished
run is kept (runner's result.json).

Run with `tools/rockdem bench time-to-answer [--sets ...] [--seeds N] [--width W --height H]`."""
import argparse
import json
import math
import shutil
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from rockdem_tools import io as rio
from rockdem_tools import plots, report, runner

ROOT = Path(__file__).resolve().parents[1]
QUANTITIES = ("sigma_c_MPa", "E_GPa", "sigma_t_MPa")


def parse_lever(name, default_speed, braz_speed, slow, qs_ratio):
    """A lever from its name: 'reference', 'default', or '+'-joined parts: 'planar' (clump
    bodies about z), 'stop' (compression stopped at the drop), 'qsN' (fix rock/quasistatic
    from the slow speed up to N x it; 'quasistatic-N' is the same). Returns (name, speed,
    Brazilian speed, -var settings or None); ValueError for an unknown part."""
    if name == "reference":
        return (name, default_speed / slow, braz_speed / slow, None)
    if name == "default":
        return (name, default_speed, braz_speed, None)
    speed, bspeed, v = default_speed, braz_speed, {}
    for part in name.split("+"):
        if part == "planar":
            v["rigid_integrate"] = "planar"
        elif part == "stop":
            v["postfac"] = 1.0
        elif part.startswith("qs") or part.startswith("quasistatic-"):
            try:
                m = float(part[2:] if part.startswith("qs") else part[len("quasistatic-"):])
            except ValueError:
                raise ValueError(f"lever part {part!r}: qsN needs a number N") from None
            speed, bspeed = default_speed / slow, braz_speed / slow
            v.update({"loading": "quasistatic", "qs_max": m, "qs_ratio": qs_ratio})
        else:
            raise ValueError(f"unknown lever part {part!r} (valid: planar, stop, qsN)")
    return (name, speed, bspeed, v)


DEFAULT_LEVERS = "default,planar,stop,planar+stop,qs8,qs8+stop,planar+qs8+stop"


def one_seed(pset, seed, width, height, root, lever_list):
    """Genesis once (in the first lever's folder; the others get a copy of the specimen), then
    the UCS and the Brazilian of every lever on that specimen."""
    base = root / pset / f"seed{seed}"
    out = {"genesis_cpu_s": 0.0, "levers": {}}
    for k, (name, speed, bspeed, loading) in enumerate(lever_list):
        d = base / name
        if k > 0 and not (d / "specimen").exists():
            shutil.copytree(base / lever_list[0][0] / "specimen", d / "specimen")
        run = runner.run_specimen_tests(pset, seed, width, height, d,
                                        sigma3s=(0.0, 2e6) if seed == 1 else (0.0,),
                                        speed=speed, braz_speed=bspeed, quiet=True, jobs=1,
                                        loading=loading)
        if k == 0:
            out["genesis_cpu_s"] = run["genesis"].get("cpu_seconds", 0.0)
        vals, cpu, timing = {}, 0.0, {}
        for t in run["tests"]:
            td = Path(t["dir"])
            test = "biaxial" if t["kind"] == "compression" and t["sigma3"] > 0 else (
                "ucs" if t["kind"] == "compression" else "brazilian")
            timing[test] = rio.timing_breakdown(td / "log.lammps")["sections_s"]
            if test == "biaxial":
                continue    # seed 1's biaxial is for the Modify share only
            cpu += t["results"].get("cpu_seconds", 0.0)
            dv = report.load_test(t["kind"], td / "timeseries.txt", seed=seed,
                                  log=td / "log.lammps")["derived"]
            if t["kind"] == "compression":
                vals["sigma_c_MPa"] = dv.get("peak_MPa")
                vals["E_GPa"] = dv.get("E_GPa")
            else:
                vals["sigma_t_MPa"] = dv.get("sigma_t_MPa")
        out["levers"][name] = {"cpu_s": cpu, "timing": timing, **vals}
    return out


def mean_se(v):
    v = np.array([x for x in v if x is not None and math.isfinite(x)], dtype=float)
    if len(v) == 0:
        return None, None
    return float(v.mean()), float(v.std(ddof=1) / math.sqrt(len(v))) if len(v) > 1 else 0.0


def modify_share(rows):
    """Modify / all sections, summed over the seeds' logs of each test kind."""
    out = {}
    for test in ("ucs", "biaxial", "brazilian"):
        secs = [r["timing"][test] for r in rows if test in r.get("timing", {})]
        tot = sum(sum(s.values()) for s in secs)
        if tot > 0:
            out[test] = sum(s.get("Modify", 0.0) for s in secs) / tot
    return out


def pick_new(levers_of_set, name=None):
    """The lever reported as the new default: name, else the cheapest within 1 % of the
    reference, else the cheapest other than the reference and the default."""
    if name:
        return levers_of_set[name]
    cand = {n: L for n, L in levers_of_set.items() if n not in ("reference", "default")}
    ok = [L for L in cand.values() if L["max_rel_err"] is not None and L["max_rel_err"] <= 0.01]
    return min(ok or cand.values(), key=lambda L: L["cpu_s"], default=None)


def summarise(pset, seeds, per_seed, lever_list):
    out = {"set": pset, "seeds": seeds, "levers": {}}
    for name, speed, bspeed, loading in lever_list:
        rows = [s["levers"][name] for s in per_seed]
        L = {"cpu_s": float(sum(r["cpu_s"] for r in rows)), "speed_m_s": speed,
             "braz_speed_m_s": bspeed, "loading": loading or {"loading": "constant"},
             "modify_share": modify_share(rows)}
        for q in QUANTITIES:
            L[q] = dict(zip(("mean", "se"), mean_se([r.get(q) for r in rows])))
        out["levers"][name] = L
    ref = out["levers"]["reference"]
    for name, L in out["levers"].items():
        errs = {}
        for q in QUANTITIES:
            m, r0 = L[q]["mean"], ref[q]["mean"]
            errs[q] = None if m is None or not r0 else (m - r0) / abs(r0)
        L["rel_err"] = errs
        L["max_rel_err"] = max((abs(e) for e in errs.values() if e is not None), default=None)
    out["genesis_cpu_s"] = float(sum(s["genesis_cpu_s"] for s in per_seed))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sets", default="sulfaset-clumped,ldb-clumped")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--width", type=float, default=0.03)
    ap.add_argument("--height", type=float, default=0.06)
    ap.add_argument("--speed", type=float, default=0.025, help="the decks' default UCS speed")
    ap.add_argument("--braz-speed", type=float, default=0.05,
                    help="the decks' default Brazilian speed")
    ap.add_argument("--slow", type=float, default=4.0, help="the reference: this x slower")
    ap.add_argument("--qs-ratio", type=float, default=1e-3)
    ap.add_argument("--jobs", type=int, default=2, help="seeds side by side")
    ap.add_argument("--levers", default=DEFAULT_LEVERS,
                    help="comma-separated levers besides the reference (always run): default, "
                         "or parts joined by '+': planar, stop, qsN (default: %(default)s)")
    ap.add_argument("--new", default="", help="the lever reported as new (see above)")
    ap.add_argument("--workdir", default="results/time-to-answer")
    ap.add_argument("--json", default=str(ROOT / "bench" / "results" / "time-to-answer.json"))
    a = ap.parse_args()
    if a.seeds < 2 or a.slow < 4 or a.width <= 0 or a.height <= 0:
        ap.error("need --seeds >= 2, --slow >= 4 (the reference is at least 4 x slower), "
                 "a positive --width and --height")
    try:
        lever_list = [parse_lever(n, a.speed, a.braz_speed, a.slow, a.qs_ratio)
                      for n in ["reference"] + [x for x in a.levers.split(",")
                                                if x and x != "reference"]]
    except ValueError as e:
        ap.error(str(e))
    if a.new and a.new not in {n for n, *_ in lever_list}:
        ap.error(f"--new {a.new} is not among the levers run")
    root = Path(a.workdir)
    t0 = time.time()
    sets = []
    for pset in a.sets.split(","):
        runner.read_parameters(pset)
        with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as ex:
            per_seed = list(ex.map(lambda s: one_seed(pset, s, a.width, a.height, root,
                                                      lever_list), range(1, a.seeds + 1)))
        sets.append(summarise(pset, a.seeds, per_seed, lever_list))
    rec = {"benchmark": "time-to-answer", "width_m": a.width, "height_m": a.height,
           "seeds": a.seeds, "slow_factor": a.slow, "wall_s": time.time() - t0, "sets": [],
           "levers": [], "modify_share": {}, "modify_share_by_set": {}, "by_set": sets,
           "note": "CPU of the UCS and Brazilian tests; genesis, shared by the levers, apart"}
    for s in sets:
        ref, dflt = s["levers"]["reference"], s["levers"].get("default")
        best = pick_new(s["levers"], a.new or None)
        if best is not None:
            best_name = next(n for n, L in s["levers"].items() if L is best)
            rec["modify_share_by_set"][s["set"]] = dict(best["modify_share"], lever=best_name)
            if not rec["modify_share"]:    # the contract's {ucs, biaxial}: the first set's
                rec["modify_share"] = dict(rec["modify_share_by_set"][s["set"]], set=s["set"])
        rec["sets"].append({
            "set": s["set"], "seeds": s["seeds"], "reference_cpu_s": ref["cpu_s"],
            "default_before_cpu_s": dflt["cpu_s"] if dflt else None,
            "new_lever": best_name if best else None,
            "new_cpu_s": best["cpu_s"] if best else None,
            "speedup": dflt["cpu_s"] / best["cpu_s"] if best and dflt else None,
            "sigma_c_rel_err": best["rel_err"]["sigma_c_MPa"] if best else None,
            "E_rel_err": best["rel_err"]["E_GPa"] if best else None,
            "sigma_t_rel_err": best["rel_err"]["sigma_t_MPa"] if best else None})
        for n, L in s["levers"].items():
            rec["levers"].append({"name": f"{s['set']}: {n}", "cpu_s": L["cpu_s"],
                                  "max_rel_err": L["max_rel_err"]})
    out = Path(a.json)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(rec, indent=2) + "\n")
    plots.plot_bench_time_to_answer(sets, out.with_suffix(".png"))
    for s in sets:
        for n, L in s["levers"].items():
            e = L["max_rel_err"]
            print(f"{s['set']:18s} {n:16s} cpu {L['cpu_s']:8.0f} s  max shift "
                  f"{'n/a' if e is None else f'{100 * e:+.2f} %'}")
    print(f"wrote {out} and {out.with_suffix('.png')}")


if __name__ == "__main__":
    main()
