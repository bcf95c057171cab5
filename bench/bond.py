#!/usr/bin/python3
"""bench bond: ROCKDEM rock/pbond + rock/contact against upstream BPM on one intact specimen.

The specimen (bench/decks/specimen.lmp): a periodic hexagonal packing of size x size equal,
just-touching disks, bonded to all 6 nearest neighbours (3 bonds per disk), with small random
initial velocities so that bonds and contacts carry non-trivial forces; strengths are huge, so
nothing breaks. It runs `steps` steps with
  ours      atom_style hybrid sphere bond, bond_style rock/pbond, pair_style rock/contact,
            fix nve/sphere disc + enforce2d                       (bench/decks/in.bond.ours)
  upstream  atom_style bpm/sphere, bond_style bpm/rotational overlay/pair yes break yes,
            pair_style gran/hooke/history, fix nve/bpm/sphere disc + enforce2d
                                                                  (bench/decks/in.bond.upstream)
with the same stiffnesses, the same time step (0.2 x the critical step that rock/timestep
reports) and the same positions, velocities and bonds, on 1 and on 2 MPI ranks.

Numbers come from LAMMPS's own timing: atom-steps/s = atoms * steps / loop time;
ns per bond = Bond-section time (average over ranks) * ranks / (bonds * steps) * 1e9, i.e.
core-nanoseconds per bond per step (on 1 rank simply Bond time / (bonds * steps)).

Run it with `tools/rockdem bench bond` (options: --size N, --steps N, --repeat N; on a shared machine use --repeat 3: the
fastest of each case counts, as one vCPU is often slowed by the host).
Writes bench/results/bond.json and the LAMMPS logs bench/results/bond-*.log.
"""
import argparse
import datetime
import json
import math
import os
import platform
import re
import sys
from pathlib import Path

from rockdem_tools import runner

ROOT = Path(__file__).resolve().parents[1]
DECKS = ROOT / "bench" / "decks"
RESULTS = ROOT / "bench" / "results"

# specimen and material (SI units; thickness t = 1)
D = 0.002            # disk diameter = nearest-neighbour distance (m)
RHO = 2650.0         # density (kg/m^3, set density/disc)
EC = 1.4e9           # modulus of bonds and contacts (Pa)
KRATIO = 2.5         # kn/ks of bonds and contacts
MU = 0.5             # contact friction
LAMBDA = 1.0         # bond radius multiplier (the ours deck uses 1.0)
STRENGTH = 1e20      # bond strengths (Pa for ours, N and N m for upstream): nothing breaks
RATIO_MIN = 4.0      # speed over upstream on 1 rank
EFFICIENCY_MIN = 0.9  # 2-rank parallel efficiency (at 10^5 disks)
V_RMS = 1e-3         # rms of each initial velocity component (m/s)
VSEED = 48271
DT_FACTOR = 0.2      # timestep = DT_FACTOR x critical step
KB_SI = 1.380649e-23


def matched_stiffness():
    """Upstream coefficients equal to ours for equal disks of radius R = D/2, t = 1.

    ours contact: Kn = t Ec (two balls of 2 t Ec in series), Ks = Kn / kratio.
    ours bond: kn_bar = Ec / (2R) per area, A = 2 lambda R t, I = 2/3 (lambda R)^3 t:
      normal kn_bar A = Ec lambda t, shear kn_bar A / kratio, bending kn_bar I.
    """
    r = D / 2
    kn_bond = EC / (2 * r) * 2 * LAMBDA * r
    kn_contact = EC
    assert abs(kn_bond - kn_contact) < 1e-6 * kn_contact  # one kn/ks serves both in the deck
    kb = EC / (2 * r) * (2.0 / 3.0) * (LAMBDA * r) ** 3
    return {"kn": kn_contact, "ks": kn_contact / KRATIO, "kb": kb}


def temperature():
    """The `velocity create` temperature giving V_RMS per component (2D: T = m v^2 / kB)."""
    mass = RHO * math.pi * (D / 2) ** 2
    return mass * V_RMS ** 2 / KB_SI


def deck_vars(size, steps, dt):
    """The -var settings every bench deck of the bonded block takes."""
    return {"deckdir": str(DECKS), "n": size, "d": D, "rho": RHO, "T": temperature(),
            "vseed": VSEED, "dt": dt, "steps": steps, "mu": MU, "strength": STRENGTH}


def launch_deck(deck, variables, ranks, log, what):
    """Run a bench deck; a failure stops the benchmark `what` with LAMMPS's error line."""
    try:
        r = runner.launch(["-in", str(deck), "-screen", "none", "-nocite"], variables,
                          log=log, np_ranks=ranks)
    except runner.RunError as e:
        sys.exit(f"bench {what}: {e}")
    if r.returncode != 0:
        sys.exit(f"bench {what}: LAMMPS failed for {Path(deck).name} on {ranks} rank(s) "
                 f"(rc {r.returncode}): {r.error_line()}\nlog: {log}")
    return r


def run_deck(case, size, steps, dt, ranks, log):
    variables = deck_vars(size, steps, dt)
    if case == "ours":
        variables.update(ec=EC, kratio=KRATIO)
    else:
        variables.update(matched_stiffness())
    r = launch_deck(DECKS / f"in.bond.{case}", variables, ranks, log, "bond")
    return parse_log(r.log_text, case, ranks, log)


def parse_log(text, case, ranks, log):
    def need(pattern, what):
        m = re.search(pattern, text, re.M)
        if not m:
            sys.exit(f"bench bond: no {what} in {log}")
        return m

    res = {"case": case, "ranks": ranks, "log": os.path.relpath(log, ROOT)}
    m = need(r"^LAMMPS \((.*?)\)", "LAMMPS version")
    res["lammps_version"] = m.group(1)
    m = need(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", "Loop time")
    res["loop_time_s"] = float(m.group(1))
    res["procs"] = int(m.group(2))
    res["steps"] = int(m.group(3))
    res["atoms"] = int(m.group(4))
    m = re.search(r"^(\S+)% CPU use with", text, re.M)
    res["cpu_use_percent"] = float(m.group(1)) if m else None
    sections = {}
    for name, tmin, tavg, tmax in re.findall(
            r"^(\w+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|", text, re.M):
        if name in ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify"):
            sections[name] = {"min": float(tmin), "avg": float(tavg), "max": float(tmax)}
    m = re.search(r"^Other\s*\|\s*\|\s*(\S+)", text, re.M)
    if m:
        sections["Other"] = {"avg": float(m.group(1))}
    if "Bond" not in sections or "Pair" not in sections:
        sys.exit(f"bench bond: no timing breakdown in {log}")
    res["sections_s"] = sections
    # thermo table: Step Atoms v_nbonds KinEng ...
    rows = []
    lines = text.splitlines()
    for k, line in enumerate(lines):
        if line.split()[:3] == ["Step", "Atoms", "v_nbonds"]:
            header = line.split()
            for row in lines[k + 1:]:
                if row.startswith("Loop time"):
                    break
                parts = row.split()
                if len(parts) == len(header):
                    rows.append(dict(zip(header, map(float, parts))))
            break
    if not rows:
        sys.exit(f"bench bond: no thermo table in {log}")
    res["bonds_initial"] = int(round(rows[0]["v_nbonds"]))
    res["bonds_final"] = int(round(float(need(r"^BENCH bonds_final (\S+)",
                                              "final bond count").group(1))))
    res["ke_initial"] = rows[0]["KinEng"]
    res["ke_final"] = rows[-1]["KinEng"]
    m = re.search(r"Total # of neighbors = (\d+)", text)
    res["neighbor_pairs"] = int(m.group(1)) if m else None
    m = re.search(r"rock/timestep: critical time step (\S+)", text)
    if m:
        res["dt_crit"] = float(m.group(1))
    res["dangerous_builds"] = int(need(r"Dangerous builds = (\d+)", "neighbor stats").group(1))
    res["neigh_builds"] = int(need(r"Neighbor list builds = (\d+)", "neighbor stats").group(1))
    res["warnings"] = sorted(set(re.findall(r"^WARNING: (.*?)(?: \(src/.*)?$", text, re.M)))
    # derived
    bonds, steps, atoms = res["bonds_initial"], res["steps"], res["atoms"]
    if steps == 0 or bonds == 0:
        return res
    lt = res["loop_time_s"]
    res["atom_steps_per_s"] = atoms * steps / lt if lt > 0 else float("nan")
    res["ns_per_bond"] = sections["Bond"]["avg"] * ranks / (bonds * steps) * 1e9
    if res["neighbor_pairs"]:
        res["pair_ns_per_neighbor_pair"] = (sections["Pair"]["avg"] * ranks /
                                            (res["neighbor_pairs"] * steps) * 1e9)
    # what the run would give with its CPU to itself (LAMMPS's "% CPU use" = CPU time / wall
    # time of the loop): a hint only, for a machine shared with other work
    if res["cpu_use_percent"]:
        res["cpu_normalised_atom_steps_per_s"] = (res["atom_steps_per_s"] /
                                                  (res["cpu_use_percent"] / 100.0))
    res["modify_ns_per_atom"] = sections["Modify"]["avg"] * ranks / (atoms * steps) * 1e9
    return res


def best_of(case, size, steps, dt, ranks, repeat):
    best = None
    for k in range(repeat):
        log = RESULTS / f"bond-{case}-np{ranks}{'' if repeat == 1 else f'-{k + 1}'}.log"
        r = run_deck(case, size, steps, dt, ranks, log)
        print(f"  {case:8s} np {ranks}: loop {r['loop_time_s']:8.3f} s  "
              f"{r['atom_steps_per_s'] / 1e6:7.3f} M atom-steps/s  "
              f"bond {r['ns_per_bond']:7.1f} ns  bonds {r['bonds_initial']} -> {r['bonds_final']}"
              f"  cpu {r['cpu_use_percent']}%",
              flush=True)
        if best is None or r["loop_time_s"] < best["loop_time_s"]:
            best = r
    return best


def critical_dt():
    """dt_crit of the intact periodic lattice from fix rock/timestep on a small copy
    (every disk of a periodic lattice has the same neighbourhood)."""
    r = run_deck("ours", 10, 0, 1e-9, 1, RESULTS / "bond-dtprobe.log")
    if "dt_crit" not in r:
        sys.exit("bench bond: rock/timestep printed no critical time step")
    return r["dt_crit"]


def machine():
    model = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    info = {"nproc": os.cpu_count(), "cpu_model": model, "hostname": platform.node()}
    try:
        info["loadavg_start"] = [float(x) for x in Path("/proc/loadavg").read_text().split()[:3]]
    except OSError:
        pass
    return info


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", type=int, default=200,
                    help="disks per side (even; default 200 = 40,000 disks, 120,000 bonds)")
    ap.add_argument("--steps", type=int, default=2000, help="time steps per run (default 2000)")
    ap.add_argument("--repeat", type=int, default=1,
                    help="runs per case, the fastest counts (default 1)")
    ap.add_argument("--out", default=str(RESULTS / "bond.json"), help="JSON result file")
    args = ap.parse_args()
    if args.size < 4 or args.size % 2:
        ap.error("--size must be an even number >= 4")
    if args.steps < 1 or args.repeat < 1:
        ap.error("--steps and --repeat must be >= 1")
    RESULTS.mkdir(parents=True, exist_ok=True)
    for old in RESULTS.glob("bond-*.log"):    # logs of an earlier run of this benchmark
        old.unlink()

    mach = machine()
    dt_crit = critical_dt()
    dt = DT_FACTOR * dt_crit
    atoms_expected = args.size * args.size
    bonds_expected = 3 * atoms_expected
    print(f"bench bond: {atoms_expected} disks, {bonds_expected} bonds expected, {args.steps} steps,"
          f" dt = {dt:.4g} s = {DT_FACTOR} x critical {dt_crit:.4g} s", flush=True)

    runs = {}
    for ranks in (1, 2):
        for case in ("ours", "upstream"):
            runs[(case, ranks)] = best_of(case, args.size, args.steps, dt, ranks, args.repeat)

    # checks: same specimen, expected counts, intact at the end
    problems = []
    for (case, ranks), r in runs.items():
        tag = f"{case} np {ranks}"
        if r["atoms"] != atoms_expected:
            problems.append(f"{tag}: {r['atoms']} atoms, expected {atoms_expected}")
        if r["bonds_initial"] != bonds_expected:
            problems.append(f"{tag}: {r['bonds_initial']} bonds, expected {bonds_expected}")
        if r["bonds_final"] != r["bonds_initial"]:
            problems.append(f"{tag}: bonds {r['bonds_initial']} -> {r['bonds_final']} (broke)")
        if r["steps"] != args.steps:
            problems.append(f"{tag}: ran {r['steps']} steps")
        if r["dangerous_builds"]:
            problems.append(f"{tag}: {r['dangerous_builds']} dangerous neighbor builds")
        if not all(math.isfinite(r[k]) for k in ("ke_initial", "ke_final")):
            problems.append(f"{tag}: kinetic energy not finite")
    ke = {k: r["ke_final"] for k, r in runs.items()}
    if abs(ke[("ours", 1)] - ke[("ours", 2)]) > 1e-6 * abs(ke[("ours", 1)]):
        problems.append(f"ours: final KE differs between 1 and 2 ranks "
                        f"({ke[('ours', 1)]:.10g} vs {ke[('ours', 2)]:.10g})")

    o1, u1, o2, u2 = (runs[("ours", 1)], runs[("upstream", 1)], runs[("ours", 2)],
                      runs[("upstream", 2)])
    result = {
        "benchmark": "bond",
        "atoms": o1["atoms"],
        "bonds": o1["bonds_initial"],
        "steps": args.steps,
        "ranks": 1,
        "ours_atom_steps_per_s": o1["atom_steps_per_s"],
        "upstream_atom_steps_per_s": u1["atom_steps_per_s"],
        "ratio": o1["atom_steps_per_s"] / u1["atom_steps_per_s"],
        "ours_ns_per_bond": o1["ns_per_bond"],
        "upstream_ns_per_bond": u1["ns_per_bond"],
        "rank2": {
            "ranks": 2,
            "ours_atom_steps_per_s": o2["atom_steps_per_s"],
            "upstream_atom_steps_per_s": u2["atom_steps_per_s"],
            "ratio": o2["atom_steps_per_s"] / u2["atom_steps_per_s"],
            "ours_ns_per_bond": o2["ns_per_bond"],
            "upstream_ns_per_bond": u2["ns_per_bond"],
            "ours_efficiency": o2["atom_steps_per_s"] / (2 * o1["atom_steps_per_s"]),
            "upstream_efficiency": u2["atom_steps_per_s"] / (2 * u1["atom_steps_per_s"]),
        },
        # the thresholds the package is held to (4 x, 90 %)
        "targets": {"ratio_min": RATIO_MIN, "efficiency_min": EFFICIENCY_MIN},
        "bonds_intact": all(r["bonds_final"] == r["bonds_initial"] for r in runs.values()),
        "checks_passed": not problems,
        "problems": problems,
        "timestep_s": dt,
        "dt_crit_s": dt_crit,
        "dt_over_crit": DT_FACTOR,
        "repeat": args.repeat,
        "size": args.size,
        "specimen": {"packing": "hex, periodic p p p, just touching", "diameter_m": D,
                     "density": RHO, "v_rms_m_per_s": V_RMS, "velocity_seed": VSEED},
        "material": {"Ec": EC, "kn_over_ks": KRATIO, "mu": MU, "lambda": LAMBDA,
                     "strength": STRENGTH, "upstream_coeffs": matched_stiffness()},
        "ns_per_bond_definition": "Bond-section avg time x ranks / (bonds x steps), ns",
        "machine": mach,
        "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        "lammps_version": o1["lammps_version"],
        "runs": {f"{c}_np{r}": v for (c, r), v in runs.items()},
    }
    try:
        result["machine"]["loadavg_end"] = [float(x) for x in
                                            Path("/proc/loadavg").read_text().split()[:3]]
    except OSError:
        pass
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")

    r2 = result["rank2"]
    ok = lambda good: "ok" if good else "BELOW TARGET"
    print()
    print(f"bench bond  ({result['atoms']} disks, {result['bonds']} bonds, {args.steps} steps, "
          f"LAMMPS {result['lammps_version']}, {mach['nproc']} x {mach['cpu_model']})")
    print(f"{'':22s}{'ours':>12s}{'upstream':>12s}{'ratio':>9s}")
    print(f"{'1 rank  M atom-steps/s':22s}{o1['atom_steps_per_s'] / 1e6:12.3f}"
          f"{u1['atom_steps_per_s'] / 1e6:12.3f}{result['ratio']:9.2f}  "
          f"(target >= {RATIO_MIN:g}: {ok(result['ratio'] >= RATIO_MIN)})")
    print(f"{'1 rank  ns/bond':22s}{o1['ns_per_bond']:12.1f}{u1['ns_per_bond']:12.1f}"
          f"{u1['ns_per_bond'] / o1['ns_per_bond']:9.2f}x faster")
    print(f"{'2 ranks M atom-steps/s':22s}{o2['atom_steps_per_s'] / 1e6:12.3f}"
          f"{u2['atom_steps_per_s'] / 1e6:12.3f}{r2['ratio']:9.2f}")
    print(f"{'2 ranks ns/bond':22s}{o2['ns_per_bond']:12.1f}{u2['ns_per_bond']:12.1f}")
    print(f"{'2-rank efficiency':22s}{100 * r2['ours_efficiency']:11.1f}%"
          f"{100 * r2['upstream_efficiency']:11.1f}%  "
          f"(target >= {100 * EFFICIENCY_MIN:g} %: {ok(r2['ours_efficiency'] >= EFFICIENCY_MIN)})")
    print("1-rank breakdown (s):  " + "  ".join(
        f"{s} {o1['sections_s'][s]['avg']:.2f}/{u1['sections_s'][s]['avg']:.2f}"
        for s in ("Pair", "Bond", "Modify", "Comm") if s in o1["sections_s"]) + "  (ours/upstream)")
    if o1.get("cpu_normalised_atom_steps_per_s") and u1.get("cpu_normalised_atom_steps_per_s"):
        print(f"1 rank, divided by CPU use ({o1['cpu_use_percent']}% / {u1['cpu_use_percent']}%): "
              f"{o1['cpu_normalised_atom_steps_per_s'] / 1e6:.3f} / "
              f"{u1['cpu_normalised_atom_steps_per_s'] / 1e6:.3f} M atom-steps/s, ratio "
              f"{o1['cpu_normalised_atom_steps_per_s'] / u1['cpu_normalised_atom_steps_per_s']:.2f}"
              f" (a hint for busy machines, not the measurement)")
    print(f"final kinetic energy ours/upstream: {o1['ke_final']:.6g} / {u1['ke_final']:.6g} J "
          f"(same specimen and stiffnesses; different bond laws)")
    print(f"bonds intact: {'yes' if result['bonds_intact'] else 'NO'}; "
          f"checks: {'passed' if not problems else 'FAILED'}")
    for p in problems:
        print(f"  problem: {p}")
    busy = [f"{k} ({v['cpu_use_percent']}%)" for k, v in result["runs"].items()
            if v["cpu_use_percent"] is not None and v["cpu_use_percent"] < 90]
    load = mach.get("loadavg_start", [0])[0]
    if busy or load > 0.5:
        print(f"note: load average {load} at start; runs below 90 % CPU use: "
              f"{', '.join(busy) or 'none'}. Other work on these cores lowers the numbers, "
              f"the 2-rank ones most; rerun on a quiet machine (or with --repeat 3).")
    print(f"wrote {os.path.relpath(args.out, ROOT)}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
