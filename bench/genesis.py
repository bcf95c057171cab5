#!/usr/bin/env python3
"""bench genesis: a sulfaset-clumped and an ldb-clumped specimen of 30 mm x 60 mm made by
inputs/genesis.lmp; counts, porosity, installed stress and time in bench/results/genesis.json.
Run with `tools/rockdem bench genesis` (optionally --width/--height in metres, --np N)."""
import argparse
import json
import re
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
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
    ap.add_argument("--ranks-check", default="sulfaset-clumped",
                    help="sets also made on 2 ranks: 1 vs 2 statistics ('' = none)")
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
                    "floaters": int(r["floaters"]), "floaters_frac": r.get("floaters_frac"),
                    "clumped_share": r.get("clumped_share", 0.0),
                    "clump_histogram": r.get("clump_histogram"),
                    "grain_diameter_mm": 1e3 * r.get("grain_diameter_m", 0.0),
                    "coordination": r["coordination"],
                    "ranks": a.np, "seconds": r["seconds"]}
            specimens.append(spec)
            print(json.dumps(spec))
        # 1 vs 2 ranks: a dynamic packing is chaotic in round-off, so the acceptance is on the
        # statistics (porosity within 0.002, coordination within 2 %, bonds within 1 %)
        ranks = []
        for pset in [p for p in a.ranks_check.split(",") if p]:
            one = next((x for x in specimens if x["set"] == pset and x["ranks"] == 1), None)
            if one is None:
                continue
            out = Path(tmp) / f"{pset}-2ranks"
            r = runner.genesis(pset, a.width, a.height, 1, out, np_ranks=2)
            chk = {"set": pset, "disks": [one["disks"], int(r["disks"])],
                   "porosity": [one["porosity"], r["porosity"]],
                   "coordination": [one["coordination"], r["coordination"]],
                   "bonds": [one["bonds"], int(r["bonds"])], "seconds_2rank": r["seconds"]}
            chk["porosity_diff"] = abs(chk["porosity"][1] - chk["porosity"][0])
            chk["coordination_rel_diff"] = abs(chk["coordination"][1] / chk["coordination"][0] - 1)
            chk["bonds_rel_diff"] = abs(chk["bonds"][1] / chk["bonds"][0] - 1)
            chk["pass"] = (chk["porosity_diff"] < 0.002 and chk["coordination_rel_diff"] < 0.02
                           and chk["bonds_rel_diff"] < 0.01)
            ranks.append(chk)
            print(json.dumps(chk))
    res = ROOT / "bench" / "results"
    res.mkdir(parents=True, exist_ok=True)
    (res / "genesis.json").write_text(json.dumps({"specimens": specimens, "ranks_1_vs_2": ranks},
                                                 indent=2) + "\n")


if __name__ == "__main__":
    main()
