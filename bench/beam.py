#!/usr/bin/env python3
"""bench beam: the axially compressed beam (inputs/beam.lmp) on one small sulfaset-clumped
specimen at several load steps (kPa of axial stress per 100 steps): peak notch stress, dilation
onset, load-ratio deviation and wall time against the step, to show which step is quasi-static.
Writes bench/results/beam.json (rows of dsig_Pa, peak_notch_stress_MPa, dilation_onset_MPa,
load_ratio_max_rel_dev, steps, seconds). Options: --set, --L, --h, --notch-h, --dsigs
(comma-separated, Pa), --seed, --np."""
import argparse
import json
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
from rockdem_tools import beam, runner   # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--set", default="sulfaset-clumped")
    ap.add_argument("--L", type=float, default=0.03)
    ap.add_argument("--h", type=float, default=0.008)
    ap.add_argument("--notch-h", type=float, default=1e-3)
    ap.add_argument("--dsigs", default="4e4,2e4,1e4,5e3")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--np", type=int, default=1)
    a = ap.parse_args()
    rows = []
    t0 = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        spec = Path(tmp) / "spec"
        g = runner.genesis(a.set, a.L, a.h, a.seed, spec, quiet=True)
        for ds in (float(s) for s in a.dsigs.split(",")):
            d = Path(tmp) / f"d{ds:g}"
            r = beam.run(str(d), a.set, a.L, a.h, a.seed, ds, a.np, spec=str(spec), quiet=True,
                         notch_h=a.notch_h, dumpevery=0, chunk=2000)
            s, _ = beam.analyse(str(d))
            rows.append({"dsig_Pa": ds, "every": 100,
                         "peak_notch_stress_MPa": s["peak_notch_stress_MPa"],
                         "dilation_onset_MPa": s["dilation_onset_MPa"],
                         "load_ratio_mean": s["load_ratio_mean"],
                         "load_ratio_max_rel_dev": s["load_ratio_max_rel_dev"],
                         "tension_cracks_pre_peak": s["tension_cracks_pre_peak"],
                         "shear_cracks_pre_peak": s["shear_cracks_pre_peak"],
                         "stop": s["stop"], "steps": s["steps"], "seconds": r["seconds"]})
            print(json.dumps(rows[-1]), flush=True)
    out = {"set": a.set, "L_mm": a.L * 1e3, "h_mm": a.h * 1e3, "notch_h_mm": a.notch_h * 1e3,
           "seed": a.seed, "ranks": a.np, "disks": int(g.get("disks", 0)), "rows": rows,
           "seconds": time.time() - t0}
    path = ROOT / "bench" / "results" / "beam.json"
    path.write_text(json.dumps(out, indent=2) + "\n")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
