"""Calibration runs: for each seed make a specimen (inputs/genesis.lmp), run the uniaxial,
biaxial and Brazilian tests on it (inputs/compression.lmp, inputs/brazilian.lmp), derive the
properties, fit the envelope and write the report (report.write_report)."""
import json
import shutil
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from . import ToolError, report, runner

ROOT = runner.ROOT


SETTINGS = "calibration-settings.json"


def _guard_folder(out, settings, force):
    """A folder holds one calibration: another call with the same settings resumes in it; one
    with other settings is refused (its report would replace the old one and the old seeds'
    folders would stay beside it), unless force, which removes the old results first."""
    f = out / SETTINGS
    old = None
    if f.exists():
        try:
            old = json.loads(f.read_text())
        except ValueError:
            old = {"unreadable": str(f)}
    elif any(out.glob("seed*/")) or (out / "report.md").exists():
        old = {"unknown": "results without a settings record"}
    if old is not None and old != settings:
        if not force:
            if "unknown" in old or "unreadable" in old:
                what = old.get("unknown") or f"{old['unreadable']} cannot be read"
            else:
                what = "; ".join(f"{k} {old.get(k)!r} -> {settings.get(k)!r}" for k in settings
                                 if old.get(k) != settings.get(k))
            raise ToolError(f"calibrate: {out} holds the results of other settings ({what}); "
                            "choose another folder, or --force to replace them")
        print(f"calibrate: replacing the results of other settings in {out}", flush=True)
        for d in out.glob("seed*"):
            if d.is_dir():
                shutil.rmtree(d)
        for name in ("report.md", SETTINGS):
            (out / name).unlink(missing_ok=True)
    f.write_text(json.dumps(settings, indent=1) + "\n")


def calibrate(pset, seeds, width, height, out, sigma3s=(0.0, 2e6, 3e6), speed=0.025,
              braz_speed=0.05, jobs=2, json_name=None, title=None, command=None, resume=False,
              jaws="flat", clump_select="centre", stamping=None, force=False, loading=None,
              params=None):
    """Run the ensemble and write <out>/report.md and the summary JSON; returns the summary.
    resume=True keeps what a killed call with the same arguments had finished and resumes its
    tests from their checkpoints (runner.run_specimen_tests); False starts afresh. A folder
    that holds another calibration is refused unless force (which removes it first). params:
    micro-parameters that replace the set's ({"ec": 1.5e9}: runner.parameter_vars)."""
    runner.parameter_vars(pset, params)    # fails early for an unknown set or parameter
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    settings = json.loads(json.dumps({
        "set": pset, "seeds": list(seeds), "width_m": width, "height_m": height,
        "sigma3_Pa": list(sigma3s), "speed_m_s": speed, "braz_speed_m_s": braz_speed,
        "jaws": jaws, "stamping": runner.stamping_vars(clump_select, **(stamping or {})),
        "json_name": json_name, **({"loading": loading} if loading else {}),
        **({"params": params} if params else {})}))
    _guard_folder(out, settings, force)
    t0 = time.time()
    seeds = list(seeds)
    # seeds in parallel when there are several, else the tests of one seed in parallel
    outer = min(jobs, len(seeds)) if len(seeds) > 1 else 1
    inner = 1 if outer > 1 else jobs

    def one(seed):
        print(f"[{pset}] seed {seed}: genesis and {len(sigma3s) + 1} tests", flush=True)
        return runner.run_specimen_tests(pset, seed, width, height, out / f"seed{seed}",
                                         sigma3s=sigma3s, speed=speed, braz_speed=braz_speed,
                                         jobs=inner, resume=resume, jaws=jaws,
                                         clump_select=clump_select, stamping=stamping,
                                         loading=loading, params=params)

    with ThreadPoolExecutor(max_workers=max(1, outer)) as ex:
        runs = list(ex.map(one, seeds))

    tests, disks = [], []
    for run in runs:
        disks.append(run["genesis"]["disks"])
        for t in run["tests"]:
            d = Path(t["dir"])
            log = d / "log.lammps"
            if t["kind"] == "compression":
                tests.append(report.load_test("compression", d / "timeseries.txt", seed=run["seed"],
                                              sigma3_MPa=t["sigma3"] * 1e-6, log=log))
            else:
                tests.append(report.load_test("brazilian", d / "timeseries.txt", seed=run["seed"],
                                              log=log))
    meta = {"set": pset, "seeds": len(seeds), "disks": float(sum(disks) / len(disks)),
            "width_mm": width * 1e3, "height_mm": height * 1e3, "platen_speed_m_s": speed,
            "brazilian_speed_m_s": braz_speed, "brazilian_jaws": jaws, "clump_select": clump_select,
            "stamping": runner.stamping_vars(clump_select, **(stamping or {})),
            "sigma3_MPa": [s * 1e-6 for s in sigma3s],
            "genesis": [r["genesis"] for r in runs],
            "loading": loading or {"loading": "constant"},
            "params": dict(runner.read_parameters(pset), **(params or {})),
            "cpu_s": sum(r["genesis"].get("cpu_seconds", 0.0) for r in runs)
            + sum(t["results"].get("cpu_seconds", 0.0) for r in runs for t in r["tests"])}
    wall = time.time() - t0
    summary = report.write_report(out, tests, meta=meta, set_name=pset,
                                  json_name=json_name or f"calibration-{pset}.json",
                                  title=title, command=command, wall_s=wall)
    return summary, wall


FITTED = "sulfaset-lab"    # the shipped fit of the laboratory values (doc/fit.md)


def demo(out=None, pset="sulfaset-clumped", width=0.015, height=0.03, seed=1, jobs=2,
         fitted=FITTED):
    """The main job, on one specimen per set (UCS, biaxial at 2 and 3 MPa, Brazilian, envelope,
    report): first the fitted synthetic rock (the shipped set `fitted`, made by tools/rockdem
    fit) against the laboratory, in OUT/fitted/; then the reference's own micro-parameters
    (pset) against the reference model, in OUT/. Prints both tables and writes OUT/demo.json
    with the time it took (bench/demo.py keeps that record in bench/results)."""
    out = Path(out) if out else Path("results") / "demo"
    t0 = time.time()
    # the demo's folder is its own: a demo with other options replaces the last one (said)
    parts = []
    if fitted:
        fs, _ = calibrate(fitted, [seed], width, height, out / "fitted", jobs=jobs, force=True,
                          json_name="summary.json",
                          title=f"ROCKDEM demo: the fitted rock {fitted} against the laboratory",
                          command="tools/rockdem demo")
        parts.append(("fitted", fs))
        print(f"\n1. The fitted synthetic rock ({fitted}, micro-parameters from "
              "tools/rockdem fit) against the laboratory:")
        print(report.format_table(fs))
    summary, wall = calibrate(pset, [seed], width, height, out, jobs=jobs, force=True,
                              json_name="summary.json",
                              title="ROCKDEM calibration demo: sulfaset-clumped",
                              command="tools/rockdem demo")
    seconds = time.time() - t0
    disks = summary.get("disks") if isinstance(summary, dict) else None
    (out / "demo.json").write_text(json.dumps({"seconds": seconds, "disks": disks,
                                               "set": pset, "fitted_set": fitted,
                                               "width_mm": width * 1e3,
                                               "height_mm": height * 1e3}, indent=2) + "\n")
    print(f"\n{2 if fitted else 1}. The reference's micro-parameters ({pset}) against the "
          "reference model:")
    print(report.format_table(summary))
    print("one specimen of 15 x 30 mm at 0.025 m/s per set here: a single seed scatters "
          "(sigma_t above all); the fit's 10 fresh seeds and the 10-seed contract ensemble "
          "(30 x 60 mm, the reference's 0.2 m/s): doc/results/README.md")
    if fitted:
        print(f"reports: {out / 'fitted' / 'report.md'} and {out / 'report.md'}  "
              f"({seconds:.0f} s)")
    else:
        print(f"report: {out / 'report.md'}  ({seconds:.0f} s)")
    return summary
