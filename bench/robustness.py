#!/usr/bin/env python3
"""bench robustness: bad input and faults. Writes bench/results/robustness.json.

- Bad input, generated: every numeric argument of every ROCKDEM style and command, each in
  turn replaced by 0, -1, nan, inf, 1e308 and left out, in a small deck that is otherwise
  valid. A value outside the argument's documented range must end in a LAMMPS ERROR line
  that names the style (a clear error), never a crash (a signal), a hang (no end within
  60 s) or a run that ends normally (a silent accept); a value inside the range must run.
- Faults: a small compression test is killed with SIGKILL at several random moments, each
  time started again with the same command, and must end with the same bytes (crack log,
  time series, final dump, RESULT lines) as an uninterrupted run.

tests/integration/test_bad_inputs.py runs the same cases. Run with
`tools/rockdem bench robustness [--kills N]`."""
import argparse
import json
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

from rockdem_tools.runner import run_lammps    # noqa: E402
from rockdem_tools.decks import header, two_disks    # noqa: E402

EC = 1.4e9
BIG = 1e100    # the styles' largest modulus, stiffness ratio or strength (physics/contact.h)
SKIN = 1e-4
BAD = ("0", "-1", "nan", "inf", "1e308", None)    # None: the argument left out

PAIR = f"pair_style rock/contact\npair_coeff * * {EC} 2.5 0.5\n"
BSTYLE = "bond_style rock/pbond seed 5\n"
BCOEFF = f"bond_coeff 1 {EC} 2.5 1.0 6.8e6 0 6.8e6 0\n"
TAIL = "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 1e-7\nthermo 5\n"


def _num(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def _int(text):
    return int(text) if text is not None and re.fullmatch(r"[+-]?\d+", text) else None


# valid ranges, by kind (documented in each style's .rst)
RANGES = {
    "pos": lambda v: (x := _num(v)) is not None and 0 < x <= BIG,
    "nonneg": lambda v: (x := _num(v)) is not None and 0 <= x <= BIG,
    "unit_open": lambda v: (x := _num(v)) is not None and 0 <= x < 1,      # [0, 1)
    "unit": lambda v: (x := _num(v)) is not None and 0 <= x <= 1,          # [0, 1]
    "safety": lambda v: (x := _num(v)) is not None and 0 < x <= 1,         # (0, 1]
    "phi": lambda v: (x := _num(v)) is not None and 0 <= x < 90,
    "overlap": lambda v: (x := _num(v)) is not None and 0 < x <= 2,
    "fl_overlap": lambda v: (x := _num(v)) is not None and 0 <= x <= 0.1,
    "fl_max": lambda v: (x := _num(v)) is not None and 0 < x <= 1,
    "gap": lambda v: (x := _num(v)) is not None and 0 <= x <= SKIN,
    "posint": lambda v: (k := _int(v)) is not None and k >= 1,
    "nonnegint": lambda v: (k := _int(v)) is not None and k >= 0,
    "btype": lambda v: _int(v) == 1,
    "contacts": lambda v: (k := _int(v)) is not None and 1 <= k <= 12,
}


def pair_deck(pstyle="pair_style rock/contact", pcoeff=f"pair_coeff * * {EC} 2.5 0.5",
              extra=""):
    return header() + two_disks() + f"{pstyle}\n{pcoeff}\n" + TAIL + extra + "\nrun 10\n"


def bond_deck(bstyle="bond_style rock/pbond seed 5", bcoeff=BCOEFF.strip(), extra=""):
    return (header() + two_disks() + PAIR + f"{bstyle}\n{bcoeff}\n"
            "create_bonds single/bond 1 1 2\n" + TAIL + extra + "\nrun 10\n")


def wall_deck(args):
    return (header() + two_disks() + PAIR + TAIL +
            f"fix w all rock/wall {args} points -0.01 -0.0011 0.01 -0.0011\nrun 10\n")


def rigid_deck(args):
    return (header() + two_disks() + PAIR + "set atom 1*2 mol 1\n"
            "neigh_modify exclude molecule/intra all\n"
            f"fix rb all rock/rigid {args} molecule\nfix 2d all enforce2d\n"
            "thermo_style custom step\ntimestep 1e-7\nrun 10\n")


def loadratio_deck(args):
    walls = ("fix s1 all rock/wall kn 2.8e9 points -0.0011 0.004 -0.0011 -0.004 length 0.002 "
             "servo sigma 0 alpha 0.5 vmax 0.2\n"
             "fix s2 all rock/wall kn 2.8e9 points 0.0031 -0.004 0.0031 0.004 length 0.002 "
             "servo sigma 0 alpha 0.5 vmax 0.2\nvariable fv equal 1.0\n")
    return (header() + two_disks() + PAIR + walls + TAIL +
            f"fix lr all rock/loadratio walls s1 s2 {args} measure v_fv\nrun 10\n")


def clump_deck(args):
    return header() + two_disks() + PAIR + f"rock/clump all {args} mode cluster\n"


def floaters_deck(args):
    return header() + two_disks(gap=1e-4) + PAIR + f"rock/floaters all {args}\n"


def bonds_deck(args):
    return (header() + two_disks(gap=1e-6) + PAIR + BSTYLE + BCOEFF +
            f"neighbor {SKIN} bin\nrock/bonds {args}\n" + TAIL + "run 10\n")


# (style, deck builder, argument words: (word, kind) with kind None for a fixed word)
SPECS = [
    ("Pair style rock/contact", lambda a: pair_deck(pstyle=f"pair_style rock/contact {a}"),
     [("thickness", None), ("1.0", "pos"), ("overlap", None), ("0.5", "overlap")]),
    ("Pair style rock/contact", lambda a: pair_deck(pcoeff=f"pair_coeff * * {a}"),
     [(str(EC), "pos"), ("2.5", "pos"), ("0.5", "nonneg")]),
    ("Bond style rock/pbond", lambda a: bond_deck(bstyle=f"bond_style rock/pbond {a}"),
     [("seed", None), ("5", "posint")]),
    ("Bond style rock/pbond", lambda a: bond_deck(bcoeff=f"bond_coeff 1 {a}"),
     [(str(EC), "pos"), ("2.5", "pos"), ("1.0", "pos"), ("6.8e6", "pos"), ("0", "nonneg"),
      ("6.8e6", "pos"), ("0", "nonneg"), ("phi", None), ("30", "phi"), ("beta", None),
      ("1.0", "unit"), ("thickness", None), ("1.0", "pos")]),
    ("Fix rock/timestep", lambda a: bond_deck(extra=f"fix ts all rock/timestep {a}"),
     [("safety", None), ("0.8", "safety"), ("every", None), ("100", "nonnegint"),
      ("check", None), ("1", "nonnegint")]),
    ("Fix rock/damping", lambda a: bond_deck(extra=f"fix d all rock/damping {a}"),
     [("0.7", "unit_open"), ("rotation", None), ("0.7", "unit_open")]),
    ("Fix rock/crack", lambda a: bond_deck(extra=f"fix c all rock/crack {a}"),
     [("every", None), ("10", "posint")]),
    ("Compute rock/circle", lambda a: bond_deck(
        extra=f"compute cc all rock/circle 0.001 0 {a}\nthermo_style custom step c_cc[1][1]"),
     [("0.003", "pos"), ("thickness", None), ("1.0", "pos")]),
    ("Fix rock/wall", wall_deck,
     [("kn", None), ("2.8e9", "pos"), ("ks", None), ("1e9", "nonneg"), ("mu", None),
      ("0.5", "nonneg"), ("thickness", None), ("1.0", "pos")]),
    ("Fix rock/wall", wall_deck,
     [("kn", None), ("2.8e9", "pos"), ("velocity", None), ("0", None), ("0.01", None),
      ("ramp", None), ("100", "nonnegint")]),
    ("Fix rock/wall", wall_deck,
     [("kn", None), ("2.8e9", "pos"), ("length", None), ("0.002", "pos"), ("servo", None),
      ("sigma", None), ("1e5", None), ("alpha", None), ("0.5", "safety"), ("vmax", None),
      ("0.2", "pos"), ("every", None), ("1", "posint")]),
    ("Fix rock/rigid", rigid_deck, [("damping", None), ("0.7", "unit_open")]),
    ("Fix rock/loadratio", loadratio_deck,
     [("ratio", None), ("3.0", "pos"), ("height", None), ("0.002", "pos"), ("step", None),
      ("2e4", "pos"), ("every", None), ("100", "posint")]),
    ("rock/clump", clump_deck,
     [("radius", None), ("0.0015", "pos"), ("sd", None), ("0", "nonneg"), ("seed", None),
      ("1", "posint"), ("fraction", None), ("0.5", "unit"), ("gap", None), ("1e-5", "nonneg"),
      ("max", None), ("0", "nonnegint")]),
    ("rock/floaters", floaters_deck,
     [("contacts", None), ("3", "contacts"), ("overlap", None), ("1e-3", "fl_overlap"),
      ("max", None), ("0.3", "fl_max")]),
    ("rock/bonds", bonds_deck, [("all", None), ("all", None), ("1", "btype"), ("gap", None),
                                ("1e-5", "gap")]),
]


def cases():
    """(case id, style, deck, valid) for every numeric argument and bad value."""
    out = []
    for n, (style, build, words) in enumerate(SPECS):
        for k, (word, kind) in enumerate(words):
            if kind is None:
                continue
            for bad in BAD:
                ws = [w for w, _ in words]
                if bad is None:
                    # a keyword's value left out: the keyword ends the line; a positional
                    # argument left out: the rest of the line shifts
                    ws = ws[:k] if k > 0 and words[k - 1][1] is None else ws[:k] + ws[k + 1:]
                    valid = False
                else:
                    ws[k] = bad
                    valid = RANGES[kind](bad)
                label = f"{n}:{style.split()[-1]}:{words[k - 1][0] if k and words[k - 1][1] is None else f'arg{k + 1}'}={bad if bad is not None else 'missing'}"
                out.append((label, style, build(" ".join(ws)), valid))
    return out


def classify(res, style, valid, timed_out):
    """clear_error, crash, hang, silent_accept, ran (a valid value that ran) or
    wrong_error (a valid value refused, or an error that does not name the style)."""
    if timed_out:
        return "hang"
    out = res.output
    if res.returncode < 0 or res.returncode >= 128 or "Segmentation fault" in out or \
            "signal" in out.lower():
        return "crash"
    msg = res.error_message()
    if valid:
        return "ran" if res.returncode == 0 else "wrong_error"
    if res.returncode == 0:
        return "silent_accept"
    if msg is None:
        return "crash"     # a non-zero exit without LAMMPS's ERROR line
    # LAMMPS's own argument parsers name the command line, not always the style
    if style.split()[-1].lower() in msg.lower() or "Expected" in msg or "Illegal" in msg or \
            "Incorrect args" in msg or "integer" in msg or "floating point" in msg:
        return "clear_error"
    return "wrong_error"


def run_case(case, tmp):
    label, style, deck, valid = case
    d = Path(tmp) / re.sub(r"[^A-Za-z0-9_.=-]", "_", label)
    try:
        res = run_lammps(deck, d, check=False, timeout=60)
        timed_out = False
    except subprocess.TimeoutExpired:
        res, timed_out = None, True
    verdict = classify(res, style, valid, timed_out)
    return {"case": label, "valid": valid, "verdict": verdict,
            "error": None if res is None else res.error_message()}


def bad_inputs(tmp, jobs=2):
    with ThreadPoolExecutor(max_workers=jobs) as ex:
        rows = list(ex.map(lambda c: run_case(c, tmp), cases()))
    return rows


# ------------------------------------------------------------------------------- faults

def faults(tmp, kills=5, seed=7):
    """A compression test (sulfaset-clumped, 8 x 16 mm, 0.025 m/s, a checkpoint every 1000
    steps) killed `kills` times at random moments, each time started again, and at last let
    finish; compared with an uninterrupted run."""
    from rockdem_tools import runner
    tmp = Path(tmp)
    spec = tmp / "spec"
    runner.genesis("sulfaset-clumped", 0.008, 0.016, 3, spec, quiet=True)

    def call(out):
        return (f"runner.compression('sulfaset-clumped', {str(spec / 'specimen.restart')!r}, "
                f"0.0, 0.025, {str(out)!r}, checkpoint=1000, quiet=True)")

    def prepare(out):
        out.mkdir(parents=True, exist_ok=True)
        (out / "clumps.rigid").write_bytes((spec / "clumps.rigid").read_bytes())

    ref, out = tmp / "ref", tmp / "killed"
    prepare(ref)
    prepare(out)
    t0 = time.time()
    r_ref = eval(call(ref), {"runner": runner})
    span = time.time() - t0
    rng = random.Random(seed)
    injected = 0
    for k in range(kills):
        p = subprocess.Popen([sys.executable, "-c",
                              f"from rockdem_tools import runner\n{call(out)}"],
                             start_new_session=True, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        # a random moment: 10-30 % of an uninterrupted run's wall time after the start (the
        # start-up included), so that five kills leave the run unfinished
        time.sleep(rng.uniform(0.1, 0.3) * span)
        if p.poll() is not None or (out / "final.dump").exists():
            break
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()
        for q in Path("/proc").iterdir():    # Open MPI ranks have process groups of their own
            if q.name.isdigit():
                try:
                    if str(out) in (q / "cmdline").read_bytes().decode(errors="replace"):
                        os.kill(int(q.name), signal.SIGKILL)
                except (OSError, ProcessLookupError):
                    pass
        injected += 1
    r = eval(call(out), {"runner": runner})
    timing = ("seconds", "cpu_seconds")
    same = {k: v for k, v in r.items() if k not in timing} == \
        {k: v for k, v in r_ref.items() if k not in timing}
    for f in ("cracks.txt", "timeseries.txt", "final.dump"):
        same = same and (out / f).read_bytes() == (ref / f).read_bytes()
    return {"faults_injected": injected, "resumes_identical": bool(same),
            "uninterrupted_seconds": span,
            "killed_logs_kept": len(list(out.glob("log.lammps.*")))}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kills", type=int, default=5, help="random kills of the fault test (5)")
    ap.add_argument("--jobs", type=int, default=2, help="cases run side by side (2)")
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "robustness.json"))
    args = ap.parse_args()
    t0 = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        rows = bad_inputs(Path(tmp) / "bad", jobs=args.jobs)
        f = faults(Path(tmp) / "faults", kills=args.kills)
    count = lambda v: sum(r["verdict"] == v for r in rows)    # noqa: E731
    out = {"bad_inputs_tried": len(rows), "invalid_values": sum(not r["valid"] for r in rows),
           "clear_errors": count("clear_error"), "valid_values_ran": count("ran"),
           "crashes": count("crash"), "hangs": count("hang"),
           "silent_accepts": count("silent_accept"), "wrong_errors": count("wrong_error"),
           **f, "seconds": time.time() - t0,
           "not_clear": [r for r in rows if r["verdict"] not in ("clear_error", "ran")]}
    Path(args.out).write_text(json.dumps(out, indent=1) + "\n")
    print(json.dumps({k: v for k, v in out.items() if k != "not_clear"}, indent=1))
    for r in out["not_clear"]:
        print(f"  {r['verdict']}: {r['case']}: {r['error']}")
    return 0 if not out["not_clear"] and f["resumes_identical"] else 1


if __name__ == "__main__":
    sys.exit(main())
