#!/usr/bin/env python3
"""bench pareto: run time against error for the time-step safety factor and the local damping
coefficient, on a small sulfaset-clumped specimen. Writes
bench/results/pareto-dt_safety.json and pareto-damping.json ({"parameter", "values", "wall_s",
"error", "default"} + extras) and a PNG next to each.

- dt_safety (timestep = f x the critical step of fix rock/timestep; 0.1 ... 1.0): the UCS
  (inputs/compression.lmp, -var dtsafety f); error = |sigma_c - sigma_c(f = 0.1)| /
  sigma_c(f = 0.1). Also the energy error of an undamped bonded lattice over the same physical
  time (bench/stability.py's vibration deck): the largest relative change of the total energy.
- damping (alpha 0.3 ... 0.9, -var damping): the UCS at the default platen speed; error =
  |sigma_c - sigma_c(ref)| / sigma_c(ref) with the reference alpha 0.7 at a quarter of the
  speed (closer to quasi-static).
Cost: wall seconds of each deck (the machine is shared: noisy) and the number of steps (not).

Run with `tools/rockdem bench pareto [--only dt_safety|damping] [--width W --height H]`."""
import argparse
import json
import importlib.util
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
from rockdem_tools import io, plots, runner   # noqa: E402

RESULTS = ROOT / "bench" / "results"
SET = "sulfaset-clumped"


def stability_module():
    spec = importlib.util.spec_from_file_location("stability", ROOT / "bench" / "stability.py")
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    return m


def ucs(spec_dir, out, speed, **extra):
    out.mkdir(parents=True, exist_ok=True)
    rigid = spec_dir / "clumps.rigid"
    if rigid.exists():
        (out / "clumps.rigid").write_bytes(rigid.read_bytes())
    v = {"set": SET, "spec": spec_dir / "specimen.restart", "sigma3": 0.0, "speed": speed,
         "out": out, "checkpoint": 0}
    v.update(extra)
    t0 = time.time()
    r = runner.run_deck("compression.lmp", v, out, label=f"UCS {out.name}", quiet=True)
    first = io.read_series(out / "timeseries.txt")["step"][0]    # the specimen's last step
    return {"sigma_c_MPa": r["peak_stress_MPa"], "steps": int(r["steps"] - first),
            "wall_s": time.time() - t0, "cpu_s": r.get("cpu_seconds")}


def sweep_dt(spec_dir, tmp, speed):
    values = [0.1, 0.2, 0.4, 0.6, 0.8, 1.0]
    runs = {f: ucs(spec_dir, tmp / f"dt{f}", speed, dtsafety=f) for f in values}
    ref = runs[0.1]["sigma_c_MPa"]
    S = stability_module()
    # undamped lattice, the same physical time for every f: 2000 steps at f = 1
    vib = {f: S.vibration(tmp, f"vib{f}", 12, 14, f, int(round(2000 / f))) for f in values}
    res = {"parameter": "dt_safety", "values": values,
           "wall_s": [runs[f]["wall_s"] for f in values],
           "error": [abs(runs[f]["sigma_c_MPa"] - ref) / ref for f in values],
           "default": 0.8,
           "error_definition": "|sigma_c - sigma_c(dt_safety 0.1)| / sigma_c(dt_safety 0.1), "
                               "UCS of one small specimen",
           "error_definition_short": "sigma_c error vs dt 0.1 x critical",
           "sigma_c_MPa": [runs[f]["sigma_c_MPa"] for f in values],
           "steps": [runs[f]["steps"] for f in values],
           "energy_error_undamped": [vib[f]["max_rel_energy_change"] for f in values],
           "energy_drift_undamped": [vib[f]["rel_energy_drift"] for f in values],
           "speed_m_s": speed}
    return res


def sweep_damping(spec_dir, tmp, speed):
    values = [0.3, 0.5, 0.7, 0.9]
    runs = {a: ucs(spec_dir, tmp / f"a{a}", speed, damping=a) for a in values}
    refrun = ucs(spec_dir, tmp / "aref", speed / 4, damping=0.7)
    ref = refrun["sigma_c_MPa"]
    return {"parameter": "damping", "values": values,
            "wall_s": [runs[a]["wall_s"] for a in values],
            "error": [abs(runs[a]["sigma_c_MPa"] - ref) / ref for a in values],
            "default": 0.7,
            "error_definition": "|sigma_c - sigma_c(ref)| / sigma_c(ref), ref = alpha 0.7 at "
                                "a quarter of the platen speed; UCS of one small specimen",
            "error_definition_short": "sigma_c error vs slow reference",
            "sigma_c_MPa": [runs[a]["sigma_c_MPa"] for a in values],
            "steps": [runs[a]["steps"] for a in values],
            "reference": {"damping": 0.7, "speed_m_s": speed / 4, **refrun},
            "speed_m_s": speed}


RES_SIZES_MM = (7.5, 15.0, 30.0, 60.0, 120.0)      # specimen width W (H = 2 W)
RES_SEEDS = {7.5: 3, 15.0: 3, 30.0: 3, 60.0: 2, 120.0: 1}
RES_BRAZ_MAX_MM = 60.0      # Brazilian disks up to this diameter (larger: hours here)
REF_W_MM, REF_UCS_SPEED, REF_BRAZ_SPEED = 15.0, 0.025, 0.05


def sweep_resolution(tmp, sizes=RES_SIZES_MM, seeds=RES_SEEDS, jobs=2):
    """Specimen size in disks (same material: the particles and clumps of the set, a wider
    specimen) against sigma_c, sigma_t, their scatter over seeds and the cost. The platen speeds
    scale with the specimen (the decks' 0.025 m/s UCS and 0.05 m/s Brazilian at 15 mm), so
    every size is loaded at the same strain rate; the cost is then about proportional to the
    disks. error = |mean sigma_c - mean sigma_c(largest)| / mean sigma_c(largest)."""
    from concurrent.futures import ThreadPoolExecutor

    def one(job):
        w, seed = job
        d = tmp / f"res{w:g}-s{seed}"
        g = runner.genesis(SET, w * 1e-3, 2 * w * 1e-3, seed, d / "spec", quiet=True)
        out = {"width_mm": w, "seed": seed, "disks": int(g["disks"]),
               "genesis_wall_s": g["seconds"], "genesis_cpu_s": g.get("cpu_seconds")}
        u = ucs(d / "spec", d / "ucs", REF_UCS_SPEED * w / REF_W_MM)
        out.update({"sigma_c_MPa": u["sigma_c_MPa"], "ucs_wall_s": u["wall_s"],
                    "ucs_cpu_s": u.get("cpu_s"), "ucs_steps": u["steps"]})
        if w <= RES_BRAZ_MAX_MM:
            b = brazilian(d / "spec", d / "braz", REF_BRAZ_SPEED * w / REF_W_MM)
            out.update({"sigma_t_MPa": b["sigma_t_MPa"], "braz_wall_s": b["wall_s"],
                        "braz_cpu_s": b.get("cpu_s")})
        with open(RESULTS / "pareto-resolution-runs.jsonl", "a") as f:   # survives a kill
            f.write(json.dumps(out) + "\n")
        print(f"  resolution W {w:g} mm seed {seed}: {out['disks']} disks, sigma_c "
              f"{out['sigma_c_MPa']:.3f} MPa, sigma_t {out.get('sigma_t_MPa', float('nan')):.3f}"
              f" MPa, UCS {out['ucs_cpu_s']:.0f} cpu-s", flush=True)
        return out

    # the largest first: the long runs start while the small ones fill the other core
    todo = [(w, k) for w in sorted(sizes, reverse=True) for k in range(1, seeds[w] + 1)]
    with ThreadPoolExecutor(max_workers=jobs) as ex:
        runs = list(ex.map(one, todo))
    import numpy as np
    rows = []
    for w in sorted(sizes):
        rr = [r for r in runs if r["width_mm"] == w]
        sc = np.array([r["sigma_c_MPa"] for r in rr])
        st = np.array([r["sigma_t_MPa"] for r in rr if "sigma_t_MPa" in r])
        rows.append({"width_mm": w, "height_mm": 2 * w, "seeds": len(rr),
                     "disks": float(np.mean([r["disks"] for r in rr])),
                     "sigma_c_mean": float(sc.mean()),
                     "sigma_c_sd": float(sc.std(ddof=1)) if len(sc) > 1 else None,
                     "sigma_t_mean": float(st.mean()) if len(st) else None,
                     "sigma_t_sd": float(st.std(ddof=1)) if len(st) > 1 else None,
                     "ucs_wall_s": float(np.mean([r["ucs_wall_s"] for r in rr])),
                     "ucs_cpu_s": float(np.mean([r["ucs_cpu_s"] for r in rr])),
                     "genesis_cpu_s": float(np.mean([r["genesis_cpu_s"] for r in rr])),
                     "braz_cpu_s": (float(np.mean([r["braz_cpu_s"] for r in rr]))
                                    if len(st) else None)})
    ref = rows[-1]["sigma_c_mean"]
    return {"parameter": "disks", "values": [r["disks"] for r in rows],
            "wall_s": [r["ucs_cpu_s"] for r in rows],
            "error": [abs(r["sigma_c_mean"] - ref) / ref for r in rows],
            "default": next((r["disks"] for r in rows if r["width_mm"] == REF_W_MM), None),
            "error_definition": "|mean sigma_c - mean sigma_c(largest specimen)| / mean "
                                "sigma_c(largest); the seed scatter is in sizes[].sigma_c_sd",
            "error_definition_short": "sigma_c error vs largest specimen",
            "wall_s_definition": "CPU seconds of one UCS (1 rank), mean over seeds: the machine "
                                 "ran two jobs at a time, so wall seconds (also recorded) "
                                 "include waiting",
            "sizes": rows, "runs": runs,
            "strain_rate_per_s": REF_UCS_SPEED / (2 * REF_W_MM * 1e-3)}


def brazilian(spec_dir, out, speed):
    out.mkdir(parents=True, exist_ok=True)
    rigid = spec_dir / "clumps.rigid"
    if rigid.exists():
        (out / "clumps.rigid").write_bytes(rigid.read_bytes())
    t0 = time.time()
    r = runner.brazilian(SET, spec_dir / "specimen.restart", speed, out, quiet=True,
                         checkpoint=0)
    return {"sigma_t_MPa": r["sigma_t_MPa"], "wall_s": time.time() - t0,
            "cpu_s": r.get("cpu_seconds")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", choices=("dt_safety", "damping", "resolution"))
    ap.add_argument("--sizes", default=None,
                    help="resolution: widths in mm, comma-separated (default 7.5,15,30,60,120)")
    ap.add_argument("--width", type=float, default=0.008)
    ap.add_argument("--height", type=float, default=0.016)
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--speed", type=float, default=0.2, help="platen speed (m/s), the default")
    a = ap.parse_args()
    RESULTS.mkdir(parents=True, exist_ok=True)
    if a.only == "resolution":
        sizes = (tuple(float(x) for x in a.sizes.split(",")) if a.sizes else RES_SIZES_MM)
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.time()
            (RESULTS / "pareto-resolution-runs.jsonl").unlink(missing_ok=True)
            res = sweep_resolution(Path(tmp), sizes=sizes,
                                   seeds={w: RES_SEEDS.get(w, 1) for w in sizes})
            res.update({"set": SET, "seconds": time.time() - t0})
            (RESULTS / "pareto-resolution.json").write_text(json.dumps(res, indent=2) + "\n")
            plots.plot_bench_pareto(res, RESULTS / "pareto-resolution.png", xlabel="CPU seconds of one UCS")
            plots.plot_bench_resolution(res, RESULTS / "pareto-resolution-sizes.png", SET)
            print("resolution", json.dumps({k: res[k] for k in ("values", "error", "wall_s")}),
                  flush=True)
        return
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        spec_dir = tmp / "spec"
        g = runner.genesis(SET, a.width, a.height, a.seed, spec_dir, quiet=True)
        for name, fn in (("dt_safety", sweep_dt), ("damping", sweep_damping)):
            if a.only and a.only != name:
                continue
            t0 = time.time()
            res = fn(spec_dir, tmp, a.speed)
            res.update({"set": SET, "disks": int(g["disks"]), "seed": a.seed,
                        "specimen_m": [a.width, a.height], "seconds": time.time() - t0})
            (RESULTS / f"pareto-{name}.json").write_text(json.dumps(res, indent=2) + "\n")
            plots.plot_bench_pareto(res, RESULTS / f"pareto-{name}.png")
            print(name, json.dumps({k: res[k] for k in ("values", "error", "wall_s", "steps")}),
                  flush=True)


if __name__ == "__main__":
    main()
