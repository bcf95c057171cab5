"""Floater elimination (rock/floaters) and the stamping order and statistics of rock/clump:
placed floaters touch three neighbours by the set overlap and no more, the same on 1 and 2
ranks; the random visiting order puts more disks into grains than the tag order, and the
share and histogram rock/clump reports are those of its molecule ids."""
import math

import numpy as np
import pytest

from test_clump import DUMP_ATOMS, EC, KRATIO, RHO, packing_data, packing_deck, read_dump_atoms
from rockdem_tools.decks import header


def loose_packing(path, seed=5):
    """A jittered hexagonal packing shrunk so that most disks touch fewer than 3 others."""
    return packing_data(path, 14, 12, seed=seed, a=2.0e-3, rmin=0.90e-3, rmax=0.99e-3,
                        jitter=0.08e-3)


FLOAT_DECK = """
read_data {data}
set type 1 density/disc {rho}
neighbor 1.0e-3 bin
pair_style rock/contact
pair_coeff * * {ec} {kr} 0.0
compute cn all contact/atom
variable isfl atom c_cn<3
run 0 post no
group fl0 variable isfl
variable n0 equal count(fl0)
rock/floaters all contacts 3 overlap 1e-3 max 0.3
variable found1 equal ${{rock_floaters_found}}
rock/floaters all contacts 3 overlap 1e-3 max 0.3
run 0 post no
group fl1 variable isfl
print "FLOATERS before $(v_n0) after $(count(fl1)) found ${{found1}} again ${{rock_floaters_found}} left ${{rock_floaters_left}}"
write_dump all custom atoms.txt id x y radius mass modify format float %.17g sort id
"""


def gaps(a):
    dx = a["x"][:, None] - a["x"][None, :]
    dy = a["y"][:, None] - a["y"][None, :]
    d = np.hypot(dx, dy) - a["radius"][:, None] - a["radius"][None, :]
    np.fill_diagonal(d, np.inf)
    return d


@pytest.mark.parametrize("np_ranks", [1, 2])
def test_floaters_placed_touch_three_neighbours_by_the_overlap(lmp, tmp_path, np_ranks):
    data = tmp_path / "pack.data"
    loose_packing(data)
    # a periodic box: every disk has a closed cage
    deck = header(boundary="p p p") + FLOAT_DECK.format(data=data, rho=RHO, ec=EC, kr=KRATIO)
    res = lmp(deck, np_ranks=np_ranks, subdir=f"np{np_ranks}")
    line = [s for s in res.output.splitlines() if s.startswith("FLOATERS")][0].split()
    before, after, found, again, left = (int(float(line[k])) for k in (2, 4, 6, 8, 10))
    # visited in tag order, a floater may gain contacts from those placed before it, or lose
    # one to a later floater moving off it: a second round places those
    assert before > 50 and 0.5 * before < found <= before
    assert again < 0.25 * before and after <= left + 2 and left <= 2
    a = read_dump_atoms(res.dir / "atoms.txt")
    r0 = {}
    for row in data.read_text().splitlines()[11:]:
        p = row.split()
        if len(p) >= 8:
            r0[int(p[0])] = (float(p[2]), float(p[3]), float(p[5]) / 2)
    g = gaps(a)
    # placed: grown, or moved to the middle of a cage smaller than the disk
    moved = np.array([(a["x"][k], a["y"][k], a["radius"][k]) != r0[int(a["id"][k])]
                      for k in range(len(a["id"]))])
    assert moved.sum() >= found - left
    # each placed disk: 3 contacts or more; a grown one overlaps no neighbour by more than
    # 1e-3 of the larger radius (one moved without growing sat in a cage smaller than itself).
    # g is computed without periodic images: check the disks away from the box edges
    grown = np.array([a["radius"][k] != r0[int(a["id"][k])][2] for k in range(len(a["id"]))])
    assert grown.sum() > 0.5 * found
    inner = (a["x"] > 3e-3) & (a["x"] < 25e-3) & (a["y"] > 3e-3) & (a["y"] < 18e-3)
    for k in np.nonzero(moved & inner)[0]:
        assert np.sum(g[k] <= 0) >= 3, k
        if grown[k]:
            # beyond the set overlap only with a disk that moved without growing (into the
            # middle of a cage smaller than itself: less overlap than it had, but more than F R)
            lim = 1e-3 * np.maximum(a["radius"][k], a["radius"]) * (1 + 1e-6) + 1e-15
            assert np.all((g[k] >= -lim) | (moved & ~grown)), k
    # the mass follows the area (density/disc kept)
    dens = a["mass"] / (math.pi * a["radius"] ** 2)
    assert np.allclose(dens, RHO, rtol=1e-12)


def test_floaters_same_on_one_and_two_ranks(lmp, tmp_path):
    data = tmp_path / "pack.data"
    loose_packing(data, seed=6)
    deck = header(boundary="p p p") + FLOAT_DECK.format(data=data, rho=RHO, ec=EC, kr=KRATIO)
    out = []
    for n in (1, 2):
        res = lmp(deck, np_ranks=n, subdir=f"np{n}")
        out.append(read_dump_atoms(res.dir / "atoms.txt"))
    for key in ("id", "x", "y", "radius", "mass"):
        assert np.array_equal(out[0][key], out[1][key]), key


STAMP = "radius 1.2e-3 sd 0.6e-3 seed 3 gap 0.2e-3 fraction 0.99"


def clump_run(lmp, data, order, subdir):
    deck = packing_deck(data, STAMP + f" order {order}", DUMP_ATOMS + """
print "SHARE ${rock_clump_share} GRAINS ${rock_clump_grains} DIAM ${rock_clump_grain_diameter} MAX ${rock_clump_max}"
print "HIST ${rock_clump_histogram}"
run 0
""")
    res = lmp(deck, subdir=subdir)
    share = [s for s in res.output.splitlines() if s.startswith("SHARE")][0].split()
    hist = [s for s in res.output.splitlines() if s.startswith("HIST")][0].split()[1]
    return read_dump_atoms(res.dir / "atoms.txt"), share, hist


def test_random_order_more_grains_and_the_reported_statistics(lmp, tmp_path):
    data = tmp_path / "pack.data"
    packing_data(data, 16, 12, seed=2)
    got = {}
    for order in ("tag", "random"):
        a, share, hist = clump_run(lmp, data, order, order)
        mol = a["mol"].astype(int)
        ids, counts = np.unique(mol, return_counts=True)
        in_grains = np.isin(mol, ids[counts >= 2])
        # the reported share, grain count, largest clump and histogram are the molecule ids'
        assert float(share[1]) == pytest.approx(in_grains.mean(), rel=1e-12)
        assert int(float(share[3])) == int((counts >= 2).sum())
        assert int(float(share[7])) == counts.max()
        sizes = {int(k): int(v) for k, v in (item.split(":") for item in hist.split(","))}
        # one-disk clumps and free disks both hold one disk: the histogram counts clumps, so
        # the disks of size-1 entries are at most those outside grains
        for size, n in sizes.items():
            if size >= 2:
                assert n == int((counts == size).sum()), size
        assert sizes.get(1, 0) <= int((counts == 1).sum())
        # grain diameter: area-equivalent 2 sqrt(sum R^2) over the grains
        r = a["radius"]
        d = [2 * math.sqrt(np.sum(r[mol == m] ** 2)) for m in ids[counts >= 2]]
        assert float(share[5]) == pytest.approx(np.mean(d), rel=1e-9)
        got[order] = in_grains.mean()
    assert got["random"] > got["tag"] + 0.1, got
