"""Numerical stability stress tests, short versions of bench/stability.py:
the time step at 0.9 x critical stays bounded and 1.1 x is warned about at the setup, before
any step (and 2 x, which does diverge, is warned about before it does); an extreme stiffness
contrast stays bounded at the recommended step; one-disk and large rigid clumps mixed run
without NaN or lost atoms; grazing wall contacts gain no energy; the energy balance of a
specimen crushed between platens closes within 1 %."""
import importlib.util
import re
from pathlib import Path


ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("stability", ROOT / "bench" / "stability.py")
S = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(S)


def test_timestep_below_critical_stays_bounded(tmp_path):
    r = S.vibration(tmp_path, "dt0.9", 12, 14, 0.9, 8000)
    assert r["warned_safe"] and not r["warned_critical"], "0.9 x: above the safe step only"
    assert not r["diverged"]
    # Verlet's instantaneous energy fluctuates by O((omega dt)^2); no secular growth
    assert r["max_rel_energy_change"] < 0.1 and r["rel_energy_drift"] < 0.02


def test_timestep_above_critical_is_warned_before_the_first_step(tmp_path):
    r = S.vibration(tmp_path, "dt1.1", 12, 14, 1.1, 2000)
    assert r["warned_critical"] and r["warned_before_first_step"]
    assert not r["diverged"], "the body estimate is conservative: 1.1 x still runs"
    # 2 x critical diverges on this lattice (bench: first divergence between 1.8 and 2.0 x);
    # the warning comes at the setup, before the energy grows
    r = S.vibration(tmp_path, "dt2.0", 12, 14, 2.0, 5000)
    assert r["warned_before_first_step"] and r["diverged"]


def test_timestep_above_critical_is_an_error_by_default(tmp_path):
    """The default action: the run stops at the setup, before its first step, with the valid
    range; no thermo row of the run is written."""
    r = S.vibration(tmp_path, "dt1.1err", 12, 14, 1.1, 2000, action="error")
    assert r["error"] and "exceeds the critical step" in r["error"]
    assert "valid: timestep <=" in r["error"] and "x critical) at step 0" in r["error"]


def test_timestep_above_critical_reduced_on_request(tmp_path):
    """action reduce: the step is set to safety x critical with a warning and the run stays
    bounded at 2 x (which diverges when left alone, above)."""
    r = S.vibration(tmp_path, "dt2.0red", 12, 14, 2.0, 5000, action="reduce")
    assert r["error"] is None and not r["diverged"]
    assert r["max_rel_energy_change"] < 0.1


def test_runaway_stops_with_the_atom(tmp_path):
    """10 x critical left to run (action warn): the disk check stops it within the first
    hundred steps, naming an atom and the step, not after the box has blown up."""
    r = S.vibration(tmp_path, "dt10", 12, 14, 10.0, 200000, action="warn")
    assert r["error"], "a runaway is an error"
    m = re.search(r"atom (\d+) (moves|has a non-finite) .* at step (\d+)", r["error"])
    assert m, r["error"]
    assert int(m.group(3)) <= 1000


def test_stiffness_contrast_stays_bounded(tmp_path):
    r = S.vibration(tmp_path, "contrast", 12, 14, 0.8, 8000, ebar_over_ec=100.0, knks=10.0)
    assert not r["warned_safe"] and not r["warned_critical"] and not r["diverged"]
    assert r["max_rel_energy_change"] < 0.1 and r["rel_energy_drift"] < 0.02


def test_one_disk_and_large_clumps_mixed(tmp_path):
    r = S.clumps(tmp_path, 12, 20, 6000)
    assert not r["nan"] and r["lost_atoms"] == 0
    assert r["one_disk_clumps"] > 0 and r["rigid_clumps"] > 0 and r["largest_clump_disks"] >= 4
    assert r["peak_stress_MPa"] > 1.0, "the platens loaded the specimen"


def test_grazing_wall_contacts_gain_no_energy(tmp_path):
    out = S.grazing(tmp_path, 20000)
    for name, r in out.items():
        assert r["fraction_of_steps_in_contact"] > 0.9, name
        # largest rise of the energy above its running minimum, over the kinetic energy:
        # measured 5e-8 (frictionless, convex vertex) to 1.7e-4 (impact on a concave bend)
        assert r["max_energy_gain_rel"] < 1e-3, (name, r)
    assert abs(out["convex_mu0"]["final_energy_change_rel"]) < 1e-6, "frictionless: conserved"
    assert out["convex_mu0.5"]["final_energy_change_rel"] < 0, "friction dissipates"


def test_energy_balance_closes_through_failure(tmp_path):
    r = S.energy_balance(tmp_path, 16, 28, 20000)
    assert not r["nan"] and r["lost_atoms"] == 0
    assert r["cracks"] > 50 and r["final_over_peak_stress"] < 0.5, "loaded past the peak"
    for k in ("dissipated_damping_J", "dissipated_friction_J", "released_bonds_J"):
        assert r[k] > 0.01 * r["work_walls_J"], k
    # work of the walls = stored + dissipated + kinetic, at every output step under load
    # (measured 8e-4 on this fast, violent failure)
    assert r["energy_balance_rel_err"] < 0.01, r


def test_damping_energy_keyword_errors(lmp):
    deck = ("dimension 2\nunits si\natom_style sphere\nregion box block 0 1 0 1 -0.5 0.5\n"
            "create_box 1 box\nfix d all rock/damping 0.7 energy maybe\n")
    res = lmp(deck, check=False)
    assert res.returncode != 0
    assert "Fix rock/damping energy: expected yes or no, got 'maybe'" in (res.error_message() or "")
