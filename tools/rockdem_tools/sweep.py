"""Parametric sweeps with ensembles of seeds (the reference's sensitivity study).

A sweep file (YAML or JSON) names a base parameter set, one varied parameter and its values,
the tests and the seeds per point:

    study: friction                 # name (the key in parametric.json)
    base: ldb-parametric            # inputs/params/<base>.lmp
    parameter: mu                   # label of the varied parameter
    values: [0.0, 0.3, 0.6, 0.9]
    vars: {p_mu: "{v}"}             # -var settings per point, "{v}" = the value; a mapping
                                    # {value: setting} gives each point its own setting
    genesis_vars: {}                # extra -var for genesis only (same templating)
    test_vars: {}                   # extra -var for the test decks only
    tests: [ucs, brazilian]         # and/or biaxial:<sigma3 MPa>
    seeds: 10                       # a count (1..N) or a list
    width_mm: 30
    height_mm: 60
    speed_m_s: 0.2                  # compression platen speed (total)
    braz_speed_m_s: 0.05

Every (value, seed) run lives in <out>/<study>/<value>/seed<k>/ and ends with a run.json;
each step of it (genesis, each test) leaves its own done-marker, so an interrupted sweep,
started again with the same command, redoes nothing that finished. Runs go side by side
(jobs, default 2 = both cores), each a single-rank LAMMPS.
"""
import hashlib
import json
import os
import re
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from . import ToolError, cracks, report, runner
from . import io as rio

DEFAULTS = {"tests": ["ucs", "brazilian"], "seeds": 10, "width_mm": 30.0, "height_mm": 60.0,
            "speed_m_s": 0.2, "braz_speed_m_s": 0.05, "vars": {}, "genesis_vars": {},
            "test_vars": {}}
QUANTITIES = ("ratio_t_c", "lateral_strain_80", "sigma_c_MPa", "sigma_t_MPa", "E_GPa", "nu",
              "braz_crack_origin_r")


def load_spec(path):
    path = Path(path)
    if not path.exists():
        raise ToolError(f"sweep file '{path}' not found")
    text = path.read_text()
    if path.suffix == ".json":
        try:
            spec = json.loads(text)
        except ValueError as e:
            raise ToolError(f"sweep file '{path}' is not valid JSON: {e}") from None
    else:
        import yaml
        try:
            spec = yaml.safe_load(text)
        except yaml.YAMLError as e:
            raise ToolError(f"sweep file '{path}' is not valid YAML: "
                            f"{' '.join(str(e).split())}") from None
    if not isinstance(spec, dict):
        raise ToolError(f"sweep file '{path}': expected a mapping of keys, got {type(spec).__name__}")
    return check_spec(spec, str(path))


def check_spec(spec, where="sweep"):
    missing = [k for k in ("study", "base", "parameter", "values") if k not in spec]
    if missing:
        raise ToolError(f"{where}: missing key(s) {', '.join(missing)}")
    unknown = set(spec) - set(DEFAULTS) - {"study", "base", "parameter", "values", "notes"}
    if unknown:
        raise ToolError(f"{where}: unknown key(s) {', '.join(sorted(unknown))}")
    s = dict(DEFAULTS, **spec)
    try:
        runner.read_parameters(s["base"])
    except runner.RunError as e:
        raise ToolError(f"{where}: {e}") from None
    if not re.fullmatch(r"[A-Za-z0-9_.-]+", str(s["study"])):
        raise ToolError(f"{where}: study name '{s['study']}' must be letters, digits, _ . -")
    if not isinstance(s["values"], list) or not s["values"]:
        raise ToolError(f"{where}: values must be a non-empty list")
    seeds = s["seeds"]
    if isinstance(seeds, int):
        if seeds < 1:
            raise ToolError(f"{where}: seeds must be >= 1, got {seeds}")
        s["seeds"] = list(range(1, seeds + 1))
    elif not (isinstance(seeds, list) and seeds and all(isinstance(k, int) and k > 0 for k in seeds)):
        raise ToolError(f"{where}: seeds must be a count or a list of positive integers")
    tests = []
    for t in s["tests"]:
        m = re.fullmatch(r"biaxial:([0-9.eE+-]+)", str(t))
        if t in ("ucs", "brazilian"):
            tests.append((t, 0.0))
        elif m:
            tests.append(("biaxial", float(m.group(1)) * 1e6))
        else:
            raise ToolError(f"{where}: unknown test '{t}' (ucs, brazilian, biaxial:<MPa>)")
    if ("ucs", 0.0) not in tests:
        raise ToolError(f"{where}: the tests must include ucs (sigma_t/sigma_c and the lateral "
                        "strain are read from it)")
    s["_tests"] = tests
    for k in ("vars", "genesis_vars", "test_vars"):
        if not isinstance(s[k], dict):
            raise ToolError(f"{where}: {k} must be a mapping of -var names to values")
        for name, val in s[k].items():
            if isinstance(val, dict):
                lost = [v for v in s["values"] if _lookup(val, v) is None]
                if lost:
                    raise ToolError(f"{where}: {k}.{name} gives no setting for value(s) "
                                    f"{', '.join(map(str, lost))}")
    for k in ("width_mm", "height_mm", "speed_m_s", "braz_speed_m_s"):
        if not float(s[k]) > 0:
            raise ToolError(f"{where}: {k} must be > 0, got {s[k]}")
    return s


def _lookup(mapping, v):
    """The setting of value v in a {value: setting} mapping (keys compared as numbers where
    they are numbers, as YAML reads 1.0e-3 and 0.001 alike), else None."""
    for key, val in mapping.items():
        if key == v or str(key) == str(v):
            return val
        try:
            if float(key) == float(v):
                return val
        except (TypeError, ValueError):
            pass
    return None


def _fill(template, v):
    return {k: str(_lookup(val, v) if isinstance(val, dict) else val).replace("{v}", str(v))
            for k, val in template.items()}


def value_label(v):
    return re.sub(r"[^A-Za-z0-9_.-]", "_", str(v))


def _done(marker):
    try:
        return json.loads(Path(marker).read_text())
    except (OSError, ValueError):
        return None


def _write_atomic(path, obj):
    path = Path(path)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(obj, indent=1, default=report._json_default) + "\n")
    os.replace(tmp, path)


_locks = {}
_locks_guard = threading.Lock()
_print_guard = threading.Lock()


def say(msg):
    """One whole line per message: print() from two threads interleaves its pieces."""
    with _print_guard:
        sys.stdout.write(msg + "\n")
        sys.stdout.flush()


def _lock(path):
    with _locks_guard:
        return _locks.setdefault(str(path), threading.Lock())


def point_key(spec, value, seed):
    """Everything that shapes one (value, seed) run: the settings, the parameter set's values
    and the decks (with what they include). A finished run is reused only under the same key."""
    common = _fill(spec["vars"], value)
    key = {"base": spec["base"], "value": value, "seed": seed,
           "genesis_vars": dict(common, **_fill(spec["genesis_vars"], value)),
           "test_vars": dict(common, **_fill(spec["test_vars"], value)),
           "W": spec["width_mm"] * 1e-3, "H": spec["height_mm"] * 1e-3,
           "speed": spec["speed_m_s"], "braz_speed": spec["braz_speed_m_s"],
           "tests": spec["_tests"], "params": runner.read_parameters(spec["base"]),
           "decks": {d: runner.deck_hash(d) for d in
                     ("genesis.lmp", "compression.lmp", "brazilian.lmp")}}
    return json.loads(json.dumps(key))


def _current(path, key):
    """The record at path if it was made under key, else None (a stale run is redone)."""
    rec = _done(path)
    return rec if rec and rec.get("key") == key else None


def run_point(spec, value, seed, out, quiet=True, log=say, specimen_root=None):
    """One (value, seed) run: genesis, then the tests; each step skipped when its marker says
    it finished with the same settings. Returns the per-run record (also in run.json)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    key = point_key(spec, value, seed)
    gvars, tvars, W, H = key["genesis_vars"], key["test_vars"], key["W"], key["H"]
    final = out / "run.json"
    prev = _current(final, key)
    if prev:
        return _refreshed(final, prev)
    gkey = {k: key[k] for k in ("base", "seed", "genesis_vars", "W", "H", "params")}
    gkey["decks"] = key["decks"]["genesis.lmp"]
    # specimens are shared by every point (of any study) with the same genesis settings:
    # <sweep out>/specimens/<hash of the settings>/seed<k>
    h = hashlib.sha1(json.dumps(dict(gkey, seed=None), sort_keys=True).encode()).hexdigest()[:10]
    sdir = Path(specimen_root or out.parent) / "specimens" / h / f"seed{seed}"
    with _lock(sdir):
        g = _done(sdir / "genesis.done")
        if not (g and g.get("key") == json.loads(json.dumps(gkey))):
            log(f"  genesis {spec['study']} {spec['parameter']}={value} seed {seed}")
            g = runner.run_deck("genesis.lmp", dict({"set": spec["base"], "W": W, "H": H,
                                                     "seed": seed, "out": sdir}, **gvars),
                                sdir, "genesis.log", quiet=quiet,
                                label=f"genesis {spec['study']}={value} seed {seed}")
            g = {"key": gkey, "results": g}
            _write_atomic(sdir / "genesis.done", g)
    tests = {}
    for kind, s3 in spec["_tests"]:
        name = kind if kind != "biaxial" else f"biaxial-{s3 / 1e6:g}MPa"
        d = out / name
        tkey = dict(gkey, kind=kind, sigma3=s3, test_vars=tvars,
                    speed=spec["speed_m_s"] if kind != "brazilian" else spec["braz_speed_m_s"],
                    test_decks=key["decks"]["brazilian.lmp" if kind == "brazilian"
                                            else "compression.lmp"])
        t = _done(d / "test.done")
        if not (t and t.get("key") == json.loads(json.dumps(tkey))):
            d.mkdir(parents=True, exist_ok=True)
            rigid = sdir / "clumps.rigid"
            if rigid.exists():
                (d / "clumps.rigid").write_bytes(rigid.read_bytes())
            v = dict({"set": spec["base"], "spec": sdir / "specimen.restart", "out": d,
                      "speed": tkey["speed"]}, **tvars)
            if kind == "brazilian":
                deck = "brazilian.lmp"
            else:
                deck = "compression.lmp"
                v["sigma3"] = s3
            log(f"  {name} {spec['study']} {spec['parameter']}={value} seed {seed}")
            r = runner.run_deck(deck, v, d, quiet=quiet,
                                label=f"{name} {spec['study']}={value} seed {seed}")
            t = {"key": tkey, "results": r}
            _write_atomic(d / "test.done", t)
        tests[name] = {"dir": str(d), "kind": kind, "sigma3": s3, "results": t["results"]}
    rec = {"key": key, "study": spec["study"], "value": value, "seed": seed,
           "genesis": g["results"], "tests": tests, "derived": derive_point(tests)}
    _write_atomic(final, rec)
    return rec


def crack_origin(d, diameter, n=5):
    """cracks.origin_radius of the Brazilian run in folder d: the median distance of its first
    n cracks from the disk's centre over the radius (the centre from the deck's RESULT lines,
    or from its logged xc, yc for runs older than those lines). None without cracks."""
    d = Path(d)
    res = rio.read_results(d / "log.lammps")
    c = (res.get("disk_centre_x_m"), res.get("disk_centre_y_m"))
    if None in c:
        c = (rio.logged_value(d / "log.lammps", "xc"), rio.logged_value(d / "log.lammps", "yc"))
    if None in c or not (d / "cracks.txt").exists():
        return None
    return cracks.origin_radius(rio.read_cracks(d / "cracks.txt"), c, 0.5 * diameter, n)


def derive_point(tests):
    """sigma_c, E, nu, lateral strain at 80 % of peak (UCS), sigma_t (Brazilian), ratio."""
    out = {q: None for q in QUANTITIES}
    notes = []
    u = tests.get("ucs")
    if u:
        d = Path(u["dir"])
        try:
            rec = report.load_test("compression", d / "timeseries.txt", log=d / "log.lammps")
            dv = rec["derived"]
            out["sigma_c_MPa"] = dv["peak_MPa"]
            out["E_GPa"] = dv.get("E_GPa")
            out["nu"] = dv.get("nu")
            out["lateral_strain_80"] = dv.get("lateral_strain_at_level")
        except ToolError as e:
            notes.append(f"ucs: {e}")
    b = tests.get("brazilian")
    if b:
        d = Path(b["dir"])
        try:
            rec = report.load_test("brazilian", d / "timeseries.txt", log=d / "log.lammps")
            out["sigma_t_MPa"] = rec["derived"].get("sigma_t_MPa")
            out["braz_crack_origin_r"] = crack_origin(d, rec["derived"]["diameter_m"])
        except ToolError as e:
            notes.append(f"brazilian: {e}")
    if out["sigma_c_MPa"] and out["sigma_t_MPa"] is not None:
        out["ratio_t_c"] = out["sigma_t_MPa"] / out["sigma_c_MPa"]
    for k, t in tests.items():
        if k.startswith("biaxial"):
            d = Path(t["dir"])
            try:
                rec = report.load_test("compression", d / "timeseries.txt", log=d / "log.lammps")
                out[f"peak_{k}_MPa"] = rec["derived"]["peak_MPa"]
            except ToolError as e:
                notes.append(f"{k}: {e}")
    out["notes"] = notes
    return out


def summarize(spec, records):
    """The parametric.json entry of one study: mean and sd over the seeds per value."""
    entry = {"parameter": spec["parameter"], "values": list(spec["values"]),
             "seeds": len(spec["seeds"]), "base": spec["base"],
             "width_mm": spec["width_mm"], "height_mm": spec["height_mm"],
             "platen_speed_m_s": spec["speed_m_s"], "brazilian_speed_m_s": spec["braz_speed_m_s"]}
    extra = sorted({k for r in records for k in r["derived"] if k.startswith("peak_biaxial")})
    for q in list(QUANTITIES) + extra:
        means, sds, ns = [], [], []
        for v in spec["values"]:
            st = report.stats([r["derived"].get(q) for r in records if r["value"] == v])
            means.append(st["mean"])
            sds.append(st["sd"])
            ns.append(st["n"])
        entry[q] = {"mean": means, "sd": sds, "n": ns}
    entry["disks"] = {"mean": [report.stats([r["genesis"].get("disks") for r in records
                                             if r["value"] == v])["mean"]
                               for v in spec["values"]]}
    entry["run_seconds"] = float(sum(r["genesis"].get("seconds", 0.0) +
                                     sum(t["results"].get("seconds", 0.0)
                                         for t in r["tests"].values()) for r in records))
    return entry


def run_sweeps(specs, out, jobs=2, quiet=True, collect=None, log=say):
    """Run every (study, value, seed) not yet finished, jobs at a time; then write each study's
    summary.json + PNG under out/<study>/ and, when collect is given, merge the studies into
    that parametric.json (existing studies of other names are kept)."""
    out = Path(out)
    # seed-major order: an interrupted (or time-boxed) sweep has every point at fewer seeds
    # rather than some studies complete and others empty
    nseed = max(len(s["seeds"]) for s in specs)
    work = [(s, v, s["seeds"][i]) for i in range(nseed) for s in specs for v in s["values"]
            if i < len(s["seeds"])]
    t0 = time.time()
    todo = [w for w in work if not _finished(w, out)]
    log(f"sweep: {len(work)} runs, {len(work) - len(todo)} already finished, {len(todo)} to do, "
        f"{jobs} side by side")
    done = [0]

    def one(w):
        s, v, k = w
        rec = run_point(s, v, k, out / s["study"] / value_label(v) / f"seed{k}", quiet=quiet,
                        log=log, specimen_root=out)
        done[0] += 1
        el = time.time() - t0
        left = el / done[0] * (len(todo) - done[0])
        log(f"sweep: {done[0]}/{len(todo)} done, {el:.0f} s elapsed, about {left:.0f} s left")
        return rec

    errors = []
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as ex:
        futs = [(w, ex.submit(one, w)) for w in todo]
        for w, f in futs:
            try:
                f.result()
            except runner.RunError as e:
                errors.append(f"{w[0]['study']} {w[1]} seed {w[2]}: {e}")
                log(f"sweep: FAILED {errors[-1]}")
    studies = {}
    for s in specs:
        # only runs made under the current key: a stale record is not summarised
        recs = []
        for v in s["values"]:
            for k in s["seeds"]:
                path = out / s["study"] / value_label(v) / f"seed{k}" / "run.json"
                rec = _current(path, point_key(s, v, k))
                if rec:
                    recs.append(_refreshed(path, rec))
        entry = summarize(s, recs)
        entry["runs_finished"] = len(recs)
        studies[s["study"]] = entry
        _write_atomic(out / s["study"] / "summary.json", entry)
        from .plots import plot_sweep_study
        plot_sweep_study(s["study"], entry, out / s["study"] / f"{s['study']}.png")
    if collect:
        collect = Path(collect)
        old = _done(collect) or {}
        merged = dict(old.get("studies", {}), **studies)
        _write_atomic(collect, {"studies": merged})
    return studies, errors, time.time() - t0


def _refreshed(path, rec=None):
    """The record of a finished run (None if there is none) with its derived values made again
    from its outputs by the current rules (e.g. the Brazilian split rule, the crack origin),
    rewritten when they changed; a run is not redone for that. Records whose test folders are
    gone keep what they have."""
    rec = rec or _done(path)
    if rec and all(Path(t["dir"]).is_dir() for t in rec["tests"].values()):
        fresh = json.loads(json.dumps(derive_point(rec["tests"]), default=report._json_default))
        if fresh != rec["derived"]:
            rec["derived"] = fresh
            _write_atomic(path, rec)
    return rec


def _finished(w, out):
    s, v, k = w
    path = out / s["study"] / value_label(v) / f"seed{k}" / "run.json"
    return _current(path, point_key(s, v, k)) is not None


def fmt_table(studies):
    lines = []
    for name, e in studies.items():
        lines.append(f"{name} ({e['parameter']}, {e['seeds']} seeds, {e['runs_finished']} runs):")
        lines.append("  value        sigma_t/sigma_c      lat.strain@80%        sigma_c MPa   sigma_t MPa")
        for i, v in enumerate(e["values"]):
            def ms(q, f):
                m, s = e[q]["mean"][i], e[q]["sd"][i]
                return "-" if m is None else f"{m:{f}} +- {s:{f}}"
            lines.append(f"  {str(v):10s} {ms('ratio_t_c', '.3f'):>18s} {ms('lateral_strain_80', '.2e'):>20s}"
                         f" {ms('sigma_c_MPa', '.1f'):>14s} {ms('sigma_t_MPa', '.2f'):>12s}")
    return "\n".join(lines)
