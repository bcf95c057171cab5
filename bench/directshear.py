#!/usr/bin/env python3
"""bench directshear: one direct shear test (inputs/directshear.lmp, sulfaset-clumped, W x W
below a 5 mm platen) at one normal stress, on 1 and 2 ranks, to its stop rule: disks, steps,
wall time, atom-steps per second, peak shear stress, in bench/results/directshear.json.
Run with `tools/rockdem bench directshear` (optionally --width in metres, --sigma in Pa,
--ranks 1,2). The full-size predictions (doc/results/direct-shear.json) record their own
wall times."""
import argparse
import json
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
from rockdem_tools import directshear as ds   # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--width", type=float, default=0.0254)
    ap.add_argument("--sigma", type=float, default=1e6)
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--set", default="sulfaset-clumped")
    ap.add_argument("--chunk-um", type=float, default=ds.DEFAULT_CHUNK_UM,
                    help="shear per chunk, um (the series' default; 0: 500 steps)")
    a = ap.parse_args()
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.time()
        spec, g = ds.make_specimen(a.set, a.width, 1, Path(tmp) / "spec")
        tg = time.time() - t0
        for n in (int(s) for s in a.ranks.split(",")):
            r = ds.run_one(a.set, spec, a.sigma, Path(tmp) / f"np{n}", width=a.width,
                           np_ranks=n, extra={"chunk_um": a.chunk_um} if a.chunk_um else None)
            steps = r["steps"]
            runs.append({"ranks": n, "disks": int(r["disks"]), "steps": int(steps),
                         "seconds": r["seconds"],
                         "atom_steps_per_s": r["disks"] * steps / r["seconds"],
                         "peak_shear_MPa": r["peak_shear_MPa"],
                         "shear_disp_at_peak_mm": r["shear_disp_at_peak_mm"],
                         "stopped_by": r["stopped_by"]})
            print(json.dumps(runs[-1]))
    out = {"set": a.set, "width_mm": a.width * 1e3, "sigma_n_MPa": a.sigma * 1e-6,
           "genesis_seconds": tg, "runs": runs,
           "note": "wall times on the shared 2-core machine; other jobs may have run alongside"}
    (ROOT / "bench" / "results" / "directshear.json").write_text(json.dumps(out, indent=2))
    print("wrote bench/results/directshear.json")


if __name__ == "__main__":
    main()
