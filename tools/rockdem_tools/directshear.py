"""Direct shear box (doc/lab-procedures.md section 3): driver and analysis.

`run_series` makes one specimen (inputs/genesis.lmp with a spare atom type for the platen's
interface layer) and runs inputs/directshear.lmp on it for each normal stress; `analyse_run`
reads one run's outputs (timeseries.txt, cracks.txt, RESULT lines, dumps) and derives the
peak, dilation, crack counts and orientations per stage, and the centre circle's stresses;
`analyse_series` fits the peak envelope tau = c + sigma_n tan(phi) and writes the Markdown
report, the JSON summary (its keys are a results contract) and the PNGs.

Stages (cumulative crack states, as the reference's saves during ds_runshear): with the shear
stress series of the shear phase, A ends where it first reaches `pre` x peak, B at the peak,
C where it first falls below `post` x peak after the peak, D at the end of the test.
"""
import json
import math
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from . import ToolError
from . import cracks as ck
from . import io as rio

# doc/lab-procedures.md section 3 (Pa)
DEFAULT_SIGMAS = (1e3, 0.1e6, 0.5e6, 1.0e6, 1.5e6, 1.85e6, 2.1e6)
# shear per chunk (the deck's chunk_um) for a series: the shear of the deck's 500-step chunk
# on the 50.8 mm sulfaset-clumped box at 0.1 m/s when the platen does not set the time step
# (1.244e-7 s), so that the light platens of the low normal stresses (smaller steps) are
# judged over the same shear as the others
DEFAULT_CHUNK_UM = 6.22
DEFAULT_PRE = 0.9
DEFAULT_POST = 0.9
SET_NAMES = ("0-45", "45-90", "90-180")
STAGES = ("A", "B", "C", "D")

# ---------------------------------------------------------------------------------------
# running


def _label(sigma_n):
    return f"sn_{sigma_n / 1e6:.4g}MPa".replace(".", "p")


def make_specimen(pset, width, seed, out, platen=5e-3, np_ranks=1, quiet=False):
    """Genesis of a width x (width + platen) specimen with 2 atom types; returns its restart."""
    from . import runner
    out = Path(out)
    r = runner.run_deck("genesis.lmp", {"set": pset, "W": width, "H": width + platen,
                                        "seed": seed, "atypes": 2, "out": out}, out,
                        "genesis.log", np_ranks=np_ranks, label=f"genesis {pset} seed {seed}",
                        quiet=quiet)
    return out / "specimen.restart", r


def run_one(pset, spec, sigma_n, out, width=0.0508, speed=0.1, ramp=1000, platen=5e-3,
            gap=None, np_ranks=1, extra=None, quiet=False):
    """One direct shear test (inputs/directshear.lmp); returns its RESULT dict (+ seconds)."""
    from . import runner
    v = {"set": pset, "spec": spec, "W": width, "sigma_n": sigma_n, "v": speed,
         "ramp": ramp, "pl": platen, "out": out}
    if gap is not None:
        v["gap"] = gap
    v.update(extra or {})
    return runner.run_deck("directshear.lmp", v, out, "log.lammps", np_ranks=np_ranks,
                           label=f"direct shear {sigma_n / 1e6:g} MPa", quiet=quiet)


def run_series(pset="sulfaset-clumped", width=0.0508, seed=1, sigmas=DEFAULT_SIGMAS,
               out="results/directshear", speed=0.1, ramp=1000, platen=5e-3, gap=None,
               jobs=2, np_ranks=1, extra=None, quiet=False, chunk_um=DEFAULT_CHUNK_UM):
    """Genesis once, then one run per normal stress (`jobs` side by side). Returns the list
    of run folders, in the order of `sigmas`. chunk_um: shear per chunk (0: the deck's
    500 steps)."""
    if not chunk_um >= 0:
        raise ToolError(f"directshear: chunk_um = {chunk_um} must be >= 0 (um of shear per chunk)")
    extra = dict(extra or {})
    if chunk_um:
        extra.setdefault("chunk_um", chunk_um)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    spec, g = make_specimen(pset, width, seed, out / "specimen", platen, np_ranks, quiet)
    meta = {"set": pset, "width_m": width, "seed": seed, "speed_m_s": speed, "ramp": ramp,
            "platen_m": platen, "gap_m": gap, "genesis_seconds": g.get("seconds"),
            "disks": g.get("disks"), "ranks": np_ranks, "jobs": jobs,
            "pl_mass": extra.get("pl_mass", "auto"), "chunk_um": extra.get("chunk_um", 0)}

    def one(s):
        d = out / _label(s)
        run_one(pset, spec, s, d, width, speed, ramp, platen, gap, np_ranks, extra, quiet)
        return d

    with ThreadPoolExecutor(max_workers=max(1, jobs)) as ex:
        dirs = list(ex.map(one, sigmas))
    meta["wall_seconds"] = time.time() - t0
    (out / "series.json").write_text(json.dumps(
        {"meta": meta, "runs": [str(d) for d in dirs]}, indent=2))
    return dirs


# ---------------------------------------------------------------------------------------
# analysis of one run (pure functions on arrays first)


def shear_phase(series, start_step):
    """The rows of the time series from the start of shearing on."""
    sel = series["step"] >= start_step
    if not np.any(sel):
        raise ToolError(f"time series has no row at or after the shear start step {start_step}")
    return {k: v[sel] for k, v in series.items()}


def stage_points(steps, tau, pre=DEFAULT_PRE, post=DEFAULT_POST):
    """Stage end steps {A, B, C, D}: first reach of pre x peak, the peak, first fall below
    post x peak after it, the last sample (a stage never reached ends at the last sample)."""
    st = np.asarray(steps, dtype=np.int64)
    t = np.asarray(tau, dtype=float)
    if st.size == 0:
        raise ToolError("empty shear series")
    kp = int(np.nanargmax(t))
    pk = float(t[kp])
    if not pk > 0:
        raise ToolError("no shear stress peak (the shear stress never rises above 0)")
    ia = int(np.nonzero(t[:kp + 1] >= pre * pk)[0][0])
    after = np.nonzero(t[kp + 1:] < post * pk)[0]
    ic = kp + 1 + int(after[0]) if after.size else st.size - 1
    return {"A": int(st[ia]), "B": int(st[kp]), "C": int(st[ic]), "D": int(st[-1])}, kp


def fit_envelope(sigma_n, tau):
    """Least-squares line tau = c + sigma_n tan(phi): (c, phi_deg, r2). Needs 2 points."""
    s = np.asarray(sigma_n, dtype=float)
    t = np.asarray(tau, dtype=float)
    if s.size < 2 or np.ptp(s) == 0:
        raise ToolError("the envelope needs peaks at two or more normal stresses")
    b, a = np.polyfit(s, t, 1)
    res = t - (a + b * s)
    ss = float(np.sum((t - t.mean()) ** 2))
    r2 = 1.0 - float(np.sum(res ** 2)) / ss if ss > 0 else 1.0
    return float(a), float(math.degrees(math.atan(b))), r2


def _at(series, step, col):
    k = int(np.argmin(np.abs(series["step"] - step)))
    return float(series[col][k])


def wall_seconds(log_path):
    """The 'Total wall time: H:MM:SS' of a LAMMPS log (None if absent)."""
    sec = None
    with open(log_path, errors="replace") as f:
        for line in f:
            if line.startswith("Total wall time:"):
                h, m, s_ = (int(v) for v in line.split()[-1].split(":"))
                sec = 3600 * h + 60 * m + s_
    return sec


def _set_means(cr):
    fs = ck.fracture_sets(cr)
    return [fs[n]["mean_deg"] for n in SET_NAMES], fs


def analyse_run(run_dir, pre=DEFAULT_PRE, post=DEFAULT_POST):
    """Numbers of one run: dict with the contract keys of a run plus details."""
    d = Path(run_dir)
    res = rio.read_results(d / "log.lammps")
    if "peak_shear_MPa" not in res:
        raise ToolError(f"{d}/log.lammps has no RESULT lines: the run did not finish")
    ser = shear_phase(rio.read_series(d / "timeseries.txt",
                                      required=("shear_disp_mm", "shear_stress_MPa")),
                      res["shear_start_step"])
    cr = rio.read_cracks(d / "cracks.txt")
    cr_shear = cr[cr["step"] > res["shear_start_step"]]
    pts, kp = stage_points(ser["step"], ser["shear_stress_MPa"], pre, post)
    peak_step = pts["B"]
    split = ck.peak_split_counts(cr_shear, peak_step)
    ranges = ck.stage_ranges([pts["A"], pts["B"], pts["C"]], STAGES,
                             first=int(res["shear_start_step"]), last=pts["D"])
    cum = ck.split_stages(cr_shear, ranges, cumulative=True)
    sets, sets_full, angles, s1s3 = {}, {}, {}, {}
    for name in STAGES:
        sets[name], sets_full[name] = _set_means(cum[name])
        angles[name] = _at(ser, pts[name], "circle_angle_deg")
        s1s3[name] = [_at(ser, pts[name], "circle_s1_MPa"), _at(ser, pts[name], "circle_s3_MPa")]
    before, after = split["before"], split["after"]
    # the normal stress while shearing: the platen's contact force, in chunk-free statistics
    sn_target = res["sigma_n_MPa"]
    sn = ser["normal_stress_MPa"]
    dev = np.abs(sn / sn_target - 1.0)
    pre_sel = ser["step"] <= peak_step
    out = {
        "sigma_n_MPa": sn_target,
        "peak_shear_MPa": float(ser["shear_stress_MPa"][kp]),
        "shear_disp_at_peak_mm": float(ser["shear_disp_mm"][kp]),
        "dilation_at_peak_mm": float(ser["dilation_mm"][kp]),
        "tension_cracks_pre_peak": int(before["tension"]),
        "shear_cracks_pre_peak": int(before["shear"]),
        "tension_cracks_post_peak": int(after["tension"]),
        "shear_cracks_post_peak": int(after["shear"]),
        "tension_per_shear_pre_peak": split["tension_per_shear_before"],
        "tension_per_shear_post_peak": split["tension_per_shear_after"],
        "fracture_sets_deg": sets,
        "sigma1_angle_deg": angles,
        "sigma1_sigma3_at_stages_MPa": s1s3,
        "sigma3_at_peak_MPa": float(ser["circle_s3_MPa"][kp]),
        "sigma1_at_peak_MPa": float(ser["circle_s1_MPa"][kp]),
        "stage_steps": pts,
        "stage_shear_disp_mm": {k: _at(ser, v, "shear_disp_mm") for k, v in pts.items()},
        "stage_crack_counts": {k: ck.counts_by_mode(v) for k, v in cum.items()},
        "fracture_sets_detail": sets_full,
        "cracks_before_shear": int(np.count_nonzero(cr["step"] <= res["shear_start_step"])),
        "normal_stress_mean_MPa": float(np.mean(sn)),
        "normal_stress_rms_rel_dev": float(np.sqrt(np.mean(dev ** 2))),
        "normal_stress_mean_rel_dev": float(abs(np.mean(sn) / sn_target - 1.0)),
        "normal_stress_mean_rel_dev_to_peak": float(abs(np.mean(sn[pre_sel]) / sn_target - 1)),
        "normal_stress_chunk_max_rel_dev": res.get("normal_stress_max_rel_dev"),
        "normal_stress_chunk_max_rel_dev_to_peak": res.get("normal_stress_max_rel_dev_to_peak"),
        # 1: rock density (the reference); older runs, made before the option, had 1
        "platen_mass_factor": res.get("platen_mass_factor", 1.0),
        "box_normal_stress_mean_MPa": float(np.mean(ser["box_normal_stress_MPa"])),
        "box_normal_stress_at_peak_MPa": float(ser["box_normal_stress_MPa"][kp]),
        "final_shear_disp_mm": float(ser["shear_disp_mm"][-1]),
        "final_shear_stress_MPa": float(ser["shear_stress_MPa"][-1]),
        "stopped_by": res.get("stopped_by"),
        "steps": res.get("steps"),
        "disks": res.get("disks"),
        "width_mm": res.get("width_m", float("nan")) * 1e3,
        "seconds": wall_seconds(d / "log.lammps"),
        "dir": str(d),
    }
    return out, ser, cr_shear, ranges


# ---------------------------------------------------------------------------------------
# plots


def _snapshot_at(run_dir, step):
    """The dump snapshot closest to `step` at or before it (peak.dump for the peak)."""
    d = Path(run_dir)
    snaps = []
    if (d / "dump.particles").exists():
        snaps += rio.read_dump(d / "dump.particles")
    for extra in ("peak.dump", "final.dump"):
        if (d / extra).exists():
            snaps += rio.read_dump(d / extra)
    if not snaps:
        return None
    before = [s for s in snaps if s.step <= step] or snaps
    return min(before, key=lambda s: abs(s.step - step))


def plot_run_stages(run, cr, ranges, outdir):
    """Crack maps at the ends of stages A-D (cumulative) and stage roses of one run."""
    from . import plots
    tag = _label(run["sigma_n_MPa"] * 1e6)
    files = []
    cum = ck.split_stages(cr, ranges, cumulative=True)
    for name in STAGES:
        snap = _snapshot_at(run["dir"], run["stage_steps"][name])
        if snap is None:
            continue
        p = Path(outdir) / f"{tag}_cracks_{name}.png"
        plots.plot_crack_map(cum[name], snap, p, title=(
            f"sigma_n {run['sigma_n_MPa']:g} MPa, stage {name} (step {run['stage_steps'][name]}, "
            f"disks of step {snap.step}): {len(cum[name])} cracks"))
        files.append(p.name)
    p = Path(outdir) / f"{tag}_roses.png"
    plots.plot_stage_roses(cr, ranges, p, cumulative=True,
                           title=f"sigma_n {run['sigma_n_MPa']:g} MPa: crack orientations at "
                                 "A (before peak), B (peak), C (post-peak), D (residual)")
    files.append(p.name)
    return files


# ---------------------------------------------------------------------------------------
# series: envelope, JSON, report

CONTRACT_RUN_KEYS = ("sigma_n_MPa", "peak_shear_MPa", "dilation_at_peak_mm",
                     "tension_cracks_pre_peak", "shear_cracks_pre_peak",
                     "tension_cracks_post_peak", "shear_cracks_post_peak", "fracture_sets_deg",
                     "sigma1_angle_deg", "sigma3_at_peak_MPa", "seconds")


def analyse_series(run_dirs, outdir, meta=None, json_name="direct-shear.json", plots=True):
    """Analyse every run, fit the envelope, write JSON + report.md + PNGs in outdir."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    runs, detail, figs = [], [], []
    for d in run_dirs:
        r, ser, cr, ranges = analyse_run(d)
        runs.append(r)
        detail.append((r, ser, cr, ranges))
    order = np.argsort([r["sigma_n_MPa"] for r in runs])
    runs = [runs[k] for k in order]
    detail = [detail[k] for k in order]
    c, phi, r2 = fit_envelope([r["sigma_n_MPa"] for r in runs],
                              [r["peak_shear_MPa"] for r in runs]) if len(runs) > 1 \
        else (float("nan"), float("nan"), float("nan"))
    if plots:
        from . import plots as pl
        pl.plot_shear_series([(r, s) for r, s, _, _ in detail], outdir / "shear_dilation.png")
        figs.append("shear_dilation.png")
        if len(runs) > 1:
            pl.plot_shear_envelope(runs, c, phi, outdir / "envelope.png")
            figs.append("envelope.png")
        pl.plot_shear_cracks_circle([(r, s) for r, s, _, _ in detail],
                                    outdir / "cracks_circle.png")
        figs.append("cracks_circle.png")
        for r, _, cr, ranges in detail:
            r["figures"] = plot_run_stages(r, cr, ranges, outdir)
    # the envelope over sigma_n >= 0.1 MPa: whether the lowest normal stresses bend it
    hi = [r for r in runs if r["sigma_n_MPa"] >= 0.1 - 1e-9]
    c1, phi1, r21 = fit_envelope([r["sigma_n_MPa"] for r in hi],
                                 [r["peak_shear_MPa"] for r in hi]) \
        if len({r["sigma_n_MPa"] for r in hi}) > 1 else (float("nan"), float("nan"), float("nan"))
    meta = dict(meta or {})
    summary = {"c_MPa": c, "phi_deg": phi, "envelope_r2": r2,
               "c_ge_0p1_MPa": c1, "phi_ge_0p1_deg": phi1, "envelope_ge_0p1_r2": r21,
               "runs": [{k: r[k] for k in CONTRACT_RUN_KEYS} | {k: v for k, v in r.items()
                                                               if k not in CONTRACT_RUN_KEYS}
                        for r in runs]}
    summary.update(meta)
    summary["figures"] = figs
    (outdir / json_name).write_text(json.dumps(summary, indent=2, default=float))
    from .report import shear_markdown
    (outdir / "report.md").write_text(shear_markdown(summary))
    return summary


