"""Automatic calibration: from laboratory properties to micro-parameters (doc/fit.md).

A targets file (YAML, `load_spec`) names the start set, the specimen, the tests, the seeds, the
laboratory properties with their tolerances and the free micro-parameters. The search works on
the logarithms x of multipliers of the free parameters (x = 0 is the start set) and on
normalised residuals: rho = ln(mean / target) / ln(1 + tol / target) for the strengths and the
modulus, (mean - target) / tol for phi; |rho| <= 1 is within tolerance (to first order).

What is known cuts the search down. A free parameter with law `stiffness` (Ec and Ebar together)
moves ln E one for one and leaves the strengths; one with law `strength` (the bond strengths and
their spread together) moves the strengths one for one and leaves E. Their Jacobian columns are
taken as known; a `probe` parameter's column (tau/sigma ratio, stamp radius) is measured by one
step of it, made together with a step of the known parameters toward the targets. Then
Levenberg-damped Gauss-Newton steps from the best point so far, each followed by a Broyden update
of the probed columns. Every candidate is one calibration ensemble (`calibrate.calibrate`) on the
same seeds, so that the differences between candidates are not drowned by seed scatter.

The search is a deterministic function of the evaluated ensembles: a killed fit, run again,
replays its log (`iterations.jsonl`) and the finished ensembles (their folders resume) and reaches
the same end point. The best candidate is then run on fresh seeds (validation), and written as
inputs/params/<name>.lmp."""
import datetime
import json
import math
import re
import shutil
import time
from pathlib import Path

import numpy as np

from . import ToolError, __version__, runner

PROPERTIES = {  # key: (label, unit, scale of the residual)
    "sigma_c_MPa": ("UCS sigma_c", "MPa", "log"),
    "sigma_t_MPa": ("Brazilian sigma_t", "MPa", "log"),
    "E_GPa": ("Young's modulus E", "GPa", "log"),
    "c_MPa": ("cohesion c (Hoek-Brown equivalent)", "MPa", "log"),
    "phi_deg": ("friction angle phi (Hoek-Brown equivalent)", "deg", "lin"),
    "phi_low_deg": ("secant friction angle at low confinement", "deg", "lin"),
}
STRENGTHS = ("sigma_c_MPa", "sigma_t_MPa", "c_MPa")
CONTRACT = ("sigma_c_MPa", "sigma_t_MPa", "E_GPa", "c_MPa", "phi_deg")    # always reported
EXTRA = ("sigma_t_over_sigma_c", "m_b", "phi_low_deg", "nu")    # reported beside them
LAWS = ("stiffness", "strength", "probe")
SEARCH_DEFAULTS = {"max_evaluations": 9, "converged": 0.5, "probe_step": 0.2,
                   "max_step": 0.5, "damping": 0.0}
LOG = "iterations.jsonl"
SETTINGS = "fit-settings.json"
VALIDATION = "validation-wall.json"


class FitError(ToolError):
    pass


# --------------------------------------------------------------------------- targets file

def _num(x, where, lo=None, hi=None, positive=False):
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise FitError(f"{where}: {x!r} is not a number")
    if not math.isfinite(v) or (positive and v <= 0) or (lo is not None and v < lo) or \
            (hi is not None and v > hi):
        rng = "> 0" if positive else f"in [{lo}, {hi}]"
        raise FitError(f"{where}: {x!r} must be a finite number {rng}")
    return v


def _seeds(x, where):
    if not isinstance(x, list) or not x or not all(isinstance(s, int) and s > 0 for s in x) \
            or len(set(x)) != len(x):
        raise FitError(f"{where}: needs a list of distinct positive integers, got {x!r}")
    return list(x)


def load_spec(path):
    """The targets file, checked: every error names the file and the key."""
    import yaml
    path = Path(path)
    try:
        doc = yaml.safe_load(path.read_text())
    except OSError as e:
        raise FitError(f"fit: targets file '{path}' cannot be read ({e.strerror})")
    except yaml.YAMLError as e:
        raise FitError(f"fit: targets file '{path}' is not YAML ({e})")
    where = f"targets file '{path}'"
    if not isinstance(doc, dict):
        raise FitError(f"{where}: needs a mapping at the top")
    for key in ("name", "start", "specimen", "seeds", "targets", "free"):
        if key not in doc:
            raise FitError(f"{where}: lacks '{key}'")
    unknown = set(doc) - {"name", "start", "description", "specimen", "tests", "seeds",
                          "targets", "free", "fixed", "search", "results_json", "jobs"}
    if unknown:
        raise FitError(f"{where}: unknown key(s) {', '.join(sorted(unknown))}")
    name = doc["name"]
    if not isinstance(name, str) or not re.fullmatch(r"[a-z0-9][a-z0-9-]*", name):
        raise FitError(f"{where}: name {name!r} must be lower-case letters, digits and '-'")
    known = runner.read_parameters(doc["start"])    # an unknown set: RunError naming the sets
    if name == doc["start"]:
        raise FitError(f"{where}: name must differ from start (the fit writes "
                       f"inputs/params/{name}.lmp)")
    sp = doc["specimen"] or {}
    spec = {"width_m": 1e-3 * _num(sp.get("width_mm"), f"{where}: specimen.width_mm",
                                   positive=True),
            "height_m": 1e-3 * _num(sp.get("height_mm"), f"{where}: specimen.height_mm",
                                    positive=True)}
    ts = doc.get("tests") or {}
    tests = {"sigma3_MPa": [_num(s, f"{where}: tests.sigma3_MPa", lo=0, hi=1e4)
                            for s in ts.get("sigma3_MPa", [0, 2, 3])],
             "platen_speed_m_s": _num(ts.get("platen_speed_m_s", 0.025),
                                      f"{where}: tests.platen_speed_m_s", positive=True),
             "brazilian_speed_m_s": _num(ts.get("brazilian_speed_m_s", 0.05),
                                         f"{where}: tests.brazilian_speed_m_s", positive=True),
             "brazilian_jaws": ts.get("brazilian_jaws", "flat")}
    if 0.0 not in tests["sigma3_MPa"] or len(tests["sigma3_MPa"]) < 2:
        raise FitError(f"{where}: tests.sigma3_MPa needs 0 (UCS) and at least one confinement")
    if tests["brazilian_jaws"] not in ("flat", "curved"):
        raise FitError(f"{where}: tests.brazilian_jaws must be flat or curved")
    seeds = doc["seeds"] or {}
    fit_seeds = _seeds(seeds.get("fit"), f"{where}: seeds.fit")
    val_seeds = _seeds(seeds.get("validation"), f"{where}: seeds.validation")
    if set(fit_seeds) & set(val_seeds):
        raise FitError(f"{where}: seeds.validation must be fresh seeds, not in seeds.fit "
                       f"(both have {sorted(set(fit_seeds) & set(val_seeds))})")
    targets = {}
    for k, t in (doc["targets"] or {}).items():
        w = f"{where}: targets.{k}"
        if k not in PROPERTIES:
            raise FitError(f"{w}: unknown property (known: {', '.join(PROPERTIES)})")
        if not isinstance(t, dict) or "value" not in t:
            raise FitError(f"{w}: needs value and one of sd, tol, rel")
        v = _num(t["value"], f"{w}.value", positive=True)
        given = [x for x in ("sd", "tol", "rel") if x in t]
        if len(given) != 1:
            raise FitError(f"{w}: give exactly one of sd (lab standard deviation), tol "
                           f"(absolute) or rel (fraction of the value), got {given or 'none'}")
        tol = _num(t[given[0]], f"{w}.{given[0]}", positive=True)
        targets[k] = {"value": v, "tol": tol * v if given[0] == "rel" else tol,
                      "given": {given[0]: t[given[0]]}}
    if not targets:
        raise FitError(f"{where}: targets is empty")
    free = {}
    for g, f in (doc["free"] or {}).items():
        w = f"{where}: free.{g}"
        if not isinstance(f, dict) or not isinstance(f.get("scales"), list) or not f["scales"]:
            raise FitError(f"{w}: needs scales (the parameters it multiplies), law and bounds")
        for p in f["scales"]:
            if p not in known or p == "set" or not isinstance(known[p], float) or known[p] <= 0:
                raise FitError(f"{w}: '{p}' is not a positive micro-parameter of set "
                               f"'{doc['start']}'")
        if f.get("law") not in LAWS:
            raise FitError(f"{w}: law must be one of {', '.join(LAWS)}, got {f.get('law')!r}")
        b = f.get("bounds")
        if not isinstance(b, list) or len(b) != 2:
            raise FitError(f"{w}: bounds must be [low, high] multipliers of the start value")
        lo = _num(b[0], f"{w}.bounds", positive=True)
        hi = _num(b[1], f"{w}.bounds", positive=True)
        if not lo < 1 < hi:
            raise FitError(f"{w}: bounds [{lo}, {hi}] must hold the start (1)")
        free[g] = {"scales": list(f["scales"]), "law": f["law"], "bounds": [lo, hi]}
    taken = [p for f in free.values() for p in f["scales"]]
    if len(set(taken)) != len(taken):
        raise FitError(f"{where}: a parameter is scaled by two free groups")
    fixed = doc.get("fixed") or []
    clash = set(fixed) & set(taken)
    if clash:
        raise FitError(f"{where}: {', '.join(sorted(clash))} both fixed and free")
    for p in fixed:
        if p not in known:
            raise FitError(f"{where}: fixed '{p}' is not a micro-parameter of set "
                           f"'{doc['start']}'")
    search = dict(SEARCH_DEFAULTS)
    for k, v in (doc.get("search") or {}).items():
        if k not in SEARCH_DEFAULTS:
            raise FitError(f"{where}: search.{k}: unknown (known: {', '.join(SEARCH_DEFAULTS)})")
        search[k] = _num(v, f"{where}: search.{k}", lo=0, hi=1e3)
    search["max_evaluations"] = int(search["max_evaluations"])
    if search["max_evaluations"] < 1 + sum(f["law"] == "probe" for f in free.values()):
        raise FitError(f"{where}: search.max_evaluations must allow the start and one probe "
                       "per probed parameter")
    return {"name": name, "start": doc["start"], "description": doc.get("description", ""),
            "specimen": spec, "tests": tests, "seeds": {"fit": fit_seeds,
                                                         "validation": val_seeds},
            "targets": targets, "free": free, "fixed": fixed, "search": search,
            "results_json": doc.get("results_json") or f"fit-{name}.json",
            "jobs": int(doc.get("jobs", 2)), "source": str(path), "yaml": doc}


# --------------------------------------------------------------------------- the search

def residuals(spec, means):
    """Normalised residual per target (order of spec['targets'])."""
    r = []
    for k, t in spec["targets"].items():
        m = means[k]
        if m is None or not math.isfinite(m) or (PROPERTIES[k][2] == "log" and m <= 0):
            raise FitError(f"fit: the ensemble gave no {k} ({m})")
        if PROPERTIES[k][2] == "log":
            r.append(math.log(m / t["value"]) / math.log1p(t["tol"] / t["value"]))
        else:
            r.append((m - t["value"]) / t["tol"])
    return np.array(r)


def prior_jacobian(spec):
    """d rho / d x for the known laws; zero columns for the probed parameters."""
    keys, groups = list(spec["targets"]), list(spec["free"])
    J = np.zeros((len(keys), len(groups)))
    for j, g in enumerate(groups):
        law = spec["free"][g]["law"]
        for i, k in enumerate(keys):
            if PROPERTIES[k][2] != "log":
                continue
            t = spec["targets"][k]
            unit = 1.0 / math.log1p(t["tol"] / t["value"])
            if (law == "stiffness" and k == "E_GPa") or (law == "strength" and k in STRENGTHS):
                J[i, j] = unit
    return J


def _bounds(spec):
    lo = np.array([math.log(f["bounds"][0]) for f in spec["free"].values()])
    hi = np.array([math.log(f["bounds"][1]) for f in spec["free"].values()])
    return lo, hi


def _step(J, r, cols, damping, max_step):
    """Least-squares step on the columns cols (Levenberg damping), capped per component."""
    d = np.zeros(J.shape[1])
    if not cols:
        return d
    A = J[:, cols]
    n = len(cols)
    M = A.T @ A + damping * np.diag(np.maximum(np.diag(A.T @ A), 1e-12)) + 1e-12 * np.eye(n)
    d[cols] = np.linalg.solve(M, -A.T @ r)
    big = np.max(np.abs(d))
    if big > max_step:
        d *= max_step / big
    return d


def within(spec, means, frac=1.0):
    return all(abs(means[k] - t["value"]) <= frac * t["tol"] for k, t in spec["targets"].items())


def misfit(r):
    return float(np.sum(np.asarray(r) ** 2))


def search(spec, evaluate, log=None):
    """Run the search; evaluate(k, x, kind) returns the ensemble means {property: value} of
    candidate k at log-multipliers x. log(record) receives every iteration. Returns the
    history and the index of the best candidate. Deterministic in the evaluated means."""
    s = spec["search"]
    groups = list(spec["free"])
    probes = [j for j, g in enumerate(groups) if spec["free"][g]["law"] == "probe"]
    known = [j for j in range(len(groups)) if j not in probes]
    lo, hi = _bounds(spec)
    J = prior_jacobian(spec)
    hist = []

    def run(x, kind, ref):
        k = len(hist)
        means = evaluate(k, x, kind)
        r = residuals(spec, means)
        rec = {"k": k, "kind": kind, "ref": ref, "x": [float(v) for v in x],
               "means": means, "rho": [float(v) for v in r], "misfit": misfit(r),
               "within": within(spec, means), "converged": within(spec, means, s["converged"])}
        hist.append(rec)
        if log:
            log(rec, J)
        return rec

    def best():
        return min(hist, key=lambda h: h["misfit"])

    run(np.zeros(len(groups)), "start", None)
    damping = s["damping"]
    for j in probes:
        if best()["converged"] or len(hist) >= s["max_evaluations"]:
            break
        b = best()
        xb, rb = np.array(b["x"]), np.array(b["rho"])
        d = _step(J, rb, known, damping, s["max_step"])
        h = s["probe_step"] if xb[j] + s["probe_step"] <= hi[j] else -s["probe_step"]
        d[j] = h
        x = np.clip(xb + d, lo, hi)
        rec = run(x, f"probe {groups[j]}", b["k"])
        _broyden(J, np.array(rec["x"]) - xb, np.array(rec["rho"]) - rb, probes)
    while not best()["converged"] and len(hist) < s["max_evaluations"]:
        b = best()
        xb, rb = np.array(b["x"]), np.array(b["rho"])
        d = _step(J, rb, list(range(len(groups))), damping, s["max_step"])
        x = np.clip(xb + d, lo, hi)
        if np.max(np.abs(x - xb)) < 1e-3:
            break    # the step is stuck at a bound or the model's optimum: no candidate left
        rec = run(x, "gauss-newton", b["k"])
        _broyden(J, np.array(rec["x"]) - xb, np.array(rec["rho"]) - rb, probes)
        # a worse candidate shortens the next step (damping), a better one lengthens it
        damping = max(damping * 0.5, 0.0) if rec["misfit"] < b["misfit"] else \
            max(4 * damping, 0.5)
    return hist, best()["k"]


def _broyden(J, dx, dr, cols):
    """Broyden's update of the columns cols (the probed ones) from one step dx -> dr."""
    if not cols:
        return
    du = np.zeros_like(dx)
    du[cols] = dx[cols]
    n2 = float(du @ du)
    if n2 < 1e-12:
        return
    J += np.outer(dr - J @ dx, du) / n2


# --------------------------------------------------------------------------- parameters

def params_at(spec, x):
    """The micro-parameters {name: value} at log-multipliers x (5 significant digits: the
    values the decks get are the values the fitted file shows)."""
    start = runner.read_parameters(spec["start"])
    out = {}
    for xi, f in zip(x, spec["free"].values()):
        for p in f["scales"]:
            out[p] = float(f"{start[p] * math.exp(xi):.5g}")
    return out


def write_params(spec, params, path, provenance):
    """inputs/params/<name>.lmp: the start set's file with the fitted values and a header."""
    src = runner.PARAMS / f"{spec['start']}.lmp"
    lines = [f"# ROCKDEM parameter set {spec['name']}: fitted by `tools/rockdem fit "
             f"{provenance['targets_file']}` on {provenance['date']}"]
    lines += [f"# {line}" for line in provenance["lines"]]
    lines.append("# Read by the decks (include; index variables, so -var on the command line "
                 "overrides them)")
    lines.append("# and by rockdem_tools (lines \"variable NAME index VALUE\").")
    for line in src.read_text().splitlines():
        m = re.match(r"(\s*variable\s+p_(\w+)\s+index\s+)(\S+)(.*)", line)
        if not m:
            continue
        name, rest = m.group(2), m.group(4)
        if name == "set":
            lines.append(f"{m.group(1)}{spec['name']}")
        elif name in params:
            lines.append(f"{m.group(1)}{params[name]:.5g}{rest}".rstrip() + "  (fitted)")
        else:
            lines.append(line)
    Path(path).write_text("\n".join(lines) + "\n")


# --------------------------------------------------------------------------- running

def _ensemble(spec, seeds, out, params=None, pset=None, title=None):
    from . import calibrate
    t = spec["tests"]
    summary, wall = calibrate.calibrate(
        pset or spec["start"], seeds, spec["specimen"]["width_m"], spec["specimen"]["height_m"],
        out, sigma3s=[s * 1e6 for s in t["sigma3_MPa"]], speed=t["platen_speed_m_s"],
        braz_speed=t["brazilian_speed_m_s"], jobs=spec["jobs"], json_name="summary.json",
        title=title, resume=True, jaws=t["brazilian_jaws"], params=params)
    return summary, wall


def _stats(summary):
    out = {}
    for k in list(PROPERTIES) + list(EXTRA):
        v = summary.get(k) or {}
        n = v.get("n") or 0
        out[k] = {"mean": v.get("mean"), "se": (v.get("sd") or 0.0) / math.sqrt(n) if n else None}
    return out


def _guard(out, spec, force):
    f = out / SETTINGS
    # max_evaluations only says when to stop: a fit may go on with more, or end with fewer
    settings = json.loads(json.dumps({k: spec[k] for k in
                                      ("name", "start", "specimen", "tests", "seeds", "targets",
                                       "free")}))
    settings["search"] = {k: v for k, v in spec["search"].items() if k != "max_evaluations"}
    if f.exists():
        old = json.loads(f.read_text())
        if old != settings:
            if not force:
                what = ", ".join(k for k in settings if old.get(k) != settings.get(k))
                raise FitError(f"fit: {out} holds a fit of other settings ({what} differ); "
                               "choose another --outdir, or --force to replace it")
            print(f"fit: replacing the fit of other settings in {out}", flush=True)
            shutil.rmtree(out)
    elif out.exists() and any(out.iterdir()):
        if not force:
            raise FitError(f"fit: {out} is not empty and holds no fit; choose another --outdir, "
                           "or --force to replace it")
        shutil.rmtree(out)
    out.mkdir(parents=True, exist_ok=True)
    f.write_text(json.dumps(settings, indent=1) + "\n")


def fit(spec, out, force=False, params_dir=None, results_dir=None, evaluate=None,
        validate=True):
    """Fit spec in out/ (resumes a killed fit of the same settings), validate the best candidate
    on the fresh seeds, write inputs/params/<name>.lmp, out/fit.json, out/report.md,
    out/convergence.png, and results_dir/<results_json> when results_dir is given. evaluate: a
    stand-in for the ensembles (tests); returns the fit record."""
    out = Path(out)
    _guard(out, spec, force)
    t0 = time.time()
    logged = {}
    if (out / LOG).exists():
        for line in (out / LOG).read_text().splitlines():
            if line.strip():
                rec = json.loads(line)
                logged[rec["k"]] = rec
    runs = {"ensembles": 0, "lammps_runs": 0, "cpu_s": 0.0, "wall_s": 0.0}
    ntests = len(spec["tests"]["sigma3_MPa"]) + 1

    def ensemble_means(k, x, kind):
        p = params_at(spec, x)
        old = logged.get(k)
        if old is not None and old.get("params") == p:
            for key in runs:
                runs[key] += old.get("cost", {}).get(key, 0)
            return {q: old["means"][q] for q in spec["targets"]}
        print(f"fit {spec['name']}: candidate {k} ({kind}): "
              + ", ".join(f"{n} {v:.4g}" for n, v in p.items()), flush=True)
        if evaluate is not None:
            stats = evaluate(k, x, p)
            cost = {"ensembles": 1, "lammps_runs": 0, "cpu_s": 0.0, "wall_s": 0.0}
        else:
            summary, wall = _ensemble(spec, spec["seeds"]["fit"], out / f"candidate{k:02d}", p,
                                   title=f"fit {spec['name']}: candidate {k} ({kind})")
            stats = _stats(summary)
            cost = {"ensembles": 1, "lammps_runs": len(spec["seeds"]["fit"]) * (ntests + 1),
                    "cpu_s": float(summary.get("meta", {}).get("cpu_s") or 0.0),
                    "wall_s": wall}
        for key in runs:
            runs[key] += cost[key]
        pending[k] = {"params": p, "stats": stats, "cost": cost}
        return {q: stats[q]["mean"] for q in spec["targets"]}

    pending = {}
    keep = []

    def log(rec, J):
        k = rec["k"]
        extra = pending.pop(k, None)
        if extra is None:    # replayed from the log
            rec.update({x: logged[k][x] for x in ("params", "stats", "cost")})
        else:
            rec.update(extra)
        rec["jacobian"] = J.tolist()
        keep.append(rec)
        with open(out / LOG, "w") as f:
            for r in keep:
                f.write(json.dumps(r) + "\n")
        print(f"fit {spec['name']}: candidate {k}: misfit {rec['misfit']:.3g}; "
              + ", ".join(f"{q} {rec['means'][q]:.4g}" for q in spec["targets"]), flush=True)

    hist, kbest = search(spec, ensemble_means, log)
    best = keep[kbest]
    name = spec["name"]
    params_dir = Path(params_dir) if params_dir else runner.PARAMS
    params_dir.mkdir(parents=True, exist_ok=True)
    pfile = params_dir / f"{name}.lmp"
    date = datetime.date.today().isoformat()
    prov = {"targets_file": spec["source"], "date": date, "lines": [
        f"Start: set {spec['start']}; free: "
        + ", ".join(f"{g} ({'/'.join(f['scales'])}, {f['law']})" for g, f in spec["free"].items()),
        f"Fit seeds {spec['seeds']['fit']}, {len(hist)} candidates, best candidate {kbest}; "
        f"validation seeds {spec['seeds']['validation']} (report: fit.json of the fit folder)",
        f"Specimen {spec['specimen']['width_m'] * 1e3:g} x {spec['specimen']['height_m'] * 1e3:g}"
        f" mm, sigma3 {spec['tests']['sigma3_MPa']} MPa, platen "
        f"{spec['tests']['platen_speed_m_s']:g} m/s, Brazilian "
        f"{spec['tests']['brazilian_speed_m_s']:g} m/s ({spec['tests']['brazilian_jaws']})",
        "Targets: " + ", ".join(f"{k} {t['value']:g} +- {t['tol']:.3g}"
                                for k, t in spec["targets"].items())]}
    write_params(spec, best["params"], pfile, prov)
    val, val_wall, val_cpu, nonlinear = None, 0.0, 0.0, None
    if validate:
        print(f"fit {name}: validation of candidate {kbest} on seeds "
              f"{spec['seeds']['validation']}", flush=True)
        if evaluate is not None:
            val = evaluate("validation", np.array(best["x"]), best["params"])
        else:
            # the shipped file itself when it is where the decks read sets, else the overrides
            by_file = params_dir == runner.PARAMS
            vfile = out / VALIDATION
            done = json.loads(vfile.read_text()) if vfile.exists() else {}
            summary, wall = _ensemble(spec, spec["seeds"]["validation"], out / "validation",
                                      pset=name if by_file else None,
                                      params=None if by_file else best["params"],
                                      title=f"fitted set {name}: fresh seeds")
            # a call that found the validation finished keeps the first call's wall time
            val_wall = done["wall_s"] if done.get("params") == best["params"] else wall
            vfile.write_text(json.dumps({"params": best["params"], "wall_s": val_wall}) + "\n")
            val = _stats(summary)
            val_cpu = float(summary.get("meta", {}).get("cpu_s") or 0.0)
            nonlinear = summary.get("envelope_nonlinear")
    achieved, src = {}, val if val is not None else best["stats"]
    for k in list(CONTRACT) + [q for q in spec["targets"] if q not in CONTRACT]:
        t = spec["targets"].get(k)
        m, se = (src.get(k) or {}).get("mean"), (src.get(k) or {}).get("se")
        achieved[k] = {"mean": m, "se": se, "target": t["value"] if t else None,
                       "tol": t["tol"] if t else None,
                       "within": None if t is None else
                       bool(m is not None and abs(m - t["value"]) <= t["tol"])}
    also = {k: src.get(k) for k in EXTRA if src.get(k)}
    if nonlinear is not None:
        also["envelope_nonlinear"] = nonlinear
    rec = {"name": name, "targets": spec["yaml"], "targets_file": spec["source"],
           "start": spec["start"], "params": best["params"],
           "params_file": str(pfile.relative_to(runner.ROOT)) if pfile.is_relative_to(
               runner.ROOT) else str(pfile),
           "achieved": achieved,
           "achieved_on": "validation seeds" if val is not None else "fit seeds",
           "also": also,
           "validation_seeds": spec["seeds"]["validation"] if val is not None else [],
           "fit_seeds": spec["seeds"]["fit"], "best_candidate": kbest,
           "iterations": [{q: r[q] for q in ("k", "kind", "ref", "params", "means", "rho",
                                             "misfit", "within")}
                          | {"se": {q: r["stats"][q]["se"] for q in spec["targets"]}}
                          for r in keep],
           "runs": runs["lammps_runs"] + (len(spec["seeds"]["validation"]) * (ntests + 1)
                                          if val is not None and evaluate is None else 0),
           "ensembles": len(keep) + (1 if val is not None else 0),
           "cpu_s": runs["cpu_s"] + val_cpu, "wall_s": runs["wall_s"] + val_wall,
           "wall_s_note": "the ensembles' wall times (search and validation) summed; an "
                          "ensemble resumed after a kill counts its last call",
           "wall_s_this_call": time.time() - t0,
           "date": date, "tool": f"rockdem_tools {__version__}"}
    (out / "fit.json").write_text(json.dumps(rec, indent=1) + "\n")
    plot_convergence(spec, keep, out / "convergence.png")
    from .report import fit_markdown
    (out / "report.md").write_text(fit_markdown(spec, rec))
    if results_dir:
        Path(results_dir).mkdir(parents=True, exist_ok=True)
        (Path(results_dir) / spec["results_json"]).write_text(json.dumps(rec, indent=1) + "\n")
    return rec


# --------------------------------------------------------------------------- outputs

def plot_convergence(spec, hist, path):
    from .plots import plot_fit_convergence
    plot_fit_convergence(hist, list(spec["targets"]), path,
                         title=f"fit {spec['name']}: candidates on seeds {spec['seeds']['fit']}")


