"""Genesis and the laboratory-test decks on small specimens: each deck runs to its stop rule on
1 and 2 ranks and writes its files; the derived values are finite and ordered; genesis meets
its installation targets; bad input stops with a clear message."""
import math
import re

import numpy as np
import pytest

from rockdem_tools import report, runner

W, H = 0.008, 0.016


@pytest.fixture(scope="module")
def specimen(tmp_path_factory):
    out = tmp_path_factory.mktemp("spec")
    g = runner.genesis("sulfaset-clumped", W, H, 3, out, quiet=True)
    return out, g


def test_genesis_targets(specimen):
    out, g = specimen
    assert (out / "specimen.data").exists() and (out / "specimen.restart").exists()
    assert abs(g["isotropic_stress_Pa"] / g["target_stress_Pa"] - 1) < 0.05
    assert g["disks"] > 200 and g["bonds"] > g["disks"]
    # at most 1 % floaters (walls counted), placed in their cages, and counted in the report
    assert g["floaters"] <= math.floor(0.01 * g["disks"])
    assert g["floaters_frac"] == pytest.approx(g["floaters"] / g["disks"], rel=1e-9)
    # the share of the disks in grains of two or more, as the specimen report counts it
    assert 0.4 < g["clumped_share"] < 0.8
    assert g["clumped_share"] == pytest.approx(g["report"]["clumped_share"], abs=1e-12)
    # porosity in measurement circles clear of the walls (PFC's measure) and in the vessel,
    # whose looser layer against the walls counts too (the target is checked below, on a
    # specimen with an interior: this one is 32 Rmin wide)
    assert g["vessel_porosity"] > g["porosity"] > 0.0
    log = (out / "genesis.log").read_text()
    m = re.search(r"rock/clump \(clump mode\): (\d+) disks.*?(\d+) free disks", log)
    assert m, "the clumped set stamps clumps"
    disks, free = int(m.group(1)), int(m.group(2))
    assert (disks - free) / disks >= 0.99, "clumped fraction reaches its target"


def test_stiff_set_genesis_ends_with_at_most_one_percent_floaters(tmp_path):
    """ldb-clumped (sigma0 / Ec about 2e-6): its floaters lose their contacts again in the
    settling rounds (about 2 % after 40), and the last placement without settling leaves at
    most 1 % at the bonding, at the isotropic stress within 5 % of sigma0."""
    g = runner.genesis("ldb-clumped", 0.015, 0.03, 1, tmp_path, quiet=True)
    assert g["floaters"] <= math.floor(0.01 * g["disks"])
    assert abs(g["isotropic_stress_Pa"] / g["target_stress_Pa"] - 1) < 0.05
    log = (tmp_path / "genesis.log").read_text()
    m = re.search(r"GENESIS note: (\d+) floaters after the settling rounds, (\d+) once placed", log)
    assert m and int(m.group(1)) > g["floaters"] == int(m.group(2))


@pytest.fixture(scope="module")
def demo_specimens(tmp_path_factory):
    """The demo's specimen (15 x 30 mm, about 1200 disks, seed 1) made on 1 and on 2 ranks."""
    out = {}
    for n in (1, 2):
        d = tmp_path_factory.mktemp(f"demo{n}")
        out[n] = runner.genesis("sulfaset-clumped", 0.015, 0.03, 1, d, np_ranks=n, quiet=True)
    return out


def test_genesis_porosity_target(demo_specimens):
    """The porosity in the measurement circles is the target within 0.005; the vessel's is
    higher (wall layer)."""
    for n, g in demo_specimens.items():
        print(f"{n} rank(s): porosity: circles {g['porosity']:.4f}, vessel "
              f"{g['vessel_porosity']:.4f}, target {g['target_porosity']}")
        assert abs(g["porosity"] - g["target_porosity"]) <= 0.005
        assert g["vessel_porosity"] > g["porosity"] + 0.005
        assert abs(g["isotropic_stress_Pa"] / g["target_stress_Pa"] - 1) < 0.05
        assert g["floaters"] <= math.floor(0.01 * g["disks"])


def test_genesis_two_ranks_same_statistics(demo_specimens):
    """A dynamic packing is chaotic in round-off, so 1 and 2 ranks give different specimens
    with the same statistics: porosity within 0.002, coordination within 2 %, the same number
    of disks, bonds within the seed-to-seed scatter."""
    g1, g2 = demo_specimens[1], demo_specimens[2]
    print(f"1 vs 2 ranks: porosity {g1['porosity']:.4f} {g2['porosity']:.4f} (vessel "
          f"{g1['vessel_porosity']:.4f} {g2['vessel_porosity']:.4f}), coordination "
          f"{g1['coordination']:.3f} {g2['coordination']:.3f}, bonds {g1['bonds']} {g2['bonds']}")
    assert g2["disks"] == g1["disks"]
    assert abs(g2["porosity"] - g1["porosity"]) < 0.002
    assert abs(g2["vessel_porosity"] - g1["vessel_porosity"]) < 0.002
    assert abs(g2["coordination"] / g1["coordination"] - 1) < 0.02
    # the bond count of one specimen scatters by 0.95 % (sd) between seeds at this size (5 seeds,
    # doc/results/calibration-sulfaset-clumped.json), and 2 ranks give another realization: a
    # single 1 vs 2 comparison cannot resolve 1 % here. Held to 2 % (about 1.5 sd of a
    # difference); the 1 % acceptance is measured at 30 x 60 mm (sd 0.5 %) by bench genesis.
    assert abs(g2["bonds"] / g1["bonds"] - 1) < 0.02


def test_specimen_report(specimen):
    out, g = specimen
    s = g["report"]
    assert (out / "specimen.json").exists() and (out / "specimen.png").stat().st_size > 10000
    assert s["disks"] == g["disks"] and s["bonds"] == g["bonds"]
    assert s["clumps"] > 0 and s["disks_in_clumps"] + s["free_disks"] == s["disks"]
    assert sum(k * v for k, v in s["clump_size_histogram"].items()) == s["disks_in_clumps"]
    assert s["mean_clump_diameter_mm"] > 2 * s["radius_min_mm"]


def read_data_bonds_and_mols(path):
    """{atom id: molecule id} and the bonds (id1, id2) of a genesis data file."""
    from rockdem_tools import specimen as sp
    a, b = sp.read_data_file(path)
    return dict(zip(a["id"].tolist(), a["mol"].tolist())), list(zip(b["i"].tolist(),
                                                                     b["j"].tolist()))


def test_no_bond_inside_a_clump(specimen):
    out, g = specimen
    mols, bonds = read_data_bonds_and_mols(out / "specimen.data")
    assert bonds
    assert all(mols[i] != mols[j] for i, j in bonds)


def test_genesis_is_deterministic(tmp_path, specimen):
    out, g = specimen
    runner.genesis("sulfaset-clumped", W, H, 3, tmp_path, quiet=True)
    a = (out / "specimen.data").read_text().splitlines()[2:]
    b = (tmp_path / "specimen.data").read_text().splitlines()[2:]
    assert a == b, "same seed, parameters and rank count: identical data file"


@pytest.fixture(scope="module")
def tests_done(specimen, tmp_path_factory):
    out, g = specimen
    spec = out / "specimen.restart"
    res = {}
    for name, s3 in (("ucs", 0.0), ("bx2", 2e6)):
        d = tmp_path_factory.mktemp(name)
        (d / "clumps.rigid").write_bytes((out / "clumps.rigid").read_bytes())
        res[name] = (d, runner.compression("sulfaset-clumped", spec, s3, 0.4, d, quiet=True))
    d = tmp_path_factory.mktemp("braz")
    (d / "clumps.rigid").write_bytes((out / "clumps.rigid").read_bytes())
    res["braz"] = (d, runner.brazilian("sulfaset-clumped", spec, 0.1, d, quiet=True))
    return res


def test_decks_write_every_file(tests_done):
    for name, (d, r) in tests_done.items():
        for f in ("log.lammps", "timeseries.txt", "cracks.txt", "final.dump"):
            assert (d / f).exists() and (d / f).stat().st_size > 0, f"{name}: {f}"
        assert r["steps"] > 0


def test_compression_stops_by_its_rule_and_values_are_ordered(tests_done):
    ucs = report.load_test("compression", tests_done["ucs"][0] / "timeseries.txt",
                           log=tests_done["ucs"][0] / "log.lammps")
    bx = report.load_test("compression", tests_done["bx2"][0] / "timeseries.txt",
                          sigma3_MPa=2.0, log=tests_done["bx2"][0] / "log.lammps")
    br = report.load_test("brazilian", tests_done["braz"][0] / "timeseries.txt",
                          log=tests_done["braz"][0] / "log.lammps")
    du, db, dr = ucs["derived"], bx["derived"], br["derived"]
    s = ucs["series"]
    # stop rule: below 0.7 x peak, past 2 x the strain at peak
    assert s["axial_stress_MPa"][-1] < 0.7 * du["peak_MPa"] + 0.05 * du["peak_MPa"]
    assert s["axial_strain"][-1] > 2 * du["strain_at_peak"]
    for v in (du["peak_MPa"], du["E_GPa"], du["nu"], dr["sigma_t_MPa"]):
        assert v is not None and math.isfinite(v)
    assert du["sigma_ci_MPa"] < du["peak_MPa"]
    assert dr["sigma_t_MPa"] < du["peak_MPa"]
    assert db["peak_MPa"] > du["peak_MPa"], "confined peak above the unconfined one"
    assert du["E_GPa"] > 0
    # stop rules: cracks formed after the peak (not an elastic seating transient), and the
    # Brazilian stopped only once D/(4 Rmax) cracks had formed (not at a local break)
    assert s["cracks_total"][-1] > s["cracks_total"][du["peak_index"]]
    bs = br["series"]
    need = tests_done["braz"][1]["split_cracks_required"]
    assert need == math.floor(dr["diameter_m"] / (4 * 0.25e-3 * 1.5)) + 1    # Rmax = 1.5 Rmin
    assert bs["cracks_total"][-1] >= need


def test_brazilian_fmax_is_frozen_at_the_split(tests_done):
    """The deck's Fmax is the largest force of the series' rows up to the split (the first row
    below 0.3 x the peak with cracks since it), the largest force after the split is that of
    the rows from the split on, and the test ran on past it to 2 x the displacement at the
    peak; the tools find the same split and the same peak."""
    d, r = tests_done["braz"]
    t = report.load_test("brazilian", d / "timeseries.txt", log=d / "log.lammps")
    s, dv = t["series"], t["derived"]
    split = r["split_step"]
    assert split > 0, "the disk split before the stop"
    step, F = s["step"], s["force_N_per_m"]
    # RESULT values carry 6 significant digits
    assert r["peak_force_N_per_m"] == pytest.approx(np.max(F[step <= split]), rel=1e-5)
    assert r["force_after_split_N_per_m"] == pytest.approx(np.max(F[step >= split]), rel=1e-5)
    k = int(np.argmin(np.abs(step - split)))
    assert r["split_frac"] == 0.3 and F[k] < 0.3 * r["peak_force_N_per_m"]
    assert s["cracks_total"][k] >= r["split_cracks_required"]
    assert s["displacement"][-1] > 2 * s["displacement"][dv["peak_index"]] * 0.9
    assert dv["split_rule"] and dv["split_index"] is not None
    assert dv["step_at_split"] == split
    assert dv["Fmax_N_per_m"] == pytest.approx(r["peak_force_N_per_m"], rel=1e-5)
    assert r["sigma_t_MPa"] * (1 - 1e-9) <= dv["sigma_t_MPa"] <= 1.1 * r["sigma_t_MPa"]


def _ucs(specimen, out, ranks, **extra):
    spec_dir, _ = specimen
    out.mkdir(parents=True, exist_ok=True)
    (out / "clumps.rigid").write_bytes((spec_dir / "clumps.rigid").read_bytes())
    v = dict({"set": "sulfaset-clumped", "spec": spec_dir / "specimen.restart", "sigma3": 0.0,
              "speed": 0.4, "out": out}, **extra)
    r = runner.run_deck("compression.lmp", v, out, np_ranks=ranks, quiet=True)
    assert r["steps"] > 0
    return report.load_test("compression", out / "timeseries.txt", log=out / "log.lammps")


def test_compression_two_ranks_identical_before_the_first_crack(specimen, tests_done, tmp_path):
    """Undamped, 1 and 2 ranks give the same record up to the first crack: the stresses and
    strains of the platens bit for bit, the lateral strain to round-off. With the decks' local damping (0.7) they
    differ by up to 6.5e-4 of the stress before the first crack (measured, 8 x 16 mm, seed 3):
    the sign(v) of local damping turns a round-off difference into a finite one; where that
    difference enters was not found."""
    # maxsteps is a step number (the test starts at the step genesis ended): 30000 steps more
    start = int(report.load_test("compression", tests_done["ucs"][0] / "timeseries.txt",
                                 log=tests_done["ucs"][0] / "log.lammps")["series"]["step"][0])
    t = {n: _ucs(specimen, tmp_path / f"r{n}", n, damping=0.0,
                 maxsteps=start + 30000)["series"] for n in (1, 2)}
    cracked = t[1]["cracks_total"] > 0
    first = int(np.argmax(cracked)) if cracked.any() else len(cracked)
    print(f"identical rows: {first} of {len(cracked)}, stress up to "
          f"{t[1]['axial_stress_MPa'][:first].max():.3f} MPa")
    assert first > 10, "loaded elastically (to about 40 % of the peak) before the first crack"
    for key in ("step", "axial_strain", "axial_stress_MPa", "cracks_total"):
        np.testing.assert_array_equal(t[1][key][:first], t[2][key][:first], err_msg=key)
    # the lateral strain is a reduction over the outermost disks: round-off (1e-14 measured)
    np.testing.assert_allclose(t[1]["lateral_strain"][:first], t[2]["lateral_strain"][:first],
                               rtol=1e-9, atol=1e-13)


def test_compression_on_two_ranks(specimen, tests_done, tmp_path):
    """With damping, after the first crack the runs diverge (chaos): on one specimen the peak
    stays close and the failure is of the same kind."""
    t2 = _ucs(specimen, tmp_path, 2)
    d1 = tests_done["ucs"][0]
    t1 = report.load_test("compression", d1 / "timeseries.txt", log=d1 / "log.lammps")
    p1, p2 = t1["derived"]["peak_MPa"], t2["derived"]["peak_MPa"]
    print(f"peak 1 rank {p1:.4f}, 2 ranks {p2:.4f} MPa")
    # one realization each; the seed-to-seed sd of sigma_c at this size is about 8 %
    assert abs(p2 / p1 - 1) < 0.25
    c1, c2 = t1["series"]["cracks_total"][-1], t2["series"]["cracks_total"][-1]
    assert 0.5 < c2 / c1 < 2, "a comparable crack count at the stop"
    assert t2["derived"]["post_peak"] and t1["derived"]["post_peak"]


@pytest.mark.parametrize("var, value, message", [
    ("clumps", "rigid", "clumps = rigid must be auto, yes, no or cluster"),
    ("cluster_factor", "0", "cluster_factor = 0 must be > 0"),
    ("clump_select", "edge", "clump_select = edge must be centre or overlap"),
])
def test_genesis_bad_switches_are_clear_errors(tmp_path, var, value, message):
    with pytest.raises(runner.RunError, match=re.escape(message)):
        runner.run_deck("genesis.lmp", {"set": "sulfaset-clumped", "W": W, "H": H, "seed": 1,
                                        "out": tmp_path, var: value}, tmp_path, quiet=True)
    with pytest.raises(runner.RunError, match="needs a stamp radius"):
        runner.run_deck("genesis.lmp", {"set": "ldb-parametric", "W": W, "H": H, "seed": 1,
                                        "out": tmp_path, "clumps": "yes"}, tmp_path, quiet=True)


def test_genesis_clump_select_overlap(specimen, tmp_path):
    """-var clump_select overlap: on the same packing (same seed) stamps that take every disk
    they overlap put more disks into clumps of two or more, and larger ones, than stamps that
    take the disks whose centres they hold; the clumped fraction still reaches its target.
    The choice is kept in the genesis report and in the key of a resumed genesis."""
    out, g = specimen
    r = runner.genesis("sulfaset-clumped", W, H, 3, tmp_path, clump_select="overlap", quiet=True)
    assert r["clump_select"] == "overlap" and g["clump_select"] == "centre"

    def clumped(log):
        m = re.search(r"rock/clump \(clump mode\): (\d+) disks, \d+ contacts, (\d+) clumps "
                      r"\((\d+) of one disk, (\d+) of 2 or more disks.*?max (\d+) disks\), "
                      r"(\d+) free disks", log)
        n, nc, n1, n2, mx, free = map(int, m.groups())
        return n, n - free - n1, mx, free
    n, multi_c, max_c, free_c = clumped((out / "genesis.log").read_text())
    n_o, multi_o, max_o, free_o = clumped((tmp_path / "genesis.log").read_text())
    assert n_o == n, "same packing before the stamps"
    assert multi_o > multi_c and max_o > max_c
    assert (n - free_o) / n >= 0.99
    # visited in tag order, where a centre stamp takes one disk at most after the first,
    # overlap stamps put more than 1.5 x as many disks into grains
    tag = {"clump_order": "tag"}
    runner.genesis("sulfaset-clumped", W, H, 3, tmp_path / "tc", stamping=tag, quiet=True)
    runner.genesis("sulfaset-clumped", W, H, 3, tmp_path / "to", clump_select="overlap",
                   stamping=tag, quiet=True)
    _, multi_tc, max_tc, _ = clumped((tmp_path / "tc" / "genesis.log").read_text())
    _, multi_to, max_to, _ = clumped((tmp_path / "to" / "genesis.log").read_text())
    assert multi_to > 1.5 * multi_tc and max_to > max_tc
    assert multi_c > 1.3 * multi_tc, "the random order puts more disks into grains"
    assert r["disks"] == g["disks"]
    with pytest.raises(runner.RunError, match="must be 'centre' or 'overlap'"):
        runner.run_specimen_tests("sulfaset-clumped", 1, W, H, tmp_path, clump_select="edge")


def test_cluster_genesis(tmp_path):
    """-var clumps cluster: bonds inside a cluster are type 2, bonds between clusters (and free
    disks) type 1; every touching pair inside a cluster is bonded; no rigid-clump file."""
    r = runner.run_deck("genesis.lmp", {"set": "ldb-parametric", "W": 0.012, "H": 0.024,
                                        "seed": 2, "out": tmp_path, "clumps": "cluster",
                                        "p_clump_rad": 1.0e-3}, tmp_path, "genesis.log",
                        quiet=True)
    assert r["clumps"] == "cluster"
    assert not (tmp_path / "clumps.rigid").exists()
    from rockdem_tools import specimen as sp
    a, b = sp.read_data_file(tmp_path / "specimen.data")
    mols = dict(zip(a["id"].tolist(), a["mol"].tolist()))
    types = {1: 0, 2: 0}
    for t, i, j in b.tolist():
        types[t] += 1
        assert (mols[i] == mols[j]) == (t == 2), f"bond {i}-{j} of type {t}"
    assert types[2] > 0 and types[1] > types[2]
    log = (tmp_path / "genesis.log").read_text()
    assert "run the test decks with -var clumped_spec no" in log


def test_unknown_parameter_set_is_a_clear_error(tmp_path):
    with pytest.raises(runner.RunError, match="unknown parameter set 'granite-x'"):
        runner.read_parameters("granite-x")
    with pytest.raises(runner.RunError, match="Cannot open input script .*granite-x.lmp"):
        runner.genesis("granite-x", W, H, 1, tmp_path, quiet=True)


def num(log, name):
    """The last value of an equal-style variable as the log echoes it after substitution."""
    return float(re.findall(rf"^variable {name} equal ([-+0-9.eE]+)\s*$", log, re.M)[-1])


def jaw_vertices(log, fix):
    """The vertices of a rock/wall polyline as the deck issued it (echoed in the log)."""
    line = [l for l in log.splitlines() if l.startswith(f"fix {fix} all rock/wall")][-1]
    v = line.split("points")[1].split("velocity")[0].split()
    return np.array([float(x) for x in v]).reshape(-1, 2)


@pytest.mark.parametrize("np_ranks", [1, 2])
def test_brazilian_curved_jaws(specimen, tmp_path, np_ranks):
    """-var jaws curved: two ISRM jaws, arcs of radius 1.5 D/2 touching the disk at its lowest
    and highest points, 0.6 D wide; the test runs to its stop rule on 1 and 2 ranks."""
    out, g = specimen
    (tmp_path / "clumps.rigid").write_bytes((out / "clumps.rigid").read_bytes())
    r = runner.run_deck("brazilian.lmp", {"set": "sulfaset-clumped",
                                          "spec": out / "specimen.restart", "speed": 0.1,
                                          "jaws": "curved", "out": tmp_path},
                        tmp_path, np_ranks=np_ranks, quiet=True)
    assert r["jaws"] == "curved"
    log = (tmp_path / "log.lammps").read_text()
    D = num(log, "D")    # the RESULT line has 6 digits
    xc = num(log, "xc")
    y0, y1 = num(log, "y0"), num(log, "y1")
    # each jaw is placed where it touches its first disk: at or beyond the disk's extreme
    # point (a disk off the axis can stand proud of the cut circle)
    ybj, ytj = num(log, "ybj"), num(log, "ytj")
    assert ybj <= y0 + 1e-12 and ytj >= y1 - 1e-12
    assert y0 - ybj < 0.05 * D and ytj - y1 < 0.05 * D
    for fix, yc, lowest in (("bot", ybj + 0.75 * D, True), ("top", ytj - 0.75 * D, False)):
        v = jaw_vertices(log, fix)
        assert len(v) == 33
        assert np.allclose(np.hypot(v[:, 0] - xc, v[:, 1] - yc), 0.75 * D, rtol=1e-9)
        ext = v[:, 1].min() if lowest else v[:, 1].max()
        assert ext == pytest.approx(ybj if lowest else ytj, abs=1e-12)
        assert v[:, 0].max() - v[:, 0].min() == pytest.approx(0.6 * D, rel=1e-9)
        # listed in the flat platen's direction: left to right below, right to left above
        assert np.all(np.diff(v[:, 0]) > 0) if lowest else np.all(np.diff(v[:, 0]) < 0)
    t = report.load_test("brazilian", tmp_path / "timeseries.txt", log=tmp_path / "log.lammps")
    # the displacement counts from the first touch, and no disk starts inside a jaw
    assert abs(t["series"]["displacement"][0]) < 1e-3 * D
    assert t["series"]["force_N_per_m"][0] < 0.05 * t["derived"]["Fmax_N_per_m"]
    assert t["derived"]["displacement_at_peak_m"] < 0.05 * D
    assert math.isfinite(t["derived"]["sigma_t_MPa"]) and t["derived"]["sigma_t_MPa"] > 0
    assert t["series"]["cracks_total"][-1] >= r["split_cracks_required"]
    # the split rule fired (not maxsteps), and the tools find the same split
    assert 0 < r["split_step"] < r["steps"] and t["derived"]["split_index"] is not None


def test_brazilian_bad_switches_are_clear_errors(specimen, tmp_path):
    out, g = specimen
    with pytest.raises(runner.RunError, match="jaws = round must be flat or curved"):
        runner.run_deck("brazilian.lmp", {"set": "sulfaset-clumped",
                                          "spec": out / "specimen.restart", "jaws": "round",
                                          "out": tmp_path}, tmp_path, quiet=True)
    for bad in ("0", "0.8"):
        with pytest.raises(runner.RunError,
                           match=re.escape(f"splitfrac = {bad} must be > 0 and <= frac (0.7)")):
            runner.run_deck("brazilian.lmp", {"set": "sulfaset-clumped",
                                              "spec": out / "specimen.restart", "splitfrac": bad,
                                              "out": tmp_path}, tmp_path, quiet=True)
    with pytest.raises(runner.RunError, match="must be 'flat' or 'curved'"):
        runner.run_specimen_tests("sulfaset-clumped", 1, W, H, tmp_path, jaws="round")


def test_compression_postfac_stops_at_the_drop_with_the_same_answer(specimen, tests_done,
                                                                     tmp_path):
    """-var postfac 1: the UCS stops at the drop below frac x peak without running on to twice
    the strain at the peak; up to there it is the same run, so the peak is the same to the
    bit, in fewer steps."""
    out, g = specimen
    d = tmp_path / "ucs"
    d.mkdir()
    (d / "clumps.rigid").write_bytes((out / "clumps.rigid").read_bytes())
    r = runner.compression("sulfaset-clumped", out / "specimen.restart", 0.0, 0.4, d, quiet=True,
                           deck_vars={"postfac": 1.0})
    ref = tests_done["ucs"][1]
    for k in ("peak_stress_MPa", "strain_at_peak", "peak_step"):
        assert r[k] == ref[k], k
    assert r["steps"] < ref["steps"]
    with pytest.raises(runner.RunError, match=re.escape("postfac = 0.5 must be >= 1")):
        runner.compression("sulfaset-clumped", out / "specimen.restart", 0.0, 0.4,
                           tmp_path / "bad", quiet=True, deck_vars={"postfac": 0.5})
