"""Clumps and clusters (doc/physics.md section 5): rock/clump stamping, disc-correct mass properties
through fix rigid/small's infile, identical clumps on 1 and 2 ranks, no bond inside a clump,
intra-cluster bonds retyped, rotation suppression, and two bonded clumps breaking in bending
at the closed-form moment."""
import math

import numpy as np
import pytest

from rockdem_tools.decks import header

RHO = 2650.0
EC = 1.4e9
KRATIO = 2.5
SIGC = 6.8e6
BIG = 1.0e12


# ---------------------------------------------------------------------- helpers

def packing_data(path, nx, ny, seed, a=2.0e-3, rmin=0.8e-3, rmax=1.0e-3, jitter=0.05e-3,
                 bond_types=1):
    """A jittered hexagonal packing of polydisperse disks (tags fixed here, so 1 and 2 ranks
    read the same atoms), in a box periodic-ready in x and y."""
    rng = np.random.default_rng(seed)
    h = a * math.sqrt(3) / 2
    lx, ly = nx * a, ny * h
    rows = []
    for j in range(ny):
        for i in range(nx):
            x = (i + 0.25 + 0.5 * (j % 2)) * a + rng.uniform(-jitter, jitter)
            y = (j + 0.5) * h + rng.uniform(-jitter, jitter)
            rows.append((x % lx, y % ly, rng.uniform(rmin, rmax)))
    lines = ["rock/clump test packing", "", f"{len(rows)} atoms", "1 atom types",
             f"{bond_types} bond types", "", f"0 {lx!r} xlo xhi", f"0 {ly!r} ylo yhi", "-0.5 0.5 zlo zhi",
             "", "Atoms # hybrid", ""]
    for k, (x, y, r) in enumerate(rows, start=1):
        lines.append(f"{k} 1 {x!r} {y!r} 0 {2 * r!r} {RHO} 0")
    path.write_text("\n".join(lines) + "\n")
    return lx, ly


def read_dump_atoms(path):
    """Last snapshot of a `dump custom` as a dict of arrays, sorted by id."""
    lines = path.read_text().splitlines()
    starts = [k for k, s in enumerate(lines) if s.startswith("ITEM: ATOMS")]
    k = starts[-1]
    cols = lines[k].split()[2:]
    n = int(lines[k - 5])
    data = np.array([[float(v) for v in s.split()] for s in lines[k + 1:k + 1 + n]])
    data = data[np.argsort(data[:, cols.index("id")])]
    return {c: data[:, i] for i, c in enumerate(cols)}


def read_dump_local(path):
    """Last snapshot of a `dump local` as an array (rows = entries)."""
    lines = path.read_text().splitlines()
    starts = [k for k, s in enumerate(lines) if s.startswith("ITEM: ENTRIES")]
    k = starts[-1]
    n = int(lines[k - 5])
    return np.array([[float(v) for v in s.split()] for s in lines[k + 1:k + 1 + n]]).reshape(n, -1)


def read_infile(path):
    rows = [s.split() for s in path.read_text().splitlines() if s.strip() and not s.startswith("#")]
    n = int(rows[0][0])
    body = np.array([[float(v) for v in r] for r in rows[1:]]).reshape(-1, 20)
    assert body.shape == (n, 20)
    return body


def disc_tensor(m, x, y, r):
    """Expected mass, centroid and in-plane tensor of a clump of disks (parallel axis)."""
    M = m.sum()
    xc, yc = (m * x).sum() / M, (m * y).sum() / M
    dx, dy = x - xc, y - yc
    izz = (0.5 * m * r ** 2 + m * (dx ** 2 + dy ** 2)).sum()
    ixx = (0.25 * m * r ** 2 + m * dy ** 2).sum()
    iyy = (0.25 * m * r ** 2 + m * dx ** 2).sum()
    ixy = -(m * dx * dy).sum()
    return M, xc, yc, ixx, iyy, izz, ixy


def packing_deck(data, clump_args, after="", boundary="p p p"):
    return header(boundary=boundary) + f"""
read_data {data} extra/bond/per/atom 8 extra/special/per/atom 8
set type 1 density/disc {RHO}
# no temperature in the thermo output: with the grains of the random stamping order the rigid
# bodies remove more degrees of freedom than compute temp counts for these few disks
thermo_style custom step atoms
neighbor 1.0e-3 bin
pair_style rock/contact
pair_coeff * * {EC} {KRATIO} 0.5
rock/clump all {clump_args}
variable rig atom gmask(clumped)
""" + after


def clumps_of(atoms):
    """{mol: [indices]} for the rigid clumps (members flagged by gmask(clumped))."""
    out = {}
    for k in range(len(atoms["id"])):
        if atoms["v_rig"][k] > 0:
            out.setdefault(int(atoms["mol"][k]), []).append(k)
    return out


STAMP = "radius 1.5e-3 sd 2.0e-3 seed 3 gap 0.5e-3 fraction 0.99"
DUMP_ATOMS = """
dump a all custom 1 atoms.txt id mol x y radius mass ix iy vx vy omegaz v_rig
dump_modify a format float %.17g
"""


# ---------------------------------------------------------------------- mass properties

def test_multi_disk_clump_inertia_is_disc_parallel_axis(lmp, tmp_path):
    data = tmp_path / "pack.data"
    lx, ly = packing_data(data, 10, 8, seed=1)
    deck = packing_deck(data, STAMP + " infile clumps.txt", """
fix r clumped rigid/small molecule infile clumps.txt
group free subtract all clumped
fix n free nve/sphere disc
fix 2d all enforce2d
compute rl all rigid/local r mol mass x y inertiax inertiay inertiaz
dump d all local 1 rigid.txt c_rl[*]
dump_modify d format float %.17g
""" + DUMP_ATOMS + """
timestep 1e-8
run 0
""")
    res = lmp(deck)
    assert "rock/clump (clump mode)" in res.output
    atoms = read_dump_atoms(res.dir / "atoms.txt")
    clumps = clumps_of(atoms)
    assert len(clumps) > 5
    assert any(len(v) >= 3 for v in clumps.values())
    rig = read_dump_local(res.dir / "rigid.txt")
    assert rig.shape[0] == len(clumps)
    infile = read_infile(res.dir / "clumps.txt")
    assert infile.shape[0] == len(clumps)
    # some clumps straddle a periodic boundary: their members got different image flags
    assert any(np.ptp(atoms["ix"][k]) + np.ptp(atoms["iy"][k]) > 0 for k in clumps.values())
    for row in rig:
        mol, mass, xcm, ycm, ia, ib, ic = row
        k = np.array(clumps[int(mol)])
        x = atoms["x"][k] + atoms["ix"][k] * lx
        y = atoms["y"][k] + atoms["iy"][k] * ly
        # the unwrapped members are contiguous (image flags reset across the boundaries)
        assert np.hypot(x[:, None] - x[None, :], y[:, None] - y[None, :]).max() < 8e-3
        M, xc, yc, ixx, iyy, izz, ixy = disc_tensor(atoms["mass"][k], x, y, atoms["radius"][k])
        assert mass == pytest.approx(M, rel=1e-14)
        assert (xcm - xc) / lx == pytest.approx(round((xcm - xc) / lx), abs=1e-12)
        assert (ycm - yc) / ly == pytest.approx(round((ycm - yc) / ly), abs=1e-12)
        # principal moments: z (last in 2D) = izz, in-plane = eigenvalues of the 2x2 block
        assert ic == pytest.approx(izz, rel=1e-12)
        lo, hi = np.linalg.eigvalsh(np.array([[ixx, ixy], [ixy, iyy]]))
        assert ia == pytest.approx(lo, rel=1e-9, abs=1e-12 * izz)
        assert ib == pytest.approx(hi, rel=1e-9, abs=1e-12 * izz)
        # the parallel-axis sum written out in full for this body
        assert ic == pytest.approx(sum(0.5 * mm * rr ** 2 + mm * ((xx - xc) ** 2 + (yy - yc) ** 2)
                                       for mm, rr, xx, yy in zip(atoms["mass"][k],
                                                                 atoms["radius"][k], x, y)),
                                   rel=1e-12)


def test_without_infile_upstream_inertia_is_not_disc(lmp, tmp_path):
    """Why the infile is needed: fix rigid/small alone takes 0.4 m r^2 per member."""
    data = tmp_path / "pack.data"
    lx, ly = packing_data(data, 10, 8, seed=1)
    deck = packing_deck(data, STAMP, """
fix r clumped rigid/small molecule
fix 2d all enforce2d
compute rl all rigid/local r mol inertiaz
dump d all local 1 rigid.txt c_rl[*]
dump_modify d format float %.17g
""" + DUMP_ATOMS + "run 0\n")
    res = lmp(deck)
    atoms = read_dump_atoms(res.dir / "atoms.txt")
    clumps = clumps_of(atoms)
    for mol, ic in read_dump_local(res.dir / "rigid.txt"):
        k = np.array(clumps[int(mol)])
        x = atoms["x"][k] + atoms["ix"][k] * lx
        y = atoms["y"][k] + atoms["iy"][k] * ly
        m, r = atoms["mass"][k], atoms["radius"][k]
        izz = disc_tensor(m, x, y, r)[5]
        assert ic == pytest.approx(izz - (0.1 * m * r ** 2).sum(), rel=1e-10)
        assert abs(ic / izz - 1) > 1e-3


def test_one_disk_clump_is_a_disc_of_half_m_r2(lmp):
    """fix rigid/small refuses one-particle bodies, so a one-disk clump stays with the disk
    integrator: unique molecule id, outside the rigid group, no infile line, and its inertia
    inside LAMMPS is m R^2 / 2 to round-off (from torque and omega over one step)."""
    R1, R2, W0, DT = 1.0e-3, 0.5e-3, 50.0, 1.0e-8
    deck = header() + f"""
region box block -0.01 0.01 -0.01 0.01 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
create_atoms 1 single 0.0 0.0 0.0
create_atoms 1 single {R1 + R2} 0.0 0.0
set atom 1 diameter {2 * R1}
set atom 2 diameter {2 * R2}
set type 1 density/disc {RHO}
pair_style rock/contact
pair_coeff * * {EC} {KRATIO} 0.5
bond_style rock/pbond seed 5
bond_coeff 1 {EC} {KRATIO} 1.0 {BIG} 0 {BIG} 0
# the stamp at the contact point (x = R1) with radius 0.7 R1 catches disk 2 only
rock/clump all radius {0.7 * R1} seed 1 fraction 0.5 infile clumps.txt
variable rig atom gmask(clumped)
create_bonds single/bond 1 1 2
group d1 id 1
group d2 id 2
fix fr d1 freeze
set atom 2 omega 0 0 {W0}
fix n all nve/sphere disc
fix 2d all enforce2d
dump a all custom 1 atoms.txt id mol mass radius omegaz tqz v_rig
dump_modify a format float %.17g
timestep {DT}
run 1
"""
    res = lmp(deck)
    assert "1 clumps (1 of one disk, 0 of 2 or more disks" in res.output
    assert read_infile(res.dir / "clumps.txt").shape == (0, 20)
    text = (res.dir / "atoms.txt").read_text().split("ITEM: TIMESTEP")
    snaps = []
    for block in text[1:]:
        rows = [s.split() for s in block.splitlines()[9:] if s.strip()]
        snaps.append({int(r[0]): [float(v) for v in r] for r in rows})
    s0, s1 = snaps[0], snaps[-1]
    # molecule ids: clump 1 = disk 2, the free disk gets the next id; nobody in the group
    assert s0[2][1] == 1 and s0[1][1] == 2
    assert s0[1][6] == 0 and s0[2][6] == 0
    m, r = s0[2][2], s0[2][3]
    w0, t0, w1, t1 = s0[2][4], s0[2][5], s1[2][4], s1[2][5]
    assert w0 == W0 and t1 != 0.0
    inertia = 0.5 * DT * (t0 + t1) / (w1 - w0)
    assert inertia == pytest.approx(0.5 * m * r * r, rel=1e-10)


def test_existing_mode_rebuilds_bodies_from_a_data_file(lmp, tmp_path):
    """A clumped specimen that moved (bodies spinning, contacts acting) is saved with
    write_data; `rock/clump ... mode existing` on the data file rebuilds the same bodies:
    molecule ids unchanged, disc mass properties of the current positions, the same body
    angular velocities (momenta from the member velocities)."""
    data = tmp_path / "pack.data"
    lx, ly = packing_data(data, 10, 8, seed=5)
    W = 20.0
    first = header(boundary="p p p") + f"""
read_data {data} extra/bond/per/atom 8 extra/special/per/atom 8
set type 1 density/disc {RHO}
mass 1 1.0
thermo_style custom step atoms    # no temperature (see packing_deck)
neighbor 1.0e-3 bin
pair_style rock/contact
pair_coeff * * {EC} {KRATIO} 0.5
# velocities before stamping: the infile carries the body momenta
variable vx atom -{W}*(y-{ly / 2})
variable vy atom {W}*(x-{lx / 2})
velocity all set v_vx v_vy NULL units box
set group all omega 0 0 {W}
rock/clump all {STAMP} infile clumps.txt
fix r clumped rigid/small molecule infile clumps.txt
group free subtract all clumped
fix n free nve/sphere disc
fix 2d all enforce2d
compute rl all rigid/local r mol mass omegaz inertiaz
dump d all local 40 rigid.txt c_rl[*]
dump_modify d format float %.17g
timestep 2e-8
run 40
write_data moved.data
"""
    res1 = lmp(first, subdir="first")
    second = header(boundary="p p p") + f"""
pair_style rock/contact
read_data {res1.dir / "moved.data"} extra/bond/per/atom 8 extra/special/per/atom 8
thermo_style custom step atoms
neighbor 1.0e-3 bin
rock/clump all mode existing infile again.txt
variable rig atom gmask(clumped)
fix r clumped rigid/small molecule infile again.txt
fix 2d all enforce2d
compute rl all rigid/local r mol mass omegaz inertiaz
dump d all local 1 rigid.txt c_rl[*]
dump_modify d format float %.17g
""" + DUMP_ATOMS + """
timestep 2e-8
run 0
"""
    res2 = lmp(second, subdir="second")
    assert "rock/clump (existing mode)" in res2.output
    r1 = read_dump_local(res1.dir / "rigid.txt")
    r2 = read_dump_local(res2.dir / "rigid.txt")
    r1, r2 = r1[np.argsort(r1[:, 0])], r2[np.argsort(r2[:, 0])]
    assert np.array_equal(r1[:, 0], r2[:, 0])
    assert np.allclose(r2[:, 1], r1[:, 1], rtol=1e-14)
    assert np.allclose(r2[:, 3], r1[:, 3], rtol=1e-9)     # inertia of the rotated bodies
    assert np.allclose(r2[:, 2], r1[:, 2], rtol=1e-9)     # body angular velocity
    assert not np.allclose(r1[:, 2], W, rtol=1e-6)        # the contacts changed the spins
    atoms = read_dump_atoms(res2.dir / "atoms.txt")
    for mol, mass, w, ic in r2:
        k = np.array(clumps_of(atoms)[int(mol)])
        x = atoms["x"][k] + atoms["ix"][k] * lx
        y = atoms["y"][k] + atoms["iy"][k] * ly
        assert ic == pytest.approx(disc_tensor(atoms["mass"][k], x, y, atoms["radius"][k])[5],
                                   rel=1e-12)


# ---------------------------------------------------------------------- parallel identity

@pytest.mark.parametrize("boundary, select", [("p p p", "centre"), ("f f p", "centre"),
                                              ("p p p", "overlap")])
def test_same_clumps_on_one_and_two_ranks(lmp, tmp_path, boundary, select):
    data = tmp_path / "pack.data"
    packing_data(data, 16, 12, seed=2)
    deck = packing_deck(data, STAMP + f" select {select} infile clumps.txt", """
fix r clumped rigid/small molecule infile clumps.txt
group free subtract all clumped
fix n free nve/sphere disc
fix 2d all enforce2d
compute rl all rigid/local r mol mass inertiaz
dump d all local 5 rigid.txt c_rl[*]
dump_modify d format float %.17g sort 1
""" + DUMP_ATOMS.replace("dump a all custom 1", "dump a all custom 5") + """
timestep 1e-8
run 5
""", boundary=boundary)
    out = {}
    for np_ranks in (1, 2):
        res = lmp(deck, np_ranks=np_ranks, subdir=f"np{np_ranks}")
        out[np_ranks] = (read_dump_atoms(res.dir / "atoms.txt"),
                         (res.dir / "clumps.txt").read_text(),
                         read_dump_local(res.dir / "rigid.txt"), res.output)
    a1, f1, r1, o1 = out[1]
    a2, f2, r2, o2 = out[2]
    for key in ("id", "mol", "ix", "iy", "v_rig"):
        assert np.array_equal(a1[key], a2[key]), key
    assert f1 == f2
    assert np.array_equal(r1[np.argsort(r1[:, 0])], r2[np.argsort(r2[:, 0])])
    summary = [s for s in o1.splitlines() if "clumped fraction" in s]
    assert summary == [s for s in o2.splitlines() if "clumped fraction" in s]
    # each disk in at most one clump, clumped fraction honoured, free disks unique ids
    mol = a1["mol"].astype(int)
    n = len(mol)
    line = [s for s in o1.splitlines() if s.startswith("rock/clump (clump mode)")][0]
    nclumps = int(line.split(" contacts, ")[1].split()[0])
    free = mol > nclumps
    assert len(set(mol[free])) == free.sum()
    assert (n - free.sum()) / n >= 0.99
    assert set(mol[~free]) == set(range(1, nclumps + 1))


# ---------------------------------------------------------------------- bonds and clusters

def pairs_in_range(atoms, lx, ly, rmin, rmax, periodic=True):
    x, y = atoms["x"], atoms["y"]
    dx = x[:, None] - x[None, :]
    dy = y[:, None] - y[None, :]
    if periodic:
        dx -= lx * np.round(dx / lx)
        dy -= ly * np.round(dy / ly)
    d = np.hypot(dx, dy)
    i, j = np.nonzero(np.triu((d >= rmin) & (d <= rmax), 1))
    return {(int(atoms["id"][a]), int(atoms["id"][b])) for a, b in zip(i, j)}


def read_bonds(path):
    b = read_dump_local(path)
    return {(int(min(r[0], r[1])), int(max(r[0], r[1]))): int(r[2]) for r in b}


BOND_DUMP = """
compute pl all property/local batom1 batom2 btype
dump b all local 1 bonds.txt c_pl[1] c_pl[2] c_pl[3]
"""


@pytest.mark.parametrize("np_ranks", [1, 2])
def test_no_bond_joins_two_disks_of_one_clump(lmp, tmp_path, np_ranks):
    data = tmp_path / "pack.data"
    lx, ly = packing_data(data, 12, 10, seed=4)
    rmin, rmax = 1.0e-3, 2.3e-3
    deck = packing_deck(data, STAMP, f"""
bond_style rock/pbond seed 9
bond_coeff 1 {EC} {KRATIO} 1.0 {SIGC} 0 {SIGC} 0
special_bonds lj/coul 0 1 1
create_bonds many all all 1 {rmin} {rmax}
special_bonds lj/coul 1 1 1
""" + DUMP_ATOMS + BOND_DUMP + "run 0\n")
    res = lmp(deck, np_ranks=np_ranks)
    assert "set neigh_modify exclude molecule/intra clumped" in res.output
    atoms = read_dump_atoms(res.dir / "atoms.txt")
    bonds = read_bonds(res.dir / "bonds.txt")
    mol = dict(zip(atoms["id"].astype(int), atoms["mol"].astype(int)))
    rig = dict(zip(atoms["id"].astype(int), atoms["v_rig"] > 0))
    every = pairs_in_range(atoms, lx, ly, rmin, rmax)
    intra = {p for p in every if mol[p[0]] == mol[p[1]]}
    assert len(intra) > 20, "the test needs intra-clump pairs in bonding range"
    assert all(rig[a] and rig[b] for a, b in intra)
    assert not (set(bonds) & intra), "a bond joins two disks of one clump"
    assert set(bonds) == every - intra


def test_cluster_mode_retypes_intra_cluster_bonds(lmp, tmp_path):
    """Clusters: molecule ids without rigidity; the documented recipe bonds inter-cluster
    pairs with type 1 and intra-cluster pairs with type 2 (strengths x 10)."""
    data = tmp_path / "pack.data"
    lx, ly = packing_data(data, 12, 10, seed=4, bond_types=2)
    rmin, rmax = 1.0e-3, 2.3e-3
    deck = header(boundary="p p p") + f"""
read_data {data} extra/bond/per/atom 8 extra/special/per/atom 8
set type 1 density/disc {RHO}
# no temperature in the thermo output: with the grains of the random stamping order the rigid
# bodies remove more degrees of freedom than compute temp counts for these few disks
thermo_style custom step atoms
neighbor 1.0e-3 bin
pair_style rock/contact
pair_coeff * * {EC} {KRATIO} 0.5
bond_style rock/pbond seed 9
bond_coeff 1 {EC} {KRATIO} 1.0 {SIGC} 0 {SIGC} 0
bond_coeff 2 {EC} {KRATIO} 1.0 {10 * SIGC} 0 {10 * SIGC} 0
rock/clump all {STAMP} mode cluster
variable rig atom gmask(clustered)
special_bonds lj/coul 0 1 1
neigh_modify exclude molecule/intra all
create_bonds many all all 1 {rmin} {rmax}
neigh_modify exclude none
neigh_modify exclude molecule/inter all
create_bonds many all all 2 {rmin} {rmax}
neigh_modify exclude none
special_bonds lj/coul 1 1 1
fix n all nve/sphere disc
fix 2d all enforce2d
""" + DUMP_ATOMS + BOND_DUMP + "timestep 1e-8\nrun 10\n"
    res = lmp(deck)
    assert "rock/clump (cluster mode)" in res.output
    assert "  set neigh_modify" not in res.output    # clusters keep their inner contacts
    atoms = read_dump_atoms(res.dir / "atoms.txt")
    bonds = read_bonds(res.dir / "bonds.txt")
    mol = dict(zip(atoms["id"].astype(int), atoms["mol"].astype(int)))
    every = pairs_in_range(atoms, lx, ly, rmin, rmax)
    intra = {p for p in every if mol[p[0]] == mol[p[1]]}
    assert len(intra) > 20
    assert set(bonds) == every
    assert all(bonds[p] == 2 for p in intra)
    assert all(bonds[p] == 1 for p in every - intra)


# ---------------------------------------------------------------------- rotation switch

@pytest.mark.parametrize("norotate", [False, True])
def test_norotate_keeps_omega_zero(lmp, norotate):
    """Oblique frictional impact of two disks: the disks spin, unless fix rock/norotate."""
    fix = "fix nr all rock/norotate" if norotate else ""
    deck = header() + f"""
region box block -0.01 0.01 -0.01 0.01 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
create_atoms 1 single 0.0 0.0 0.0
create_atoms 1 single {2.02e-3 * math.cos(math.pi / 6)} {2.02e-3 * math.sin(math.pi / 6)} 0.0
set type 1 diameter 2e-3
set type 1 density/disc {RHO}
pair_style rock/contact
pair_coeff * * {EC} {KRATIO} 0.8
velocity all set 0 0 0 units box
group d2 id 2
velocity d2 set -10.0 0 0 units box
fix n all nve/sphere disc
{fix}
fix 2d all enforce2d
compute pw all property/atom omegaz
variable aw atom abs(c_pw)
compute w all reduce max v_aw
variable wabs equal c_w
compute vy all reduce max vy
thermo_style custom step v_wabs c_vy
thermo 10
timestep 1e-8
run 1000
"""
    res = lmp(deck)
    th = res.thermo()
    w = th["v_wabs"]
    assert th["c_vy"].max() > 1.0, "the disks must have collided"
    if norotate:
        assert np.all(w == 0.0)
    else:
        assert w.max() > 100.0


# ---------------------------------------------------------------------- two bonded clumps

@pytest.mark.parametrize("np_ranks", [1, 2])
def test_two_bonded_clumps_break_in_bending(lmp, np_ranks):
    """Two 3-disk clumps (columns: small, big, small) whose big disks are bonded across a
    gap, spun in opposite directions about their centroids (the big disks' centres): the
    bond sees a pure relative rotation. The bond moment reaches the bodies (the rotational
    kinetic energy they lose equals the bond energy), the members never move relative to
    one another, and the bond breaks in tension at |M| = 2/3 sigma_c Rbar^2 t / beta."""
    R, r, gap, W, DT = 1.0e-3, 0.5e-3, 1.0e-3, 4000.0, 1.0e-9
    x2 = 2 * R + gap
    deck = header(boundary="f f p") + f"""
region box block -0.006 0.009 -0.006 0.006 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
neighbor 2.0e-4 bin
create_atoms 1 single 0.0 0.0 0.0
create_atoms 1 single 0.0 {R + r} 0.0
create_atoms 1 single 0.0 {-(R + r)} 0.0
create_atoms 1 single {x2} 0.0 0.0
create_atoms 1 single {x2} {R + r} 0.0
create_atoms 1 single {x2} {-(R + r)} 0.0
set atom 1 diameter {2 * R}
set atom 4 diameter {2 * R}
set atom 2*3 diameter {2 * r}
set atom 5*6 diameter {2 * r}
set type 1 density/disc {RHO}
group c1 id 1:3
group c2 id 4:6
# rigid rotation about each centroid: v = w x d, omega = w (clump 1: -W, clump 2: +W)
variable vx1 atom {W}*y
variable vy1 atom -{W}*x
variable vx2 atom -{W}*y
variable vy2 atom {W}*(x-{x2})
velocity c1 set v_vx1 v_vy1 NULL units box
velocity c2 set v_vx2 v_vy2 NULL units box
set group c1 omega 0 0 {-W}
set group c2 omega 0 0 {W}
pair_style rock/contact
pair_coeff * * {EC} {KRATIO} 0.5
bond_style rock/pbond seed 5
bond_coeff 1 {EC} {KRATIO} 1.0 {SIGC} 0 {BIG} 0
# the stamp at the first contact (1,2), point (0, R), radius 2.75 mm: disks 1-3 only
rock/clump all radius 2.75e-3 seed 1 fraction 1.0 infile clumps.txt
create_bonds single/bond 1 1 4
fix r clumped rigid/small molecule infile clumps.txt
fix 2d all enforce2d
fix cr all rock/crack file cracks.txt every 1
compute er all erotate/rigid r
compute ke all ke/rigid r
compute bl all bond/local engpot
compute be all reduce sum c_bl inputs local
compute rl all rigid/local r mol omegaz inertiaz
dump d all local 100 rigid.txt c_rl[*]
dump_modify d format float %.17g
dump a all custom 100 atoms.txt id mol x y omegaz
dump_modify a format float %.17g
variable etot equal c_er+c_ke+c_be
thermo_style custom step c_er c_ke c_be v_etot f_cr[1]
thermo_modify format float %.15g
thermo 20
timestep {DT}
run 3000
"""
    res = lmp(deck, np_ranks=np_ranks)
    assert "2 clumps (0 of one disk, 2 of 2 or more disks" in res.output
    th = res.thermo()
    # geometry of the bond and the closed-form breaking moment
    rbar = R
    inertia_b = 2.0 / 3.0 * rbar ** 3
    kn = EC / (2 * R)
    mc = 2.0 / 3.0 * SIGC * rbar ** 2
    c = np.loadtxt(res.dir / "cracks.txt", comments="#", ndmin=2)
    assert c.shape[0] == 1
    step, mode, fn, fs, moment = c[0, 0], c[0, 2], c[0, 9], c[0, 10], c[0, 11]
    assert mode == 1, "bending failure is tensile"
    assert abs(moment) == pytest.approx(mc, rel=5e-3)
    assert abs(fn) < 1e-6 * mc / rbar and abs(fs) < 1e-6 * mc / rbar
    # the bond moment reaches the bodies: rotational energy lost = bond energy gained
    before = th["Step"] < step
    er, ke, be = th["c_er"][before], th["c_ke"][before], th["c_be"][before]
    assert be[-1] > 0.5 * mc ** 2 / (kn * inertia_b) * 0.9
    assert er[0] - er[-1] == pytest.approx(be[-1], rel=1e-5)
    assert np.all(ke < 1e-9 * er[0])
    # rotation up to the break = bond moment / bond rotational stiffness (2 W t minus the slowing)
    assert abs(moment) / (kn * inertia_b) < 2 * W * step * DT
    # rigid bodies: members keep their distances, spin like the body, bodies opposite
    snaps = (res.dir / "atoms.txt").read_text().split("ITEM: TIMESTEP")[1:]
    ref = None
    for block in snaps:
        rows = np.array([[float(v) for v in s.split()] for s in block.splitlines()[9:] if s.strip()])
        rows = rows[np.argsort(rows[:, 0])]
        d = np.hypot(rows[:, None, 2] - rows[None, :, 2], rows[:, None, 3] - rows[None, :, 3])
        intra = np.concatenate([d[:3, :3].ravel(), d[3:, 3:].ravel()])
        if ref is None:
            ref = intra
        assert np.allclose(intra, ref, rtol=0, atol=1e-12)
        w = rows[:, 4]
        assert np.allclose(w[:3], w[0], rtol=1e-12) and np.allclose(w[3:], w[3], rtol=1e-12)
        assert w[0] == pytest.approx(-w[3], rel=1e-9)
    rig = read_dump_local(res.dir / "rigid.txt")
    assert np.allclose(np.abs(rig[:, 1]), abs(w[0]), rtol=1e-12)


# ---------------------------------------------------------------------- bad input

def _two(style="hybrid sphere bond", dim=2):
    return f"""
dimension {dim}
units si
atom_style {style}
boundary f f p
region box block -0.01 0.01 -0.01 0.01 -0.5 0.5
create_box 1 box
create_atoms 1 single 0.0 0.0 0.0
create_atoms 1 single 0.002 0.0 0.0
set type 1 diameter 0.002
set type 1 density 2650
"""


GOOD = "rock/clump all radius 1.5e-3 seed 1"
C = r"Rock/clump"
BAD_CASES = [
    ("no-args", _two() + "rock/clump\n", r"Illegal rock/clump command: missing argument"),
    ("no-group", _two() + "rock/clump nogroup radius 1e-3 seed 1\n", C + r": group nogroup does not exist"),
    ("missing-value", _two() + "rock/clump all radius\n", r"Illegal rock/clump radius command"),
    ("no-radius", _two() + "rock/clump all seed 1\n", C + r": keyword radius is required"),
    ("no-seed", _two() + "rock/clump all radius 1e-3\n", C + r": keyword seed is required"),
    ("radius-zero", _two() + "rock/clump all radius 0 seed 1\n", C + r": radius must be > 0, got 0"),
    ("sd-negative", _two() + GOOD + " sd -1\n", C + r": sd must be >= 0, got -1"),
    ("seed-zero", _two() + "rock/clump all radius 1e-3 seed 0\n", C + r": seed must be a positive integer"),
    ("fraction-range", _two() + GOOD + " fraction 1.5\n", C + r": fraction must be in \[0, 1\], got 1.5"),
    ("gap-negative", _two() + GOOD + " gap -1e-3\n", C + r": gap must be >= 0"),
    ("mode-bad", _two() + GOOD + " mode rigid\n", C + r": mode must be clump, cluster or existing, got 'rigid'"),
    ("passes-zero", _two() + GOOD + " passes 0\n", C + r": passes must be >= 1, got 0"),
    ("select-bad", _two() + GOOD + " select edge\n", C + r": select must be centre or overlap, got 'edge'"),
    ("order-bad", _two() + GOOD + " order spatial\n", C + r": order must be random or tag, got 'spatial'"),
    ("retake-bad", _two() + GOOD + " retake maybe\n", r"Expected boolean parameter instead of 'maybe'"),
    ("max-negative", _two() + GOOD + " max -2\n", C + r": max must be >= 0 disks per clump \(0: no cap\), got -2"),
    ("floaters-no-group", _two() + "rock/floaters nogroup\n", r"Rock/floaters: group nogroup does not exist"),
    ("floaters-contacts", _two() + "rock/floaters all contacts 0\n", r"Rock/floaters: contacts must be in \[1, 12\], got 0"),
    ("floaters-overlap", _two() + "rock/floaters all overlap 0.5\n", r"Rock/floaters: overlap must be in \[0, 0.1\]"),
    ("floaters-max", _two() + "rock/floaters all max 0\n", r"Rock/floaters: max must be in \(0, 1\]"),
    ("floaters-box", _two() + "rock/floaters all box 1 0 0 1\n", r"Rock/floaters: box needs finite xlo < xhi and ylo < yhi"),
    ("floaters-box-short", _two() + "rock/floaters all box 0 1 0\n", r"Illegal rock/floaters box command: missing argument"),
    ("floaters-keyword", _two() + "rock/floaters all colour red\n", r"Rock/floaters: unknown keyword 'colour' \(valid: contacts overlap max box\)"),
    ("floaters-3d", _two(dim=3) + "rock/floaters all\n", r"Rock/floaters requires a 2d simulation"),
    ("unknown-keyword", _two() + GOOD + " colour red\n", C + r": unknown keyword 'colour' \(valid: radius"),
    ("group-all", _two() + GOOD + " group all\n", C + r": group must not be 'all'"),
    ("group-same", _two() + "group g id 1 2\nrock/clump g radius 1e-3 seed 1 group g\n",
     C + r": group g must differ from the command's group-ID"),
    ("cluster-infile", _two() + GOOD + " mode cluster infile f.txt\n",
     C + r": infile is for rigid clumps, not with mode cluster"),
    ("existing-needs-no-radius", _two() + "rock/clump all mode existing sd -1\n",
     C + r": sd must be >= 0"),
    ("three-d", _two(dim=3) + GOOD + "\n", C + r" requires a 2d simulation"),
    ("no-molecule", _two(style="sphere") + GOOD + "\n", C + r" requires atom attribute molecule"),
    ("empty-group", _two() + "group none empty\nrock/clump none radius 1e-3 seed 1\n",
     C + r": group none has no atoms"),
    ("infile-unwritable", _two() + GOOD + " infile /nonexistent/dir/f.txt\n",
     C + r": cannot open infile /nonexistent/dir/f.txt"),
    ("norotate-args", _two() + "fix nr all rock/norotate 1\n", r"Fix rock/norotate takes no arguments, got '1'"),
    ("norotate-no-omega", _two(style="bond").replace(
        "set type 1 diameter 0.002\nset type 1 density 2650\n", "mass 1 1.0\n") +
     "fix nr all rock/norotate\n", r"Fix rock/norotate requires atom attributes omega and torque"),
]


@pytest.mark.parametrize("deck,pattern", [c[1:] for c in BAD_CASES], ids=[c[0] for c in BAD_CASES])
def test_bad_input_is_a_clear_error(lmp, deck, pattern):
    from test_errors import check_error, run_case
    check_error(run_case(lmp, deck), pattern)


@pytest.mark.parametrize("case", ["infile-unwritable", "empty-group"])
def test_bad_input_is_a_clear_error_on_two_ranks(lmp, case):
    from test_errors import check_error, run_case
    deck, pattern = dict((c[0], c[1:]) for c in BAD_CASES)[case]
    check_error(run_case(lmp, deck, np_ranks=2), pattern)
