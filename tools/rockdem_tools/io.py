"""Readers for ROCKDEM / LAMMPS output: crack logs, thermo logs, text dumps.

All readers raise ToolError with a message naming the file when it is missing, empty or
malformed, so the command line can report it in one line.
"""
import os

import re

import numpy as np

from . import ToolError

# columns written by fix rock/crack (see its file header)
CRACK_COLUMNS = ("step", "time", "mode", "id1", "id2", "x", "y", "angle", "size", "fn", "fs",
                 "moment")
_INT_COLUMNS = {"step", "mode", "id1", "id2"}


def crack_dtype(names=CRACK_COLUMNS):
    return np.dtype([(n, np.int64 if n in _INT_COLUMNS else np.float64) for n in names])


def _require_file(path, what):
    if not os.path.exists(path):
        raise ToolError(f"{what} '{path}' does not exist")
    if os.path.isdir(path):
        raise ToolError(f"{what} '{path}' is a directory, not a file")


def read_cracks(path):
    """Crack log of fix rock/crack -> numpy structured array, one row per broken bond.

    Columns are named from the file's `# step time mode ...` header line when present
    (else the standard CRACK_COLUMNS). A file with a header and no rows gives an empty
    array; a file with neither header nor rows is an error (it is not a crack log).
    """
    _require_file(path, "crack file")
    names = None
    rows = []
    with open(path) as f:
        for lineno, line in enumerate(f, 1):
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                words = s.lstrip("#").split()
                if words[:3] == ["step", "time", "mode"]:
                    names = tuple(words)
                continue
            parts = s.split()
            ncol = len(names) if names else len(CRACK_COLUMNS)
            if len(parts) != ncol:
                raise ToolError(f"crack file '{path}' line {lineno}: expected {ncol} columns, "
                                f"found {len(parts)}")
            try:
                rows.append(tuple(float(p) for p in parts))
            except ValueError:
                raise ToolError(f"crack file '{path}' line {lineno}: not a number in '{s}'")
    if names is None and not rows:
        raise ToolError(f"crack file '{path}' is empty (no header, no records): "
                        "not a fix rock/crack log")
    names = names or CRACK_COLUMNS
    missing = [c for c in ("step", "mode", "x", "y", "angle", "size") if c not in names]
    if missing:
        raise ToolError(f"crack file '{path}': header lacks column(s) {', '.join(missing)}")
    dt = crack_dtype(names)
    out = np.zeros(len(rows), dtype=dt)
    if rows:
        a = np.array(rows, dtype=float)
        for k, n in enumerate(names):
            out[n] = a[:, k]
    return out


# ---------------------------------------------------------------------------------------
# thermo logs

def thermo_runs(lines):
    """The one-line thermo tables in LAMMPS output lines (a log, or the screen output): list
    (one per run) of dicts column -> list of floats. Rows of another width or with words that
    are not numbers (warnings, messages) are skipped; a run cut short (error, kill) has no
    "Loop time" line and keeps what it printed."""
    runs, keys, cur = [], None, None
    for line in lines:
        words = line.split()
        if words[:1] == ["Step"]:
            if cur is not None:
                runs.append(cur)
            keys, cur = words, {k: [] for k in words}
            continue
        if cur is None:
            continue
        if line.startswith("Loop time"):
            runs.append(cur)
            keys, cur = None, None
            continue
        if len(words) != len(keys):
            continue
        try:
            vals = [float(w) for w in words]
        except ValueError:
            continue
        for k, v in zip(keys, vals):
            cur[k].append(v)
    if cur is not None:
        runs.append(cur)
    return runs


def _parse_log_fallback(path):
    """Reader of a log's one-line thermo output when lammps.formats is not importable."""
    with open(path, errors="replace") as f:
        return thermo_runs(f)


def read_log(path):
    """Thermo tables of a LAMMPS log: list (one per run) of dicts column -> numpy array.

    Uses lammps.formats.LogFile when the LAMMPS Python module is importable, else a small
    parser of the default one-line thermo style. Raises ToolError when the file is missing
    or holds no thermo output.
    """
    _require_file(path, "log file")
    runs = None
    try:
        from lammps.formats import LogFile
    except ImportError:
        LogFile = None
    if LogFile is not None:
        try:
            runs = LogFile(path).runs
        except Exception:    # odd logs: fall back rather than fail
            runs = None
    if runs is None:
        runs = _parse_log_fallback(path)
    out = []
    for r in runs:
        d = {k: np.asarray(v, dtype=float) for k, v in r.items()}
        if d and len(next(iter(d.values()))) > 0:
            out.append(d)
    if not out:
        raise ToolError(f"log file '{path}' holds no thermo output (empty, or LAMMPS stopped "
                        "before the first run)")
    return out


TIMING_SECTIONS = ("Pair", "Bond", "Kspace", "Neigh", "Comm", "Output", "Modify", "Other")


def timing_breakdown(path):
    """LAMMPS's "MPI task timing breakdown" summed over every run of a log: {'loop_s': the
    summed "Loop time" values, 'sections_s': {section: summed average seconds}, 'share':
    {section: fraction of the summed sections}}. A deck that runs in chunks prints one table a
    chunk; the sums are the whole test's. Raises ToolError when the log has no table."""
    _require_file(path, "log file")
    loop, secs = 0.0, {}
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("Loop time of "):
                loop += float(line.split()[3])
                continue
            words = [w.strip() for w in line.split("|")]
            if len(words) == 6 and words[0] in TIMING_SECTIONS:
                # min | avg | max | %varavg | %total; "Other" has only the avg
                try:
                    avg = float(words[2])
                except ValueError:
                    continue
                secs[words[0]] = secs.get(words[0], 0.0) + avg
    total = sum(secs.values())
    if not secs or total <= 0.0:
        raise ToolError(f"log file '{path}' has no timing breakdown (a run cut short, or "
                        "timer off)")
    return {"loop_s": loop, "sections_s": secs,
            "share": {k: v / total for k, v in secs.items()}}


def thermo_with(runs, column):
    """Concatenate the runs of a log that have `column` (e.g. 'v_F'), in order."""
    sel = [r for r in runs if column in r]
    if not sel:
        return None
    keys = [k for k in sel[0] if all(k in r for r in sel)]
    return {k: np.concatenate([r[k] for r in sel]) for k in keys}


# ---------------------------------------------------------------------------------------
# text dumps (dump custom / write_dump custom)

class Snapshot:
    """One dump snapshot: step, box bounds ((xlo,xhi),(ylo,yhi),(zlo,zhi)), atoms."""

    def __init__(self, step, box, atoms):
        self.step = step
        self.box = box
        self.atoms = atoms    # numpy structured array, fields named as in the dump

    def __len__(self):
        return len(self.atoms)


def read_dump(path, last_only=False):
    """Text dump -> list of Snapshot (fields from the ITEM: ATOMS header, all floats;
    'id' and 'type' as integers). last_only keeps only the final snapshot."""
    _require_file(path, "dump file")
    snaps = []
    with open(path) as f:
        lines = iter(f)
        for line in lines:
            if not line.startswith("ITEM: TIMESTEP"):
                continue
            try:
                step = int(next(lines).split()[0])
                hdr = next(lines)
                if not hdr.startswith("ITEM: NUMBER OF ATOMS"):
                    raise ValueError(hdr)
                n = int(next(lines).split()[0])
                hdr = next(lines)
                if not hdr.startswith("ITEM: BOX BOUNDS"):
                    raise ValueError(hdr)
                box = tuple(tuple(float(v) for v in next(lines).split()[:2]) for _ in range(3))
                hdr = next(lines)
                if not hdr.startswith("ITEM: ATOMS"):
                    raise ValueError(hdr)
                names = hdr.split()[2:]
                data = [next(lines).split() for _ in range(n)]
            except (StopIteration, ValueError, IndexError):
                raise ToolError(f"dump file '{path}': truncated or malformed snapshot "
                                f"after {len(snaps)} complete one(s)")
            dt = np.dtype([(c, np.int64 if c in ("id", "type", "mol") else np.float64)
                           for c in names])
            atoms = np.zeros(n, dtype=dt)
            if n:
                a = np.array(data, dtype=float)
                if a.shape[1] != len(names):
                    raise ToolError(f"dump file '{path}' step {step}: {a.shape[1]} columns "
                                    f"but header names {len(names)}")
                for k, c in enumerate(names):
                    atoms[c] = a[:, k]
            snap = Snapshot(step, box, atoms)
            if last_only:
                snaps = [snap]
            else:
                snaps.append(snap)
    if not snaps:
        raise ToolError(f"dump file '{path}' holds no snapshot (empty, or not a LAMMPS text "
                        "dump)")
    return snaps


# ---------------------------------------------------------------------------------------
# time series of the lab-test decks (fix print / fix ave/time files, or YAML)

_PREFIXES = ("v_", "c_", "f_")


def _clean_name(name):
    """Column name of a header word: 'TimeStep' -> 'step', 'v_axial_strain' -> 'axial_strain'."""
    if name == "TimeStep":
        return "step"
    for p in _PREFIXES:
        if name.startswith(p) and len(name) > len(p):
            return name[len(p):]
    return name


def read_series(path, required=()):
    """Time-series file -> dict column -> numpy float array.

    Plain columns (fix print with a `# name name ...` title, fix ave/time files: the last
    '#' line whose word count matches the data names the columns; 'TimeStep' -> 'step' and
    v_/c_/f_ prefixes are dropped), or YAML (.yaml/.yml: a mapping column -> list, or a
    list of row mappings). Raises ToolError for a missing or empty file, ragged rows,
    non-numbers, no header, or a column of `required` that is absent.
    """
    _require_file(path, "time-series file")
    path = str(path)
    if path.endswith((".yaml", ".yml")):
        cols = _read_series_yaml(path)
    else:
        cols = _read_series_columns(path)
    missing = [c for c in required if c not in cols]
    if missing:
        raise ToolError(f"time-series file '{path}': missing column(s) {', '.join(missing)} "
                        f"(has: {', '.join(cols)})")
    return cols


def _read_series_columns(path):
    headers, rows, ncol = [], [], None
    with open(path, errors="replace") as f:
        for lineno, line in enumerate(f, 1):
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                headers.append(s.lstrip("#").split())
                continue
            parts = s.split()
            if ncol is None:
                ncol = len(parts)
            elif len(parts) != ncol:
                if lineno == _last_line_number(path):    # a run killed mid-write
                    break
                raise ToolError(f"time-series file '{path}' line {lineno}: expected {ncol} "
                                f"columns, found {len(parts)}")
            try:
                rows.append([float(p) for p in parts])
            except ValueError:
                if not rows:
                    # an unmarked header line (first non-comment line)
                    headers.append(parts)
                    ncol = None
                    continue
                raise ToolError(f"time-series file '{path}' line {lineno}: not a number in "
                                f"'{s}'")
    if not rows:
        raise ToolError(f"time-series file '{path}' holds no data rows (empty, or the run "
                        "stopped before the first output)")
    names = next((h for h in reversed(headers) if len(h) == ncol), None)
    if names is None:
        raise ToolError(f"time-series file '{path}': no header line naming its {ncol} "
                        "columns (expected '# step time ...')")
    names = [_clean_name(n) for n in names]
    a = np.array(rows, dtype=float)
    return {n: a[:, k].copy() for k, n in enumerate(names)}


def _last_line_number(path):
    n = 0
    with open(path, errors="replace") as f:
        for n, _ in enumerate(f, 1):
            pass
    return n


def _read_series_yaml(path):
    import yaml
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except yaml.YAMLError as e:
        raise ToolError(f"time-series file '{path}': not valid YAML ({e.__class__.__name__})")
    if isinstance(doc, dict) and "data" in doc and "keywords" in doc:    # LAMMPS thermo YAML
        doc = [dict(zip(doc["keywords"], row)) for row in doc["data"]]
    if isinstance(doc, list) and doc and all(isinstance(r, dict) for r in doc):
        keys = list(doc[0])
        doc = {k: [r.get(k, np.nan) for r in doc] for k in keys}
    if not isinstance(doc, dict) or not doc:
        raise ToolError(f"time-series file '{path}': empty, or not a mapping of columns")
    try:
        cols = {_clean_name(str(k)): np.asarray(v, dtype=float).ravel() for k, v in doc.items()}
    except (TypeError, ValueError):
        raise ToolError(f"time-series file '{path}': a column holds non-numbers")
    sizes = {v.size for v in cols.values()}
    if len(sizes) != 1 or 0 in sizes:
        raise ToolError(f"time-series file '{path}': columns empty or of different lengths")
    return cols


def result_line(line, prefixes=("RESULT",), first_word=False):
    """The (key, value) of a `RESULT key value...` line printed by the decks (or of another
    prefix, e.g. GENESIS), else None. The key is a word (`GENESIS note: ...` is no value); the
    value is the rest of the line, or with first_word its first word only (the decks' remarks
    after it, e.g. `GENESIS floaters_iteration 40 118` -> 40); a float when it reads as one."""
    words = line.split()
    if len(words) < 3 or words[0] not in prefixes or not re.fullmatch(r"\w+", words[1]):
        return None
    val = words[2] if first_word else " ".join(words[2:])
    try:
        return words[1], float(val)
    except ValueError:
        return words[1], val


def results_of(lines, prefixes=("RESULT",), first_word=False):
    """Every result line of LAMMPS output lines as a dict; the last value of a key wins."""
    out = {}
    for line in lines:
        kv = result_line(line, prefixes, first_word)
        if kv:
            out[kv[0]] = kv[1]
    return out


def read_results(path):
    """`RESULT key value` lines printed by the lab-test decks (log or screen output) ->
    dict key -> float (or string when not a number); the last value of a key wins."""
    _require_file(path, "log file")
    with open(path, errors="replace") as f:
        return results_of(f)


def logged_value(path, name):
    """The number last assigned to LAMMPS variable `name` by an echoed `variable NAME equal
    <number>` line of a log (a deck's $(...) immediate values appear so), or None."""
    _require_file(path, "log file")
    out = None
    head = f"variable {name} equal "
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith(head):
                try:
                    out = float(line[len(head):].split()[0])
                except (ValueError, IndexError):
                    pass
    return out
