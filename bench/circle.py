#!/usr/bin/python3
"""bench circle: compute rock/circle (measurement circles) against its acceptance checks.

Runs, in a scratch folder, the decks of tests/integration/circle_decks.py:
  homogeneous  bonded periodic hexagonal lattice under affine biaxial strain (-2e-4, -1e-4):
               circle stresses at 5 positions (2 straddling the periodic boundaries) against
               the box stress (compute pressure NULL virial), and 3 interior circles against
               compute stress/atom NULL virial + compute reduce/region over the same circle;
  rotation     the same lattice (contacts only: a sheared box is triclinic, where bond
               rock/pbond cannot run yet) with the loading at 0 and at 30 degrees;
  porosity     regular hexagonal and square packings, a circle of 10 disk diameters in
               the middle;
  cost         a periodic bonded lattice (--size cells along x, random velocities) run
               --steps steps without the compute, with it defined but never output, and
               with 4 circles output every 100 steps, the three cases interleaved --repeat
               times in one LAMMPS process (Python module); the process CPU time of each
               run command, fastest run of each case (wall-clock times are recorded too).

Writes bench/results/circle.json: homogeneous_max_rel_err, vs_stress_atom_max_rel_err,
rotation_angle_err_deg, porosity_hex, porosity_square, cost_when_idle_rel, and details.
Relative stress errors are the largest component difference over the largest principal
stress magnitude of the reference.
"""
import argparse
import datetime
import json
import math
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
from rockdem_tools import circle_decks as cd  # noqa: E402
from rockdem_tools import runner  # noqa: E402

RESULTS = ROOT / "bench" / "results"
COL = {name: k for k, name in enumerate(cd.COLUMNS)}
R = 5 * cd.A
CIRCLES = [(cd.LX / 2, cd.LY / 2, R), (0.3 * cd.LX, 0.3 * cd.LY, R),
           (0.72 * cd.LX, 0.7 * cd.LY, R), (0.01 * cd.LX, 0.5 * cd.LY, R),
           (0.5 * cd.LX, 0.99 * cd.LY, R)]
INTERIOR = [0, 1, 2]


def lmp(deck, workdir, ranks=1):
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "in.deck").write_text(deck)
    try:
        r = runner.launch(["-in", "in.deck", "-screen", "none"], log=workdir / "log.lammps",
                          np_ranks=ranks, cwd=workdir)
    except runner.RunError as e:
        sys.exit(f"bench circle: {e}")
    if r.returncode != 0:
        sys.exit(f"LAMMPS failed in {workdir}:\n{(r.log_text + r.output)[-3000:]}")
    return r.log_text


def rel_err(row, ref):
    s = np.array([row[COL["sxx"]], row[COL["syy"]], row[COL["sxy"]]])
    ref = np.asarray(ref, dtype=float)
    scale = abs(ref[0] + ref[1]) / 2 + math.hypot((ref[0] - ref[1]) / 2, ref[2])
    return float(np.max(np.abs(s - ref)) / scale)


def angle_diff(a, b):
    d = a - b
    while d > 90.0:
        d -= 180.0
    while d <= -90.0:
        d += 180.0
    return d


def homogeneous(tmp):
    d = tmp / "homogeneous"
    lmp(cd.lattice_deck(CIRCLES, stress_atom=True), d)
    rows = cd.last(cd.read_vector_file(d / "circ.txt"))
    box = cd.last(cd.read_scalar_file(d / "box.txt"))
    ref = box[:3]
    sa = cd.last(cd.read_scalar_file(d / "sa.txt"))
    exx, eyy, exy = cd.box_strain(box[3], box[4], box[5])
    kn = 2.0 * cd.EC
    closed = cd.closed_form_stress(exx, eyy, exy, kn, kn / cd.KRATIO)
    errs = [rel_err(r, ref) for r in rows]
    up = {k: -sa[3 * k:3 * k + 3] / (math.pi * CIRCLES[k][2] ** 2) for k in INTERIOR}
    errs_up = [rel_err(rows[k], up[k]) for k in INTERIOR]
    return {
        "homogeneous_max_rel_err": max(errs),
        "vs_stress_atom_max_rel_err": max(errs_up),
        "homogeneous": {
            "box_stress_pa": ref.tolist(), "closed_form_stress_pa": list(closed),
            "box_vs_closed_form_rel_err": rel_err(np.r_[ref, np.zeros(10)], closed),
            "strain": [exx, eyy, exy], "circles": [list(c) for c in CIRCLES],
            "circle_stress_pa": rows[:, :3].tolist(), "rel_err_vs_box": errs,
            "stress_atom_stress_pa": {str(k + 1): up[k].tolist() for k in INTERIOR},
            "rel_err_vs_stress_atom": errs_up,
            "porosity": rows[:, COL["porosity"]].tolist(),
            "coordination": rows[:, COL["coordination"]].tolist(),
            "velocity_gradient": rows[:, COL["dvxdx"]:COL["dvydy"] + 1].tolist(),
        },
    }


def rotation(tmp):
    ang, errs = {}, []
    for theta in (0.0, 30.0):
        d = tmp / f"rotation{theta:g}"
        lmp(cd.lattice_deck(CIRCLES, theta=theta, bonds=False), d)
        rows = cd.last(cd.read_vector_file(d / "circ.txt"))
        box = cd.last(cd.read_scalar_file(d / "box.txt"))
        errs += [rel_err(r, box[:3]) for r in rows]
        ang[theta] = rows[:, COL["angle"]]
    diffs = [angle_diff(b, a) for a, b in zip(ang[0.0], ang[30.0])]
    return {
        "rotation_angle_err_deg": max(abs(x - 30.0) for x in diffs),
        "rotation": {"angle_0_deg": ang[0.0].tolist(), "angle_30_deg": ang[30.0].tolist(),
                     "difference_deg": diffs, "rel_err_vs_box": errs, "bonds": False},
    }


def porosity(tmp):
    out = {}
    for kind, key in (("hex", "porosity_hex"), ("sq", "porosity_square")):
        d = tmp / f"porosity-{kind}"
        span = 40 * cd.A
        circles = [(0.5 * span, 0.5 * span, 10 * cd.A), (0.37 * span, 0.41 * span, 10 * cd.A)]
        lmp(cd.packing_deck(kind, circles), d)
        rows = cd.last(cd.read_vector_file(d / "circ.txt"))
        out[key] = float(rows[0, COL["porosity"]])
        out[key + "_all"] = rows[:, COL["porosity"]].tolist()
    out["porosity_exact"] = {"hex": 1 - math.pi / (2 * math.sqrt(3)), "square": 1 - math.pi / 4}
    return out


def cost_deck(size, steps, repeat):
    """Periodic bonded hex lattice with random velocities; one LAMMPS process runs `steps`
    steps `repeat` times in each case, interleaved: none (no compute), idle (compute
    rock/circle with 4 circles defined, never output), output (the same, output every 100
    steps by fix ave/time), every1 (output every step: the cost of one evaluation). A
    warm-up run of 2 x steps comes first."""
    ny = max(2, round(size / math.sqrt(3)))
    lx, ly = size * cd.A, ny * cd.A * math.sqrt(3)
    circles = [(lx * fx, ly * fy, 0.1 * min(lx, ly)) for fx, fy in
               ((0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75))]
    mass = 2650.0 * math.pi * (cd.A / 2) ** 2
    temp = mass * 1e-3 ** 2 / 1.380649e-23
    deck = cd.HEADER.format(boundary="p p p", newton="on") + f"""
lattice hex {cd.A} origin 0.25 0.25 0
region box block 0 {size} 0 {ny} -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 8
create_atoms 1 box
set type 1 diameter {cd.A}
set type 1 density/disc 2650
pair_style rock/contact
pair_coeff * * {cd.EC} {cd.KRATIO} {cd.MU}
bond_style rock/pbond seed 5
bond_coeff 1 {cd.EC} {cd.KRATIO} 1.0 1e20 0 1e20 0
special_bonds lj/coul 0 1 1
create_bonds many all all 1 {0.999 * cd.A} {1.001 * cd.A}
special_bonds lj/coul 1 1 1
neighbor {0.3 * cd.A} bin
velocity all create {temp:.10g} 4928 dist gaussian loop geom
fix nve all nve/sphere disc
fix 2d all enforce2d
timestep 2e-8
thermo {steps}
run {2 * steps}
"""
    for _ in range(repeat):
        deck += f"""print "CASE none"
run {steps}
compute circ all rock/circle {cd.circles_arg(circles)}
print "CASE idle"
run {steps}
fix oc all ave/time 1 1 100 c_circ[*] mode vector file circ.txt
print "CASE output"
run {steps}
unfix oc
fix oc all ave/time 1 1 1 c_circ[*] mode vector file circ1.txt
print "CASE every1"
run {steps}
unfix oc
uncompute circ
"""
    return deck


def cost(tmp, size, steps, repeat):
    """Run the cost deck in this process through the LAMMPS Python module and time each
    run by this process's CPU time (time.process_time), which a busy machine does not
    inflate the way it inflates wall-clock time; LAMMPS's Loop time (wall) is kept too."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    from lammps import lammps
    work = tmp / "cost"
    work.mkdir(parents=True, exist_ok=True)
    cwd = os.getcwd()
    os.chdir(work)
    lmp = lammps(cmdargs=["-screen", "none", "-log", "log.lammps"])
    try:
        deck = cost_deck(size, steps, repeat)
        head, body = deck.split('print "CASE none"', 1)
        lmp.commands_string(head)
        times = {"none": [], "idle": [], "output": [], "every1": []}
        wall = {k: [] for k in times}
        case = None
        for line in ('print "CASE none"' + body).splitlines():
            if line.startswith("print \"CASE "):
                case = line.split()[2].strip('"')
                continue
            if not line.strip():
                continue
            if line.startswith("run "):
                t0, w0 = time.process_time(), time.perf_counter()
                lmp.command(line)
                times[case].append(time.process_time() - t0)
                wall[case].append(time.perf_counter() - w0)
            else:
                lmp.command(line)
        atoms = lmp.get_natoms()
    finally:
        lmp.close()
        os.chdir(cwd)
    best = {k: min(v) for k, v in times.items()}
    med = {k: float(np.median(v)) for k, v in times.items()}
    return {
        "cost_when_idle_rel": (best["idle"] - best["none"]) / best["none"],
        "cost": {
            "atoms": atoms, "steps_per_run": steps, "runs_per_case": repeat, "circles": 4,
            "timer": "process CPU time of each run command (LAMMPS Python module), "
                     "cases interleaved in one process",
            "cpu_time_best_s": best, "cpu_time_median_s": med, "cpu_times_s": times,
            "wall_times_s": wall,
            "cost_when_idle_rel_median": (med["idle"] - med["none"]) / med["none"],
            "cost_when_output_every_100_rel": (best["output"] - best["none"]) / best["none"],
            "cost_when_output_every_step_rel": (best["every1"] - best["none"]) / best["none"],
            "ms_per_evaluation": 1e3 * (best["every1"] - best["none"]) / steps,
        },
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", type=int, default=120, help="cost lattice: cells along x")
    ap.add_argument("--steps", type=int, default=500, help="cost: steps per run")
    ap.add_argument("--repeat", type=int, default=8,
                    help="cost: runs per case, interleaved (the fastest counts)")
    ap.add_argument("--out", default=str(RESULTS / "circle.json"))
    args = ap.parse_args()

    result = {}
    with tempfile.TemporaryDirectory(prefix="rockdem-circle-") as t:
        tmp = Path(t)
        result.update(homogeneous(tmp))
        result.update(rotation(tmp))
        result.update(porosity(tmp))
        result.update(cost(tmp, args.size, args.steps, args.repeat))
    targets = {"homogeneous_max_rel_err": 0.03, "vs_stress_atom_max_rel_err": 0.05,
               "rotation_angle_err_deg": 1.0}
    problems = [f"{k} = {result[k]:.4g} > {v}" for k, v in targets.items() if result[k] > v]
    for key, exact in (("porosity_hex", 1 - math.pi / (2 * math.sqrt(3))),
                       ("porosity_square", 1 - math.pi / 4)):
        if abs(result[key] - exact) > 0.002:
            problems.append(f"{key} = {result[key]:.5f}, exact {exact:.5f} +- 0.002")
    result["checks_passed"] = not problems
    result["problems"] = problems
    result["machine"] = {"nproc": os.cpu_count(), "loadavg": list(os.getloadavg())}
    result["date"] = datetime.datetime.now().isoformat(timespec="seconds")
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")

    print(f"homogeneous: circle vs box stress, max rel err {result['homogeneous_max_rel_err']:.2e}"
          f" (5 circles; box vs closed form "
          f"{result['homogeneous']['box_vs_closed_form_rel_err']:.2e})")
    print(f"vs stress/atom + reduce/region: max rel err {result['vs_stress_atom_max_rel_err']:.2e}")
    print(f"rotation by 30 deg: max angle error {result['rotation_angle_err_deg']:.3g} deg")
    print(f"porosity: hex {result['porosity_hex']:.5f} (0.09310), "
          f"square {result['porosity_square']:.5f} (0.21460)")
    c = result["cost"]
    print(f"cost ({c['atoms']} atoms, {c['steps_per_run']} steps, best of "
          f"{c['runs_per_case']} interleaved): idle {result['cost_when_idle_rel']:+.2%} "
          f"(median {c['cost_when_idle_rel_median']:+.2%}), output every 100 steps "
          f"{c['cost_when_output_every_100_rel']:+.2%}, every step "
          f"{c['cost_when_output_every_step_rel']:+.2%} ({c['ms_per_evaluation']:.3g} ms per "
          f"evaluation of 4 circles); best CPU times {c['cpu_time_best_s']}")
    print(f"wrote {args.out}" + ("" if not problems else f"; PROBLEMS: {problems}"))
    return 0 if not problems else 1


if __name__ == "__main__":
    sys.exit(main())
