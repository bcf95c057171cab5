#!/usr/bin/env python3
"""bench beamfull: the axially compressed beam at the laboratory size: a
406.4 x 88.9 mm sulfaset-clumped beam (Rmin 0.25 mm, about 10^5 disks; the reference had to
scale its beam down fourfold) made by genesis and loaded to failure with inputs/beam.lmp
(every length of the set-up scales with L and h, the load step stays 5 kPa per 100 steps).
Writes bench/results/beam-full.json (disks, steps, wall and CPU seconds of genesis and beam,
atom-steps/s, the beam's predictions) and the beam report (Markdown + PNG) in --outdir.
Checkpoints (default every 50000 steps): a killed run resumes when started again with the
same --work folder. Options: --set, --L, --h, --seed, --np, --dsig, --work, --outdir."""
import argparse
import json
import re
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
from rockdem_tools import beam, runner   # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--set", default="sulfaset-clumped")
    ap.add_argument("--L", type=float, default=0.4064)
    ap.add_argument("--h", type=float, default=0.0889)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--dsig", type=float, default=5e3)
    ap.add_argument("--work", default="results/beam-full", help="run folder (kept: resumable)")
    ap.add_argument("--outdir", default=None, help="report folder (default: WORK/report)")
    a = ap.parse_args()
    work = Path(a.work)
    spec = work / "specimen"
    t0 = time.time()
    if (spec / "specimen.data").exists():
        g = {m.group(1): m.group(2) for m in
             re.finditer(r"^GENESIS (\S+) (\S+)$", (spec / "genesis.log").read_text(), re.M)}
        print(f"reusing the specimen in {spec}")
    else:
        g = runner.genesis(a.set, a.L, a.h, a.seed, spec, np_ranks=a.np)
    run = work / "beam"
    run.mkdir(parents=True, exist_ok=True)
    if not (run / "checkpoint.vars").exists():    # a resume keeps the run's own clump file
        (run / "clumps.rigid").write_bytes((spec / "clumps.rigid").read_bytes())
    r = beam.run(str(run), a.set, a.L, a.h, a.seed, a.dsig, a.np, spec=str(spec))
    outdir = Path(a.outdir) if a.outdir else work / "report"
    s = beam.report(str(run), str(outdir), set_name=a.set, seconds=r["seconds"])
    keys = ("peak_notch_stress_MPa", "peak_notch_stress_meas_MPa", "dilation_onset_MPa",
            "load_ratio_mean", "load_ratio_max_rel_dev", "tension_cracks_pre_peak",
            "shear_cracks_pre_peak", "tension_cracks_post_peak", "shear_cracks_post_peak",
            "stop", "steps", "peak_step", "L_mm", "h_mm")
    atoms = float(r.get("rock_disks", 0)) + float(r.get("added_atoms", 0))
    out = {"set": a.set, "seed": a.seed, "ranks": a.np, "load_step_kPa": a.dsig * 1e-3,
           "disks": int(r["disks"]), "genesis_disks": int(float(g.get("disks", 0))),
           "bonds": int(float(g.get("bonds", 0))),
           "genesis_seconds": g.get("seconds"), "genesis_cpu_seconds": g.get("cpu_seconds"),
           "beam_seconds": r["seconds"], "beam_cpu_seconds": r.get("cpu_seconds"),
           "atom_steps_per_s": atoms * float(r["steps"]) / r["seconds"],
           "total_seconds": time.time() - t0, "report": str(outdir)}
    out.update({k: s.get(k) for k in keys})
    path = ROOT / "bench" / "results" / "beam-full.json"
    path.write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
