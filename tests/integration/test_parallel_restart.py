"""One fracture test whose failure sequence is insensitive to round-off (parallel bonded chains
pulled apart, each breaking at its weakest bond) run with newton_bond on/off on 1 and 2 MPI
ranks: the same broken-bond set. And write_restart/read_restart continues exactly like an
uninterrupted run: same crack records, same positions to round-off."""
import numpy as np
import pytest

from rockdem_tools.decks import bond_all, header

A = 0.002          # disk diameter and chain spacing
NCHAIN, NDISK = 8, 16
V = 0.05
DT = 2.0e-7
STEPS = 14000


def build_specimen():
    """The chains, built once on one rank: create_atoms numbers atoms by rank layout, and
    the bond strengths follow the tags, so every run reads the same data file."""
    L = (NDISK - 1) * A
    return header() + f"""
lattice custom {A} a1 1 0 0 a2 0 2 0 a3 0 0 1 basis 0 0 0 origin 0 0 0
region box block {-2 * A} {L + 2 * A} {-2 * A} {2 * NCHAIN * A} -0.5 0.5 units box
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
mass 1 1.0  # unused: per-atom masses from density/disc
region chains block {-0.1 * A} {L + 0.1 * A} {-0.1 * A} {2 * (NCHAIN - 1) * A + 0.1 * A} INF INF units box
create_atoms 1 region chains
set type 1 diameter {A}
set type 1 density/disc 2650
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
bond_style rock/pbond seed 777
bond_coeff 1 1.4e9 2.5 1.0 6.8e6 1.7e6 1e12 0
""" + bond_all(0.999 * A, 1.001 * A) + "write_data chains.data\n"


def chain_deck(newton, data):
    L = (NDISK - 1) * A
    return header(newton=newton) + f"""
pair_style rock/contact
bond_style rock/pbond seed 777
read_data {data} extra/special/per/atom 4
region rleft block INF {0.5 * A} INF INF INF INF units box
region rright block {L - 0.5 * A} INF INF INF INF INF units box
group left region rleft
group right region rright
group ends union left right
group inner subtract all ends
velocity all set 0 0 0 units box
velocity right set {V} 0 0 units box
"""


def dynamics(newton_crack_append="no"):
    return f"""
fix fr ends freeze
fix damp inner rock/damping 0.7
fix nve all nve/sphere disc
fix 2d all enforce2d
fix cr all rock/crack file cracks.txt every 50 append {newton_crack_append}
timestep {DT}
thermo_style custom step f_cr[1] f_cr[2] f_cr[3]
thermo 1000
"""


FINAL = "write_dump all custom final.txt id x y vx vy modify sort id format float %.16g\n"


def cracks(res):
    c = np.loadtxt(res.dir / "cracks.txt", comments="#", ndmin=2)
    return c


def key_set(c):
    return sorted((int(r[3]), int(r[4]), int(r[2])) for r in c)


def final_positions(res):
    return np.loadtxt(res.dir / "final.txt", skiprows=9)


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    from conftest import run_lammps
    d = tmp_path_factory.mktemp("data")
    run_lammps(build_specimen(), d)
    return d / "chains.data"


@pytest.fixture(scope="module")
def reference(tmp_path_factory, data):
    from conftest import run_lammps
    d = tmp_path_factory.mktemp("ref")
    return run_lammps(chain_deck("on", data) + dynamics() + f"run {STEPS}\n" + FINAL, d)


def test_reference_breaks_every_chain(reference):
    c = cracks(reference)
    assert set(c[:, 2]) == {1.0}, "chains pulled apart fail in tension"
    # every chain (a row at y = 2 A k) broke
    chains = sorted(set(np.rint(c[:, 6] / (2 * A)).astype(int)))
    assert chains == list(range(NCHAIN))
    assert NCHAIN <= c.shape[0] <= NCHAIN + 3


@pytest.mark.parametrize("newton,nranks", [("off", 1), ("on", 2), ("off", 2)])
def test_same_broken_bonds_any_rank_count_and_newton(lmp, data, reference, newton, nranks):
    res = lmp(chain_deck(newton, data) + dynamics() + f"run {STEPS}\n" + FINAL, np_ranks=nranks)
    c, cref = cracks(res), cracks(reference)
    assert key_set(c) == key_set(cref)
    # same failure steps (a round-off shift by one step at most)
    steps = dict(((int(r[3]), int(r[4])), r[0]) for r in c)
    for r in cref:
        assert abs(steps[(int(r[3]), int(r[4]))] - r[0]) <= 1
    # crack records agree: position, force at failure
    order = np.lexsort((c[:, 4], c[:, 3]))
    oref = np.lexsort((cref[:, 4], cref[:, 3]))
    np.testing.assert_allclose(c[order][:, 5:10], cref[oref][:, 5:10], rtol=1e-6, atol=1e-9)
    p, pref = final_positions(res), final_positions(reference)
    np.testing.assert_allclose(p[:, 1:3], pref[:, 1:3], rtol=0, atol=1e-9)


@pytest.mark.parametrize("nranks", [1, 2])
def test_restart_continues_exactly(lmp, data, reference, nranks):
    half = STEPS // 2
    first = lmp(chain_deck("on", data) + dynamics() + f"run {half}\nwrite_restart half.restart\n",
                np_ranks=nranks, subdir="restart")
    n_before = cracks(first).shape[0]
    assert 0 < n_before < cracks(reference).shape[0], "the restart must fall between failures"
    second = lmp("atom_modify map array\nread_restart half.restart\n" + dynamics("yes")
                 + f"run {half}\n" + FINAL, np_ranks=nranks, subdir="restart")
    c, cref = cracks(second), cracks(reference)
    assert c.shape[0] == cracks(reference).shape[0], "no crack lost or duplicated across the restart"
    np.testing.assert_array_equal(c[:, [0, 2, 3, 4]], cref[:, [0, 2, 3, 4]])
    np.testing.assert_allclose(c[:, 5:12], cref[:, 5:12], rtol=1e-9, atol=1e-12)
    th = second.thermo()
    assert th["f_cr[1]"][-1] == c.shape[0], "crack counts continue from the restart"
    # round-off only: positions to 1e-12 m (box 3.8e-2 m), velocities to 2e-8 of the pull speed
    # (on 2 ranks the restarted run sums forces in another order)
    p, pref = final_positions(second), final_positions(reference)
    np.testing.assert_allclose(p[:, 1:3], pref[:, 1:3], rtol=0, atol=1e-12)
    np.testing.assert_allclose(p[:, 3:5], pref[:, 3:5], rtol=0, atol=2e-8 * V)
