#!/usr/bin/env python3
"""bench sweep: does the parametric sweep driver use both cores, and what did the whole
parametric study cost?

1. One small sweep (ldb-parametric plain disks, 2 friction values x `--seeds` seeds, UCS and
   Brazilian on `--width-mm` x 2 width specimens, default 30 x 60 mm as the study) run twice
   from scratch, one run at a time (--jobs 1) and two side by side (--jobs 2): the driver's
   wall time of each, the summed CPU time of the LAMMPS runs, the cores in use (CPU / wall)
   and the speed-up jobs 1 -> 2.
   Both sweeps must give the same results: each run is a single-rank LAMMPS, so the number
   of runs side by side cannot change them.
2. The study in doc/results/parametric.json (or --study): runs and summed run time per study
   (genesis and tests, single-rank runs), and the total.

Wall clocks are the measure here (the question is how long a user waits), so the load
average at the start is recorded: a machine shared with other work lowers the speed-up.
Writes bench/results/sweep.json. Run with `tools/rockdem bench sweep`.
"""
import argparse
import json
import os
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
from rockdem_tools import sweep   # noqa: E402

SPEC = """study: bench_sweep
base: ldb-parametric
parameter: mu
values: [0.0, 0.5]
test_vars: {{p_mu: "{{v}}"}}
tests: [ucs, brazilian]
seeds: {seeds}
width_mm: {w}
height_mm: {h}
"""


def _cpu(out):
    """Summed CPU seconds of every LAMMPS run (genesis and tests) under a sweep folder."""
    tot = 0.0
    for f in list(out.glob("specimens/*/seed*/genesis.done")) + list(out.glob("*/*/seed*/*/test.done")):
        tot += float(json.loads(f.read_text())["results"].get("cpu_seconds", 0.0))
    return tot


def timed_sweep(spec, out, jobs):
    t0 = time.time()
    studies, errors, _ = sweep.run_sweeps([spec], out, jobs=jobs, log=lambda *_: None)
    wall = time.time() - t0
    if errors:
        raise SystemExit(f"bench sweep: runs failed: {errors}")
    cpu = _cpu(out)
    e = studies["bench_sweep"]
    return {"jobs": jobs, "wall_s": wall, "cpu_s": cpu, "cores_in_use": cpu / wall,
            "runs": e["runs_finished"],
            "sigma_c_MPa": e["sigma_c_MPa"]["mean"], "sigma_t_MPa": e["sigma_t_MPa"]["mean"]}


def study_cost(path):
    if not Path(path).exists():
        return None
    st = json.loads(Path(path).read_text()).get("studies", {})
    per = {k: {"seeds": v.get("seeds"), "runs": v.get("runs_finished"),
               "run_seconds": v.get("run_seconds")} for k, v in st.items()}
    return {"studies": per,
            "runs": sum(v["runs"] or 0 for v in per.values()),
            "run_seconds": sum(v["run_seconds"] or 0.0 for v in per.values())}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--width-mm", type=float, default=30.0)
    ap.add_argument("--seeds", type=int, default=2)
    ap.add_argument("--study", default=str(ROOT / "doc" / "results" / "parametric.json"))
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "sweep.json"))
    a = ap.parse_args()
    if a.width_mm <= 0 or a.seeds < 1:
        ap.error(f"--width-mm = {a.width_mm} must be > 0 and --seeds = {a.seeds} >= 1")
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        f = Path(tmp) / "bench_sweep.yaml"
        f.write_text(SPEC.format(seeds=a.seeds, w=a.width_mm, h=2 * a.width_mm))
        spec = sweep.load_spec(f)
        one = timed_sweep(spec, Path(tmp) / "jobs1", 1)
        print(json.dumps(one))
        two = timed_sweep(spec, Path(tmp) / "jobs2", 2)
        print(json.dumps(two))
    same = one["sigma_c_MPa"] == two["sigma_c_MPa"] and one["sigma_t_MPa"] == two["sigma_t_MPa"]
    res = {"specimen_mm": [a.width_mm, 2 * a.width_mm], "set": "ldb-parametric",
           "seeds": a.seeds, "load_average_at_start": load, "cpus": os.cpu_count(),
           "jobs1": one, "jobs2": two, "speedup_jobs2": one["wall_s"] / two["wall_s"],
           "same_results": same, "study": study_cost(a.study)}
    print(f"sweep of {one['runs']} runs: jobs 1 {one['wall_s']:.0f} s, jobs 2 {two['wall_s']:.0f} s "
          f"(speed-up {res['speedup_jobs2']:.2f}, {two['cores_in_use']:.2f} cores in use); "
          f"same results: {same}")
    if res["study"]:
        s = res["study"]
        print(f"study: {s['runs']} runs, {s['run_seconds'] / 3600:.2f} h of single-rank run time "
              f"in all")
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(res, indent=2) + "\n")
    if not same:
        raise SystemExit("bench sweep: jobs 1 and jobs 2 gave different results")


if __name__ == "__main__":
    main()
