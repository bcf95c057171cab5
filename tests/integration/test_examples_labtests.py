"""The small laboratory-test examples (examples/labtests: uniaxial, biaxial at 2 MPa, Brazilian
on a 7.5 x 15 mm sulfaset-clumped specimen) run to their stop rules and reproduce the RESULT
lines of their reference logs, and the tools derive the same answer from their time series
(one answer per run: the deck's peak and the tools' are the same sample of the same rows). A change of physics that moves them is meant to fail here:
regenerate the logs with
  tools/rockdem lmp -in examples/labtests/in.NAME -log examples/labtests/log.NAME.ref
and say why in the commit."""
import math

import pytest

from conftest import ROOT, run_lammps
from rockdem_tools import io as rio
from rockdem_tools import labtests as lt
from rockdem_tools import runplots

EX = ROOT / "examples" / "labtests"


def same(deck, tool):
    """The deck prints about 6 significant digits; the tools' value rounded so is the same."""
    return float(f"{tool:.6g}") == float(deck)


def assert_one_answer(name, got, series_path):
    """The deck's RESULT values and rockdem_tools' derivation from the time series agree, and
    the series has each step once."""
    ser = rio.read_series(series_path)
    steps = ser["step"]
    assert len(set(steps.tolist())) == steps.size, f"{name}: a step written twice"
    assert (steps[1:] > steps[:-1]).all(), f"{name}: steps out of order"
    if name.startswith("brazilian"):
        d = lt.derive_brazilian(ser, got["diameter_m"], nsplit=got["split_cracks_required"],
                                split_frac=got["split_frac"])
        pairs = [("peak_force_N_per_m", d["Fmax_N_per_m"]), ("sigma_t_MPa", d["sigma_t_MPa"]),
                 ("peak_step", d["step_at_peak"])]
        if got["split_step"] > 0:
            pairs += [("split_step", d["step_at_split"]),
                      ("force_after_split_N_per_m", d["force_after_split_N_per_m"])]
        else:
            assert d["split_index"] is None, f"{name}: the tools found a split the deck did not"
    else:
        d = lt.derive_compression(ser)
        pairs = [("peak_stress_MPa", d["peak_MPa"]), ("strain_at_peak", d["strain_at_peak"]),
                 ("peak_step", d["step_at_peak"])]
    for k, v in pairs:
        assert same(got[k], v), f"{name}: deck {k} = {got[k]}, tools {v}"


def check_figures(run_dir, log, outdir, captured):
    """`tools/rockdem plot` writes its four figures; each axes has a label with a unit and a
    legend. Returns the figures (matplotlib) in the order of runplots.FIGURES."""
    n0 = len(captured)
    paths = runplots.plot_run(run_dir, outdir, log)
    assert [p.name for p in paths] == list(runplots.FIGURES)
    for p in paths:
        assert p.is_file() and p.stat().st_size > 10000, p
    figs = captured[n0:]
    assert len(figs) == 4
    for name, fig in zip(runplots.FIGURES, figs):
        for ax in fig.axes:
            if ax.name == "polar":
                assert "per bin" in ax.get_ylabel(), name
            else:
                for lab in (ax.get_xlabel(), ax.get_ylabel()):
                    assert "(" in lab and ")" in lab, f"{name}: axis label {lab!r} has no unit"
            assert ax.get_legend() is not None, f"{name}: an axes without a legend"
    return figs


def results(text):
    return rio.results_of(text.splitlines())


@pytest.mark.parametrize("name", ["ucs", "biaxial", "brazilian"])
def test_labtest_example_matches_its_reference_log(name, tmp_path, captured):
    ref = results((EX / f"log.{name}.ref").read_text())
    res = run_lammps((EX / f"in.{name}").read_text(), tmp_path, timeout=600)
    got = results(res.stdout)
    assert set(got) == set(ref), f"RESULT keys differ: {set(got) ^ set(ref)}"
    for k, v in ref.items():
        if isinstance(v, float):
            assert math.isclose(got[k], v, rel_tol=1e-6, abs_tol=1e-12), f"{name}: {k}"
        else:
            assert got[k] == v, f"{name}: {k}"
    out = tmp_path / "results" / f"example-{name}"
    for f in ("specimen.restart", "timeseries.txt", "cracks.txt", "final.dump"):
        assert (out / f).is_file() and (out / f).stat().st_size > 0, f
    assert_one_answer(name, got, out / "timeseries.txt")
    # one log per procedure, and the test's is one thermo run per phase: the specimen-bounds
    # probe (the Brazilian's twice: before and after the cut), the timestep probe with the
    # walls, (the isotropic stage), the loading
    log = out / f"{name}.log"
    assert (out / "genesis.log").is_file() and log.is_file()
    from lammps.formats import LogFile
    nruns = len(LogFile(str(log)).runs)
    assert nruns == {"ucs": 3, "biaxial": 4, "brazilian": 4}[name], f"{name}: {nruns} runs"
    assert "RESULT" in log.read_text()
    # quiet: no warning at the decks' defaults
    assert "WARNING" not in res.stdout, [l for l in res.stdout.splitlines() if "WARNING" in l]
    (tmp_path / "log.txt").write_text(res.stdout)
    figs = check_figures(out, tmp_path / "log.txt", tmp_path / "figures", captured)
    if name == "ucs":
        # the axial curve spans the strain axis: lateral strain of spalled fragments does not
        # squeeze it into a sliver
        ax = figs[0].axes[0]
        lo, hi = ax.get_xlim()
        ea = 100 * rio.read_series(out / "timeseries.txt")["axial_strain"]
        assert (ea.max() - 0.0) / (hi - lo) > 0.35
    # the crack map has the specimen at the peak and at the end
    assert len(figs[3].axes) == 2
    # each stopped by its rule, not by maxsteps
    assert got["steps"] < 3000000
    if name == "brazilian":
        assert got["split_step"] > 0 and got["sigma_t_MPa"] > 0
    else:
        assert got["peak_stress_MPa"] > 0


def test_curved_jaw_brazilian_has_one_answer(tmp_path):
    """The Brazilian example between curved jaws: the deck and the tools agree."""
    res = run_lammps((EX / "in.brazilian").read_text(), tmp_path, timeout=600,
                     variables={"jaws": "curved"})
    got = results(res.stdout)
    assert got["jaws"] == "curved"
    assert_one_answer("brazilian-curved", got, tmp_path / "results" / "example-brazilian" /
                      "timeseries.txt")
