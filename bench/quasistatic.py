#!/usr/bin/env python3
"""bench quasistatic: the uniaxial test of one sulfaset-clumped specimen at several platen
speeds; sigma_c and E against speed, and the fastest speed whose halving changes sigma_c and E
by less than 1 %. Writes bench/results/quasistatic.json (speeds_m_s, sigma_c_MPa, E_GPa,
chosen_m_s), the Brazilian sigma_t at --braz-speeds, and the run time against error Pareto
bench/results/pareto-platen_speed.json + .png (error: relative change of sigma_c, E, sigma_t
from the slowest run). Options: --set, --width, --height, --speeds (comma-separated, m/s),
--jaws (the Brazilian's platens), --jobs (the UCS and the Brazilian series side by side).
A set other than sulfaset-clumped writes quasistatic-<set>.json and pareto-platen_speed-<set>.*
so that the committed sulfaset-clumped figures stay."""
import argparse
import json
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
from rockdem_tools import report, runner   # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--set", default="sulfaset-clumped")
    ap.add_argument("--width", type=float, default=0.015)
    ap.add_argument("--height", type=float, default=0.03)
    ap.add_argument("--speeds", default="0.8,0.4,0.2,0.1,0.05,0.025,0.0125,0.00625")
    ap.add_argument("--braz-speeds", default="0.2,0.1,0.05,0.025,0.0125")
    ap.add_argument("--default", type=float, default=0.025, help="the decks' default speed")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jaws", default="flat", choices=("flat", "curved"))
    ap.add_argument("--jobs", type=int, default=1, help="run the two series side by side (2)")
    a = ap.parse_args()
    speeds = [float(s) for s in a.speeds.split(",")]
    with tempfile.TemporaryDirectory() as tmp:
        spec_dir = Path(tmp) / "spec"
        runner.genesis(a.set, a.width, a.height, a.seed, spec_dir)

        def workdir(name):
            d = Path(tmp) / name
            d.mkdir()
            rigid = spec_dir / "clumps.rigid"
            if rigid.exists():
                (d / "clumps.rigid").write_bytes(rigid.read_bytes())
            return d

        def ucs_series():
            out = []
            for v in speeds:
                d = workdir(f"v{v}")
                r = runner.compression(a.set, spec_dir / "specimen.restart", 0.0, v, d)
                t = report.load_test("compression", d / "timeseries.txt", log=d / "log.lammps")
                out.append({"speed": v, "sigma_c": t["derived"]["peak_MPa"],
                            "E": t["derived"]["E_GPa"], "seconds": r["seconds"]})
                print(json.dumps(out[-1]), flush=True)
            return out

        def braz_series():
            out = []
            for v in [float(x) for x in a.braz_speeds.split(",") if x]:
                d = workdir(f"b{v}")
                r = runner.brazilian(a.set, spec_dir / "specimen.restart", v, d, jaws=a.jaws)
                t = report.load_test("brazilian", d / "timeseries.txt", log=d / "log.lammps")
                out.append({"speed": v, "sigma_t": t["derived"]["sigma_t_MPa"],
                            "seconds": r["seconds"]})
                print(json.dumps(out[-1]), flush=True)
            return out

        with ThreadPoolExecutor(max_workers=max(1, min(2, a.jobs))) as ex:
            fu, fb = ex.submit(ucs_series), ex.submit(braz_series)
            rows, braz = fu.result(), fb.result()
    braz.sort(key=lambda r: -r["speed"])
    rows.sort(key=lambda r: -r["speed"])
    chosen = None
    for k in range(len(rows) - 1):
        fast, half = rows[k], rows[k + 1]
        if abs(half["speed"] * 2 - fast["speed"]) > 1e-12:
            continue
        dsc = abs(fast["sigma_c"] / half["sigma_c"] - 1)
        dE = abs(fast["E"] / half["E"] - 1)
        fast["halving_change_sigma_c"] = dsc
        fast["halving_change_E"] = dE
        if chosen is None and dsc < 0.01 and dE < 0.01:
            chosen = fast["speed"]
    out = {"set": a.set, "width_mm": a.width * 1e3, "height_mm": a.height * 1e3,
           "speeds_m_s": [r["speed"] for r in rows], "sigma_c_MPa": [r["sigma_c"] for r in rows],
           "E_GPa": [r["E"] for r in rows], "seconds": [r["seconds"] for r in rows],
           "halving_change_sigma_c": [r.get("halving_change_sigma_c") for r in rows],
           "halving_change_E": [r.get("halving_change_E") for r in rows],
           "chosen_m_s": chosen, "criterion": "halving the speed changes sigma_c and E by < 1 %",
           "slow_scatter": slow_scatter(rows, chosen),
           "brazilian_speeds_m_s": [r["speed"] for r in braz],
           "sigma_t_MPa": [r["sigma_t"] for r in braz],
           "brazilian_seconds": [r["seconds"] for r in braz], "jaws": a.jaws, "seed": a.seed}
    res = ROOT / "bench" / "results"
    res.mkdir(parents=True, exist_ok=True)
    tag = "" if a.set == "sulfaset-clumped" else f"-{a.set}"
    (res / f"quasistatic{tag}.json").write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))
    pareto(out, a.default, res, tag)


def slow_scatter(rows, chosen):
    """sigma_c of one specimen at and below twice the chosen speed: a failing specimen is
    chaotic in round-off, so below some speed sigma_c scatters without trend; its relative sd
    bounds what a single-specimen halving test can resolve."""
    if chosen is None:
        return None
    sc = [r["sigma_c"] for r in rows if r["speed"] <= 2 * chosen + 1e-12]
    if len(sc) < 2:
        return None
    m = sum(sc) / len(sc)
    sd = (sum((x - m) ** 2 for x in sc) / (len(sc) - 1)) ** 0.5
    return {"speeds_m_s": [r["speed"] for r in rows if r["speed"] <= 2 * chosen + 1e-12],
            "sigma_c_MPa": sc, "mean": m, "sd_rel": sd / m,
            "later_halvings_sigma_c": [r.get("halving_change_sigma_c") for r in rows
                                       if r["speed"] < chosen - 1e-12]}


def pareto(q, default, res, tag=""):
    """Run time against error: each speed's wall time and the relative change of sigma_c, E
    (and sigma_t for the Brazilian speeds) from the slowest run."""
    sc0, E0 = q["sigma_c_MPa"][-1], q["E_GPa"][-1]
    err = [max(abs(s / sc0 - 1), abs(e / E0 - 1)) for s, e in zip(q["sigma_c_MPa"], q["E_GPa"])]
    out = {"parameter": "platen_speed_m_s", "values": q["speeds_m_s"], "wall_s": q["seconds"],
           "error": err, "error_definition": "max(|sigma_c/sigma_c(slowest) - 1|, "
           "|E/E(slowest) - 1|), uniaxial test", "default": default,
           "chosen_quasistatic": q["chosen_m_s"], "set": q["set"],
           "width_mm": q["width_mm"], "height_mm": q["height_mm"]}
    if q.get("sigma_t_MPa"):
        st0 = q["sigma_t_MPa"][-1]
        out["brazilian"] = {"values": q["brazilian_speeds_m_s"], "wall_s": q["brazilian_seconds"],
                            "error": [abs(s / st0 - 1) for s in q["sigma_t_MPa"]]}
    (res / f"pareto-platen_speed{tag}.json").write_text(json.dumps(out, indent=2) + "\n")
    from rockdem_tools.plots import plot_bench_platen_speed
    plot_bench_platen_speed(out, err, default, q, res / f"pareto-platen_speed{tag}.png")


if __name__ == "__main__":
    main()
