#!/usr/bin/env python3
"""bench walls: a short confined compression (servo side walls) and a short beam loading
(load-ratio control), plus the wall-force bookkeeping check. Writes bench/results/walls.json.

Run with `tools/rockdem bench walls` (the environment of `tools/rockdem env` is set)."""
import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

from rockdem_tools.runner import run_lammps            # noqa: E402
from rockdem_tools import wall_decks as walls    # noqa: E402


def main():
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args()
    out = {"benchmark": "walls"}
    t0 = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        sigma3, vmax = 1.0e6, 0.5
        th = run_lammps(walls.confined_specimen(sigma3=sigma3, vmax=vmax, steps=12000),
                        tmp / "servo").thermo()
        settled = th["Step"] >= 3000
        sl, sr = th["f_left[10]"], th["f_right[10]"]
        first = int(np.argmax(sl >= sigma3))
        out["servo_max_rel_err"] = float(max(np.abs(sl[settled] / sigma3 - 1).max(),
                                             np.abs(sr[settled] / sigma3 - 1).max()))
        out["servo_overshoot_rel"] = float(max(sl[first:].max(), sr[first:].max()) / sigma3 - 1)
        out["servo_max_speed_m_s"] = float(max(np.abs(th["f_left[7]"]).max(),
                                               np.abs(th["f_right[7]"]).max()))
        out["servo_vmax_m_s"] = vmax
        out["servo_settled_after_steps"] = 3000
        out["servo_axial_over_sigma3"] = float(0.5 * (th["f_top[10]"][-1] + th["f_bot[10]"][-1])
                                               / sigma3)

        th = run_lammps(walls.loadratio_beam_deck(), tmp / "beam").thermo()
        loaded = th["f_lr[1]"] >= 5 * 2e4
        ratio = th["f_lr[5]"][loaded]
        out["load_ratio_target"] = 3.0
        out["load_ratio_mean"] = float(ratio.mean())
        out["load_ratio_max_rel_dev"] = float(np.abs(ratio / 3.0 - 1).max())
        out["load_ratio_increments"] = int(th["f_lr[6]"][-1])

        th = run_lammps(walls.disks_between_platens() + "run 1500\n", tmp / "sum").thermo()
        wall = np.column_stack([th["f_floor[1]"] + th["f_top[1]"], th["f_floor[2]"] + th["f_top[2]"]])
        disks = np.column_stack([th["c_fsum[1]"], th["c_fsum[2]"]])
        out["wall_force_vs_contact_sum_rel_err"] = float(np.abs(wall + disks).max()
                                                         / np.abs(wall).max())
    out["seconds"] = time.time() - t0
    res = ROOT / "bench" / "results"
    res.mkdir(parents=True, exist_ok=True)
    (res / "walls.json").write_text(json.dumps(out, indent=2) + "\n")
    for k, v in out.items():
        print(f"{k:36s} {v}")


if __name__ == "__main__":
    main()
