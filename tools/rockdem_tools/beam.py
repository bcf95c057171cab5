"""Axially compressed beam in four-point bending (doc/lab-procedures.md section 4): analysis of a run of
inputs/beam.lmp (its folder: beam.txt, cracks.txt, dump.particles, geometry.txt, log).

Everything is compression positive, deflections positive downward (mm), stresses in MPa.
"""
import json
import os

import numpy as np

from . import ToolError
from . import cracks as ck
from . import io as rio

CIRCLE_NAMES = ("below notch", "left of notch", "right of notch", "centre", "bottom fibre",
                "beside left platen", "beside right platen")
RATIO_FROM = 0.05      # the ratio is judged once the required vertical force >= 5 % of its peak
ONSET_FIT = (0.1, 0.4)  # dilation fitted as linear in the notch stress over 10-40 % of the peak
ONSET_RUN = 5          # onset: first of ONSET_RUN consecutive samples off the line
ONSET_REL = 0.05       # ... by more than 5 % of the line's value (or 4 rms residuals)


def run(folder, pset="sulfaset-clumped", L=0.1, h=0.022, seed=1, dsig=5e3, np_ranks=1,
        spec=None, quiet=False, **extra):
    """Run inputs/beam.lmp into folder (genesis of an L x h specimen there first, unless spec
    names a genesis folder); returns the RESULT values and the wall time ('seconds')."""
    from . import runner
    v = {"set": pset, "L": L, "h": h, "seed": seed, "dsig": dsig, "out": folder}
    if spec:
        v["spec"] = spec
    v.update(extra)
    return runner.run_deck("beam.lmp", v, folder, np_ranks=np_ranks, quiet=quiet,
                           label=f"beam {pset} {L * 1e3:g} x {h * 1e3:g} mm")


def load_run(folder, log=None):
    """Time series, cracks, geometry and RESULT lines of a beam run folder."""
    ser = rio.read_series(os.path.join(folder, "beam.txt"),
                          required=("step", "notch_stress_MPa", "force_ratio", "fv_req_N",
                                    "defl_top_mm", "defl_bot_mm", "dilation_mm"))
    cpath = os.path.join(folder, "cracks.txt")
    cr = rio.read_cracks(cpath) if os.path.exists(cpath) else None
    geo = read_geometry(os.path.join(folder, "geometry.txt"))
    res = {}
    for cand in ([log] if log else []) + [os.path.join(folder, "log.lammps")]:
        if cand and os.path.exists(cand):
            res = rio.read_results(cand)
            break
    return ser, cr, geo, res


def read_geometry(path):
    """geometry.txt of the deck -> dict name -> float or list of floats."""
    if not os.path.exists(path):
        raise ToolError(f"beam geometry file '{path}' not found (written by inputs/beam.lmp)")
    out = {}
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w or w[0].startswith("#"):
                continue
            vals = [float(v) for v in w[1:]]
            out[w[0]] = vals[0] if len(vals) == 1 else vals
    return out


def peak_index(ser):
    """Sample of the peak notch stress (the required load level, as bm_stress): the first
    sample that reaches the maximum."""
    s = ser["notch_stress_MPa"]
    return int(np.nonzero(s >= np.nanmax(s))[0][0])


def load_ratio_stats(ser, R, kp=None, start=RATIO_FROM):
    """Mean and largest relative deviation from R of the measured force ratio from the sample
    where the required vertical force first reaches `start` x its peak up to the peak."""
    kp = peak_index(ser) if kp is None else kp
    fv = ser["fv_req_N"]
    k0 = int(np.nonzero(fv >= start * np.nanmax(fv[:kp + 1]))[0][0])
    r = ser["force_ratio"][k0:kp + 1]
    r = r[np.isfinite(r)]
    if r.size == 0:
        raise ToolError("beam: no force-ratio sample in the loading window")
    return {"mean": float(r.mean()), "max_rel_dev": float(np.max(np.abs(r / R - 1.0))),
            "rms_rel_dev": float(np.sqrt(np.mean((r / R - 1.0) ** 2))),
            "from_step": int(ser["step"][k0]), "to_step": int(ser["step"][kp]),
            "samples": int(r.size)}


def dilation_onset(stress, dilation, peak=None, fit=ONSET_FIT, run=ONSET_RUN, rel=ONSET_REL):
    """Notch stress at the onset of dilation: the dilation (top minus bottom deflection) is
    fitted as a straight line in the notch stress over fit[0]..fit[1] x peak; the onset is the
    first sample above fit[1] x peak that starts `run` consecutive samples lying further from
    the line than max(4 x the rms residual of the fit, `rel` x the line's own value there: a
    departure of 5 % from the linear trend by default). Returns (onset or None, details)."""
    s = np.asarray(stress, float)
    d = np.asarray(dilation, float)
    kp = int(np.nanargmax(s)) if peak is None else int(peak)
    s, d = s[:kp + 1], d[:kp + 1]
    pk = float(s[-1]) if s.size else 0.0
    sel = (s >= fit[0] * pk) & (s <= fit[1] * pk)
    if sel.sum() < 3:
        return None, {"reason": "fewer than 3 samples in the fit window"}
    a, b = np.polyfit(s[sel], d[sel], 1)
    res = d - (a * s + b)
    rms = float(np.sqrt(np.mean(res[sel] ** 2)))
    tol = np.maximum(4.0 * rms, rel * np.abs(a * s + b))
    off = np.abs(res) > tol
    start = int(np.nonzero(s > fit[1] * pk)[0][0]) if np.any(s > fit[1] * pk) else s.size
    for k in range(start, s.size - run + 1):
        if off[k:k + run].all():
            return float(s[k]), {"slope_mm_per_MPa": float(a), "rms_fit_mm": rms,
                                 "rel": rel, "index": k}
    return None, {"slope_mm_per_MPa": float(a), "rms_fit_mm": rms, "rel": rel,
                  "reason": "no departure from the line before the peak"}


def calibrated_envelope(set_name, root=None):
    """c, phi, m_b, sigma_c of doc/results/calibration-<set>.json (None when absent)."""
    root = root or os.environ.get("ROCKDEM_ROOT") or os.path.join(os.path.dirname(__file__),
                                                                  "..", "..")
    path = os.path.join(root, "doc", "results", f"calibration-{set_name}.json")
    if not os.path.exists(path):
        return None
    d = json.load(open(path))

    def mean(k):
        v = d.get(k)
        return v.get("mean") if isinstance(v, dict) else v
    return {"c_MPa": mean("c_MPa"), "phi_deg": mean("phi_deg"), "m_b": mean("m_b"),
            "sigma_c_MPa": mean("sigma_c_MPa"), "sigma_ci_MPa": mean("sigma_ci_MPa"),
            "file": os.path.relpath(path, root)}


# doc/parameter-sets.md: onset-of-dilation loci reported by the reference, sigma1 = a sigma_c + b sigma3
DILATION_LOCI = {"sulfaset-clumped": (0.5, 2.0), "ldb-clumped": (0.3, 1.6)}


def stage_table(cr, ser, kp):
    """Crack counts by mode per stage: A (to 50 % of peak), B (50-90 %), C (90 % to peak),
    D (post-peak, to the end of the run)."""
    s = ser["notch_stress_MPa"]
    st = ser["step"].astype(np.int64)
    pk = s[kp]

    def first(f):
        k = np.nonzero(s[:kp + 1] >= f * pk)[0]
        return int(st[k[0]]) if k.size else int(st[kp])
    b = [first(0.5), first(0.9), int(st[kp])]
    ranges = ck.stage_ranges(b, ("A", "B", "C", "D"), first=int(st[0]), last=int(st[-1]))
    out = {}
    parts = ck.split_stages(cr, ranges) if cr is not None else {}
    for name, (lo, hi) in ranges.items():
        c = ck.counts_by_mode(parts[name]) if cr is not None else {"total": 0, "tension": 0,
                                                                     "shear": 0}
        out[name] = {"steps": [lo, hi], "tension": int(c["tension"]), "shear": int(c["shear"]),
                     "total": int(c["total"])}
    return out


def analyse(folder, set_name=None, R=None, log=None):
    """Derived quantities of a beam run (JSON-ready dict)."""
    ser, cr, geo, res = load_run(folder, log)
    set_name = set_name or res.get("set") or "sulfaset-clumped"
    R = float(R if R is not None else res.get("ratio", 3.0))
    kp = peak_index(ser)
    pk = float(ser["notch_stress_MPa"][kp])
    peak_step = int(ser["step"][kp])
    lr = load_ratio_stats(ser, R, kp)
    onset, od = dilation_onset(ser["notch_stress_MPa"], ser["dilation_mm"], kp)
    split = ck.peak_split_counts(cr, peak_step) if cr is not None else None
    out = {
        "peak_notch_stress_MPa": pk,
        "dilation_onset_MPa": onset,
        "load_ratio_mean": lr["mean"],
        "load_ratio_max_rel_dev": lr["max_rel_dev"],
        "tension_cracks_pre_peak": int(split["before"]["tension"]) if split else 0,
        "shear_cracks_pre_peak": int(split["before"]["shear"]) if split else 0,
        "tension_cracks_post_peak": int(split["after"]["tension"]) if split else 0,
        "shear_cracks_post_peak": int(split["after"]["shear"]) if split else 0,
        "disks": int(res["disks"]) if "disks" in res else None,
        "set": set_name,
        "L_mm": 1e3 * float(res.get("L_m", geo.get("L0", float("nan")))),
        "h_mm": 1e3 * float(res.get("h_m", geo.get("H0", float("nan")))),
        "load_step_kPa": 1e-3 * float(res["dsig_Pa"]) if "dsig_Pa" in res else None,
        "load_step_every": int(res["every"]) if "every" in res else None,
        "ratio_target": R,
        "peak_step": peak_step,
        "peak_notch_stress_meas_MPa": float(np.nanmax(ser["notch_stress_meas_MPa"]))
        if "notch_stress_meas_MPa" in ser else None,
        "peak_fv_N": float(np.nanmax(ser["fv_N"])) if "fv_N" in ser else None,
        "defl_top_at_peak_mm": float(ser["defl_top_mm"][kp]),
        "defl_bot_at_peak_mm": float(ser["defl_bot_mm"][kp]),
        "stop": res.get("stop"),
        "steps": int(res["steps"]) if "steps" in res else int(ser["step"][-1]),
        "load_ratio_window": lr,
        "dilation_onset_fit": od,
        "stages": stage_table(cr, ser, kp),
    }
    circ = {}
    for i, name in enumerate(CIRCLE_NAMES, 1):
        k1, k3 = f"c{i}_s1_MPa", f"c{i}_s3_MPa"
        if k1 in ser:
            circ[name] = {"sigma1_at_peak_MPa": float(ser[k1][kp]),
                          "sigma3_at_peak_MPa": float(ser[k3][kp])}
    out["circles_at_peak"] = circ
    return out, (ser, cr, geo, res)


def report(folder, outdir=None, set_name=None, R=None, log=None, seconds=None, plots=True):
    """Analyse a run, write beam.json, beam.md and the PNGs into outdir (default: folder)."""
    outdir = outdir or folder
    os.makedirs(outdir, exist_ok=True)
    summary, data = analyse(folder, set_name, R, log)
    summary["seconds"] = seconds
    env = calibrated_envelope(summary["set"])
    summary["envelope"] = env
    from .plots import plot_beam    # the argument plots says whether to draw
    figs = plot_beam(folder, outdir, summary, data, env) if plots else {}
    summary["figures"] = {k: os.path.basename(v) for k, v in figs.items()}
    with open(os.path.join(outdir, "beam.json"), "w") as f:
        json.dump(summary, f, indent=2)
    with open(os.path.join(outdir, "beam.md"), "w") as f:
        from .report import beam_markdown
        f.write(beam_markdown(summary))
    return summary


