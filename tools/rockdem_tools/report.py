"""Calibration report of a set of lab tests: derived values per test and per seed, ensemble
mean +- sd next to the laboratory and reference-model values (doc/parameter-sets.md), envelope fits,
plots (PNG), a Markdown report and a summary JSON (its keys are a results contract: keep them).

A test record is a dict:
    {"kind": "compression" | "brazilian", "seed": int, "sigma3_MPa": float (compression,
     nominal confinement), "series": {column: array}, "derived": {...} (from
     labtests.derive_*), "results": {...} (RESULT lines of the log, optional),
     "label": str (optional), "source": str (optional)}
load_test() builds one from a time-series file; summarize() turns a list of them into the
summary dict; write_report() writes summary JSON + report.md + PNGs.

Which tests give which number: sigma_c, E, nu, sigma_ci and the lateral strain from the
uniaxial tests (sigma3 = 0); sigma_t from the Brazilian tests; c, phi, m_b from one envelope
fit per seed (that seed's compression peaks at every confinement; HB with sigma_ci = that
seed's UCS), then mean +- sd over the seeds. A pooled fit over all peaks is reported too.
sd is the sample standard deviation (ddof = 1); 0 for a single value.

The Markdown reports of the other tools are here too, each a function of the summary its tool
made: beam_markdown (tools/rockdem beam), shear_markdown (directshear), findings_markdown
(findings), fit_markdown (fit).
"""
import json
import math
import time
from pathlib import Path

import numpy as np

from . import ToolError, __version__
from . import envelope as env
from . import labtests as lt
from .progress import format_duration

TARGETS_FILE = Path(__file__).resolve().parents[2] / "inputs" / "targets" / "calibration.yaml"


def load_targets(path=TARGETS_FILE):
    """Per parameter set: lab, reference and acceptance ({quantity: [kind, tolerance,
    against]}) from the data file (inputs/targets/calibration.yaml, values of
    doc/parameter-sets.md)."""
    import yaml
    try:
        data = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as e:
        raise ToolError(f"targets file '{path}': {e}")
    for name, tg in (data or {}).items():
        for key in ("lab", "reference", "acceptance", "notes"):
            if key not in tg:
                raise ToolError(f"targets file '{path}': set {name} lacks '{key}'")
        for q, rule in tg["acceptance"].items():
            if (not isinstance(rule, list) or len(rule) != 3
                    or rule[0] not in ("rel", "abs", "max", "min")
                    or rule[2] not in ("lab", "reference", None)):
                raise ToolError(f"targets file '{path}': set {name}, {q}: acceptance must be "
                                f"[rel|abs|max|min, tolerance, lab|reference|null], got {rule}")
    return data or {}


TARGETS = load_targets()

QUANTITIES = [  # key, label, unit, format
    ("sigma_c_MPa", "UCS sigma_c", "MPa", ".2f"),
    ("sigma_t_MPa", "Brazilian sigma_t", "MPa", ".3f"),
    ("sigma_t_over_sigma_c", "sigma_t / sigma_c", "", ".3f"),
    ("E_GPa", "Young's modulus E (tangent, 50 %)", "GPa", ".3f"),
    ("E_secant_GPa", "E (secant, 50 %)", "GPa", ".3f"),
    ("nu", "Poisson's ratio nu (2D, tangent, 50 %)", "", ".3f"),
    ("sigma_ci_MPa", "crack initiation sigma_ci (2 %)", "MPa", ".2f"),
    ("sigma_ci_over_sigma_c", "sigma_ci / sigma_c", "", ".3f"),
    ("lateral_strain_80", "lateral strain at 80 % of peak", "", ".3e"),
    ("c_MPa", "cohesion c (Hoek-Brown equivalent)", "MPa", ".2f"),
    ("phi_deg", "friction angle phi (Hoek-Brown equivalent)", "deg", ".1f"),
    ("c_lsq_MPa", "cohesion c (least-squares line)", "MPa", ".2f"),
    ("phi_lsq_deg", "friction angle phi (least-squares line)", "deg", ".1f"),
    ("m_b", "Hoek-Brown m_b (s = 1)", "", ".2f"),
    ("phi_low_deg", "secant friction angle, low confinement", "deg", ".1f"),
]

DEFINITIONS = [
    "Sign convention: rock mechanics, compression positive (stress and strain); lateral "
    "strain is negative when the specimen bulges; 2D volumetric strain = axial + lateral.",
    "Peak: the maximum axial stress of the record; 'post-peak reached' when the stress then "
    "fell by at least 5 % of it.",
    "E and nu: tangent at 50 % of peak: least-squares slope over the pre-peak samples whose "
    "stress increase over the first sample (the deviator for a confined test) lies within "
    "40-60 % of the peak increase; nu = -d(lateral strain)/d(axial strain) over the same "
    "samples. The secant E (first sample to the 50 % point) is reported alongside.",
    "sigma_ci: the axial stress at which the crack count (from the start of axial loading) "
    "first reaches 2 % of its value at the peak (reference definition).",
    "Lateral strain at 80 %: interpolated at the first pre-peak crossing of 80 % of the peak "
    "increase.",
    "sigma_t = 2 Fmax / (pi D t), Fmax the peak platen force, D the disk diameter, t the "
    "thickness (forces per metre of thickness, t = 1 m).",
    "Hoek-Brown (s = 1): least squares in sigma1 of sigma1 = sigma3 + sigma_ci "
    "sqrt(m_b sigma3/sigma_ci + 1), sigma_ci = the UCS. Headline c and phi (as the reference "
    "derived its own): the Mohr-Coulomb line equivalent to that Hoek-Brown envelope over "
    "sigma_t < sigma3 < sigma3max, sigma3max the largest confinement tested (Hoek, "
    "Carranza-Torres & Corkum 2002). Beside it, the least-squares line sigma1 = a + b sigma3 "
    "through the compression peaks, sin phi = (b-1)/(b+1), c = a (1 - sin phi)/(2 cos phi). "
    "Per seed, then mean +- sd over seeds.",
    "Secant friction angle at low confinement: from the mean peaks at the two lowest "
    "confinements (the UCS and the first confined level), phi = asin((b-1)/(b+1)) with "
    "b = d sigma1/d sigma3.",
]


# ------------------------------------------------------------------------------ statistics

def stats(values):
    """{"mean", "sd", "n", "values"} of the finite values (sd: ddof = 1; 0 for one value;
    mean and sd None when there is none)."""
    v = [float(x) for x in values if x is not None and math.isfinite(float(x))]
    if not v:
        return {"mean": None, "sd": None, "n": 0, "values": []}
    a = np.asarray(v)
    return {"mean": float(a.mean()), "sd": float(a.std(ddof=1)) if a.size > 1 else 0.0,
            "n": int(a.size), "values": v}


def _is_uniaxial(t, tol=1e-9):
    return t["kind"] == "compression" and abs(t.get("sigma3_MPa", 0.0)) <= tol


# ---------------------------------------------------------------------------- test records

def load_test(kind, series, seed=None, sigma3_MPa=0.0, log=None, diameter=None,
              thickness=1.0, label=None, **derive_kw):
    """Read a time-series file (or take a dict of columns) and derive its values.

    kind: "compression" (uniaxial = sigma3 0, or biaxial) or "brazilian" (needs the disk
    `diameter` in m, or a RESULT diameter_m line in `log`). log: LAMMPS log whose
    `RESULT key value` lines are kept under "results".
    """
    from . import io as rio
    if kind not in ("compression", "brazilian"):
        raise ToolError(f"test kind must be 'compression' or 'brazilian', got '{kind}'")
    source = None
    if not isinstance(series, dict):
        source = str(series)
        req = ("axial_strain", "axial_stress_MPa") if kind == "compression" else \
            ("force_N_per_m",)
        series = rio.read_series(series, required=req)
    results = rio.read_results(log) if log else {}
    if kind == "compression":
        d = lt.derive_compression(series, **derive_kw)
    else:
        D = diameter if diameter is not None else results.get("diameter_m")
        if D is None:
            raise ToolError("Brazilian test: the disk diameter is unknown (pass diameter=, or "
                            "print 'RESULT diameter_m D' in the deck)")
        ns = results.get("split_cracks_required")    # the deck's split rule, if it has one
        d = lt.derive_brazilian(series, float(D), thickness,
                                nsplit=None if ns is None else float(ns),
                                split_frac=float(results.get("split_frac",
                                                             lt.DEFAULT_SPLIT_FRAC)))
    rec = {"kind": kind, "seed": seed, "series": lt.as_series(series), "derived": d,
           "results": results, "label": label, "source": source}
    if kind == "compression":
        rec["sigma3_MPa"] = float(sigma3_MPa)
    return rec


def test_label(t):
    if t.get("label"):
        return t["label"]
    if t["kind"] == "brazilian":
        return f"Brazilian seed {t['seed']}"
    return ("UCS" if _is_uniaxial(t) else f"biaxial {t['sigma3_MPa']:g} MPa") + \
        f" seed {t['seed']}"


# ------------------------------------------------------------------------------ envelopes

def _peaks(tests):
    comp = [t for t in tests if t["kind"] == "compression"]
    return (np.array([t["sigma3_MPa"] for t in comp], float),
            np.array([t["derived"]["peak_MPa"] for t in comp], float))


def seed_envelopes(tests, include_tension=False):
    """One envelope fit per seed (its compression peaks, and its Brazilian point if
    include_tension): list of {"seed", "c_MPa", "phi_deg", "m_b", "phi_low_deg", ...}.
    Seeds with peaks at fewer than two confinements are skipped (listed with "skipped")."""
    seeds = sorted({t["seed"] for t in tests}, key=lambda s: (s is None, s))
    out = []
    for sd in seeds:
        ts = [t for t in tests if t["seed"] == sd]
        s3, s1 = _peaks(ts)
        br = [t["derived"]["sigma_t_MPa"] for t in ts if t["kind"] == "brazilian"]
        sig_t = float(np.mean(br)) if br else None
        row = {"seed": sd, "points": int(s3.size)}
        lv = env.confinement_levels(s3, s1)[0]
        if lv.size < 2:
            row["skipped"] = f"peaks at {lv.size} confinement level(s), need 2"
            out.append(row)
            continue
        try:
            mc = env.fit_mohr_coulomb(s3, s1, sig_t, include_tension)
            row.update(c_lsq_MPa=mc.c, phi_lsq_deg=mc.phi_deg, mc_r2=mc.r2, mc_rms=mc.rms)
        except lt.DerivationError as e:
            row["mc_error"] = str(e)
        ucs = env.uniaxial_strength(s3, s1)
        try:
            if ucs is not None:
                hb = env.fit_hoek_brown(s3, s1, sigma_ci=ucs, sigma_t=sig_t,
                                        include_tension=include_tension)
            else:
                hb = env.fit_hoek_brown(s3, s1, free_sigma_ci=True, sigma_t=sig_t,
                                        include_tension=include_tension)
            row.update(m_b=hb.m_b, hb_sigma_ci=hb.sigma_ci, hb_r2=hb.r2, hb_rms=hb.rms)
            c_hb, phi_hb = env.hb_equivalent_mc(hb.sigma_ci, hb.m_b, float(np.max(s3)), hb.s)
            row.update(c_MPa=c_hb, phi_deg=phi_hb, sigma3_max_MPa=float(np.max(s3)))
        except lt.DerivationError as e:
            row["hb_error"] = str(e)
        sec = env.secant_friction_angles(s3, s1)
        row["phi_low_deg"] = sec[0][2]
        row["phi_high_deg"] = sec[-1][2]
        out.append(row)
    return out


# ---------------------------------------------------------------------------------- summary

def _first_result(tests, key):
    for t in tests:
        v = t.get("results", {}).get(key)
        if v is not None:
            return v
    return None


def _check(kind, tol, target, value):
    """Acceptance check: rel/abs against target, max/min against tol; None if unknown."""
    if value is None or (kind in ("rel", "abs") and target is None):
        return None
    if kind == "rel":
        return bool(abs(value - target) <= tol * abs(target))
    if kind == "abs":
        return bool(abs(value - target) <= tol)
    if kind == "max":
        return bool(value <= tol)
    if kind == "min":
        return bool(value >= tol)
    raise ValueError(kind)


def summarize(tests, meta=None, set_name=None, include_tension=False):
    """Summary dict of a list of test records: the Results-contract keys ("seeds", "disks",
    "width_mm", "height_mm", "platen_speed_m_s", "sigma_c_MPa", "sigma_t_MPa", "E_GPa",
    "nu", "sigma_ci_MPa", "c_MPa", "phi_deg", "m_b", each statistic {"mean", "sd", "n",
    "values"}), plus per-confinement statistics, the pooled envelope, per-seed envelopes,
    the comparison with doc/parameter-sets.md and the per-test derived values.

    meta: dict that may give disks, width_mm, height_mm, platen_speed_m_s,
    brazilian_speed_m_s, ... (else taken from the RESULT lines of the tests' logs).
    """
    if not tests:
        raise ToolError("no tests to summarize")
    meta = dict(meta or {})
    comp = [t for t in tests if t["kind"] == "compression"]
    ucs = [t for t in comp if _is_uniaxial(t)]
    br = [t for t in tests if t["kind"] == "brazilian"]
    seeds = sorted({t["seed"] for t in tests if t["seed"] is not None})

    disks = meta.get("disks", _first_result(comp, "disks"))
    w = meta.get("width_mm")
    if w is None and _first_result(comp, "width_m") is not None:
        w = 1e3 * _first_result(comp, "width_m")
    h = meta.get("height_mm")
    if h is None and _first_result(comp, "height_m") is not None:
        h = 1e3 * _first_result(comp, "height_m")
    speed = meta.get("platen_speed_m_s", _first_result(comp, "speed_m_s"))

    dv = lambda ts, k: [t["derived"].get(k) for t in ts]    # noqa: E731
    s = {
        "set": set_name or meta.get("set"),
        "seeds": len(seeds) if seeds else max(len(ucs), 1),
        "seed_list": seeds,
        "disks": None if disks is None else int(disks),
        "width_mm": None if w is None else float(w),
        "height_mm": None if h is None else float(h),
        "platen_speed_m_s": None if speed is None else float(speed),
        "sigma_c_MPa": stats(dv(ucs, "peak_MPa")),
        "sigma_t_MPa": stats(dv(br, "sigma_t_MPa")),
        "E_GPa": stats(dv(ucs, "E_GPa")),
        "nu": stats(dv(ucs, "nu")),
        "sigma_ci_MPa": stats(dv(ucs, "sigma_ci_MPa")),
    }
    # the specimens: grain share and floaters (from the genesis records in meta)
    gens = [g for g in (meta.get("genesis") or []) if isinstance(g, dict)]
    shares = [g.get("clumped_share") for g in gens if g.get("clumped_share") is not None]
    s["clumped_share"] = stats(shares)
    fl = [g.get("floaters_frac") if g.get("floaters_frac") is not None else
          (g["floaters"] / g["disks"] if g.get("floaters") is not None and g.get("disks") else None)
          for g in gens]
    fl = [f for f in fl if f is not None]
    s["floaters_max_frac"] = float(max(fl)) if fl else None
    s["E_secant_GPa"] = stats(dv(ucs, "E_secant_GPa"))
    s["nu_secant"] = stats(dv(ucs, "nu_secant"))
    s["sigma_ci_over_sigma_c"] = stats(dv(ucs, "sigma_ci_ratio"))
    s["lateral_strain_80"] = stats(dv(ucs, "lateral_strain_at_level"))
    s["strain_at_peak"] = stats(dv(ucs, "strain_at_peak"))
    # sigma_t / sigma_c per seed when both exist, else the ratio of the means
    ratios = []
    for sd in seeds:
        u = [t["derived"]["peak_MPa"] for t in ucs if t["seed"] == sd]
        b = [t["derived"]["sigma_t_MPa"] for t in br if t["seed"] == sd]
        if u and b:
            ratios.append(np.mean(b) / np.mean(u))
    s["sigma_t_over_sigma_c"] = stats(ratios)
    if not ratios and s["sigma_c_MPa"]["mean"] and s["sigma_t_MPa"]["mean"]:
        s["sigma_t_over_sigma_c"] = {"mean": s["sigma_t_MPa"]["mean"] /
                                     s["sigma_c_MPa"]["mean"], "sd": None, "n": 0,
                                     "values": [], "note": "ratio of the ensemble means"}

    # per-seed envelopes -> c, phi, m_b statistics
    per_seed = seed_envelopes(tests, include_tension)
    s["envelope_per_seed"] = per_seed
    for key in ("c_MPa", "phi_deg", "c_lsq_MPa", "phi_lsq_deg", "m_b", "phi_low_deg",
                "phi_high_deg"):
        s[key] = stats([r.get(key) for r in per_seed])
    s["c_phi_definition"] = ("c_MPa, phi_deg: Mohr-Coulomb equivalent of each seed's Hoek-Brown "
                             "fit over sigma_t..sigma3max (Hoek et al. 2002); c_lsq_MPa, "
                             "phi_lsq_deg: least-squares line through the seed's peaks")
    s["include_tension_in_fits"] = bool(include_tension)

    # pooled envelope over all peaks
    s3, s1 = _peaks(tests)
    s["peaks"] = [[float(a), float(b)] for a, b in zip(s3, s1)]
    try:
        s["envelope_pooled"] = env.fit_envelope(
            s3, s1, sigma_t=s["sigma_t_MPa"]["mean"], include_tension=include_tension,
            sigma_ci=s["sigma_c_MPa"]["mean"]) if env.confinement_levels(s3, s1)[0].size >= 2 \
            else None
    except lt.DerivationError as e:
        s["envelope_pooled"] = {"error": str(e)}
    hbp = (s["envelope_pooled"] or {}).get("hoek_brown")
    if hbp:
        try:
            c_hb, phi_hb = env.hb_equivalent_mc(hbp["sigma_ci"], hbp["m_b"], float(np.max(s3)),
                                                hbp.get("s", 1.0))
            s["envelope_pooled"]["hoek_brown_equivalent_mc"] = {
                "c": c_hb, "phi_deg": phi_hb, "sigma3_max": float(np.max(s3))}
        except lt.DerivationError as e:
            s["envelope_pooled"]["hoek_brown_equivalent_mc"] = {"error": str(e)}
    nl = (s["envelope_pooled"] or {}).get("nonlinearity")
    s["envelope_nonlinear"] = None if nl is None else nl["nonlinear"]

    # per confinement level
    levels = []
    for lv in sorted({t["sigma3_MPa"] for t in comp}):
        ts = [t for t in comp if t["sigma3_MPa"] == lv]
        levels.append({"sigma3_MPa": lv, "n": len(ts),
                       "peak_MPa": stats(dv(ts, "peak_MPa")),
                       "sigma3_at_peak_MPa": stats(dv(ts, "sigma3_at_peak_MPa")),
                       "E_GPa": stats(dv(ts, "E_GPa")), "nu": stats(dv(ts, "nu")),
                       "sigma_ci_MPa": stats(dv(ts, "sigma_ci_MPa")),
                       "lateral_strain_80": stats(dv(ts, "lateral_strain_at_level")),
                       "strain_at_peak": stats(dv(ts, "strain_at_peak"))})
    s["per_confinement"] = levels

    # comparison with doc/parameter-sets.md
    tg = TARGETS.get(s["set"] or "")
    if tg:
        cmp_ = {}
        for key, (kind, tol, against) in tg["acceptance"].items():
            val = (s.get(key) or {}).get("mean")
            target = tg[against].get(key) if against else None
            cmp_[key] = {"model": val, "target": target, "kind": kind, "tolerance": tol,
                         "against": against, "pass": _check(kind, tol, target, val)}
        s["acceptance"] = cmp_
        s["targets"] = {"lab": tg["lab"], "reference": tg["reference"], "notes": tg["notes"]}
    s["tests"] = [{"label": test_label(t), "kind": t["kind"], "seed": t["seed"],
                   "sigma3_MPa": t.get("sigma3_MPa"), "source": t.get("source"),
                   "results": t.get("results") or {},
                   "derived": {k: v for k, v in t["derived"].items()}} for t in tests]
    s["definitions"] = DEFINITIONS
    s["meta"] = meta
    s["tool"] = f"rockdem_tools {__version__}"
    return s


# ------------------------------------------------------------------------------ formatting

def _fmt(v, fmt=".3g"):
    if v is None:
        return "n/a"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    try:
        return format(float(v), fmt)
    except (TypeError, ValueError):
        return str(v)


def _msd(st, fmt):
    if not st or st.get("mean") is None:
        return "n/a"
    sd = st.get("sd")
    n = st.get("n")
    out = _fmt(st["mean"], fmt)
    if sd is not None and n and n > 1:
        out += f" ± {_fmt(sd, fmt)}"
    if n:
        out += f" (n={n})"
    return out


def _target_cell(tg, key, which, fmt):
    if not tg:
        return ""
    d = tg[which]
    v = d.get(key)
    if v is None:
        return ""
    sd = d.get(key + "_sd")
    return _fmt(v, fmt) + (f" ± {_fmt(sd, fmt)}" if sd is not None else "")


def comparison_rows(summary):
    """Rows (label, model, lab, reference, acceptance) for the results table."""
    tg = summary.get("targets")
    acc = summary.get("acceptance", {})
    rows = []
    for key, label, unit, fmt in QUANTITIES:
        st = summary.get(key)
        if not st or st.get("mean") is None and not (tg and (key in tg["lab"] or
                                                            key in tg["reference"])):
            continue
        a = acc.get(key)
        if a is None:
            chk = ""
        else:
            tol = f"{100 * a['tolerance']:g} %" if a["kind"] == "rel" else \
                f"{a['tolerance']:g}{' ' + unit if unit else ''}" if a["kind"] == "abs" else \
                f"{'<=' if a['kind'] == 'max' else '>='} {a['tolerance']:g}"
            chk = ("within " if a["kind"] in ("rel", "abs") else "") + tol + ": " + \
                {True: "PASS", False: "FAIL", None: "n/a"}[a["pass"]]
        rows.append((label + (f" ({unit})" if unit else ""), _msd(st, fmt),
                     _target_cell(tg, key, "lab", fmt), _target_cell(tg, key, "reference", fmt),
                     chk))
    return rows


def format_table(summary):
    """Plain-text table of the results next to the laboratory and reference values."""
    rows = [("quantity", "model (mean ± sd)", "lab", "reference", "acceptance")] + \
        comparison_rows(summary)
    wid = [max(len(r[i]) for r in rows) for i in range(5)]
    lines = ["  ".join(c.ljust(wid[i]) for i, c in enumerate(r)).rstrip() for r in rows]
    lines.insert(1, "  ".join("-" * w for w in wid))
    return "\n".join(lines)


def _md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return out


def markdown(summary, figures=None, title=None, command=None, wall_s=None):
    """The Markdown report text (figures: list of (file name, caption))."""
    s = summary
    L = [f"# {title or 'Calibration report: ' + (s.get('set') or 'lab tests')}", "",
         f"Generated by rockdem_tools {__version__} on {time.strftime('%Y-%m-%d %H:%M:%S')}"
         + (f"; wall time {format_duration(wall_s)}" if wall_s else "") + ".", ""]
    if command:
        L += ["```", command, "```", ""]
    L += ["## Specimen and loading", ""]
    L += _md_table(["seeds", "disks", "specimen W x H (mm)", "platen speed (m/s)"],
                   [(s["seeds"], _fmt(s["disks"]),
                     f"{_fmt(s['width_mm'], '.2f')} x {_fmt(s['height_mm'], '.2f')}",
                     _fmt(s["platen_speed_m_s"], "g"))])
    extra = {k: v for k, v in (s.get("meta") or {}).items()
             if k not in ("disks", "width_mm", "height_mm", "platen_speed_m_s", "set", "genesis")}
    if extra:
        L += ["", "Other settings: " + ", ".join(f"`{k} = {v}`" for k, v in extra.items())]
    gens = [g for g in (s.get("meta") or {}).get("genesis") or [] if isinstance(g, dict)]
    if gens:
        L += ["", "Specimens (genesis): floaters are disks with fewer than 3 contacts, the "
              "vessel's walls counted; grains are clumps of two or more disks.", ""]
        L += _md_table(
            ["seed", "disks", "porosity", "isotropic stress (MPa)", "floaters (%)",
             "disks in grains (%)", "grain diameter (mm)", "clump sizes (disks:count)"],
            [(_fmt(g.get("seed"), ".0f"), _fmt(g.get("disks"), ".0f"),
              _fmt(g.get("porosity"), ".4f"),
              _fmt(g["isotropic_stress_Pa"] * 1e-6 if g.get("isotropic_stress_Pa") is not None
                   else None, ".4f"),
              _fmt(100 * g["floaters_frac"] if g.get("floaters_frac") is not None else None,
                   ".2f"),
              _fmt(100 * g["clumped_share"] if g.get("clumped_share") is not None else None,
                   ".1f"),
              _fmt(1e3 * g["grain_diameter_m"] if g.get("grain_diameter_m") is not None
                   else None, ".3f"),
              str(g.get("clump_histogram", "n/a")).replace(",", ", "))
             for g in gens])
    L += ["", "## Results (ensemble mean ± sd over seeds) and targets", ""]
    L += _md_table(["quantity", "model", "laboratory", "reference model", "acceptance"],
                   comparison_rows(s))
    if s.get("targets", {}).get("notes"):
        L += ["", f"Targets (doc/parameter-sets.md): {s['targets']['notes']}."]
    L += ["", "## Every test", ""]
    rows = []
    for t in s["tests"]:
        d = t["derived"]
        if t["kind"] != "compression":
            continue
        rows.append((t["label"], _fmt(t["sigma3_MPa"], "g"), _fmt(d["peak_MPa"], ".3f"),
                     _fmt(d["strain_at_peak"], ".3e"), _fmt(d.get("E_tangent_GPa"), ".3f"),
                     _fmt(d.get("E_secant_GPa"), ".3f"), _fmt(d.get("nu"), ".3f"),
                     _fmt(d.get("sigma_ci_MPa"), ".2f"), _fmt(d.get("sigma_ci_ratio"), ".2f"),
                     _fmt(d.get("lateral_strain_at_level"), ".2e"),
                     _fmt(d.get("cracks_at_peak"), ".0f"), _fmt(d.get("post_peak"))))
    if rows:
        L += _md_table(["test", "σ3 (MPa)", "peak σ1 (MPa)", "ε_a at peak", "E_t (GPa)",
                        "E_s (GPa)", "ν", "σci (MPa)", "σci/σc", "ε_l at 80 %",
                        "cracks at peak", "post-peak"], rows)
    rows = [(t["label"], _fmt(t["derived"]["diameter_m"] * 1e3, ".2f"),
             _fmt(t["derived"]["Fmax_N_per_m"] / 1e3, ".3f"),
             _fmt(t["derived"]["sigma_t_MPa"], ".3f"),
             _fmt(t["derived"].get("cracks_total_at_peak"), ".0f"),
             _fmt(t["derived"]["post_peak"])) for t in s["tests"] if t["kind"] == "brazilian"]
    if rows:
        L += ["", "Brazilian tests:", ""]
        L += _md_table(["test", "D (mm)", "Fmax (kN/m)", "σt (MPa)", "cracks at peak",
                        "post-peak"], rows)
    if s.get("per_confinement"):
        L += ["", "Per confinement level:", ""]
        L += _md_table(["σ3 (MPa)", "n", "peak σ1 (MPa)", "σ3 measured at peak (MPa)",
                        "E (GPa)", "ν", "σci (MPa)"],
                       [(_fmt(r["sigma3_MPa"], "g"), r["n"], _msd(r["peak_MPa"], ".3f"),
                         _msd(r["sigma3_at_peak_MPa"], ".3f"), _msd(r["E_GPa"], ".3f"),
                         _msd(r["nu"], ".3f"), _msd(r["sigma_ci_MPa"], ".2f"))
                        for r in s["per_confinement"]])
    L += ["", "## Envelope", ""]
    ep = s.get("envelope_pooled")
    if ep and "mohr_coulomb" in ep:
        mc, hb = ep["mohr_coulomb"], ep.get("hoek_brown")
        L.append(f"Pooled fit over all {mc['n']} points"
                 f"{' (Brazilian point included)' if ep['include_tension'] else ''}: "
                 f"Mohr-Coulomb c = {mc['c']:.3f} MPa, φ = {mc['phi_deg']:.2f}°, "
                 f"R² = {mc['r2']:.4f}, rms residual {mc['rms']:.3g} MPa.")
        if hb:
            L.append(f"Hoek-Brown (s = 1, σci = {hb['sigma_ci']:.3f} MPa): m_b = "
                     f"{hb['m_b']:.3f}, R² = {hb['r2']:.4f}, rms residual {hb['rms']:.3g} MPa.")
        hf = ep.get("hoek_brown_free")
        if hf:
            L.append(f"Hoek-Brown with σci free: σci = {hf['sigma_ci']:.3f} MPa, m_b = "
                     f"{hf['m_b']:.3f}, rms {hf['rms']:.3g} MPa.")
        for k, name in (("mohr_coulomb_alt", "Mohr-Coulomb"), ("hoek_brown_alt", "Hoek-Brown")):
            a = ep.get(k)
            if a:
                what = "with" if a["includes_tension"] else "without"
                val = f"c = {a['c']:.3f} MPa, φ = {a['phi_deg']:.2f}°" if "c" in a else \
                    f"m_b = {a['m_b']:.3f}"
                L.append(f"{name} {what} the Brazilian point: {val}, rms {a['rms']:.3g} MPa.")
        nl = ep.get("nonlinearity")
        if nl:
            L.append(f"Non-linearity: secant φ {nl['phi_low_deg']:.1f}° between σ3 = "
                     f"{nl['low_range'][0]:g} and {nl['low_range'][1]:g} MPa, "
                     f"{nl['phi_high_deg']:.1f}° between {nl['high_range'][0]:g} and "
                     f"{nl['high_range'][1]:g} MPa; rms HB / MC = "
                     f"{_fmt(nl.get('rms_ratio_hb_mc'), '.2f')}; non-linear "
                     f"(drop >= {nl['min_drop_deg']:g}°): {_fmt(nl['nonlinear'])}.")
    elif ep and "error" in ep:
        L.append(f"Envelope fit failed: {ep['error']}")
    else:
        L.append("No envelope: compression peaks at fewer than two confinement levels.")
    rows = [(r["seed"], r["points"], _fmt(r.get("c_MPa"), ".3f"), _fmt(r.get("phi_deg"), ".2f"),
             _fmt(r.get("m_b"), ".3f"), _fmt(r.get("phi_low_deg"), ".1f"),
             r.get("skipped") or r.get("mc_error") or r.get("hb_error") or "")
            for r in s.get("envelope_per_seed", [])]
    if rows:
        L += ["", "Per seed:", ""]
        L += _md_table(["seed", "points", "c (MPa)", "φ (°)", "m_b", "φ low (°)", "note"],
                       rows)
    if figures:
        L += ["", "## Plots", ""]
        for name, cap in figures:
            L += [f"{cap}:", "", f"![{cap}]({name})", ""]
    L += ["## Definitions", ""] + [f"- {d}" for d in s.get("definitions", [])] + [""]
    return "\n".join(L)


def _json_default(o):
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, (np.floating,)):
        return float(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (bool, np.bool_)):
        return bool(o)
    raise TypeError(type(o).__name__)


def _clean(o):
    """JSON-safe copy: NaN/inf -> None."""
    if isinstance(o, dict):
        return {k: _clean(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_clean(v) for v in o]
    if isinstance(o, (float, np.floating)):
        return float(o) if math.isfinite(o) else None
    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.bool_):
        return bool(o)
    return o


def _crack_maps(tests, outdir, plots, per_group=1):
    """Crack maps (PNG) of the tests that carry "cracks_file" and "dump" paths: the first
    `per_group` seeds of each test type (uniaxial, each confinement, Brazilian)."""
    from . import io as rio
    figs, done = [], {}
    for t in tests:
        cf, dp = t.get("cracks_file"), t.get("dump")
        if not cf or not dp:
            continue
        key = (t["kind"], t.get("sigma3_MPa"))
        if done.get(key, 0) >= per_group:
            continue
        done[key] = done.get(key, 0) + 1
        snap = rio.read_dump(dp, last_only=True)[-1]
        cr = rio.read_cracks(cf)
        name = "crack_map_" + "".join(c if c.isalnum() else "_" for c in test_label(t)) + ".png"
        plots.plot_crack_map(cr, snap, outdir / name,
                             title=f"{test_label(t)}: {len(cr)} cracks, {len(snap)} disks")
        figs.append((name, f"Crack map, {test_label(t)}"))
    return figs


def write_report(outdir, tests, meta=None, set_name=None, include_tension=False,
                 json_name="summary.json", title=None, command=None, wall_s=None,
                 extra_json=None):
    """Write <outdir>/{json_name, report.md, stress_strain.png, cracks_strain.png,
    envelope.png, brazilian.png, crack_map_*.png (tests with "cracks_file" and "dump")};
    returns the summary dict."""
    from . import plots
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    s = summarize(tests, meta, set_name, include_tension)
    if extra_json:
        s.update(extra_json)
    figs = []
    if any(t["kind"] == "compression" for t in tests):
        plots.plot_stress_strain(tests, outdir / "stress_strain.png")
        figs.append(("stress_strain.png", "Axial stress against axial and lateral strain; "
                     "volumetric strain"))
        if any("cracks_total" in t["series"] for t in tests if t["kind"] == "compression"):
            plots.plot_cracks_vs_strain(tests, outdir / "cracks_strain.png")
            figs.append(("cracks_strain.png", "Crack count against axial strain"))
    ep = s.get("envelope_pooled")
    if s["peaks"]:
        tg = s.get("targets") or {}
        plots.plot_envelope(s["peaks"], outdir / "envelope.png",
                            mc=(ep or {}).get("mohr_coulomb"), hb=(ep or {}).get("hoek_brown"),
                            sigma_t=s["sigma_t_MPa"]["mean"], lab=tg.get("lab"),
                            reference=tg.get("reference"),
                            hb_mc=(ep or {}).get("hoek_brown_equivalent_mc"))
        figs.append(("envelope.png", "Peak-strength envelope: model peaks, least-squares "
                     "Mohr-Coulomb, Hoek-Brown and its Mohr-Coulomb equivalent, laboratory and "
                     "reference model"))
    if any(t["kind"] == "brazilian" for t in tests):
        plots.plot_brazilian(tests, outdir / "brazilian.png")
        figs.append(("brazilian.png", "Brazilian tests: force and cracks against displacement"))
    figs += _crack_maps(tests, outdir, plots)
    s["figures"] = [f for f, _ in figs]
    s = _clean(s)
    (outdir / json_name).write_text(json.dumps(s, indent=2, default=_json_default) + "\n")
    (outdir / "report.md").write_text(markdown(s, figs, title, command, wall_s))
    return s


# ----------------------------------------------------------------------- manifest (CLI)

def load_manifest(path):
    """Tests listed in a JSON or YAML manifest:
        {"set": "sulfaset-clumped", "meta": {...}, "include_tension": false,
         "tests": [{"kind": "compression", "seed": 1, "sigma3_MPa": 0,
                    "series": "ucs/timeseries.txt", "log": "ucs/log.lammps",
                    "cracks_file": "ucs/cracks.txt", "dump": "ucs/final.dump"},
                   {"kind": "brazilian", "seed": 1, "series": "br/timeseries.txt",
                    "diameter_m": 0.03}, ...]}
    Relative paths are relative to the manifest's folder. Returns (tests, dict)."""
    from . import io as rio
    rio._require_file(path, "manifest")
    path = Path(path)
    text = path.read_text()
    try:
        if path.suffix in (".yaml", ".yml"):
            import yaml
            doc = yaml.safe_load(text)
        else:
            doc = json.loads(text)
    except Exception as e:
        raise ToolError(f"manifest '{path}': cannot parse ({e.__class__.__name__}: {e})")
    if not isinstance(doc, dict) or not isinstance(doc.get("tests"), list) or not doc["tests"]:
        raise ToolError(f"manifest '{path}': needs a non-empty 'tests' list")
    tests = []
    for i, e in enumerate(doc["tests"]):
        if not isinstance(e, dict) or "series" not in e or "kind" not in e:
            raise ToolError(f"manifest '{path}': test {i} needs 'kind' and 'series'")
        ser = path.parent / e["series"]
        log = path.parent / e["log"] if e.get("log") else None
        try:
            rec = load_test(e["kind"], ser, seed=e.get("seed"),
                            sigma3_MPa=float(e.get("sigma3_MPa", 0.0)), log=log,
                            diameter=e.get("diameter_m"),
                            thickness=float(e.get("thickness_m", 1.0)), label=e.get("label"))
        except lt.DerivationError as err:
            raise ToolError(f"manifest '{path}': test {i} ({e['series']}): {err}")
        for k in ("cracks_file", "dump"):
            if e.get(k):
                rec[k] = str(path.parent / e[k])
        tests.append(rec)
    return tests, doc


# ---------------------------------------------------------------------------
# the Markdown reports of the other tools (each a function of its summary)


def _fmt_beam(v, spec=".3g"):
    return "n/a" if v is None else format(v, spec)


def beam_markdown(s):
    w = s["load_ratio_window"]
    lines = [f"# Axially compressed beam in four-point bending ({s['set']})", "",
             f"Specimen {s['L_mm']:.1f} x {s['h_mm']:.1f} mm, {s['disks']} disks; load step "
             f"{_fmt_beam(s['load_step_kPa'])} kPa of axial stress every {s['load_step_every']} "
             f"steps; R = {s['ratio_target']}; stop: {s['stop']} after {s['steps']} steps"
             + (f" ({s['seconds']:.0f} s)." if s.get("seconds") else "."), "",
             "| quantity | value |", "|---|---|",
             f"| peak notch stress (required loads, bm_stress) | "
             f"{s['peak_notch_stress_MPa']:.3f} MPa |",
             f"| peak notch stress (measured loads) | {_fmt_beam(s['peak_notch_stress_meas_MPa'], '.3f')} MPa |",
             f"| dilation onset | {_fmt_beam(s['dilation_onset_MPa'], '.3f')} MPa |",
             f"| load ratio mean (steps {w['from_step']}-{w['to_step']}) | {w['mean']:.4f} |",
             f"| load ratio max relative deviation | {100 * w['max_rel_dev']:.2f} % |",
             f"| load ratio rms relative deviation | {100 * w['rms_rel_dev']:.2f} % |",
             f"| deflection at peak, top / bottom | {s['defl_top_at_peak_mm']:.4f} / "
             f"{s['defl_bot_at_peak_mm']:.4f} mm |",
             f"| cracks before peak: tension / shear | {s['tension_cracks_pre_peak']} / "
             f"{s['shear_cracks_pre_peak']} |",
             f"| cracks after peak: tension / shear | {s['tension_cracks_post_peak']} / "
             f"{s['shear_cracks_post_peak']} |", "",
             "Crack counts per stage (A: to 50 % of the peak notch stress, B: 50-90 %, "
             "C: 90 % to peak, D: after the peak):", "",
             "| stage | steps | tension | shear |", "|---|---|---|---|"]
    for k, v in s["stages"].items():
        lines.append(f"| {k} | {v['steps'][0]}-{v['steps'][1]} | {v['tension']} | {v['shear']} |")
    lines += ["", "Circle stresses at the peak (MPa):", "", "| circle | sigma1 | sigma3 |",
              "|---|---|---|"]
    for k, v in s["circles_at_peak"].items():
        lines.append(f"| {k} | {v['sigma1_at_peak_MPa']:.3f} | {v['sigma3_at_peak_MPa']:.3f} |")
    if s.get("envelope"):
        e = s["envelope"]
        lines += ["", f"Envelope drawn on the stress paths: Mohr-Coulomb c = {_fmt_beam(e['c_MPa'])} "
                  f"MPa, phi = {_fmt_beam(e['phi_deg'])} deg from {e['file']}; dilation locus of "
                  "doc/parameter-sets.md sigma1 = a sigma_c + b sigma3 with sigma_c the calibrated "
                  f"uniaxial strength {_fmt_beam(e['sigma_c_MPa'])} MPa."]
    lines.append("")
    for k, v in s.get("figures", {}).items():
        lines.append(f"![{k}]({v})")
    return "\n".join(lines) + "\n"


def _fmt_shear(v, nd=3):
    if v is None:
        return "-"
    if isinstance(v, float):
        return "nan" if math.isnan(v) else f"{v:.{nd}g}"
    return str(v)


def shear_markdown(s):
    from .directshear import STAGES
    runs = s["runs"]
    L = ["# Direct shear box: predictions", ""]
    meta = [f"{k}: {_fmt_shear(s[k]) if isinstance(s[k], float) else s[k]}"
            for k in ("set", "width_mm", "disks", "seed", "platen_speed_m_s", "gap_mm",
                      "platen_mm", "ranks", "wall_seconds") if k in s]
    if meta:
        L += ["- " + "; ".join(meta), ""]
    L += [f"Peak envelope (least squares): **c = {_fmt_shear(s['c_MPa'])} MPa, "
          f"phi = {_fmt_shear(s['phi_deg'])} deg** (r2 = {_fmt_shear(s.get('envelope_r2'))}).", ""]
    if s.get("c_ge_0p1_MPa") is not None and math.isfinite(s["c_ge_0p1_MPa"]):
        L += [f"Over sigma_n >= 0.1 MPa only: c = {_fmt_shear(s['c_ge_0p1_MPa'])} MPa, "
              f"phi = {_fmt_shear(s['phi_ge_0p1_deg'])} deg (r2 = "
              f"{_fmt_shear(s.get('envelope_ge_0p1_r2'))}).", ""]
    L += ["| sigma_n (MPa) | peak tau (MPa) | disp at peak (mm) | dilation at peak (um) | "
          "T/S cracks pre-peak | T/S post-peak | sigma3 at peak (MPa) | stop | s |",
          "|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        L.append(f"| {_fmt_shear(r['sigma_n_MPa'])} | {_fmt_shear(r['peak_shear_MPa'])} | "
                 f"{_fmt_shear(r['shear_disp_at_peak_mm'])} | {_fmt_shear(r['dilation_at_peak_mm'] * 1e3)} | "
                 f"{r['tension_cracks_pre_peak']}/{r['shear_cracks_pre_peak']} | "
                 f"{r['tension_cracks_post_peak']}/{r['shear_cracks_post_peak']} | "
                 f"{_fmt_shear(r['sigma3_at_peak_MPa'])} | {r.get('stopped_by')} | "
                 f"{_fmt_shear(r['seconds'], 4)} |")
    L += ["", "Fracture-set mean orientations (deg, cumulative cracks at the end of each stage; "
          "sets 0-45, 45-90, 90-180) and sigma1 direction at the centre circle:", "",
          "| sigma_n (MPa) | stage | step | shear disp (mm) | cracks T/S | sets (deg) | "
          "sigma1 angle (deg) |", "|---|---|---|---|---|---|---|"]
    for r in runs:
        for st in STAGES:
            cc = r["stage_crack_counts"][st]
            sets = ", ".join(_fmt_shear(v) for v in r["fracture_sets_deg"][st])
            L.append(f"| {_fmt_shear(r['sigma_n_MPa'])} | {st} | {r['stage_steps'][st]} | "
                     f"{_fmt_shear(r['stage_shear_disp_mm'][st])} | {cc['tension']}/{cc['shear']} | "
                     f"{sets} | {_fmt_shear(r['sigma1_angle_deg'][st])} |")
    L += ["", "Normal stress while shearing (platen contact force / W t; target = sigma_n):", "",
          "| sigma_n (MPa) | mean rel. dev | rms rel. dev | max chunk-mean dev (to peak) | "
          "max chunk-mean dev (all) | lower-box reaction at peak (MPa) |",
          "|---|---|---|---|---|---|"]
    for r in runs:
        L.append(f"| {_fmt_shear(r['sigma_n_MPa'])} | {_fmt_shear(r['normal_stress_mean_rel_dev'])} | "
                 f"{_fmt_shear(r['normal_stress_rms_rel_dev'])} | "
                 f"{_fmt_shear(r['normal_stress_chunk_max_rel_dev_to_peak'])} | "
                 f"{_fmt_shear(r['normal_stress_chunk_max_rel_dev'])} | "
                 f"{_fmt_shear(r['box_normal_stress_at_peak_MPa'])} |")
    L += [""]
    for f in s.get("figures", []):
        L.append(f"![{f}]({f})")
    for r in runs:
        for f in r.get("figures", []):
            L.append(f"![{f}]({f})")
    return "\n".join(L) + "\n"


def findings_markdown(par, findings, sweep_seconds=None):
    st = par.get("studies", {})
    lines = ["# Parametric study: why clumps (doc/parameter-sets.md findings 1-9)", "",
             "Generated by `python3 -m rockdem_tools findings` from "
             "`doc/results/parametric.json` (the sweeps of `inputs/sweeps/*.yaml`, run with "
             "`tools/rockdem sweep`) and `doc/results/calibration-ldb-clumped.json`. Each point "
             "is the mean ± sd over the seeds of one specimen per seed; the verdict follows the "
             "rule in its row. The rules were written before the runs; rule 5 was tightened "
             "after them (a 1 % fall of the ratio had counted as 'lower').", ""]
    if st:
        any_s = next(iter(st.values()))
        lines += [f"Specimens {any_s['width_mm']:g} x {any_s['height_mm']:g} mm, compression "
                  f"{any_s['platen_speed_m_s']:g} m/s, Brazilian {any_s['brazilian_speed_m_s']:g} "
                  f"m/s (the reference's speeds; bench/results/quasistatic.json shows 0.2 m/s is "
                  f"not quasi-static for sulfaset-clumped's sigma_c; for ldb-parametric it is "
                  f"within 2 %, see the discussion). Seeds per point: "
                  + ", ".join(f"{k} {v['seeds']}" for k, v in st.items()) + "."]
        if sweep_seconds:
            lines[-1] += (f" Run time of the whole study: {sweep_seconds / 60:.0f} min (2 runs side "
                          f"by side; their use of both cores: bench/results/sweep.json).")
        lines.append("")
    lines += ["| # | finding (reference) | this package | verdict | rule |", "|---|---|---|---|---|"]
    for x in findings:
        lines.append(f"| {x['n']} | {x['claim']} | {x['got']} | {x['verdict']} | {x['rule']} |")
    lines.append("")
    for name, s in st.items():
        lines.append(f"![{name}](parametric/{name}.png)")
    lines.append("")
    return "\n".join(lines)


def fit_markdown(spec, rec):
    from . import runner
    from .fit import PROPERTIES
    L = [f"# Fit {rec['name']}", "",
         f"Targets: `{rec['targets_file']}`; start set `{rec['start']}`; written "
         f"`{rec['params_file']}`; {rec['ensembles']} ensembles, {rec['runs']} LAMMPS runs, "
         f"{rec['wall_s']:.0f} s of wall time (the ensembles, summed), "
         f"{rec['cpu_s']:.0f} CPU-seconds.", "",
         f"## Achieved ({rec['achieved_on']}: {rec['validation_seeds'] or rec['fit_seeds']})",
         "", "| property | mean | SE | target | tolerance | within |", "|---|---|---|---|---|---|"]
    for k, a in rec["achieved"].items():
        if a["mean"] is None:
            continue
        tg = ("-", "-", "(not a target)") if a["target"] is None else \
            (f"{a['target']:g}", f"{a['tol']:.3g}", "yes" if a["within"] else "NO")
        L.append(f"| {PROPERTIES[k][0]} ({PROPERTIES[k][1]}) | {a['mean']:.4g} | "
                 f"{a['se'] or 0:.2g} | " + " | ".join(tg) + " |")
    for k, v in rec.get("also", {}).items():
        L.append(f"| {k} | {v['mean']:.4g} | {v['se'] or 0:.2g} | - | - | (not a target) |"
                 if isinstance(v, dict) else f"| {k} | {v} | | | | |")
    L += ["", "## Fitted micro-parameters", "", "| parameter | start | fitted |", "|---|---|---|"]
    start = runner.read_parameters(spec["start"])
    for p, v in rec["params"].items():
        L.append(f"| {p} | {start[p]:.5g} | {v:.5g} |")
    L += ["", "## Iterations (fit seeds)", "",
          "| k | kind | " + " | ".join(spec["free"]) + " | "
          + " | ".join(spec["targets"]) + " | misfit |",
          "|" + "---|" * (3 + len(spec["free"]) + len(spec["targets"]))]
    for it in rec["iterations"]:
        pv = [it["params"][spec["free"][g]["scales"][0]] for g in spec["free"]]
        L.append(f"| {it['k']} | {it['kind']} | " + " | ".join(f"{v:.4g}" for v in pv) + " | "
                 + " | ".join(f"{it['means'][q]:.4g} +- {it['se'][q] or 0:.2g}"
                              for q in spec["targets"]) + f" | {it['misfit']:.3g} |")
    L += ["", "(free parameters shown by their first scaled micro-parameter)", "",
          "![convergence](convergence.png)", "",
          "The validation ensemble's report with the calibration figures: "
          "[validation/report.md](validation/report.md).", ""]
    return "\n".join(L)
