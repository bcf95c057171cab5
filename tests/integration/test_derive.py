"""Derivations of the lab tests (tools/rockdem_tools: labtests, envelope, report, progress) on
synthetic curves with known answers, and their error paths. No LAMMPS needed.
"""
import io as _io
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]

from rockdem_tools import ToolError    # noqa: E402
from rockdem_tools import envelope as env    # noqa: E402
from rockdem_tools import io as rio    # noqa: E402
from rockdem_tools import labtests as lt    # noqa: E402
from rockdem_tools import progress as pg    # noqa: E402
from rockdem_tools import report as rp    # noqa: E402


# ----------------------------------------------------------------------- synthetic curves

def bilinear_test(E=2500.0, nu=0.3, peak=12.0, base=0.0, n=4001, ncracks=400.0,
                  soft=0.5, lin=0.8):
    """Compression record with known answers (stress in MPa, E in MPa): linear (E, nu) up to
    lin x the peak increase, a parabola to the peak with zero slope there, then linear
    softening to soft x peak increase at 3 x the strain at peak. Lateral strain -nu x axial
    in the linear part, dilating faster after it. Cracks: ncracks (x/xp)^4 up to the peak."""
    dpk = peak - base
    e1 = lin * dpk / E                       # end of the linear part
    # parabola s = base + lin dpk + E (e - e1) - E (e - e1)^2 / (2 (ep - e1)) peaks at ep with
    # height (1 - lin) dpk: E (ep - e1) / 2 = (1 - lin) dpk
    ep = e1 + 2 * (1 - lin) * dpk / E
    emax = 3 * ep
    e = np.linspace(0.0, emax, n)
    s = np.where(e <= e1, base + E * e,
                 base + lin * dpk + E * (e - e1) - E * (e - e1) ** 2 / (2 * (ep - e1)))
    post = e > ep
    s[post] = peak - (1 - soft) * dpk * (e[post] - ep) / (emax - ep)
    el = np.where(e <= e1, -nu * e, -nu * e1 - 3 * nu * (e - e1) - 50 * (e - e1) ** 2)
    cr = np.where(e <= ep, ncracks * (e / ep) ** 4, ncracks + 2000 * (e - ep) / ep)
    series = {"step": np.arange(n) * 100.0, "time": np.arange(n) * 1e-6, "axial_strain": e,
              "lateral_strain": el, "axial_stress_MPa": s,
              "lateral_stress_MPa": np.full(n, base), "cracks_total": np.floor(cr),
              "cracks_tension": np.floor(0.8 * cr), "cracks_shear": np.floor(cr) -
              np.floor(0.8 * cr)}
    known = {"E": E, "nu": nu, "peak": peak, "ep": ep, "e1": e1,
             # 2 % crack point: (e/ep)^4 = 0.02
             "e_ci": ep * 0.02 ** 0.25}
    return series, known


def bilinear_stress(e, known, E, peak, base=0.0, lin=0.8):
    dpk = peak - base
    e1, ep = known["e1"], known["ep"]
    return base + E * e if e <= e1 else \
        base + lin * dpk + E * (e - e1) - E * (e - e1) ** 2 / (2 * (ep - e1))


def write_series(path, series, header=True):
    names = list(series)
    with open(path, "w") as f:
        if header:
            f.write("# " + " ".join(names) + "\n")
        for row in zip(*series.values()):
            f.write(" ".join(f"{v:.10g}" for v in row) + "\n")
    return path


def brazilian_series(fmax=1.0e5, n=801, D=0.03):
    d = np.linspace(0, 1e-4, n)
    dp = 0.6e-4
    F = np.where(d <= dp, fmax * (d / dp) ** 1.5, fmax * (1 - 3 * (d - dp) / 1e-4))
    cr = np.floor(np.where(d <= dp, 50 * (d / dp) ** 3, 50 + 1e6 * (d - dp)))
    return {"step": np.arange(n), "time": np.arange(n) * 1e-6, "displacement": d,
            "force_N_per_m": F, "cracks_total": cr, "cracks_tension": cr,
            "cracks_shear": np.zeros(n)}


# ------------------------------------------------------------------------------------ peak

def test_find_peak_and_post_peak():
    s, k = bilinear_test()
    pk = lt.find_peak(s["axial_stress_MPa"])
    assert pk.value == pytest.approx(12.0, rel=1e-6)
    assert s["axial_strain"][pk.index] == pytest.approx(k["ep"], rel=1e-3)
    assert pk.post_peak and pk.drop == pytest.approx(0.5, rel=1e-6)
    # a record cut at the peak has no post-peak
    rising = s["axial_stress_MPa"][:pk.index + 1]
    assert not lt.find_peak(rising).post_peak
    with pytest.raises(ValueError, match="no post-peak"):
        lt.find_peak(rising, require_post_peak=True)
    # a tiny dip is not a post-peak (min_drop 5 %)
    assert not lt.find_peak([0, 5, 10, 9.8]).post_peak
    assert lt.find_peak([0, 5, 10, 9.4]).post_peak


def test_find_peak_errors():
    with pytest.raises(ValueError, match="empty"):
        lt.find_peak([])
    with pytest.raises(ValueError, match="no peak"):
        lt.find_peak(np.zeros(10))
    with pytest.raises(ValueError, match="no finite"):
        lt.find_peak([np.nan, np.nan])
    with pytest.raises(ToolError):    # DerivationError is both ValueError and ToolError
        lt.find_peak([])


# --------------------------------------------------------------------------------- E and nu

@pytest.mark.parametrize("method", ["tangent", "secant"])
def test_E_nu_bilinear_known(method):
    s, k = bilinear_test(E=2500.0, nu=0.3)
    E = lt.youngs_modulus(s["axial_strain"], s["axial_stress_MPa"], method=method)
    nu = lt.poisson_ratio(s["axial_strain"], s["lateral_strain"], s["axial_stress_MPa"],
                          method=method)
    assert E == pytest.approx(2500.0, rel=1e-6)
    assert nu == pytest.approx(0.3, rel=1e-6)


def test_E_tangent_vs_secant_parabola():
    """sigma = P (2x - x^2), x = e/ep: at 50 % of peak x = 1 - sqrt(1/2), tangent
    2 sqrt(1/2) P/ep, secant 0.5 P / (x ep)."""
    P, ep = 10.0, 0.004
    e = np.linspace(0, 1.5 * ep, 20001)
    x = e / ep
    sig = np.where(x <= 1, P * (2 * x - x * x), P * (1 - 0.8 * (x - 1)))
    x50 = 1 - math.sqrt(0.5)
    tan = 2 * math.sqrt(0.5) * P / ep
    sec = 0.5 * P / (x50 * ep)
    assert lt.youngs_modulus(e, sig, method="secant") == pytest.approx(sec, rel=1e-6)
    # narrow band: the local least squares is the derivative
    assert lt.youngs_modulus(e, sig, band=0.01) == pytest.approx(tan, rel=1e-3)
    # default band (40-60 %) on a curved branch: within 1 %
    assert lt.youngs_modulus(e, sig) == pytest.approx(tan, rel=1e-2)
    assert lt.DEFAULT_METHOD == "tangent"


def test_E_base_is_first_sample_deviator():
    """A confined test starts at sigma3: E and nu come from the deviator (base = first
    sample), the peak is sigma1."""
    s, k = bilinear_test(E=3000.0, nu=0.25, peak=20.0, base=3.0)
    d = lt.derive_compression(s)
    assert d["peak_MPa"] == pytest.approx(20.0, rel=1e-6)
    assert d["E_MPa"] == pytest.approx(3000.0, rel=1e-6)
    assert d["E_secant_MPa"] == pytest.approx(3000.0, rel=1e-6)
    assert d["nu"] == pytest.approx(0.25, rel=1e-6)
    assert d["base_MPa"] == 3.0


def test_E_coarse_sampling_uses_chord():
    s, k = bilinear_test(n=31)    # ~1 sample in the 40-60 % band
    e, sig = s["axial_strain"], s["axial_stress_MPa"]
    pk = lt.find_peak(sig)
    lo, hi = pk.level(0.4), pk.level(0.6)
    assert np.count_nonzero((sig[:pk.index + 1] >= lo) & (sig[:pk.index + 1] <= hi)) < 3
    assert lt.youngs_modulus(e, sig) == pytest.approx(2500.0, rel=1e-6)


def test_E_with_noise():
    s, k = bilinear_test(n=4001)
    rng = np.random.default_rng(1)
    noisy = s["axial_stress_MPa"] + rng.normal(0, 0.05, s["axial_strain"].size)
    E = lt.youngs_modulus(s["axial_strain"], noisy)
    assert E == pytest.approx(2500.0, rel=0.05)


def test_E_nu_errors():
    s, k = bilinear_test()
    e, sig = s["axial_strain"], s["axial_stress_MPa"]
    with pytest.raises(ValueError, match="method"):
        lt.youngs_modulus(e, sig, method="chord")
    with pytest.raises(ValueError, match="different lengths"):
        lt.youngs_modulus(e[:-1], sig)
    with pytest.raises(ValueError, match="empty"):
        lt.youngs_modulus([], [])
    with pytest.raises(ValueError, match="level"):
        lt.youngs_modulus(e, sig, level=1.5)
    with pytest.raises(ValueError, match="band"):
        lt.youngs_modulus(e, sig, band=0.6)
    with pytest.raises(ValueError, match="no peak"):
        lt.youngs_modulus(e, np.zeros_like(e))


# ------------------------------------------------------------------- sigma_ci and lateral

def test_crack_initiation_known_2_percent_point():
    s, k = bilinear_test(ncracks=20000.0)
    r = lt.crack_initiation(s["axial_stress_MPa"], s["cracks_total"],
                            strain=s["axial_strain"])
    expect = bilinear_stress(k["e_ci"], k, 2500.0, 12.0)
    assert r["threshold"] == pytest.approx(0.02 * 20000, rel=2e-3)
    assert r["strain"] == pytest.approx(k["e_ci"], rel=2e-3)
    assert r["sigma_ci"] == pytest.approx(expect, rel=2e-3)
    assert r["ratio"] == pytest.approx(expect / 12.0, rel=2e-3)
    # fraction is a parameter
    r10 = lt.crack_initiation(s["axial_stress_MPa"], s["cracks_total"], fraction=0.1,
                              strain=s["axial_strain"])
    assert r10["strain"] == pytest.approx(k["ep"] * 0.1 ** 0.25, rel=2e-3)


def test_crack_initiation_counts_from_start_and_interpolates():
    stress = np.array([0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 7.0])
    cracks = np.array([5, 5, 5, 6, 15, 105, 300], float)    # 5 cracks before loading
    r = lt.crack_initiation(stress, cracks)
    # relative count at peak 100, threshold 2: crossed between samples 3 (1) and 4 (10)
    assert r["cracks_at_peak"] == 100 and r["threshold"] == pytest.approx(2.0)
    assert r["index"] == 4
    assert r["sigma_ci"] == pytest.approx(6.0 + 2.0 * (2 - 1) / (10 - 1))
    r_abs = lt.crack_initiation(stress, cracks, from_start=False)
    assert r_abs["cracks_at_peak"] == 105


def test_crack_initiation_errors():
    with pytest.raises(ValueError, match="no cracks before the peak"):
        lt.crack_initiation([0, 1, 2, 1], [3, 3, 3, 9])
    with pytest.raises(ValueError, match="fraction"):
        lt.crack_initiation([0, 1, 2, 1], [0, 1, 2, 3], fraction=0)
    with pytest.raises(ValueError, match="different lengths"):
        lt.crack_initiation([0, 1, 2], [0, 1])


def test_lateral_strain_at_80_percent():
    s, k = bilinear_test(nu=0.3)
    # 80 % of peak is the end of the linear part: lateral strain -nu e1
    v = lt.lateral_strain_at(s["lateral_strain"], s["axial_stress_MPa"])
    assert v == pytest.approx(-0.3 * k["e1"], rel=1e-3)    # kink between two samples
    # 50 %: -nu x 0.5 peak / E
    v50 = lt.value_at_level(s["lateral_strain"], s["axial_stress_MPa"], 0.5)
    assert v50 == pytest.approx(-0.3 * 6.0 / 2500.0, rel=1e-6)


# ----------------------------------------------------------------------- post-peak, stop

def test_post_peak_truncation():
    s, k = bilinear_test(soft=0.5)
    e, sig = s["axial_strain"], s["axial_stress_MPa"]
    end, dropped = lt.post_peak_end(e, sig, frac=0.7)
    assert dropped
    assert sig[end - 1] < 0.7 * 12.0 <= sig[end - 2]
    # the softening is linear from 12 at ep to 6 at 3 ep: 8.4 at ep + 0.6 (2 ep) / ... 
    e70 = k["ep"] + (12.0 - 8.4) / 6.0 * 2 * k["ep"]
    assert e[end - 1] == pytest.approx(e70, rel=2e-3)
    end_m, _ = lt.post_peak_end(e, sig, frac=0.7, margin=0.2 * k["ep"])
    assert e[end_m - 1] == pytest.approx(e70 + 0.2 * k["ep"], rel=2e-3)
    cut = lt.truncate_post_peak(s, frac=0.7)
    assert all(v.size == end for v in cut.values())
    # never below 0.3 x peak: the whole record
    assert lt.post_peak_end(e, sig, frac=0.3) == (e.size, False)
    with pytest.raises(ValueError, match="frac"):
        lt.post_peak_end(e, sig, frac=1.2)


def test_stop_criterion_incremental_and_array():
    s, k = bilinear_test(soft=0.3)
    e, sig = s["axial_strain"], s["axial_stress_MPa"]
    stop = lt.StopCriterion(frac=0.7, strain_factor=2.0)
    hit = None
    for i, (a, b) in enumerate(zip(e, sig)):
        if stop.update(a, b):
            hit = i
            break
    assert hit is not None
    # both conditions hold at the hit and not one sample earlier
    assert sig[hit] < 0.7 * 12.0 and e[hit] > 2 * k["ep"]
    assert not (sig[hit - 1] < 0.7 * 12.0 and e[hit - 1] > 2 * k["ep"])
    assert stop.peak == pytest.approx(12.0) and stop.strain_at_peak == pytest.approx(
        k["ep"], rel=1e-3)
    assert lt.should_stop(e[:hit + 1], sig[:hit + 1])
    assert not lt.should_stop(e[:hit], sig[:hit])
    assert stop.fraction_done() == 1.0
    # stress low but strain not yet 2 x strain at peak: go on
    st2 = lt.StopCriterion(frac=0.7, strain_factor=2.0)
    for a, b in [(0, 0), (1, 10), (1.5, 5)]:
        assert not st2.update(a, b)
    assert st2.update(2.5, 5)
    # base: measured on the deviator
    st3 = lt.StopCriterion(frac=0.7, base=3.0)
    for a, b in [(0, 3), (1, 13), (3, 11)]:
        assert not st3.update(a, b)    # 11 - 3 = 8 > 0.7 x 10
    assert st3.update(3.1, 9.5)
    with pytest.raises(ValueError, match="frac"):
        lt.StopCriterion(frac=0)


def test_stop_fraction_done():
    st = lt.StopCriterion()
    assert st.fraction_done() == 0.0
    st.update(0.001, 5.0)
    assert st.fraction_done() is None
    assert st.fraction_done(expected_peak_strain=0.005) == pytest.approx(0.1)
    st.update(0.005, 10.0)
    st.update(0.006, 9.0)
    assert st.post_peak
    assert st.fraction_done() == pytest.approx(0.6)


# ------------------------------------------------------------------------------ Brazilian

def test_brazilian_tensile_strength():
    assert lt.tensile_strength(1.0e5, 0.03) == pytest.approx(2e5 / (math.pi * 0.03))
    assert lt.tensile_strength(2.0e5, 0.03, 2.0) == pytest.approx(2e5 / (math.pi * 0.03))
    d = lt.derive_brazilian(brazilian_series(fmax=1.0e5), 0.03)
    assert d["sigma_t_MPa"] == pytest.approx(2e5 / (math.pi * 0.03) * 1e-6, rel=1e-6)
    assert d["post_peak"] and d["displacement_at_peak_m"] == pytest.approx(0.6e-4, rel=1e-3)
    assert d["cracks_total_at_peak"] == pytest.approx(50, abs=1)    # floor() of the count
    with pytest.raises(ValueError, match="diameter"):
        lt.tensile_strength(1e5, 0.0)
    with pytest.raises(ValueError, match="positive"):
        lt.tensile_strength(-1.0, 0.03)
    with pytest.raises(ValueError, match="missing column"):
        lt.derive_brazilian({"displacement": [0, 1]}, 0.03)


def reloaded_brazilian(f1=4.0e4, f2=1.2e5, n=1300):
    """A disk that first loses a protruding grain under a platen (the force to 20 % of 0.3 f1,
    2 cracks), then has a crack that leaves it carrying half of 0.7 f1 (40 cracks), splits at
    f1 (the force to 10 %, 60 cracks), and whose halves the jaws then load again to f2 > f1:
    the record's maximum is the halves', not the disk's."""
    i = np.arange(n, dtype=float)
    F = np.empty(n)
    cr = np.zeros(n)
    F[:100] = 0.3 * f1 * i[:100] / 100                  # to the knock-off
    F[100:110] = 0.06 * f1
    cr[100:] = 2
    F[110:300] = np.linspace(0.06 * f1, 0.7 * f1, 190)   # to the partial crack
    F[300:310] = 0.35 * f1
    cr[300:] = 40
    F[310:500] = np.linspace(0.35 * f1, f1, 190)         # on to the split
    F[500:600] = 0.1 * f1
    cr[500:] = 60
    F[600:1000] = np.linspace(0.1 * f1, f2, 400)         # the halves, reloaded
    F[1000:] = 0.5 * f2
    cr[1000:] = 100
    return {"step": i * 100, "displacement": i * 1e-7, "force_N_per_m": F,
            "cracks_total": cr, "cracks_tension": cr, "cracks_shear": np.zeros(n)}


def test_brazilian_split_freezes_fmax():
    """With the deck's split rule (nsplit cracks, force below 0.3 x peak), sigma_t comes from
    the peak before the split; neither the knock-off (too few cracks) nor the partial crack
    (the disk keeps half its load) is taken for it; the reload of the halves is reported
    apart. Without nsplit the record's maximum is used (older logs)."""
    D, f1, f2 = 0.015, 4.0e4, 1.2e5
    s = reloaded_brazilian(f1, f2)
    d = lt.derive_brazilian(s, D, nsplit=13)
    assert d["split_rule"] and d["split_index"] == 500 and d["split_frac"] == 0.3
    assert d["Fmax_N_per_m"] == pytest.approx(f1, rel=1e-9)
    assert d["sigma_t_MPa"] == pytest.approx(2 * f1 / (math.pi * D) * 1e-6, rel=1e-9)
    assert d["peak_index"] == 499 and d["cracks_total_at_peak"] == 40
    assert d["force_after_split_N_per_m"] == pytest.approx(f2, rel=1e-9)
    assert d["step_at_split"] == 50000
    # each guard matters: fewer cracks take the knock-off for the split, a split fraction
    # above 0.5 the partial crack
    assert lt.derive_brazilian(s, D, nsplit=2)["Fmax_N_per_m"] == pytest.approx(0.3 * f1,
                                                                                 rel=0.02)
    assert lt.derive_brazilian(s, D, nsplit=13, split_frac=0.7)["Fmax_N_per_m"] == \
        pytest.approx(0.7 * f1, rel=0.01)
    # no split found (more cracks needed than ever formed): the record's peak
    d = lt.derive_brazilian(s, D, nsplit=1000)
    assert d["split_index"] is None and d["Fmax_N_per_m"] == pytest.approx(f2)
    d = lt.derive_brazilian(s, D)
    assert not d["split_rule"] and d["Fmax_N_per_m"] == pytest.approx(f2)
    with pytest.raises(ValueError, match="split_frac"):
        lt.derive_brazilian(s, D, nsplit=13, split_frac=1.5)


# ---------------------------------------------------------------------- derive (all of it)

def test_derive_compression_known():
    s, k = bilinear_test(ncracks=20000.0)
    d = lt.derive_compression(s)
    assert d["peak_MPa"] == pytest.approx(12.0, rel=1e-6)
    assert d["E_GPa"] == pytest.approx(2.5, rel=1e-6)
    assert d["E_tangent_GPa"] == d["E_GPa"]
    assert d["nu"] == pytest.approx(0.3, rel=1e-6)
    assert d["sigma_ci_MPa"] == pytest.approx(bilinear_stress(k["e_ci"], k, 2500.0, 12.0),
                                              rel=2e-3)
    assert d["sigma_ci_MPa"] < d["peak_MPa"]
    assert d["lateral_strain_at_level"] == pytest.approx(-0.3 * k["e1"], rel=1e-3)
    assert d["post_peak"] and d["reached_frac"]
    assert d["strain_at_peak"] == pytest.approx(k["ep"], rel=1e-3)
    assert d["notes"] == []
    json.dumps(d)    # JSON-ready


def test_derive_compression_missing_and_empty():
    s, _ = bilinear_test()
    with pytest.raises(ValueError, match=r"missing column\(s\) axial_stress_MPa"):
        lt.derive_compression({"axial_strain": s["axial_strain"]})
    with pytest.raises(ValueError, match="empty"):
        lt.derive_compression({"axial_strain": [], "axial_stress_MPa": []})
    with pytest.raises(ValueError, match="different lengths"):
        lt.derive_compression({"axial_strain": [0, 1], "axial_stress_MPa": [0, 1, 2]})
    with pytest.raises(ValueError, match="no peak"):
        lt.derive_compression({"axial_strain": [0, 1, 2], "axial_stress_MPa": [0, 0, 0]})
    with pytest.raises(ValueError, match="dict of columns"):
        lt.derive_compression([1, 2, 3])
    # optional columns missing: values None with a note, not an error
    d = lt.derive_compression({"axial_strain": s["axial_strain"],
                               "axial_stress_MPa": s["axial_stress_MPa"]})
    assert d["nu"] is None and d["sigma_ci_MPa"] is None and len(d["notes"]) == 2
    # no cracks at all: sigma_ci None with the reason
    s2 = dict(s, cracks_total=np.zeros_like(s["axial_strain"]))
    d2 = lt.derive_compression(s2)
    assert d2["sigma_ci_MPa"] is None and any("no cracks" in n for n in d2["notes"])


# ------------------------------------------------------------------------------- envelope

S3 = np.array([0.0, 1.0, 2.0, 3.0, 5.0, 10.0])


def test_mc_line_roundtrip():
    a, b = env.mc_line(2.9, 36.1)
    c, phi = env.mc_from_line(a, b)
    assert (c, phi) == pytest.approx((2.9, 36.1))
    assert b == pytest.approx((1 + math.sin(math.radians(36.1))) /
                              (1 - math.sin(math.radians(36.1))))


def test_fit_mohr_coulomb_exact_and_noisy():
    s1 = env.mohr_coulomb(S3, 2.95, 35.1)
    f = env.fit_mohr_coulomb(S3, s1)
    assert f.c == pytest.approx(2.95, rel=1e-9) and f.phi_deg == pytest.approx(35.1, rel=1e-9)
    assert f.r2 == pytest.approx(1.0) and f.rms < 1e-9 and f.n == 6
    rng = np.random.default_rng(7)
    s3n = np.repeat(S3, 5)
    s1n = env.mohr_coulomb(s3n, 2.95, 35.1) + rng.normal(0, 0.2, s3n.size)
    g = env.fit_mohr_coulomb(s3n, s1n)
    assert g.c == pytest.approx(2.95, abs=0.25)
    assert g.phi_deg == pytest.approx(35.1, abs=1.0)
    assert 0.95 < g.r2 < 1.0 and 0.1 < g.rms < 0.3
    assert len(g.residuals) == s3n.size


def test_fit_mohr_coulomb_with_brazilian_point():
    # a line through (0, 10) and (-2, 0) and (2, 20): b = 5, a = 10
    f = env.fit_mohr_coulomb([0.0, 2.0], [10.0, 20.0], sigma_t=2.0)
    assert f.includes_tension and f.n == 3
    assert (f.a, f.b) == pytest.approx((10.0, 5.0))
    g = env.fit_mohr_coulomb([0.0, 2.0], [10.0, 20.0], sigma_t=2.0, include_tension=False)
    assert not g.includes_tension and g.n == 2


def test_fit_mohr_coulomb_errors():
    with pytest.raises(ValueError, match="at least 2"):
        env.fit_mohr_coulomb([0.0], [10.0])
    with pytest.raises(ValueError, match="two different sigma3"):
        env.fit_mohr_coulomb([2.0, 2.0], [10.0, 11.0])
    with pytest.raises(ValueError, match="no positive friction"):
        env.fit_mohr_coulomb([0.0, 5.0], [10.0, 12.0])
    with pytest.raises(ValueError, match="differ in length"):
        env.fit_mohr_coulomb([0.0, 5.0], [10.0])
    with pytest.raises(ValueError, match="sigma_t"):
        env.fit_mohr_coulomb([0.0, 5.0], [10.0, 30.0], sigma_t=-1.0)


def test_fit_hoek_brown_exact_fixed_and_free():
    s1 = env.hoek_brown(S3, 12.27, 5.48)
    f = env.fit_hoek_brown(S3, s1)    # sigma_ci from the sigma3 = 0 point
    assert f.sigma_ci == pytest.approx(12.27) and not f.free_sigma_ci
    assert f.m_b == pytest.approx(5.48, rel=1e-6)
    assert f.rms < 1e-6 and f.r2 == pytest.approx(1.0)
    g = env.fit_hoek_brown(S3[1:], s1[1:], free_sigma_ci=True)    # no UCS point needed
    assert g.sigma_ci == pytest.approx(12.27, rel=1e-5)
    assert g.m_b == pytest.approx(5.48, rel=1e-5)
    h = env.fit_hoek_brown(S3[1:], s1[1:], sigma_ci=12.27)
    assert h.m_b == pytest.approx(5.48, rel=1e-6)


def test_fit_hoek_brown_noisy():
    rng = np.random.default_rng(3)
    s3 = np.repeat(S3, 5)
    s1 = env.hoek_brown(s3, 12.0, 5.0) + rng.normal(0, 0.2, s3.size)
    f = env.fit_hoek_brown(s3, s1)
    assert f.m_b == pytest.approx(5.0, rel=0.1)
    g = env.fit_hoek_brown(s3, s1, free_sigma_ci=True)
    assert g.m_b == pytest.approx(5.0, rel=0.15) and g.sigma_ci == pytest.approx(12.0,
                                                                                 rel=0.05)
    assert 0.1 < g.rms < 0.3 and g.rms <= f.rms + 1e-12


def test_fit_hoek_brown_with_tension_point_and_errors():
    s1 = env.hoek_brown(S3, 12.0, 5.0)
    # the HB uniaxial tensile strength with s = 1: sigma3 (sigma1 = 0) root
    t = -12.0 * (5.0 - math.sqrt(25.0 + 4.0)) / 2.0
    f = env.fit_hoek_brown(S3, s1, sigma_t=t)
    assert f.includes_tension and f.m_b == pytest.approx(5.0, rel=1e-5)
    with pytest.raises(ValueError, match="no uniaxial point"):
        env.fit_hoek_brown(S3[1:], s1[1:])
    with pytest.raises(ValueError, match="sigma_ci must be > 0"):
        env.fit_hoek_brown(S3, s1, sigma_ci=-1.0)
    with pytest.raises(ValueError, match="at least 3"):
        env.fit_hoek_brown([0.0, 1.0], [12.0, 16.0], free_sigma_ci=True)


def test_hb_tension_point_residual_along_sigma3():
    assert env.hb_tensile_strength(12.0, 5.0) == pytest.approx(12.0 * (math.sqrt(29) - 5) / 2)
    s1 = env.hoek_brown(S3, 12.0, 5.0)
    # a Brazilian strength consistent with m_b = 8 pulls the fit from 5 toward 8
    st8 = env.hb_tensile_strength(12.0, 8.0)
    f = env.fit_hoek_brown(S3, s1, sigma_t=st8)
    assert 5.0 < f.m_b < 8.0
    assert f.residuals[-1] == pytest.approx(-st8 + env.hb_tensile_strength(12.0, f.m_b))
    g = env.fit_hoek_brown(S3, s1, sigma_t=st8, include_tension=False)
    assert g.m_b == pytest.approx(5.0, rel=1e-6)


def test_nonlinearity_hb_vs_mc():
    s1_hb = env.hoek_brown(S3, 12.0, 8.0)
    nl = env.nonlinearity(S3, s1_hb)
    assert nl["nonlinear"] is True
    assert nl["phi_low_deg"] > nl["phi_high_deg"] + 5
    # low: secant from the UCS to sigma3 = 1
    b = (s1_hb[1] - s1_hb[0]) / 1.0
    assert nl["phi_low_deg"] == pytest.approx(math.degrees(math.asin((b - 1) / (b + 1))))
    assert nl["rms_ratio_hb_mc"] < 1e-3
    assert nl["hb_tangent_phi_low_deg"] == pytest.approx(
        env.friction_angle_from_slope(1 + 8.0 / 2))
    s1_mc = env.mohr_coulomb(S3, 3.0, 35.0)
    nl2 = env.nonlinearity(S3, s1_mc)
    assert nl2["nonlinear"] is False
    assert nl2["phi_low_deg"] == pytest.approx(35.0) and nl2["phi_high_deg"] == \
        pytest.approx(35.0)
    assert env.nonlinearity([0.0, 2.0], [10.0, 20.0])["nonlinear"] is None
    with pytest.raises(ValueError, match=">= 2 confinement"):
        env.nonlinearity([1.0, 1.0], [10.0, 11.0])


def test_confinement_levels_grouping():
    lv, mean, sd, n = env.confinement_levels([0, 2, 0, 2, 3], [10, 20, 12, 22, 25])
    assert lv.tolist() == [0, 2, 3] and mean.tolist() == [11, 21, 25]
    assert n.tolist() == [2, 2, 1] and sd[0] == pytest.approx(math.sqrt(2))


def test_fit_envelope_bundle():
    s1 = env.hoek_brown(S3, 12.27, 5.48)
    e = env.fit_envelope(S3, s1, sigma_t=2.24)
    assert not e["include_tension"]
    assert e["hoek_brown"]["m_b"] == pytest.approx(5.48, rel=1e-6)
    assert e["mohr_coulomb_alt"]["includes_tension"]
    assert e["hoek_brown_free"]["sigma_ci"] == pytest.approx(12.27, rel=1e-5)
    assert e["nonlinearity"]["nonlinear"]
    json.dumps(e)


# --------------------------------------------------------------------------------- readers

def test_read_series_print_and_ave_time(tmp_path):
    s, _ = bilinear_test(n=11)
    p = write_series(tmp_path / "ts.txt", s)
    d = rio.read_series(p, required=lt.COMPRESSION_COLUMNS)
    assert list(d) == list(s)
    np.testing.assert_allclose(d["axial_stress_MPa"], s["axial_stress_MPa"], rtol=1e-9)
    # fix ave/time style: two comment lines, TimeStep and v_ prefixes
    q = tmp_path / "ave.txt"
    q.write_text("# Time-averaged data for fix ts\n# TimeStep v_ea v_sa c_n[1]\n"
                 "0 0 0 0\n100 0.001 2.5 3\n")
    d2 = rio.read_series(q)
    assert list(d2) == ["step", "ea", "sa", "n[1]"] and d2["sa"][1] == 2.5
    # unmarked header line
    r = tmp_path / "plain.txt"
    r.write_text("step force_N_per_m\n0 0\n1 5\n")
    assert rio.read_series(r)["force_N_per_m"].tolist() == [0, 5]
    # a last row cut by a kill is dropped
    u = tmp_path / "cut.txt"
    u.write_text("# a b c\n1 2 3\n4 5 6\n7 8\n")
    assert rio.read_series(u)["a"].tolist() == [1, 4]


def test_read_series_yaml(tmp_path):
    p = tmp_path / "ts.yaml"
    p.write_text("step: [0, 1, 2]\nv_axial_stress_MPa: [0, 1.5, 1.0]\n")
    d = rio.read_series(p)
    assert d["axial_stress_MPa"].tolist() == [0, 1.5, 1.0]
    q = tmp_path / "rows.yml"
    q.write_text("- {step: 0, F: 1}\n- {step: 1, F: 2}\n")
    assert rio.read_series(q)["F"].tolist() == [1, 2]


@pytest.mark.parametrize("content,message", [
    ("", "no data rows"),
    ("# step time\n", "no data rows"),
    ("1 2 3\n4 5 6\n", "no header"),
    ("# a b\n1 2\n3\n4 5\n", "expected 2 columns"),
    ("# a b\n1 2\n3 x\n", "not a number"),
])
def test_read_series_errors(tmp_path, content, message):
    p = tmp_path / "bad.txt"
    p.write_text(content)
    with pytest.raises(ToolError, match=message):
        rio.read_series(p)


def test_read_series_missing(tmp_path):
    with pytest.raises(ToolError, match="does not exist"):
        rio.read_series(tmp_path / "nope.txt")
    p = write_series(tmp_path / "ts.txt", {"step": [0, 1], "time": [0, 1]})
    with pytest.raises(ToolError, match="missing column.*axial_strain"):
        rio.read_series(p, required=("axial_strain",))


def test_load_test_deck_format(tmp_path):
    """The header of inputs/compression.lmp's time series, plus its RESULT lines."""
    s, k = bilinear_test(n=401)
    cols = {"step": s["step"], "time": s["time"], "axial_strain": s["axial_strain"],
            "lateral_strain": s["lateral_strain"], "lateral_strain_walls": s["lateral_strain"],
            "axial_stress_MPa": s["axial_stress_MPa"],
            "lateral_stress_MPa": s["lateral_stress_MPa"], "cracks_total": s["cracks_total"],
            "cracks_tension": s["cracks_tension"], "cracks_shear": s["cracks_shear"]}
    p = write_series(tmp_path / "timeseries.txt", cols)
    log = tmp_path / "log.lammps"
    log.write_text("RESULT peak_stress_MPa 12.0\nRESULT width_m 0.03\nRESULT height_m 0.06\n"
                   "RESULT disks 1500\nRESULT speed_m_s 0.2\n")
    t = rp.load_test("compression", p, seed=4, sigma3_MPa=0.0, log=log)
    assert t["derived"]["E_GPa"] == pytest.approx(2.5, rel=1e-6)
    assert t["results"]["disks"] == 1500 and t["source"] == str(p)
    s_ = rp.summarize([t])
    assert s_["disks"] == 1500 and s_["width_mm"] == pytest.approx(30.0)
    assert s_["platen_speed_m_s"] == 0.2 and s_["seeds"] == 1
    assert s_["c_MPa"]["mean"] is None    # one confinement: no envelope
    b = write_series(tmp_path / "br.txt", brazilian_series())
    blog = tmp_path / "blog"
    blog.write_text("RESULT diameter_m 0.03\n")
    tb = rp.load_test("brazilian", b, seed=4, log=blog)
    assert tb["derived"]["diameter_m"] == 0.03
    with pytest.raises(ToolError, match="diameter is unknown"):
        rp.load_test("brazilian", b, seed=4)
    with pytest.raises(ToolError, match="kind"):
        rp.load_test("shear", b)
    with pytest.raises(ToolError, match="missing column"):
        rp.load_test("compression", b)


def test_read_results(tmp_path):
    p = tmp_path / "log.lammps"
    p.write_text('print "RESULT peak_stress_MPa ${x}"\nRESULT peak_stress_MPa 12.5\n'
                 "RESULT set sulfaset-clumped\nRESULT disks 1200\n")
    r = rio.read_results(p)
    assert r == {"peak_stress_MPa": 12.5, "set": "sulfaset-clumped", "disks": 1200.0}


# -------------------------------------------------------------------------------- progress

def test_progress_eta_by_steps_and_fraction():
    t = [0.0]
    out = _io.StringIO()
    p = pg.Progress(total_steps=1000, label="ucs", interval=0, stream=out, clock=lambda: t[0])
    t[0] = 10.0
    line = p.update(250)
    assert p.rate() == pytest.approx(25.0) and p.eta() == pytest.approx(30.0)
    assert "step 250/1000" in line and "25 %" in line and "left ~30 s" in line
    assert out.getvalue().strip() == line
    q = pg.Progress(interval=60, stream=None, clock=lambda: t[0])
    t[0] = 20.0
    assert q.update(100, fraction=0.25) is not None    # first update always prints
    assert q.eta() == pytest.approx(10.0 * 0.75 / 0.25)
    assert q.update(120, fraction=0.3) is None         # rate-limited
    assert "done" in q.finish()
    assert pg.format_duration(3725) == "1 h 02 min" and pg.format_duration(None) == "?"
    assert pg.format_duration(125) == "2 min 05 s"


def test_thermo_stream():
    ts = pg.ThermoStream()
    rows = [ts.feed(x) for x in ["LAMMPS (4 Feb 2025)", "   Step v_ea v_sa", "  0 0 0",
                                 "WARNING: something", "  100 0.001 2.5",
                                 "Loop time of 1 on 1 procs", "  200 1 1",
                                 "RESULT peak_stress_MPa 12.3", "ERROR: bad"]]
    got = [r for r in rows if r]
    assert got == [{"Step": 0, "v_ea": 0, "v_sa": 0}, {"Step": 100, "v_ea": 0.001,
                                                       "v_sa": 2.5}]
    assert ts.results == {"peak_stress_MPa": 12.3}
    assert ts.errors == ["ERROR: bad"] and len(ts.warnings) == 1


# --------------------------------------------------------------------------------- report

def synthetic_campaign(seeds=(1, 2, 3), c=2.9, phi=36.1, with_brazilian=True, hb=None,
                       levels=(0.0, 1.0, 2.0, 3.0)):
    """Tests of an ensemble whose peaks follow a known MC envelope (or HB if hb=(ci, m))."""
    rng = np.random.default_rng(11)
    tests = []
    for sd in seeds:
        jitter = 1 + 0.01 * rng.standard_normal()
        for s3 in levels:
            pk = (env.hoek_brown(s3, *hb) if hb else env.mohr_coulomb(s3, c, phi)) * jitter
            ser, _ = bilinear_test(E=2510.0 * jitter, nu=0.3, peak=float(pk), base=s3,
                                   n=801, ncracks=3000.0)
            tests.append({"kind": "compression", "seed": sd, "sigma3_MPa": s3, "series": ser,
                          "derived": lt.derive_compression(ser),
                          "results": {"disks": 1234, "width_m": 0.03, "height_m": 0.06,
                                      "speed_m_s": 0.05}})
        if with_brazilian:
            br = brazilian_series(fmax=2.24e6 * math.pi * 0.03 / 2 * jitter)
            tests.append({"kind": "brazilian", "seed": sd, "series": br,
                          "derived": lt.derive_brazilian(br, 0.03), "results": {}})
    return tests


def test_summarize_contract_and_recovery():
    tests = synthetic_campaign()
    s = rp.summarize(tests, set_name="sulfaset-clumped")
    for key in ("seeds", "disks", "width_mm", "height_mm", "platen_speed_m_s"):
        assert key in s
    for key in ("sigma_c_MPa", "sigma_t_MPa", "E_GPa", "nu", "sigma_ci_MPa", "c_MPa",
                "phi_deg", "m_b"):
        assert set(s[key]) >= {"mean", "sd"}, key
        assert s[key]["mean"] is not None and math.isfinite(s[key]["mean"]), key
    assert s["seeds"] == 3 and s["disks"] == 1234
    assert s["width_mm"] == pytest.approx(30.0) and s["height_mm"] == pytest.approx(60.0)
    assert s["platen_speed_m_s"] == 0.05
    a, _ = env.mc_line(2.9, 36.1)
    assert s["sigma_c_MPa"]["mean"] == pytest.approx(a, rel=0.03)
    assert s["sigma_t_MPa"]["mean"] == pytest.approx(2.24, rel=0.03)
    assert s["E_GPa"]["mean"] == pytest.approx(2.51, rel=0.03)
    assert s["nu"]["mean"] == pytest.approx(0.3, rel=1e-6)
    # each seed's peaks are scaled by 1 +- 1 %: c and phi move a little. The least-squares
    # line recovers the straight envelope; the headline pair is the Hoek-Brown equivalent of
    # each seed's HB fit over 0..3 MPa
    assert s["c_lsq_MPa"]["mean"] == pytest.approx(2.9, rel=0.03)
    assert s["phi_lsq_deg"]["mean"] == pytest.approx(36.1, abs=0.5)
    for row in s["envelope_per_seed"]:
        c_hb, phi_hb = env.hb_equivalent_mc(row["hb_sigma_ci"], row["m_b"], 3.0)
        assert row["c_MPa"] == pytest.approx(c_hb, rel=1e-12)
        assert row["phi_deg"] == pytest.approx(phi_hb, rel=1e-12)
        assert row["c_MPa"] != pytest.approx(row["c_lsq_MPa"], rel=1e-3)
    assert s["c_MPa"]["mean"] == pytest.approx(
        np.mean([r["c_MPa"] for r in s["envelope_per_seed"]]), rel=1e-12)
    assert s["c_MPa"]["n"] == 3 and s["sigma_c_MPa"]["sd"] > 0
    assert s["sigma_ci_MPa"]["mean"] < s["sigma_c_MPa"]["mean"]
    assert s["sigma_t_over_sigma_c"]["mean"] == pytest.approx(2.24 / a, rel=0.05)
    assert [r["sigma3_MPa"] for r in s["per_confinement"]] == [0.0, 1.0, 2.0, 3.0]
    # a straight envelope read through a Hoek-Brown fit: the headline phi is off by more
    # than the 3 deg of the acceptance, and the check says so
    assert abs(s["phi_deg"]["mean"] - 36.1) > 3.0
    assert s["acceptance"]["phi_deg"]["pass"] is False
    assert s["acceptance"]["E_GPa"]["pass"] is True
    # a linear (MC) envelope is not flagged non-linear
    assert s["envelope_nonlinear"] is False
    json.dumps(rp._clean(s))


def test_hb_equivalent_mc_reference_values():
    # the reference's sigma_ci and m_b over sigma3max = 3 MPa give its own c and phi
    c, phi = env.hb_equivalent_mc(12.27, 5.48, 3.0)
    assert c == pytest.approx(2.90, abs=0.005) and phi == pytest.approx(36.1, abs=0.05)
    # and the package's pooled fit of the 15 x 30 mm ensemble (sigma_ci 10.82, m_b 5.67)
    c, phi = env.hb_equivalent_mc(10.82, 5.67, 3.0)
    assert c == pytest.approx(2.56, abs=0.005) and phi == pytest.approx(35.9, abs=0.05)
    # a wider range averages flatter parts of the envelope: lower phi, higher c
    c2, phi2 = env.hb_equivalent_mc(12.27, 5.48, 10.0)
    assert phi2 < 36.1 - 3 and c2 > 2.9
    # the equivalent line is a fit to the HB curve over sigma_t..sigma3max: it crosses the
    # curve twice inside that range
    a, b = env.mc_line(*env.hb_equivalent_mc(12.27, 5.48, 3.0))
    xs = np.linspace(-env.hb_tensile_strength(12.27, 5.48), 3.0, 2001)
    d = a + b * xs - env.hoek_brown(xs, 12.27, 5.48)
    assert int(np.sum(np.diff(np.sign(d)) != 0)) == 2
    for bad in ((0.0, 5.0, 3.0), (10.0, -1.0, 3.0), (10.0, 5.0, 0.0)):
        with pytest.raises(lt.DerivationError, match="must be > 0"):
            env.hb_equivalent_mc(*bad)


def test_summarize_headline_c_phi_from_hoek_brown():
    # peaks on the reference's own HB envelope at 0, 2, 3 MPa: the headline pair is its c, phi
    tests = synthetic_campaign(hb=(12.27, 5.48), levels=(0.0, 2.0, 3.0))
    s = rp.summarize(tests, set_name="sulfaset-clumped")
    assert s["c_MPa"]["mean"] == pytest.approx(2.90, rel=0.02)
    assert s["phi_deg"]["mean"] == pytest.approx(36.1, abs=0.3)
    assert s["phi_lsq_deg"]["mean"] < s["phi_deg"]["mean"]
    eq = s["envelope_pooled"]["hoek_brown_equivalent_mc"]
    assert eq["sigma3_max"] == 3.0 and eq["phi_deg"] == pytest.approx(36.1, abs=0.3)
    assert s["acceptance"]["phi_deg"]["pass"] is True
    assert s["acceptance"]["c_MPa"]["pass"] is True


def test_summarize_specimen_keys_from_genesis_records():
    # clumped_share per seed and the largest floater share of the ensemble (floaters_frac, or
    # floaters / disks for records that lack it)
    tests = synthetic_campaign(seeds=(1, 2))
    gens = [{"seed": 1, "disks": 1000, "floaters": 9, "floaters_frac": 0.009,
             "clumped_share": 0.60},
            {"seed": 2, "disks": 1000, "floaters": 7, "clumped_share": 0.62}]
    s = rp.summarize(tests, meta={"genesis": gens}, set_name="sulfaset-clumped")
    assert s["clumped_share"]["mean"] == pytest.approx(0.61) and s["clumped_share"]["n"] == 2
    assert s["floaters_max_frac"] == pytest.approx(0.009)
    gens[1]["floaters"] = 12
    assert rp.summarize(tests, meta={"genesis": gens})["floaters_max_frac"] == pytest.approx(0.012)
    assert rp.summarize(tests)["floaters_max_frac"] is None
    assert "Specimens (genesis)" in rp.markdown(rp._clean(s))


def test_summarize_hb_ensemble_and_ldb_checks():
    tests = synthetic_campaign(hb=(200.0, 25.0), with_brazilian=True,
                               levels=(0.0, 5.0, 10.0, 20.0))
    s = rp.summarize(tests, set_name="ldb-clumped")
    assert s["m_b"]["mean"] == pytest.approx(25.0, rel=0.02)
    assert s["envelope_nonlinear"] is True
    assert s["phi_low_deg"]["mean"] > 45
    assert s["acceptance"]["phi_low_deg"]["pass"] is True
    assert s["acceptance"]["sigma_t_over_sigma_c"]["pass"] is True    # 2.24 / 200


def test_stats():
    assert rp.stats([1.0, 2.0, 3.0]) == {"mean": 2.0, "sd": 1.0, "n": 3,
                                         "values": [1.0, 2.0, 3.0]}
    assert rp.stats([5.0, None, float("nan")])["sd"] == 0.0
    assert rp.stats([])["mean"] is None
    with pytest.raises(ToolError, match="no tests"):
        rp.summarize([])


def test_write_report_files(tmp_path):
    tests = synthetic_campaign(seeds=(1, 2))
    s = rp.write_report(tmp_path / "rep", tests, set_name="sulfaset-clumped",
                        meta={"platen_speed_m_s": 0.1})
    out = tmp_path / "rep"
    for f in ("summary.json", "report.md", "stress_strain.png", "cracks_strain.png",
              "envelope.png", "brazilian.png"):
        assert (out / f).is_file() and (out / f).stat().st_size > 0, f
    j = json.loads((out / "summary.json").read_text())
    assert j["platen_speed_m_s"] == 0.1 and j["seeds"] == 2
    md = (out / "report.md").read_text()
    assert "![" in md and "envelope.png" in md and "12.27" in md and "Definitions" in md
    assert s["figures"] == ["stress_strain.png", "cracks_strain.png", "envelope.png",
                            "brazilian.png"]
    table = rp.format_table(s)
    assert "UCS sigma_c" in table and "11.60 ± 1.00" in table


# ------------------------------------------------------------------------------------ CLI

def run_cli(*args, cwd=None):
    env_ = dict(os.environ)
    env_["PYTHONPATH"] = str(ROOT / "tools") + os.pathsep + env_.get("PYTHONPATH", "")
    return subprocess.run([sys.executable, "-m", "rockdem_tools", *map(str, args)],
                          capture_output=True, text=True, env=env_, cwd=cwd or ROOT,
                          timeout=300)


def test_cli_derive_and_errors(tmp_path):
    s, _ = bilinear_test(n=801)
    p = write_series(tmp_path / "ts.txt", s)
    r = run_cli("derive", "compression", p, "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["E_GPa"] == pytest.approx(2.5, rel=1e-6)
    b = write_series(tmp_path / "br.txt", brazilian_series())
    r = run_cli("derive", "brazilian", b, "--diameter", 0.03)
    assert r.returncode == 0 and "sigma_t_MPa" in r.stdout
    r = run_cli("derive", "brazilian", b)
    assert r.returncode == 1 and "--diameter" in r.stderr
    # the split rule from the command line, and its bad values
    r = run_cli("derive", "brazilian", b, "--diameter", 0.03, "--nsplit", 10, "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["split_rule"] and d["split_frac"] == 0.3
    for args, msg in ((("--split-frac", 1.5), "split_frac = 1.5 must be in (0, 1)"),
                      (("--nsplit", -1), "nsplit = -1.0 must be >= 0")):
        r = run_cli("derive", "brazilian", b, "--diameter", 0.03, "--nsplit", 10, *args)
        assert r.returncode == 1 and msg in r.stderr, r.stderr
        assert "Traceback" not in r.stderr
    r = run_cli("derive", "compression", tmp_path / "missing.txt")
    assert r.returncode == 1 and "does not exist" in r.stderr
    e = tmp_path / "empty.txt"
    e.write_text("")
    r = run_cli("derive", "compression", e)
    assert r.returncode == 1 and "no data rows" in r.stderr
    flat = write_series(tmp_path / "flat.txt", {"axial_strain": [0, 1, 2],
                                                "axial_stress_MPa": [0, 0, 0]})
    r = run_cli("derive", "compression", flat)
    assert r.returncode == 1 and "no peak" in r.stderr
    assert "Traceback" not in r.stderr


def test_cli_report_manifest(tmp_path):
    tests = synthetic_campaign(seeds=(1, 2))
    entries = []
    for i, t in enumerate(tests):
        f = write_series(tmp_path / f"t{i}.txt", t["series"])
        e = {"kind": t["kind"], "seed": t["seed"], "series": f.name}
        if t["kind"] == "compression":
            e["sigma3_MPa"] = t["sigma3_MPa"]
        else:
            e["diameter_m"] = 0.03
        entries.append(e)
    # crack map for the first test: a crack log and a dump
    (tmp_path / "cracks.txt").write_text(
        "# step time mode id1 id2 x y angle size fn fs moment\n"
        "100 1e-5 1 1 2 0.001 0.001 30 5e-4 1 0 0\n200 2e-5 2 2 3 0.002 0.001 100 5e-4 0 1 0\n")
    (tmp_path / "final.dump").write_text(
        "ITEM: TIMESTEP\n300\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff pp\n0 0.01\n"
        "0 0.01\n-0.5 0.5\nITEM: ATOMS id type x y radius\n1 1 0.001 0.001 3e-4\n"
        "2 1 0.002 0.001 3e-4\n")
    entries[0].update(cracks_file="cracks.txt", dump="final.dump")
    m = tmp_path / "manifest.json"
    m.write_text(json.dumps({"set": "sulfaset-clumped", "meta": {"disks": 99, "width_mm": 30,
                                                                "height_mm": 60,
                                                                "platen_speed_m_s": 0.05},
                             "tests": entries}))
    r = run_cli("report", m, "-o", tmp_path / "out", "--json-name", "calibration.json")
    assert r.returncode == 0, r.stderr
    j = json.loads((tmp_path / "out" / "calibration.json").read_text())
    assert j["disks"] == 99 and j["seeds"] == 2 and j["c_lsq_MPa"]["mean"] == pytest.approx(
        2.9, rel=0.02)
    assert "UCS sigma_c" in r.stdout
    assert j["figures"][-1] == "crack_map_UCS_seed_1.png"
    assert (tmp_path / "out" / "crack_map_UCS_seed_1.png").is_file()
    assert "crack_map_UCS_seed_1.png" in (tmp_path / "out" / "report.md").read_text()
    bad = tmp_path / "bad.json"
    bad.write_text('{"tests": []}')
    r = run_cli("report", bad, "-o", tmp_path / "o2")
    assert r.returncode == 1 and "non-empty 'tests'" in r.stderr
    m2 = tmp_path / "m2.json"
    m2.write_text(json.dumps({"tests": [{"kind": "compression", "series": "nope.txt"}]}))
    r = run_cli("report", m2, "-o", tmp_path / "o3")
    assert r.returncode == 1 and "does not exist" in r.stderr
