#!/usr/bin/env python3
"""bench genesis: a sulfaset-clumped and an ldb-clumped specimen of 30 mm x 60 mm made by
inputs/genesis.lmp; counts, porosity, installed stress and time in bench/results/genesis.json.
Run with `tools/rockdem bench genesis` (optionally --width/--height in metres, --np N)."""
import argparse
import json
import re
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from rockdem_tools import runner   # noqa: E402


def clump_counts(log):
    m = re.search(r"rock/clump \(clump mode\): (\d+) disks, \d+ contacts, (\d+) clumps "
                  r"\((\d+) of one disk, (\d+) of 2 or more.*?\), (\d+) free disks", log)
    if not m:
        return {"clumps": 0, "clumps_multi": 0, "free_disks": None}
    return {"clumps": int(m.group(2)), "clumps_multi": int(m.group(4)),
            "free_disks": int(m.group(5))}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--width", type=float, default=0.03)
    ap.add_argument("--height", type=float, default=0.06)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--sets", default="sulfaset-clumped,ldb-clumped")
    a = ap.parse_args()
    specimens = []
    with tempfile.TemporaryDirectory() as tmp:
        for pset in a.sets.split(","):
            out = Path(tmp) / pset
            r = runner.genesis(pset, a.width, a.height, 1, out, np_ranks=a.np)
            log = (out / "genesis.log").read_text()
            cc = clump_counts(log)
            disks = int(r["disks"])
            spec = {"set": pset, "width_mm": a.width * 1e3, "height_mm": a.height * 1e3,
                    "disks": disks, "clumps": cc["clumps"], "clumps_of_two_or_more": cc["clumps_multi"],
                    "free_disks": cc["free_disks"] if cc["free_disks"] is not None else disks,
                    "bonds": int(r["bonds"]), "porosity": r["porosity"],
                    "vessel_porosity": r.get("vessel_porosity"),
                    "target_porosity": r["target_porosity"],
                    "isotropic_stress_MPa": r["isotropic_stress_Pa"] * 1e-6,
                    "target_stress_MPa": r["target_stress_Pa"] * 1e-6,
                    "floaters": int(r["floaters"]), "coordination": r["coordination"],
                    "ranks": a.np, "seconds": r["seconds"]}
            specimens.append(spec)
            print(json.dumps(spec))
    res = ROOT / "bench" / "results"
    res.mkdir(parents=True, exist_ok=True)
    (res / "genesis.json").write_text(json.dumps({"specimens": specimens}, indent=2) + "\n")


if __name__ == "__main__":
    main()
