"""Shared helpers for the integration tests: run LAMMPS decks with the ROCKDEM plugin.

Tests run through `tools/rockdem test`, which exports ROCKDEM_LMP (the LAMMPS binary),
LAMMPS_PLUGIN_PATH (our plugin) and the Open MPI root permissions.
"""
import os
from pathlib import Path

import pytest

from rockdem_tools import runner

ROOT = Path(__file__).resolve().parents[2]
LMP = os.environ.get("ROCKDEM_LMP")


def _require_env():
    if not LMP or not os.path.exists(LMP):
        pytest.fail("ROCKDEM_LMP is not set: run the suite with `tools/rockdem test`")


def run_lammps(deck, workdir, np_ranks=1, variables=None, timeout=600, check=True):
    """rockdem_tools.runner.run_lammps, after checking the environment."""
    _require_env()
    return runner.run_lammps(deck, workdir, np_ranks, variables, timeout, check)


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
