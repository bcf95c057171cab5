"""Run the ROCKDEM decks (genesis, compression, Brazilian, direct shear, beam) as LAMMPS
subprocesses, with visible progress, and collect the 'GENESIS key value' / 'RESULT key value'
lines they print.

Checkpoint and resume: the compression, Brazilian, direct shear and beam decks checkpoint
every `checkpoint` steps (inputs/checkpoint.lmp), genesis at the end of a loop iteration once
`checkpoint` steps have passed (genesis-checkpoint.vars); each resumes by itself when run again with the same variables
in the same folder, and run_deck keeps the log of the interrupted run (log.lammps.1, .2, ...).
run_specimen_tests(resume=True) also keeps what a killed call had finished: the specimen
(genesis.json) and each finished test (result.json), when their arguments are the same.

The environment comes from `tools/rockdem env` (ROCKDEM_LMP, LAMMPS_PLUGIN_PATH, ...)."""

import hashlib
import json
import os
import re
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from . import ToolError
from .io import result_line

ROOT = Path(__file__).resolve().parents[2]
INPUTS = ROOT / "inputs"
PARAMS = INPUTS / "params"


class RunError(ToolError, RuntimeError):
    pass


def parameter_sets():
    return sorted(p.stem for p in PARAMS.glob("*.lmp"))


def read_parameters(name):
    """The p_* values of a named parameter set (the same file the decks include)."""
    path = PARAMS / f"{name}.lmp"
    if not path.exists():
        raise RunError(f"unknown parameter set '{name}' (known: {', '.join(parameter_sets())})")
    out = {}
    for line in path.read_text().splitlines():
        m = re.match(r"\s*variable\s+p_(\w+)\s+index\s+(\S+)", line)
        if m:
            try:
                out[m.group(1)] = float(m.group(2))
            except ValueError:
                out[m.group(1)] = m.group(2)
    return out


def parameter_vars(pset, params):
    """-var settings that replace micro-parameters of a set: {"ec": 1.5e9} -> {"p_ec": ...};
    a name the set does not have, or a value that is not a positive finite number, is refused."""
    if not params:
        return {}
    known = read_parameters(pset)
    out = {}
    for k, v in params.items():
        if k not in known or k == "set":
            raise RunError(f"parameter '{k}' is not a micro-parameter of set '{pset}' "
                           f"(known: {', '.join(n for n in known if n != 'set')})")
        try:
            x = float(v)
        except (TypeError, ValueError):
            x = float("nan")
        if not (x >= 0 and x < float("inf")):
            raise RunError(f"parameter '{k}' = {v!r} must be a finite number >= 0")
        out[f"p_{k}"] = repr(x)
    return out


def lmp_binary():
    lmp = os.environ.get("ROCKDEM_LMP")
    if not lmp or not os.path.exists(lmp):
        raise RunError("ROCKDEM_LMP is not set: run through `tools/rockdem` (it builds LAMMPS)")
    return lmp


class LammpsResult:
    """The outcome of run_lammps: exit status, screen output, its thermo tables."""

    def __init__(self, proc, workdir):
        self.returncode = proc.returncode
        self.stdout = proc.stdout
        self.stderr = proc.stderr
        self.output = proc.stdout + proc.stderr
        self.dir = Path(workdir)

    def thermo(self, run_index=-1):
        """Thermo table of one run (default the last) as a dict of numpy arrays."""
        import numpy as np
        from .io import thermo_runs
        run = thermo_runs(self.stdout.splitlines())[run_index]
        return {k: np.asarray(v, dtype=float) for k, v in run.items()}

    def error_message(self):
        m = re.search(r"ERROR(?: on proc \d+)?: (.*)", self.output)
        return m.group(1) if m else None


def run_lammps(deck, workdir, np_ranks=1, variables=None, timeout=600, check=True):
    """Write `deck` (the text of an input deck) to workdir/in.deck and run it with the screen
    output captured, no log file; returns a LammpsResult. With check, a failed run raises
    RunError with the end of the output. For short decks (tests, benchmarks); the lab tests
    run through run_deck."""
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "in.deck").write_text(deck)
    cmd = [lmp_binary(), "-in", "in.deck", "-log", "none", "-echo", "screen"]
    for k, v in (variables or {}).items():
        cmd += ["-var", k, str(v)]
    if np_ranks > 1:
        cmd = ["mpirun", "-np", str(np_ranks), "--oversubscribe"] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMP_NUM_THREADS="1")
    proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout,
                          env=env)
    res = LammpsResult(proc, workdir)
    if check and proc.returncode != 0:
        raise RunError(f"LAMMPS failed (rc {proc.returncode}):\n{res.output[-4000:]}")
    return res


class Launch:
    """What launch() measured: exit status, screen output, the log's text, wall and CPU
    seconds of the child (and its ranks), its peak resident memory."""

    def __init__(self, returncode, output, log_text, wall_s, cpu_s, max_rss_bytes):
        self.returncode, self.output, self.log_text = returncode, output, log_text
        self.wall_s, self.cpu_s, self.max_rss_bytes = wall_s, cpu_s, max_rss_bytes

    def error_line(self):
        """LAMMPS's first ERROR line, else the end of the output."""
        m = re.findall(r"ERROR.*", self.log_text + self.output)
        return m[0] if m else (self.output[-2000:] or "(no output)")


def launch(args, variables=None, log=None, np_ranks=1, cwd=None):
    """Run the LAMMPS binary with args and -var settings (under mpirun for np_ranks > 1, not
    bound to cores: these machines are shared) in cwd, by default a temporary folder; log: the
    log file (its text is returned). For the benchmarks, which time and size whole runs."""
    import tempfile
    cmd = [lmp_binary(), *args]
    if log is not None:
        cmd += ["-log", str(log)]
    for k, v in (variables or {}).items():
        cmd += ["-var", k, repr(v) if isinstance(v, float) else str(v)]
    if np_ranks > 1:
        cmd = ["mpirun", "-np", str(np_ranks), "--oversubscribe", "--bind-to", "none"] + cmd
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    t0 = time.time()
    with tempfile.TemporaryDirectory(prefix="rockdem-run-") as tmp:
        proc = subprocess.Popen(cmd, cwd=cwd or tmp, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, env=env)
        out = proc.stdout.read().decode(errors="replace")
        _, status, usage = os.wait4(proc.pid, 0)
    wall = time.time() - t0
    text = Path(log).read_text() if log is not None and Path(log).exists() else ""
    return Launch(os.waitstatus_to_exitcode(status), out, text, wall,
                  usage.ru_utime + usage.ru_stime, usage.ru_maxrss * 1024)


def run_deck(deck, variables, workdir, log_name="log.lammps", np_ranks=1, label=None,
             quiet=False, progress_every=20.0):
    """Run inputs/<deck> with -var settings; returns the dict of RESULT/GENESIS values.
    Prints a progress line (step, elapsed, last thermo values) every progress_every seconds."""
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    log = workdir / log_name
    if _has_checkpoint(workdir) and log.exists():
        # the deck will resume: keep the interrupted run's log
        k = 1
        while log.with_name(f"{log.name}.{k}").exists():
            k += 1
        log.rename(log.with_name(f"{log.name}.{k}"))
    # LAMMPS runs in the caller's directory, so that a relative path means the same to the
    # deck as to the Python side (the decks include each other through ${root}); no log.cite
    cmd = [lmp_binary(), "-nocite", "-in", str(INPUTS / deck), "-log", str(workdir / log_name)]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    if np_ranks > 1:
        cmd = ["mpirun", "-np", str(np_ranks), "--oversubscribe", "--bind-to", "none"] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMP_NUM_THREADS="1", ROCKDEM_ROOT=str(ROOT))
    label = label or deck
    t0 = time.time()
    last = t0
    results, tail = {}, []
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env=env)
    for line in proc.stdout:
        tail.append(line)
        tail = tail[-40:]
        kv = result_line(line, ("RESULT", "GENESIS"), first_word=True)
        if kv:
            results[kv[0]] = kv[1]
        if not quiet and re.match(r"\s+\d+\s", line) and time.time() - last > progress_every:
            last = time.time()
            print(f"  [{label}] {time.time() - t0:6.0f} s  step {line.split()[0]}", flush=True)
    # the child's CPU time next to the wall time: on a shared machine the wall time measures
    # the load as much as the run (mpirun's figure includes the ranks it waited for)
    _, status, usage = os.wait4(proc.pid, 0)
    rc = proc.returncode = os.waitstatus_to_exitcode(status)
    if rc != 0:
        # LAMMPS's own line first (Open MPI may add an ORTE_ERROR_LOG line after it)
        err = [l for l in tail if l.startswith("ERROR")] or [l for l in tail if "ERROR" in l]
        raise RunError(f"{label}: LAMMPS failed (exit {rc}): "
                       f"{err[-1].strip() if err else ''.join(tail[-5:])}")
    results["seconds"] = time.time() - t0
    results["cpu_seconds"] = usage.ru_utime + usage.ru_stime
    return results


def _has_checkpoint(workdir):
    """A checkpoint a deck resumes from: checkpoint.vars (the test decks) or NAME-checkpoint.vars
    (genesis-checkpoint.vars; a test deck that makes its own specimen can leave both)."""
    return any(p.name == "checkpoint.vars" or p.name.endswith("-checkpoint.vars")
               for p in Path(workdir).glob("*checkpoint.vars") if p.is_file())


STAMPING_DEFAULTS = {"clump_select": "centre", "clump_order": "random", "clump_retake": "no",
                     "clump_max": 0}


def stamping_vars(clump_select="centre", clump_order="random", clump_retake=False, clump_max=0):
    """The genesis deck's stamping variables that differ from its defaults (rock/clump select,
    order, retake, max), checked."""
    if clump_select not in ("centre", "overlap"):
        raise RunError(f"clump_select = {clump_select!r} must be 'centre' or 'overlap'")
    if clump_order not in ("random", "tag"):
        raise RunError(f"clump_order = {clump_order!r} must be 'random' or 'tag'")
    if int(clump_max) < 0:
        raise RunError(f"clump_max = {clump_max} must be >= 0 (0: no cap)")
    v = {"clump_select": clump_select, "clump_order": clump_order,
         "clump_retake": "yes" if clump_retake else "no", "clump_max": int(clump_max)}
    return {k: x for k, x in v.items() if x != STAMPING_DEFAULTS[k]}


def deck_files(deck):
    """The deck and every inputs/*.lmp it includes, directly or not (sorted names)."""
    seen, todo = set(), [deck]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        text = (INPUTS / name).read_text()
        for m in re.findall(r"inputs/([A-Za-z0-9_${}]+\.lmp)", text):
            # a name chosen by a variable (platens_${loading}.lmp): every file it can be
            todo += [p.name for p in sorted(INPUTS.glob(re.sub(r"\$\{\w+\}", "*", m)))
                     if p.name not in seen]
    return sorted(seen)


def deck_hash(deck):
    """A hash of a deck and what it includes: a result made by other decks is not reused."""
    h = hashlib.sha256()
    for name in deck_files(deck):
        h.update(name.encode() + b"\0" + (INPUTS / name).read_bytes())
    return h.hexdigest()[:16]


def genesis_decks_hash():
    """A hash of the genesis decks: a specimen made by other decks is not reused."""
    return deck_hash("genesis.lmp")


def genesis(pset, width, height, seed, out, checkpoint=None, clump_select="centre",
            stamping=None, deck_vars=None, **kw):
    """Make a specimen in out/ (data file, restart, log) and its report (specimen.json/png).
    checkpoint: as for compression (None: the deck's default; 0: none); a killed call made
    again resumes from its last checkpoint and makes the same specimen. clump_select: which
    disks a clump stamp takes (rock/clump select: centre or overlap); stamping: further
    stamping_vars (clump_order, clump_retake, clump_max); deck_vars: other -var settings of
    inputs/genesis.lmp (e.g. ke_rel, the settling tolerance)."""
    from . import specimen
    v = _checkpoint_vars({"set": pset, "W": width, "H": height, "seed": seed, "out": out},
                         checkpoint)
    v.update(stamping_vars(clump_select, **(stamping or {})))
    v.update(deck_vars or {})
    r = run_deck("genesis.lmp", v, out, "genesis.log", label=f"genesis {pset} seed {seed}", **kw)
    r["report"] = specimen.report(out)
    return r


def _checkpoint_vars(v, checkpoint):
    """checkpoint=None keeps the deck's default (inputs/checkpoint.lmp); 0 turns it off."""
    if checkpoint is not None:
        v["checkpoint"] = int(checkpoint)
    return v


def compression(pset, spec, sigma3, speed, out, checkpoint=None, deck_vars=None, **kw):
    """inputs/compression.lmp; deck_vars: other -var settings (e.g. dumpevery)."""
    v = _checkpoint_vars({"set": pset, "spec": spec, "sigma3": sigma3, "speed": speed,
                          "out": out}, checkpoint)
    v.update(deck_vars or {})
    return run_deck("compression.lmp", v, out,
                    label=f"{'UCS' if sigma3 == 0 else f'biaxial {sigma3 / 1e6:g} MPa'} {Path(out).name}",
                    **kw)


def brazilian(pset, spec, speed, out, checkpoint=None, jaws="flat", deck_vars=None, **kw):
    v = _checkpoint_vars({"set": pset, "spec": spec, "speed": speed, "out": out}, checkpoint)
    if jaws != "flat":
        v["jaws"] = jaws
    v.update(deck_vars or {})
    return run_deck("brazilian.lmp", v, out, label=f"Brazilian {Path(out).name}", **kw)


def _reuse(path, key):
    """The results stored at path by a finished earlier call with the same key, else None."""
    try:
        d = json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return None
    return d.get("results") if d.get("key") == key else None


def _store(path, key, results):
    tmp = Path(str(path) + ".tmp")
    tmp.write_text(json.dumps({"key": key, "results": results}, indent=1, default=str))
    tmp.replace(path)    # atomic: a kill leaves the old file or the new one


def run_specimen_tests(pset, seed, width, height, out, sigma3s=(0.0, 2e6, 3e6), speed=0.025,
                       braz_speed=0.05, jobs=1, quiet=False, resume=True, checkpoint=None,
                       jaws="flat", clump_select="centre", stamping=None, loading=None,
                       params=None):
    """Genesis, then every compression test and the Brazilian on that specimen.
    Returns {'genesis': {...}, 'tests': [{'kind', 'sigma3', 'dir', 'results'}...]}.
    resume: a call killed part way and made again with the same arguments keeps the specimen
    and the finished tests and resumes genesis and the others from their checkpoints
    (resume=False starts every step afresh). jaws: the Brazilian's platens, flat or curved (ISRM jaws,
    run in brazilian-curved/). loading: the decks' platen control as -var settings, e.g.
    {"loading": "quasistatic", "qs_max": 8} (None: their constant-speed default). params:
    micro-parameters that replace the set's, {name: value} without the p_ (e.g. {"ec": 1.5e9}),
    given to every deck as -var p_NAME (the set's files hold index variables)."""
    if jaws not in ("flat", "curved"):
        raise RunError(f"jaws = {jaws!r} must be 'flat' or 'curved'")
    out = Path(out)
    spec_dir = out / "specimen"
    spec = spec_dir / "specimen.restart"
    pvars = parameter_vars(pset, params)
    gkey = {"set": pset, "width": width, "height": height, "seed": seed,
            "params": dict(read_parameters(pset), **(params or {})),
            "decks": genesis_decks_hash()}
    gkey.update(stamping_vars(clump_select, **(stamping or {})))
    g = _reuse(spec_dir / "genesis.json", gkey) if resume and spec.exists() else None
    if g is None:
        if not resume:
            for f in spec_dir.glob("genesis-checkpoint*"):
                f.unlink()
        g = genesis(pset, width, height, seed, spec_dir, quiet=quiet, checkpoint=checkpoint,
                    clump_select=clump_select, stamping=stamping, deck_vars=pvars)
        _store(spec_dir / "genesis.json", gkey, g)
    jobs_list = [("compression", s3, out / ("ucs" if s3 == 0 else f"biaxial-{s3 / 1e6:g}MPa"))
                 for s3 in sigma3s] + [("brazilian", 0.0,
                                   out / ("brazilian" if jaws == "flat" else f"brazilian-{jaws}"))]

    def one(job):
        kind, s3, d = job
        key = {"genesis": gkey, "kind": kind, "sigma3": s3,
               "speed": speed if kind == "compression" else braz_speed, "checkpoint": checkpoint,
               "decks": deck_hash(f"{kind}.lmp")}
        if kind == "brazilian" and jaws != "flat":
            key["jaws"] = jaws    # flat keeps the key of the runs made before jaws existed
        if loading:
            key["loading"] = loading    # the default keeps the key of the runs made before it
        r = _reuse(d / "result.json", key) if resume else None
        if r is None:
            # each test reads the specimen's clumps from its own folder
            d.mkdir(parents=True, exist_ok=True)
            if not resume:
                for f in d.glob("checkpoint*"):
                    f.unlink()
            rigid = spec_dir / "clumps.rigid"
            if rigid.exists() and not (d / "checkpoint.vars").exists():
                (d / "clumps.rigid").write_bytes(rigid.read_bytes())
            if kind == "compression":
                r = compression(pset, spec, s3, speed, d, quiet=quiet, checkpoint=checkpoint,
                                deck_vars=dict(loading or {}, **pvars))
            else:
                r = brazilian(pset, spec, braz_speed, d, quiet=quiet, checkpoint=checkpoint,
                              jaws=jaws, deck_vars=dict(loading or {}, **pvars))
            _store(d / "result.json", key, r)
        return {"kind": kind, "sigma3": s3, "dir": str(d), "results": r}

    with ThreadPoolExecutor(max_workers=max(1, jobs)) as ex:
        tests = list(ex.map(one, jobs_list))
    return {"genesis": g, "tests": tests, "seed": seed, "set": pset}


