"""Shared helpers for the integration tests: run LAMMPS decks with the ROCKDEM plugin.

Tests run through `tools/rockdem test`, which exports ROCKDEM_LMP (the LAMMPS binary),
LAMMPS_PLUGIN_PATH (our plugin) and the Open MPI root permissions.
"""
import os
import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
LMP = os.environ.get("ROCKDEM_LMP")


def _require_env():
    if not LMP or not os.path.exists(LMP):
        pytest.fail("ROCKDEM_LMP is not set: run the suite with `tools/rockdem test`")


class LammpsResult:
    def __init__(self, proc, workdir):
        self.returncode = proc.returncode
        self.stdout = proc.stdout
        self.stderr = proc.stderr
        self.output = proc.stdout + proc.stderr
        self.dir = Path(workdir)

    def thermo(self, run_index=-1):
        """Thermo table of one run (default the last) as a dict of numpy arrays."""
        import numpy as np
        blocks = []
        lines = self.stdout.splitlines()
        k = 0
        while k < len(lines):
            if lines[k].split()[:1] == ["Step"]:
                header = lines[k].split()
                rows = []
                k += 1
                while k < len(lines) and not lines[k].startswith("Loop time"):
                    parts = lines[k].split()
                    if len(parts) == len(header):
                        try:
                            rows.append([float(p) for p in parts])
                        except ValueError:
                            pass
                    k += 1
                blocks.append((header, np.array(rows)))
            k += 1
        header, data = blocks[run_index]
        return {h: data[:, c] for c, h in enumerate(header)}

    def error_message(self):
        m = re.search(r"ERROR(?: on proc \d+)?: (.*)", self.output)
        return m.group(1) if m else None


def run_lammps(deck, workdir, np_ranks=1, variables=None, timeout=600, check=True):
    """Write `deck` to workdir/in.deck and run it; returns a LammpsResult."""
    _require_env()
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "in.deck").write_text(deck)
    cmd = [LMP, "-in", "in.deck", "-log", "none", "-echo", "screen"]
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
        raise AssertionError(f"LAMMPS failed (rc {proc.returncode}):\n{res.output[-4000:]}")
    return res


@pytest.fixture
def lmp(tmp_path):
    """Callable fixture: lmp(deck, np_ranks=1, variables=None, subdir='run', check=True)."""
    def _run(deck, np_ranks=1, variables=None, subdir="run", check=True, timeout=600):
        return run_lammps(deck, tmp_path / subdir, np_ranks, variables, timeout, check)
    return _run


@pytest.fixture
def captured(monkeypatch):
    """The figures the plot functions save, kept open for inspection (and still written)."""
    import matplotlib.figure
    figs = []
    real = matplotlib.figure.Figure.savefig

    def keep(self, *a, **k):
        figs.append(self)
        return real(self, *a, **k)
    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", keep)
    return figs


def plots_of_run(run_dir, outdir, captured):
    """`tools/rockdem plot` of a run folder writes its four figures, the crack map with the
    specimen at the peak and at the end."""
    from rockdem_tools import runplots
    paths = runplots.plot_run(run_dir, outdir)
    assert [p.name for p in paths] == list(runplots.FIGURES) and all(p.is_file() for p in paths)
    assert len(captured[-1].axes) == 2
