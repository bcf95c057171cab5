#!/usr/bin/python3
"""bench scale: a 2D bonded specimen of 10^6 disks, built and run intact on 1
and 2 MPI ranks; memory per disk including its bonds; atom-steps/s. Writes
bench/results/scale.json.

The specimen is the one of `bench bond` (bench/decks/specimen.lmp + in.bond.ours): a periodic
hexagonal packing of size x size just-touching disks, every nearest-neighbour pair bonded
(3 bonds per disk), rock/pbond + rock/contact, small random velocities, nothing breaks.

Memory: the peak resident set size of the LAMMPS process (wait4 ru_maxrss) on 1 rank for the
full size and for a small copy; bytes_per_disk = the difference over the difference in disks,
so the executable, libraries and fixed buffers do not count. LAMMPS's own estimate ("Per MPI
rank memory allocation", the arrays it knows of) is recorded next to it.
Speed: LAMMPS's loop time, atom-steps/s = disks x steps / loop time; efficiency on 2 ranks =
rate(2) / (2 rate(1)). The machine's cores are shared: the JSON records % CPU use.

Run it with `tools/rockdem bench scale [--size N] [--steps N] [--small N]`."""
import argparse
import datetime
import json
import re
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
import bond as B    # noqa: E402  (specimen, material, command line and log parser)

RESULTS = ROOT / "bench" / "results"


def run(size, steps, dt, ranks, log, deck="in.bond.ours", **extra):
    """One run of a bench deck (in.bond.ours: intact); returns bond.parse_log's dict plus the
    peak RSS (bytes) and the LAMMPS memory estimate (bytes per rank, max)."""
    variables = dict(B.deck_vars(size, steps, dt), ec=B.EC, kratio=B.KRATIO)
    variables.update(extra)
    run = B.launch_deck(B.DECKS / deck, variables, ranks, log, f"scale (size {size})")
    r = B.parse_log(run.log_text, "ours", ranks, log)
    r["wall_s"] = run.wall_s
    r["max_rss_bytes"] = run.max_rss_bytes
    m = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| \S+ \| (\S+) Mbytes",
                   run.log_text)
    r["lammps_mem_bytes_per_rank"] = float(m[-1]) * 1024 * 1024 if m else None
    return r


def fracture(a, dt):
    """The full-size specimen stretched along x until bonds fail, 1 rank (in.scale.fracture):
    strain to failure about sigma_c / E = 0.005, reached in about 2/3 of the steps."""
    steps = a.fracture_steps or 300
    fdt = 0.8 / B.DT_FACTOR * dt
    erate = 0.0075 / (steps * fdt)
    log = RESULTS / "scale-fracture-np1.log"
    rf = run(a.size, steps, fdt, 1, log, deck="in.scale.fracture", erate=erate, sigc=6.8e6)
    m = re.search(r"^BENCH cracks (\S+)", log.read_text(), re.M)
    return {"disks": rf["atoms"], "steps": rf["steps"], "timestep_s": fdt, "erate_per_s": erate,
            "bonds_initial": rf["bonds_initial"], "bonds_final": rf["bonds_final"],
            "cracks": int(float(m.group(1))) if m else None,
            "atom_steps_per_s": rf["atom_steps_per_s"], "cpu_use_percent": rf["cpu_use_percent"],
            "max_rss_bytes": rf["max_rss_bytes"], "loop_time_s": rf["loop_time_s"],
            "deck": "bench/decks/in.scale.fracture"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", type=int, default=1000, help="disks per side (even; 1000 = 10^6)")
    ap.add_argument("--small", type=int, default=100, help="disks per side of the memory baseline")
    ap.add_argument("--steps", type=int, default=200, help="time steps per run")
    ap.add_argument("--fracture-steps", type=int, default=0,
                    help="also a fracturing run of the full size on 1 rank (box stretched along "
                         "x until bonds fail), this many steps at 0.8 x critical (0 = none)")
    ap.add_argument("--fracture-only", action="store_true",
                    help="only the fracturing run, added to the existing --out file")
    ap.add_argument("--out", default=str(RESULTS / "scale.json"))
    a = ap.parse_args()
    if a.size % 2 or a.small % 2 or a.small >= a.size:
        ap.error("--size and --small must be even, --small < --size")
    RESULTS.mkdir(parents=True, exist_ok=True)
    mach = B.machine()
    dt = B.DT_FACTOR * B.critical_dt()
    t0 = time.time()
    if a.fracture_only:
        out = json.loads(Path(a.out).read_text())
        out["fracture"] = fracture(a, dt)
        Path(a.out).write_text(json.dumps(out, indent=2) + "\n")
        print(json.dumps(out["fracture"], indent=1))
        return
    small = run(a.small, a.steps, dt, 1, RESULTS / "scale-small-np1.log")
    r1 = run(a.size, a.steps, dt, 1, RESULTS / "scale-np1.log")
    r2 = run(a.size, a.steps, dt, 2, RESULTS / "scale-np2.log")
    disks, bonds = r1["atoms"], r1["bonds_initial"]
    per_disk = (r1["max_rss_bytes"] - small["max_rss_bytes"]) / (disks - small["atoms"])
    lmp_per_disk = ((r1["lammps_mem_bytes_per_rank"] - small["lammps_mem_bytes_per_rank"])
                    / (disks - small["atoms"])) if r1["lammps_mem_bytes_per_rank"] else None
    problems = []
    for tag, r in (("np1", r1), ("np2", r2)):
        if r["bonds_final"] != r["bonds_initial"] or r["bonds_initial"] != 3 * r["atoms"]:
            problems.append(f"{tag}: bonds {r['bonds_initial']} -> {r['bonds_final']}")
        if r["dangerous_builds"]:
            problems.append(f"{tag}: {r['dangerous_builds']} dangerous builds")
    out = {
        "benchmark": "scale",
        "disks": disks,
        "bonds": bonds,
        "bytes_per_disk": per_disk,
        "atom_steps_per_s_1rank": r1["atom_steps_per_s"],
        "atom_steps_per_s_2rank": r2["atom_steps_per_s"],
        "efficiency_2rank": r2["atom_steps_per_s"] / (2 * r1["atom_steps_per_s"]),
        "bytes_per_disk_definition": "(peak RSS at full size - peak RSS at the small size) / "
                                     "(difference in disks), 1 rank; includes the 3 bonds "
                                     "per disk, their history, contacts, neighbour lists",
        "bytes_per_bond_share": per_disk / 3.0,
        "lammps_estimate_bytes_per_disk": lmp_per_disk,
        "max_rss_bytes_full_1rank": r1["max_rss_bytes"],
        "max_rss_bytes_small_1rank": small["max_rss_bytes"],
        "small_disks": small["atoms"],
        "steps": a.steps,
        "cpu_use_percent": {"np1": r1["cpu_use_percent"], "np2": r2["cpu_use_percent"]},
        "loop_time_s": {"np1": r1["loop_time_s"], "np2": r2["loop_time_s"]},
        "wall_s_incl_setup": {"np1": r1["wall_s"], "np2": r2["wall_s"]},
        "ns_per_bond": {"np1": r1["ns_per_bond"], "np2": r2["ns_per_bond"]},
        "targets": {"bytes_per_disk_max": 1024, "efficiency_min": 0.9},
        "intact": not problems,
        "problems": problems,
        "timestep_s": dt,
        "machine": mach,
        "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        "seconds": time.time() - t0,
    }
    if a.fracture_steps:
        out["fracture"] = fracture(a, dt)
        out["seconds"] = time.time() - t0
    Path(a.out).write_text(json.dumps(out, indent=2) + "\n")
    for k in ("disks", "bonds", "bytes_per_disk", "lammps_estimate_bytes_per_disk",
              "atom_steps_per_s_1rank", "atom_steps_per_s_2rank", "efficiency_2rank",
              "cpu_use_percent", "problems"):
        print(f"{k:32s} {out[k]}")


if __name__ == "__main__":
    main()
