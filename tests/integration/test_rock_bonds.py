"""rock/bonds: bonds exactly the pairs whose surface gap is below the tolerance, never two
disks of one clump, never twice; the same bond set on 1 and 2 ranks."""
import numpy as np
import pytest

from rockdem_tools.decks import header

A = 0.002


def deck(gap, mol=False, twice=False):
    d = header(boundary="f f p") + f"""
lattice hex {A} origin 0 0 0
region box block {-2 * A} {14 * A} {-2 * A} {12 * A} -0.5 0.5 units box
create_box 1 box bond/types 1 extra/bond/per/atom 10 extra/special/per/atom 10
mass 1 1.0
region rows block 0 {12 * A} 0 {10 * A} INF INF units box
create_atoms 1 region rows
variable d atom {A}*(0.97+0.03*sin(5123*x+3371*y))
set type 1 diameter v_d
set type 1 density/disc 2650
"""
    if mol:
        d += "variable m atom 1+floor(x/(3*" + str(A) + "))\nset type 1 mol v_m\n"
    d += f"""
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
bond_style rock/pbond
bond_coeff 1 1.4e9 2.5 1.0 1e7 0 1e7 0
neighbor {0.5 * A} bin
rock/bonds all all 1 gap {gap}
"""
    if twice:
        d += f"rock/bonds all all 1 gap {gap}\n"
    d += "write_dump all custom atoms.txt id mol x y radius modify sort id format float %.17g\n"
    d += "write_data out.data\n"
    return d


def read_bonds(path):
    lines = open(path).read().splitlines()
    k = lines.index("Bonds")
    out = []
    for line in lines[k + 2:]:
        p = line.split()
        if len(p) < 4:
            break
        out.append(tuple(sorted((int(p[2]), int(p[3])))))
    return sorted(out)


def expected_bonds(atoms, gap, clumps):
    ids, mol, x, y, r = atoms[:, 0], atoms[:, 1], atoms[:, 2], atoms[:, 3], atoms[:, 4]
    out = []
    for a in range(len(ids)):
        d = np.hypot(x - x[a], y - y[a]) - r - r[a]
        for b in np.nonzero((d < gap) & (ids > ids[a]))[0]:
            if clumps and mol[a] > 0 and mol[a] == mol[b]:
                continue
            out.append((int(ids[a]), int(ids[b])))
    return sorted(out)


@pytest.mark.parametrize("mol", [False, True], ids=["free", "clumps"])
def test_bonds_follow_the_surface_gap(lmp, mol):
    gap = 0.06 * A
    res = lmp(deck(gap, mol=mol))
    atoms = np.loadtxt(res.dir / "atoms.txt", skiprows=9)
    got = read_bonds(res.dir / "out.data")
    exp = expected_bonds(atoms, gap, clumps=mol)
    assert len(exp) > 50
    assert got == exp
    if mol:
        m = dict(zip(atoms[:, 0].astype(int), atoms[:, 1]))
        assert all(m[i] != m[j] for i, j in got), "no bond inside a clump"


def test_no_duplicates_and_rank_independent(lmp):
    gap = 0.06 * A
    one = read_bonds(lmp(deck(gap), subdir="one").dir / "out.data")
    twice = read_bonds(lmp(deck(gap, twice=True), subdir="twice").dir / "out.data")
    assert twice == one, "a second call adds nothing"
    two = lmp(deck(gap), np_ranks=2, subdir="np2")
    # create_atoms numbers atoms by rank: compare bonds as pairs of positions
    def by_pos(res):
        atoms = np.loadtxt(res.dir / "atoms.txt", skiprows=9)
        pos = {int(i): (round(xx / A, 6), round(yy / A, 6)) for i, _, xx, yy, _ in atoms}
        return sorted(tuple(sorted((pos[i], pos[j]))) for i, j in read_bonds(res.dir / "out.data"))
    assert by_pos(two) == by_pos(lmp(deck(gap), subdir="one_again"))


def test_bad_gap(lmp):
    res = lmp(deck(-1.0), check=False)
    assert "rock/bonds: gap must be >= 0, got -1" in res.error_message()
    res = lmp(deck(0.9 * A), check=False, subdir="skin")
    assert "exceeds the neighbor skin" in res.error_message()


def periodic_hex_deck(balance, slots, newton="on", steps=0):
    """A periodic 12 x 12 hexagonal packing of just-touching disks, every contact bonded."""
    n = 12
    d = header(newton=newton, boundary="p p p") + f"""
lattice hex {A}
region box block 0 {n} 0 {n // 2} -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom {slots} extra/special/per/atom 6
create_atoms 1 box
set type 1 diameter {A}
set type 1 density/disc 2650
velocity all create 1e16 4871 dist gaussian mom yes rot no loop geom
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
bond_style rock/pbond
bond_coeff 1 1.4e9 2.5 1.0 1e20 0 1e20 0
neighbor {0.3 * A} bin
rock/bonds all all 1 gap {0.1 * A} balance {balance}
fix nve all nve/sphere disc
fix 2d all enforce2d
timestep 1e-7
thermo_style custom step ke
thermo_modify format float %.15g
run {steps}
write_data out.data
"""
    return d


def owners(path):
    """Bonds per owning disk: write_data lists a bond under the disk that stores it."""
    lines = open(path).read().splitlines()
    k = lines.index("Bonds")
    count = {}
    for line in lines[k + 2:]:
        p = line.split()
        if len(p) < 4:
            break
        count[int(p[2])] = count.get(int(p[2]), 0) + 1
    return count


def last_ke(res):
    return float(res.thermo()["KinEng"][-1])


@pytest.mark.parametrize("np_ranks", [1, 2])
def test_balance_stores_three_bonds_per_disk(lmp, np_ranks):
    # lower-tag ownership: the lowest IDs of a periodic lattice own all 6 of their bonds
    lower = lmp(periodic_hex_deck("no", 6), np_ranks=np_ranks, subdir="lower")
    assert max(owners(lower.dir / "out.data").values()) == 6
    short = lmp(periodic_hex_deck("no", 3), np_ranks=np_ranks, subdir="short", check=False)
    assert "exceed 3 bonds per atom" in short.error_message()
    # balanced: each disk stores exactly its 3 upward bonds, in 3 slots
    bal = lmp(periodic_hex_deck("yes", 3), np_ranks=np_ranks, subdir="balanced")
    own = owners(bal.dir / "out.data")
    assert len(own) == 144 and set(own.values()) == {3}
    assert read_bonds(bal.dir / "out.data") == read_bonds(lower.dir / "out.data")


@pytest.mark.parametrize("newton", ["on", "off"])
def test_balance_leaves_the_dynamics_unchanged(lmp, newton):
    a = lmp(periodic_hex_deck("no", 6, newton=newton, steps=200), subdir="lower")
    # newton_bond off stores every bond on both disks: balance changes nothing there
    slots = 3 if newton == "on" else 6
    b = lmp(periodic_hex_deck("yes", slots, newton=newton, steps=200), subdir="balanced")
    assert last_ke(a) == pytest.approx(last_ke(b), rel=1e-9)
    assert last_ke(a) > 0
