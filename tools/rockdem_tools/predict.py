"""Blind predictions of a parameter set (the reference's workflow after its calibration): the
direct-shear series at the reference's normal stresses and the axially compressed beam, run on
the set and written beside the same predictions of the reference's own set (doc/results)."""
import json
import time
from pathlib import Path

from . import ToolError, beam, directshear, runner

REFERENCE_SET = "sulfaset-clumped"
RESULTS = runner.ROOT / "doc" / "results"


def _reference():
    """The committed predictions of the reference's set (direct-shear.json, beam.json)."""
    ref = {"set": REFERENCE_SET}
    try:
        ds = json.loads((RESULTS / "direct-shear.json").read_text())
        ref["direct_shear"] = {"c_MPa": ds.get("c_MPa"), "phi_deg": ds.get("phi_deg"),
                               "c_ge_0p1_MPa": ds.get("c_ge_0p1_MPa"),
                               "phi_ge_0p1_deg": ds.get("phi_ge_0p1_deg"),
                               "width_mm": ds.get("width_mm"),
                               "peaks": [{"sigma_n_MPa": r["sigma_n_MPa"],
                                          "peak_shear_MPa": r["peak_shear_MPa"]}
                                         for r in ds.get("runs", [])]}
    except (OSError, ValueError, KeyError):
        ref["direct_shear"] = None
    try:
        bm = json.loads((RESULTS / "beam.json").read_text())
        ref["beam"] = {k: bm.get(k) for k in ("peak_notch_stress_MPa", "dilation_onset_MPa",
                                               "L_mm", "h_mm")}
    except (OSError, ValueError):
        ref["beam"] = None
    return ref


def predict(pset, outdir=None, width=0.0508, sigmas="0.001,0.1,0.5,1.0,1.5,1.85,2.1", seed=1,
            jobs=2, beam_L=0.1, beam_h=0.022, results_dir=None, beam_vars=None, quiet=False):
    """Run the direct-shear series and the beam on pset; write OUT/predict-<set>.json (and a
    copy in results_dir) with the peaks per normal stress, their envelope and the beam's peak
    notch stress and dilation onset, beside the reference set's. beam_vars: other -var settings
    of inputs/beam.lmp (a small beam's notch and load step). Returns that record."""
    runner.read_parameters(pset)    # an unknown set: one clear error
    try:
        sig = [float(s) * 1e6 for s in str(sigmas).split(",")]
    except ValueError:
        raise ToolError(f"predict: --sigmas must be comma-separated MPa values, got {sigmas!r}")
    if len(sig) < 2 or any(s <= 0 for s in sig):
        raise ToolError(f"predict: needs at least two normal stresses > 0 MPa, got {sigmas!r}")
    out = Path(outdir or f"results/predict-{pset}")
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    dirs = directshear.run_series(pset, width, seed, sig, out / "direct-shear", jobs=jobs,
                                  quiet=quiet)
    meta = json.loads((out / "direct-shear" / "series.json").read_text())["meta"]
    ds = directshear.analyse_series(dirs, out / "direct-shear",
                                    meta={"set": pset, "width_mm": width * 1e3,
                                          "disks": meta.get("disks"), "seed": seed})
    r = beam.run(str(out / "beam"), pset=pset, L=beam_L, h=beam_h, seed=seed, quiet=quiet,
                 **(beam_vars or {}))
    bm = beam.report(str(out / "beam"), set_name=pset, seconds=r.get("seconds"))
    rec = {"set": pset, "seed": seed,
           "peaks": [{"sigma_n_MPa": x["sigma_n_MPa"], "peak_shear_MPa": x["peak_shear_MPa"]}
                     for x in ds["runs"]],
           "c_MPa": ds["c_MPa"], "phi_deg": ds["phi_deg"],
           "c_ge_0p1_MPa": ds["c_ge_0p1_MPa"], "phi_ge_0p1_deg": ds["phi_ge_0p1_deg"],
           "direct_shear_width_mm": width * 1e3,
           "peak_notch_stress_MPa": bm.get("peak_notch_stress_MPa"),
           "dilation_onset_MPa": bm.get("dilation_onset_MPa"),
           "beam_L_mm": beam_L * 1e3, "beam_h_mm": beam_h * 1e3,
           "reference_set": _reference(), "wall_s": time.time() - t0,
           "reports": {"direct_shear": str(out / "direct-shear" / "report.md"),
                       "beam": str(out / "beam" / "beam.md")}}
    text = json.dumps(rec, indent=1, default=float) + "\n"
    (out / f"predict-{pset}.json").write_text(text)
    if results_dir:
        Path(results_dir).mkdir(parents=True, exist_ok=True)
        (Path(results_dir) / f"predict-{pset}.json").write_text(text)
    return rec
