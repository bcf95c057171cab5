"""Command line: python3 -m rockdem_tools {demo,plot,cracks,plot-cracks,derive,report,...} ..."""
import argparse
import json
import os
import sys

from . import ToolError, __version__


def _cmd_cracks(args):
    from . import cracks as ck
    from . import io as rio
    cr = rio.read_cracks(args.file)
    s = ck.summary(cr, nbins=args.bins)
    if args.json:
        print(json.dumps(s, indent=2))
        return 0
    c = s["counts"]
    print(f"{args.file}: {c['total']} cracks (tension {c['tension']}, shear {c['shear']})")
    extra = {k: v for k, v in c.items() if k not in ("total", "tension", "shear")}
    if extra:
        print("  other modes: " + ", ".join(f"{k} {v}" for k, v in extra.items()))
    if c["total"]:
        print(f"  steps {s['first_step']} .. {s['last_step']}, mean size "
              f"{s['mean_size']:.4g}")
        r = s["rose"]
        e = r["edges_deg"]
        print("  orientation (deg)  tension  shear")
        for i in range(len(e) - 1):
            print(f"  {e[i]:6.1f}-{e[i + 1]:<6.1f}     {r['tension'][i]:7d}  {r['shear'][i]:5d}")
    return 0


def _cmd_plot(args):
    from . import runplots
    for p in runplots.plot_run(args.dir, args.outdir, args.log):
        print(p)


def _cmd_plot_cracks(args):
    from . import io as rio
    from . import plots
    cr = rio.read_cracks(args.file)
    snaps = rio.read_dump(args.dump, last_only=args.step is None)
    if args.step is None:
        snap = snaps[-1]
    else:
        match = [s for s in snaps if s.step == args.step]
        if not match:
            raise ToolError(f"dump '{args.dump}' has no snapshot at step {args.step} (has "
                            f"{', '.join(str(s.step) for s in snaps[:10])}"
                            f"{' ...' if len(snaps) > 10 else ''})")
        snap = match[0]
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    plots.plot_crack_map(cr, snap, args.output)
    print(f"wrote {args.output}")
    return 0


def _cmd_derive(args):
    from . import io as rio
    from . import labtests as lt
    if args.kind == "compression":
        ser = rio.read_series(args.file, required=("axial_strain", "axial_stress_MPa"))
        d = lt.derive_compression(ser, method=args.method, frac=args.frac)
    else:
        if args.log and not os.path.isfile(args.log):
            raise ToolError(f"derive: --log '{args.log}' not found")
        res = rio.read_results(args.log) if args.log else {}
        if args.diameter is None:
            if "diameter_m" not in res:
                raise ToolError("brazilian: give --diameter D (m), or --log with a "
                                "'RESULT diameter_m D' line")
            args.diameter = res["diameter_m"]
        if args.nsplit is None:
            args.nsplit = res.get("split_cracks_required")
        if args.split_frac is None:
            args.split_frac = res.get("split_frac", lt.DEFAULT_SPLIT_FRAC)
        ser = rio.read_series(args.file, required=("force_N_per_m",))
        d = lt.derive_brazilian(ser, args.diameter, args.thickness, nsplit=args.nsplit,
                                split_frac=args.split_frac)
    if args.json:
        print(json.dumps(d, indent=2))
        return 0
    for k, v in d.items():
        if k == "notes":
            for n in v:
                print(f"  note: {n}")
            continue
        print(f"  {k:<34} {v:.6g}" if isinstance(v, float) else f"  {k:<34} {v}")
    return 0


def _cmd_report(args):
    from . import report
    tests, doc = report.load_manifest(args.manifest)
    s = report.write_report(args.outdir, tests, meta=doc.get("meta"), set_name=doc.get("set"),
                            include_tension=bool(doc.get("include_tension", False)),
                            json_name=args.json_name)
    print(report.format_table(s))
    print(f"wrote {args.outdir}/report.md, {args.outdir}/{args.json_name}, "
          + ", ".join(s.get("figures", [])))
    return 0


def _cmd_plate(args):
    from . import demo
    return demo.run(args)


def _cmd_demo(args):
    from . import calibrate
    calibrate.demo(out=args.outdir, width=args.width, height=args.height, seed=args.seed,
                   jobs=args.jobs)
    return 0


def _cmd_specimen(args):
    from . import specimen
    s = specimen.report(args.dir, args.outdir)
    print(json.dumps(s, indent=2))
    return 0


def _pos_float(text):
    """A finite number > 0 (sizes, speeds, thicknesses)."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (v > 0 and v < float("inf")):
        raise argparse.ArgumentTypeError(f"{text} must be a finite number > 0")
    return v


def _fraction(text):
    v = _pos_float(text)
    if v >= 1:
        raise argparse.ArgumentTypeError(f"{text} must be in (0, 1)")
    return v


def _pos_int(text):
    v = _nonneg_int(text)
    if v < 1:
        raise argparse.ArgumentTypeError(f"{v} must be >= 1")
    return v


def _csv(text, kind, what, example):
    try:
        return [kind(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a comma-separated list of {what} "
                                         f"(e.g. {example})") from None


def _seed_list(text):
    """Comma-separated seeds, each an integer >= 1, none twice."""
    seeds = _csv(text, int, "integers", "1,2,3")
    if any(k < 1 for k in seeds) or len(set(seeds)) != len(seeds):
        raise argparse.ArgumentTypeError(f"{text}: seeds must be >= 1 and distinct")
    return seeds


def _mpa_list(text):
    """Comma-separated confining stresses in MPa, each >= 0."""
    vals = _csv(text, float, "numbers", "MPa: 0,2,3")
    if any(not (v >= 0 and v < float("inf")) for v in vals):
        raise argparse.ArgumentTypeError(f"{text}: confining stresses must be finite and >= 0")
    return vals


def _nonneg_int(text):
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"{v} must be >= 0")
    return v


def _loading(args):
    """The decks' platen control and clump integration from --loading/--qs-max/--qs-ratio and
    --rigid-integrate (None: constant speed, fix rigid/small's quaternion step)."""
    out = {}
    if args.loading != "constant":
        out = {"loading": "quasistatic", "qs_max": args.qs_max, "qs_ratio": args.qs_ratio}
    if args.rigid_integrate != "quaternion":
        out["rigid_integrate"] = args.rigid_integrate
    return out or None


def _cmd_calibrate(args):
    from . import calibrate
    seeds = args.seeds
    sig3 = [s * 1e6 for s in args.sigma3]
    summary, wall = calibrate.calibrate(args.set, seeds, args.width, args.height, args.outdir,
                                        sigma3s=sig3, speed=args.speed,
                                        braz_speed=args.braz_speed, jobs=args.jobs,
                                        json_name=args.json_name, jaws=args.jaws,
                                        resume=args.resume, force=args.force,
                                        clump_select=args.clump_select,
                                        stamping={"clump_order": args.clump_order,
                                                  "clump_retake": args.clump_retake == "yes",
                                                  "clump_max": args.clump_max},
                                        loading=_loading(args))
    print(f"wrote {args.outdir}/report.md ({wall:.0f} s)")
    return 0


def _cmd_fit(args):
    from . import fit
    spec = fit.load_spec(args.targets)
    if args.jobs:
        spec["jobs"] = args.jobs
    out = args.outdir or f"results/fit-{spec['name']}"
    rec = fit.fit(spec, out, force=args.force, results_dir=args.results,
                  validate=not args.no_validate)
    for k, a in rec["achieved"].items():
        if a["target"] is None:
            continue
        print(f"  {k:12s} {a['mean']:.4g} +- {a['se']:.2g} (target {a['target']:g} +- "
              f"{a['tol']:.3g}): {'within' if a['within'] else 'OUTSIDE'}")
    print(f"wrote {rec['params_file']}, {out}/fit.json, {out}/report.md, {out}/convergence.png")
    return 0


def _cmd_predict(args):
    from . import predict
    rec = predict.predict(args.set, args.outdir, width=args.width, sigmas=args.sigmas,
                          seed=args.seed, jobs=args.jobs, beam_L=args.beam_L,
                          beam_h=args.beam_h, results_dir=args.results)
    print(json.dumps({k: rec[k] for k in ("set", "c_MPa", "phi_deg", "peak_notch_stress_MPa",
                                          "dilation_onset_MPa")}, indent=2))
    return 0


def _cmd_sweep(args):
    from . import sweep
    specs = [sweep.load_spec(f) for f in args.spec]
    if args.seeds:
        for s in specs:
            s["seeds"] = list(range(1, args.seeds + 1))
    names = [s["study"] for s in specs]
    if len(set(names)) != len(names):
        raise ToolError(f"two sweep files name the same study: {', '.join(names)}")
    studies, errors, wall = sweep.run_sweeps(specs, args.outdir, jobs=args.jobs,
                                             quiet=not args.verbose, collect=args.collect)
    print(sweep.fmt_table(studies))
    print(f"sweep: {wall:.0f} s; summaries under {args.outdir}/<study>/"
          + (f"; merged into {args.collect}" if args.collect else ""))
    for e in errors:
        print(f"rockdem_tools: failed run: {e}", file=sys.stderr)
    return 1 if errors else 0


def _cmd_findings(args):
    from . import findings
    fs = findings.write(args.parametric, args.ldb, args.output, sweep_seconds=args.seconds,
                        notes=args.notes)
    for x in fs:
        print(f"finding {x['n']}: {x['verdict']}: {x['got']}")
    print(f"wrote {args.output}")
    return 0


def _cmd_beam(args):
    from . import beam
    seconds = None
    if args.run:
        r = beam.run(args.dir, pset=args.set, L=args.L, h=args.h, seed=args.seed, dsig=args.dsig,
                     np_ranks=args.np, spec=args.spec)
        seconds = r["seconds"]
    s = beam.report(args.dir, args.outdir, set_name=args.set if args.run else None,
                    log=args.log, seconds=seconds)
    keys = ("peak_notch_stress_MPa", "dilation_onset_MPa", "load_ratio_mean",
            "load_ratio_max_rel_dev", "tension_cracks_pre_peak", "shear_cracks_pre_peak",
            "tension_cracks_post_peak", "shear_cracks_post_peak", "disks", "seconds")
    print(json.dumps({k: s.get(k) for k in keys}, indent=2))
    print(f"wrote {args.outdir or args.dir}/beam.md, beam.json and PNGs")
    return 0


def _cmd_directshear(args):
    from . import directshear as ds
    out = args.outdir
    manifest = os.path.join(out, "series.json")
    if args.analyse_only:
        if not os.path.exists(manifest):
            raise ToolError(f"directshear --analyse-only: no {manifest} (run the series first)")
        doc = json.load(open(manifest))
        dirs, meta = doc["runs"], doc["meta"]
    else:
        sig = [float(s) * 1e6 for s in args.sigmas.split(",")]
        if any(s <= 0 for s in sig):
            raise ToolError(f"directshear: normal stresses must be > 0 MPa, got {args.sigmas}")
        if args.pl_mass is not None and not 0 < args.pl_mass <= 1:
            raise ToolError(f"directshear: --pl-mass must be > 0 and <= 1, got {args.pl_mass}")
        if args.chunk_um is not None and args.chunk_um < 0:
            raise ToolError(f"directshear: --chunk-um must be >= 0, got {args.chunk_um}")
        dirs = ds.run_series(args.set, args.width, args.seed, sig, out, args.speed, args.ramp,
                             args.platen, args.gap, args.jobs, args.np,
                             extra=None if args.pl_mass is None else {"pl_mass": args.pl_mass},
                             chunk_um=ds.DEFAULT_CHUNK_UM if args.chunk_um is None
                             else args.chunk_um)
        meta = json.load(open(manifest))["meta"]
    meta = {"set": meta["set"], "width_mm": meta["width_m"] * 1e3, "disks": meta.get("disks"),
            "seed": meta["seed"], "platen_speed_m_s": meta["speed_m_s"],
            "platen_mm": meta["platen_m"] * 1e3, "ranks": meta.get("ranks"),
            "wall_seconds": meta.get("wall_seconds"),
            "genesis_seconds": meta.get("genesis_seconds"),
            "pl_mass": meta.get("pl_mass", 1.0)}
    s = ds.analyse_series(dirs, out, meta=meta, json_name=args.json_name)
    print(f"c = {s['c_MPa']:.4g} MPa, phi = {s['phi_deg']:.4g} deg")
    for r in s["runs"]:
        print(f"  sigma_n {r['sigma_n_MPa']:7.4g} MPa: peak {r['peak_shear_MPa']:.4g} MPa, "
              f"dilation at peak {r['dilation_at_peak_mm'] * 1e3:.4g} um, cracks T/S pre "
              f"{r['tension_cracks_pre_peak']}/{r['shear_cracks_pre_peak']} post "
              f"{r['tension_cracks_post_peak']}/{r['shear_cracks_post_peak']}")
    print(f"wrote {out}/report.md, {out}/{args.json_name}")
    return 0


def build_parser():
    p = argparse.ArgumentParser(prog="rockdem_tools",
                                description="ROCKDEM tools: demo run, crack statistics, plots")
    p.add_argument("--version", action="version", version=f"rockdem_tools {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    dm = sub.add_parser("demo", help="the calibration demo: a sulfaset-clumped specimen, UCS, "
                        "biaxial at 2 and 3 MPa, Brazilian, envelope and report")
    dm.add_argument("--outdir", default="results/demo", help="output folder (results/demo)")
    dm.add_argument("--width", type=_pos_float, default=0.015, help="specimen width, m (0.015)")
    dm.add_argument("--height", type=_pos_float, default=0.03, help="specimen height, m (0.03)")
    dm.add_argument("--seed", type=int, default=1, help="seed (1)")
    dm.add_argument("--jobs", type=_pos_int, default=2, help="tests run side by side (2)")
    dm.set_defaults(func=_cmd_demo)

    sp = sub.add_parser("specimen", help="specimen report (JSON + PNG) of a genesis folder")
    sp.add_argument("dir", help="folder with specimen.data (and genesis.log)")
    sp.add_argument("-o", "--outdir", default=None, help="output folder (default: dir)")
    sp.set_defaults(func=_cmd_specimen)

    cal = sub.add_parser("calibrate", help="ensemble calibration of a parameter set")
    cal.add_argument("--set", required=True, help="parameter set (inputs/params/<set>.lmp)")
    cal.add_argument("--seeds", type=_seed_list, default="1,2,3,4,5", help="comma-separated seeds")
    cal.add_argument("--width", type=_pos_float, default=0.015, help="specimen width, m")
    cal.add_argument("--height", type=_pos_float, default=0.03, help="specimen height, m")
    cal.add_argument("--sigma3", type=_mpa_list, default="0,2,3", help="confining stresses, MPa")
    cal.add_argument("--speed", type=_pos_float, default=0.025,
                     help="total platen speed, m/s (0.025: quasi-static, bench quasistatic)")
    cal.add_argument("--braz-speed", type=_pos_float, default=0.05, help="Brazilian speed, m/s")
    cal.add_argument("--jaws", choices=("flat", "curved"), default="flat",
                     help="Brazilian platens: flat (the reference) or curved ISRM jaws")
    cal.add_argument("--clump-select", choices=("centre", "overlap"), default="centre",
                     help="disks a clump stamp takes: centre inside it (doc/physics.md) or overlapping it")
    cal.add_argument("--clump-order", choices=("random", "tag"), default="random",
                     help="order the stamps visit the contacts: a seeded random permutation "
                          "(default) or sorted atom-ID pairs")
    cal.add_argument("--clump-retake", choices=("no", "yes"), default="no",
                     help="yes: a stamp takes disks already clumped too (they leave their clump)")
    cal.add_argument("--clump-max", type=_nonneg_int, default=0,
                     help="at most this many disks per clump (0: no cap)")
    cal.add_argument("--resume", action="store_true",
                     help="keep the specimens and tests a run into the same folder finished with "
                          "the same arguments (a changed --jaws reruns only the Brazilians)")
    cal.add_argument("--force", action="store_true",
                     help="replace the results of other settings in the output folder")
    cal.add_argument("--loading", choices=["constant", "quasistatic"], default="constant",
                     help="platen control of the compression and Brazilian decks: constant "
                          "speed, or --speed x the factor of fix rock/quasistatic")
    cal.add_argument("--qs-max", type=_pos_float, default=8.0,
                     help="quasistatic: the largest speed factor (8)")
    cal.add_argument("--qs-ratio", type=_fraction, default=1e-3,
                     help="quasistatic: the mean force ratio held below (1e-3)")
    cal.add_argument("--rigid-integrate", choices=["quaternion", "planar"], default="quaternion",
                     help="clump bodies: fix rigid/small's quaternion step, or the planar one "
                          "(fix rock/rigid integrate planar; faster)")
    cal.add_argument("--jobs", type=_pos_int, default=2, help="runs side by side")
    cal.add_argument("-o", "--outdir", required=True, help="output folder")
    cal.add_argument("--json-name", default=None, help="summary name (calibration-<set>.json)")
    cal.set_defaults(func=_cmd_calibrate)

    sw = sub.add_parser("sweep", help="parametric sweep(s) with ensembles of seeds (resumable)")
    sw.add_argument("spec", nargs="+", help="sweep file(s), YAML or JSON (see rockdem_tools.sweep)")
    sw.add_argument("-o", "--outdir", default="results/sweeps", help="output folder (results/sweeps)")
    sw.add_argument("--jobs", type=_pos_int, default=2, help="runs side by side (2 = both cores)")
    sw.add_argument("--seeds", type=_pos_int, help="override the seeds per point: 1..N")
    sw.add_argument("--collect", help="merge the study summaries into this JSON "
                    "(e.g. doc/results/parametric.json)")
    sw.add_argument("-v", "--verbose", action="store_true", help="progress of each LAMMPS run")
    sw.set_defaults(func=_cmd_sweep)

    fd = sub.add_parser("findings", help="the parametric study's findings page from parametric.json")
    fd.add_argument("--parametric", default="doc/results/parametric.json")
    fd.add_argument("--ldb", default="doc/results/calibration-ldb-clumped.json",
                    help="ldb-clumped calibration summary (finding 9)")
    fd.add_argument("-o", "--output", default="doc/results/parametric.md")
    fd.add_argument("--seconds", type=float, help="wall time of the whole study, s")
    fd.add_argument("--notes", help="Markdown appended to the page (discussion)")
    fd.set_defaults(func=_cmd_findings)

    d = sub.add_parser("plate", help="run the bonded-plate fracture example and write a report")
    d.add_argument("--outdir", default="results/demo",
                   help="output folder, relative to the repository root (default results/demo)")
    d.add_argument("--seed", type=int, help="random seed (packing and bond strengths)")
    d.add_argument("--speed", type=_pos_float, help="grip speed, m/s each side")
    d.add_argument("--size", type=_pos_float, help="plate width = height, m")
    d.add_argument("--np", type=_pos_int, default=1, help="MPI ranks (default 1)")
    d.add_argument("--var", nargs=2, action="append", metavar=("NAME", "VALUE"),
                   help="extra -var for the deck (repeatable), e.g. --var nmax 20000")
    d.add_argument("-q", "--quiet", action="store_true", help="no progress output")
    d.set_defaults(func=_cmd_plate)

    c = sub.add_parser("cracks", help="summary of a fix rock/crack log")
    c.add_argument("file", help="crack log (fix rock/crack file)")
    c.add_argument("--bins", type=_pos_int, default=6, help="orientation bins over [0,180)")
    c.add_argument("--json", action="store_true", help="print the summary as JSON")
    c.set_defaults(func=_cmd_cracks)

    pl = sub.add_parser("plot", help="the pictures of one lab-test run: load curve, crack "
                        "count, rose, crack map at the peak and at the end (PNG)")
    pl.add_argument("dir", help="run folder of a deck (timeseries.txt or beam.txt, cracks.txt, "
                    "final.dump, peak.dump or dump.particles)")
    pl.add_argument("-o", "--outdir", help="folder for the PNGs (default: the run folder)")
    pl.add_argument("--log", help="the run's LAMMPS log, for its RESULT lines (default "
                    "DIR/log.lammps)")
    pl.set_defaults(func=_cmd_plot)

    pc = sub.add_parser("plot-cracks", help="crack map PNG on the disks of a dump")
    pc.add_argument("file", help="crack log (fix rock/crack file)")
    pc.add_argument("dump", help="LAMMPS text dump with x y radius columns")
    pc.add_argument("-o", "--output", required=True, help="PNG file to write")
    pc.add_argument("--step", type=int, help="dump snapshot to draw (default the last)")
    pc.set_defaults(func=_cmd_plot_cracks)

    dv = sub.add_parser("derive", help="derived values of one lab test's time series")
    dv.add_argument("kind", choices=("compression", "brazilian"))
    dv.add_argument("file", help="time-series file of the deck (timeseries.txt)")
    dv.add_argument("--diameter", type=_pos_float, help="Brazilian disk diameter (m)")
    dv.add_argument("--thickness", type=_pos_float, default=1.0, help="thickness (m), default 1")
    dv.add_argument("--log", help="LAMMPS log with RESULT lines (diameter_m for Brazilian)")
    dv.add_argument("--method", choices=("tangent", "secant"), default="tangent",
                    help="E and nu at 50 %% of peak (default tangent)")
    dv.add_argument("--frac", type=_fraction, default=0.7, help="post-peak fraction (0.7)")
    dv.add_argument("--split-frac", type=float, default=None,
                    help="Brazilian: a split drops the force below this x the peak (default the "
                         "log's RESULT split_frac, else 0.3)")
    dv.add_argument("--nsplit", type=float, default=None,
                    help="Brazilian: cracks a split needs (default the log's RESULT "
                         "split_cracks_required; without either, Fmax is the record's peak)")
    dv.add_argument("--json", action="store_true", help="print JSON")
    dv.set_defaults(func=_cmd_derive)

    r = sub.add_parser("report", help="calibration report from a manifest of test outputs")
    r.add_argument("manifest", help="JSON/YAML: {set, meta, tests: [{kind, seed, sigma3_MPa, "
                   "series, log, diameter_m}]}")
    r.add_argument("-o", "--outdir", required=True, help="output folder")
    r.add_argument("--json-name", default="summary.json", help="summary file name")
    r.set_defaults(func=_cmd_report)

    bm = sub.add_parser("beam", help="axially compressed beam: analyse a run of inputs/beam.lmp "
                        "(report, JSON, PNGs); with --run, run genesis and the deck first")
    bm.add_argument("dir", help="run folder (beam.txt, cracks.txt, dump.particles, log.lammps)")
    bm.add_argument("-o", "--outdir", default=None, help="report folder (default: dir)")
    bm.add_argument("--log", default=None, help="the run's LAMMPS log (default DIR/log.lammps)")
    bm.add_argument("--run", action="store_true", help="run the beam deck into dir first")
    bm.add_argument("--set", default="sulfaset-clumped", help="parameter set (with --run)")
    bm.add_argument("--L", type=_pos_float, default=0.1, help="beam length, m (0.1)")
    bm.add_argument("--h", type=_pos_float, default=0.022, help="beam height, m (0.022)")
    bm.add_argument("--seed", type=int, default=1, help="genesis and bond seed (1)")
    bm.add_argument("--dsig", type=_pos_float, default=5e3, help="load step, Pa per 100 steps (5e3)")
    bm.add_argument("--np", type=_pos_int, default=1, help="MPI ranks (1)")
    bm.add_argument("--spec", default=None, help="genesis folder to reuse (default: make one)")
    bm.set_defaults(func=_cmd_beam)

    ft = sub.add_parser("fit", help="automatic calibration: micro-parameters from laboratory "
                        "properties (a targets file, doc/fit.md), validated on fresh seeds")
    ft.add_argument("targets", help="targets file (YAML), e.g. inputs/targets/sulfaset-lab.yaml")
    ft.add_argument("-o", "--outdir", default=None, help="fit folder (results/fit-<name>); "
                    "the same call again resumes a killed fit there")
    ft.add_argument("--results", default=None,
                    help="folder for the contract JSON (results_json of the targets file)")
    ft.add_argument("--jobs", type=_pos_int, default=None, help="runs side by side (file, 2)")
    ft.add_argument("--no-validate", action="store_true",
                    help="skip the fresh-seed check (achieved then holds the fit seeds' means)")
    ft.add_argument("--force", action="store_true",
                    help="replace a fit of other settings in the folder")
    ft.set_defaults(func=_cmd_fit)

    pr = sub.add_parser("predict", help="blind predictions of a fitted set: the direct shear "
                        "series (the reference's normal stresses) and the compressed beam")
    pr.add_argument("--set", required=True, help="parameter set (inputs/params/<set>.lmp)")
    pr.add_argument("-o", "--outdir", default=None, help="folder (results/predict-<set>)")
    pr.add_argument("--width", type=_pos_float, default=0.0508,
                    help="direct-shear specimen width, m (0.0508, the reference's)")
    pr.add_argument("--sigmas", default="0.001,0.1,0.5,1.0,1.5,1.85,2.1",
                    help="normal stresses, MPa (the reference's)")
    pr.add_argument("--beam-L", type=_pos_float, default=0.1, help="beam length, m (0.1)")
    pr.add_argument("--beam-h", type=_pos_float, default=0.022, help="beam height, m (0.022)")
    pr.add_argument("--seed", type=int, default=1, help="seed (1)")
    pr.add_argument("--jobs", type=_pos_int, default=2, help="runs side by side (2)")
    pr.add_argument("--results", default=None,
                    help="folder for predict-<set>.json (e.g. doc/results)")
    pr.set_defaults(func=_cmd_predict)

    ds = sub.add_parser("directshear", help="direct shear box series: genesis, one run per "
                        "normal stress, envelope, crack stages, report")
    ds.add_argument("--set", default="sulfaset-clumped", help="parameter set")
    ds.add_argument("--width", type=_pos_float, default=0.0508, help="specimen width W, m (0.0508)")
    ds.add_argument("--seed", type=int, default=1, help="seed (1)")
    ds.add_argument("--sigmas", default="0.001,0.1,0.5,1.0,1.5,1.85,2.1",
                    help="normal stresses, MPa (doc/lab-procedures.md section 3)")
    ds.add_argument("--speed", type=_pos_float, default=0.1, help="final lower-box speed, m/s")
    ds.add_argument("--ramp", type=int, default=1000, help="velocity ramp, steps (1000)")
    ds.add_argument("--platen", type=_pos_float, default=5e-3, help="platen thickness, m (0.005)")
    ds.add_argument("--gap", type=_pos_float, default=None, help="box gap, m (7 mm x W / 50.8 mm)")
    ds.add_argument("--pl-mass", type=float, default=None,
                    help="factor on the platen's mass (default: the deck's sigma_n / 10 MPa "
                         "within [1e-4, 1]; 1: rock density, as the reference)")
    ds.add_argument("--chunk-um", type=float, default=None,
                    help="shear per chunk of checks and normal-stress means, um (default "
                         "6.22: the deck's 500 steps at 0.1 m/s without a light platen; 0: "
                         "500 steps)")
    ds.add_argument("--jobs", type=_pos_int, default=2, help="runs side by side (2)")
    ds.add_argument("--np", type=_pos_int, default=1, help="MPI ranks per run (1)")
    ds.add_argument("--analyse-only", action="store_true",
                    help="analyse the runs listed in OUTDIR/series.json again")
    ds.add_argument("--json-name", default="direct-shear.json", help="summary file name")
    ds.add_argument("-o", "--outdir", default="results/directshear", help="output folder")
    ds.set_defaults(func=_cmd_directshear)
    return p


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except ToolError as e:
        print(f"rockdem_tools: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        # a file that is missing, unreadable or unwritable: its name, not a traceback
        what = f"'{e.filename}'" if e.filename else ""
        print(f"rockdem_tools: error: {what} {e.strerror or e}".strip(), file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("rockdem_tools: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
