"""compute rock/circle: measurement circles (doc/physics.md section 8).

- porosity of regular hexagonal and square packings (lens areas for the cut disks);
- homogeneous state: a bonded hexagonal lattice in a periodic box under affine biaxial
  strain (fix deform remap v, every disk on the affine velocity field, see circle_decks):
  circle stresses at several positions (two straddling the periodic boundaries) equal the
  box stress (compute pressure NULL virial) within 3 % and the closed-form lattice
  elasticity within 2 %, and agree with stress/atom + reduce/region within 5 %;
- rotating the loading by 30 degrees rotates the sigma1 angle by 30 +- 1 degrees;
- velocity gradient exact for an affine velocity field, across periodic images too;
- rigid two-disk clumps in a servo-confined block: all bodies sum to the walls' force moments,
  lines of small circles to the axial wall stress (section equilibrium);
- bodies: with every clump one disk the clump-aware stress equals the free-disk one to
  round-off; two-disk bodies in the homogeneous state still give the box stress;
- 1 vs 2 MPI ranks and newton on/off identical to round-off, with a circle straddling the
  sub-domain boundary; argument errors.
"""
import math

import numpy as np
import pytest

from rockdem_tools import circle_decks as cd
from rockdem_tools.circle_decks import A, LX, LY

R = 5 * A   # measurement circle radius: 5 disk diameters
# interior circles and two straddling the periodic x and y boundaries
CIRCLES = [(LX / 2, LY / 2, R), (0.3 * LX, 0.3 * LY, R), (0.72 * LX, 0.7 * LY, R),
           (0.01 * LX, 0.5 * LY, R), (0.5 * LX, 0.99 * LY, R)]
INTERIOR = [0, 1, 2]
COL = {name: k for k, name in enumerate(cd.COLUMNS)}


def run_circles(lmp, deck, subdir, np_ranks=1, stress_atom=False):
    res = lmp(deck, np_ranks=np_ranks, subdir=subdir)
    out = {"circ": cd.read_vector_file(res.dir / "circ.txt"), "res": res}
    if (res.dir / "box.txt").exists():
        out["box"] = cd.read_scalar_file(res.dir / "box.txt")
    if stress_atom:
        out["sa"] = cd.read_scalar_file(res.dir / "sa.txt")
    return out


def box_stress(out):
    """Compression-positive stress and small strain of the box at the last step."""
    b = cd.last(out["box"])
    return b[:3], cd.box_strain(b[3], b[4], b[5])


def rel_err(circle_row, ref):
    """Largest component difference relative to the largest principal stress magnitude."""
    s = np.array([circle_row[COL["sxx"]], circle_row[COL["syy"]], circle_row[COL["sxy"]]])
    scale = max(abs(ref[0] + ref[1]) / 2 + math.hypot((ref[0] - ref[1]) / 2, ref[2]), 1e-300)
    return float(np.max(np.abs(s - np.asarray(ref)))) / scale


def angle_diff(a, b):
    d = a - b
    while d > 90.0:
        d -= 180.0
    while d <= -90.0:
        d += 180.0
    return d


# ------------------------------------------------------------------ porosity

@pytest.mark.parametrize("kind,expected,coord", [("hex", 1 - math.pi / (2 * math.sqrt(3)), 6.0),
                                                 ("sq", 1 - math.pi / 4, 4.0)])
def test_porosity_regular_packings(lmp, kind, expected, coord):
    # the box is 40 cells a side; circles well inside, centred on and off lattice sites
    span = 40 * A
    circles = [(0.5 * span, 0.5 * span, 10 * A), (0.37 * span, 0.41 * span, 10 * A),
               (0.55 * span, 0.45 * span, 12.3 * A)]
    out = run_circles(lmp, cd.packing_deck(kind, circles), f"por-{kind}")
    rows = cd.last(out["circ"])
    for k, row in enumerate(rows):
        assert row[COL["porosity"]] == pytest.approx(expected, abs=0.002), f"circle {k + 1}"
        # every disk touches and is bonded to its neighbours: one interaction each
        assert row[COL["coordination"]] == pytest.approx(coord, abs=1e-12)
        assert row[COL["nbody"]] > 100
    print(f"porosity {kind}: {[round(r[COL['porosity']], 5) for r in rows]} (exact {expected:.5f})")


# ------------------------------------------------------------------ homogeneous stress

def test_homogeneous_biaxial_matches_box_and_closed_form(lmp):
    out = run_circles(lmp, cd.lattice_deck(CIRCLES, stress_atom=True), "homog", stress_atom=True)
    ref, (exx, eyy, exy) = box_stress(out)
    rows = cd.last(out["circ"])
    kn = 2.0 * cd.EC          # bond kn_bar A + contact Kn, both = Ec t for equal disks
    closed = cd.closed_form_stress(exx, eyy, exy, kn, kn / cd.KRATIO)
    assert ref[0] == pytest.approx(closed[0], rel=0.01)
    assert ref[1] == pytest.approx(closed[1], rel=0.01)
    errs = []
    for k, row in enumerate(rows):
        e = rel_err(row, ref)
        errs.append(e)
        assert e < 0.03, f"circle {k + 1}: {row[:3]} vs box {ref}"
        assert rel_err(row, closed) < 0.02
        # sigma1 along x (the larger compression), sigma3 along y
        assert row[COL["s1"]] == pytest.approx(row[COL["sxx"]], rel=1e-3)
        assert abs(angle_diff(row[COL["angle"]], 0.0)) < 0.5
        assert row[COL["coordination"]] == pytest.approx(6.0)
    print(f"homogeneous: max rel err vs box {max(errs):.2e}; box {ref}, closed form {closed}")

    # upstream: stress/atom summed over the same circle region / circle area (tension +)
    sa = cd.last(out["sa"])
    for k in INTERIOR:
        area = math.pi * CIRCLES[k][2] ** 2
        up = -sa[3 * k:3 * k + 3] / area
        assert rel_err(rows[k], up) < 0.05, f"circle {k + 1}: {rows[k][:3]} vs stress/atom {up}"


def test_thickness_scales_the_stress(lmp):
    # thickness t: stiffer bonds and contacts (force per unit strain x t); the circle stress
    # is force / (length t), so circle stress x t equals the 2d box virial
    out = run_circles(lmp, cd.lattice_deck(CIRCLES[:2], thickness=2.0), "thick")
    ref, _ = box_stress(out)
    for row in cd.last(out["circ"]):
        assert rel_err(row * 2.0, ref) < 0.01


# ------------------------------------------------------------------ rotation

def test_rotating_the_loading_rotates_sigma1(lmp):
    # contacts only: a sheared periodic box is triclinic, where bond rock/pbond cannot run yet
    angles = {}
    for theta in (0.0, 30.0):
        out = run_circles(lmp, cd.lattice_deck(CIRCLES, theta=theta, bonds=False),
                          f"rot{theta:g}")
        ref, _ = box_stress(out)
        rows = cd.last(out["circ"])
        for k, row in enumerate(rows):
            assert rel_err(row, ref) < 0.03, f"theta {theta} circle {k + 1}"
        angles[theta] = rows[:, COL["angle"]]
    d = [angle_diff(b, a) for a, b in zip(angles[0.0], angles[30.0])]
    print(f"rotation: sigma1 angles {angles[0.0]} -> {angles[30.0]}, differences {d}")
    for k, dk in enumerate(d):
        assert dk == pytest.approx(30.0, abs=1.0), f"circle {k + 1}"


# ------------------------------------------------------------------ velocity gradient

def test_velocity_gradient_of_an_affine_field(lmp):
    # at step 0 every disk is exactly on v = L (x - xc) with L upper triangular (the box's);
    # circles across the periodic boundaries see images moving h_rate faster (remap v)
    e1, e2, theta, steps = -2e-4, -1e-4, 30.0, 2000
    dxx, dyy, dxy = cd.strain_rates(e1, e2, theta, steps)
    out = run_circles(lmp, cd.lattice_deck(CIRCLES, e1, e2, theta, steps, bonds=False),
                      "grad")
    rows = out["circ"][0]
    expected = [dxx, 2 * dxy, 0.0, dyy]
    scale = max(abs(v) for v in expected)
    for k, row in enumerate(rows):
        got = row[COL["dvxdx"]:COL["dvydy"] + 1]
        assert np.max(np.abs(got - expected)) < 1e-9 * scale, f"circle {k + 1}: {got}"


# ------------------------------------------------------------------ bodies (clumps)

def test_single_disk_bodies_equal_free_disks(lmp):
    circles = CIRCLES[:4]
    extra = (f"compute cm all rock/circle {cd.circles_arg(circles)} bodies molecule\n"
             f"fix om all ave/time 1 1 2000 c_cm[*] mode vector file cm.txt format \" %.17g\"\n")
    deck = cd.lattice_deck(circles, molecules="atom", thermal=2e-3, extra_computes=extra,
                           circle_opts=" bodies atom")
    out = run_circles(lmp, deck, "bodies1")
    free = cd.last(out["circ"])
    clump = cd.last(cd.read_vector_file(out["res"].dir / "cm.txt"))
    scale = np.max(np.abs(free), axis=0) + 1e-300
    assert np.max(np.abs(clump - free) / scale) < 1e-12


def test_two_disk_bodies_in_the_homogeneous_state(lmp):
    # bodies of two neighbouring disks (molecule IDs; the bond between them stays, and is
    # dropped from the body's sum as internal): every disk is in equilibrium, so the body
    # stress with the branch from the body centroid equals the disk stress, i.e. the box's
    out = run_circles(lmp, cd.lattice_deck(CIRCLES, molecules="pair",
                                           circle_opts=" bodies molecule"), "bodies2")
    ref, _ = box_stress(out)
    for k, row in enumerate(cd.last(out["circ"])):
        assert rel_err(row, ref) < 0.03, f"circle {k + 1}"
        # each disk has 6 partners, one inside its body: 10 external interactions per body
        assert row[COL["coordination"]] == pytest.approx(10.0, abs=0.3)


def test_rigid_small_clumps_are_detected(lmp):
    # fix rigid/small molecule (two-disk clumps, contacts only, internal pairs excluded):
    # the default `bodies auto` makes the clumps bodies, as `bodies molecule` does without
    # looking at the fix; `bodies atom` treats the members as free disks
    circles = CIRCLES[:4]
    extra = ""
    for name, opt in (("cm", "molecule"), ("ca", "atom")):
        extra += (f"compute {name} all rock/circle {cd.circles_arg(circles)} bodies {opt}\n"
                  f"fix o{name} all ave/time 1 1 20 c_{name}[*] mode vector file {name}.txt "
                  f"format \" %.17g\"\n")
    deck = cd.lattice_deck(circles, molecules="pair", bonds=False, steps=20, jiggle=2e-6,
                           extra_computes=extra)
    deck = deck.replace("fix nve all nve/sphere disc",
                        "neigh_modify exclude molecule/intra all\nfix nve all rigid/small molecule")
    deck = deck.replace("comm_modify vel yes", "comm_modify vel yes cutoff 0.008")
    out = run_circles(lmp, deck, "rigid")
    auto = out["circ"]
    mol = cd.read_vector_file(out["res"].dir / "cm.txt")
    atom = cd.read_vector_file(out["res"].dir / "ca.txt")
    for step in (0, 20):
        scale = np.max(np.abs(auto[step]), axis=0) + 1e-300
        assert np.max(np.abs(auto[step] - mol[step]) / scale) < 1e-12
        assert np.max(np.abs(auto[step][:, :3] - atom[step][:, :3]) / scale[:3]) > 1e-3
        # a clump has the external contacts of both its disks
        np.testing.assert_allclose(auto[step][:, COL["coordination"]],
                                   2 * atom[step][:, COL["coordination"]], rtol=0.15)
        assert np.all(atom[step][:, COL["nbody"]] > 1.7 * auto[step][:, COL["nbody"]])


# ------------------------------------------------------------------ parallel, newton

def test_ranks_and_newton_identical(lmp):
    # a disturbed state (random displacements, so contacts carry scattered forces, and
    # random velocities on top of the loading) measured at steps 0, 50 and 100 (short, so
    # the trajectories themselves agree to round-off); circles 1 and 2 straddle the
    # boundary between the two sub-domains (processors 2 1 1 cuts x at LX / 2)
    circles = [(LX / 2, LY / 2, R), (LX / 2 + 0.3 * R, 0.3 * LY, 1.7 * R)] + CIRCLES[3:]
    results = {}
    for newton in ("on", "off"):
        for ranks in (1, 2):
            deck = cd.lattice_deck(circles, newton=newton, thermal=2e-3, jiggle=2e-6,
                                   steps=100, every=50)
            if ranks == 2:
                deck = deck.replace("atom_modify map array",
                                    "atom_modify map array\nprocessors 2 1 1")
            out = run_circles(lmp, deck, f"par{newton}{ranks}", np_ranks=ranks)
            results[(newton, ranks)] = out["circ"]
    base = results[("on", 1)]
    for step in (0, 50, 100):
        scale = np.max(np.abs(base[step]), axis=0) + 1e-300
        for key, rows in results.items():
            err = np.max(np.abs(rows[step] - base[step]) / scale)
            assert err < 1e-11, f"{key} step {step} differs by {err:.2e}"
    assert base[0][0, COL["nbody"]] > 50
    # the disturbed state is not trivial: shear stress and a scattered coordination
    assert abs(base[100][0, COL["sxy"]]) > 1e-3 * base[100][0, COL["s1"]]
    assert 3.0 < base[0][0, COL["coordination"]] < 6.0


# ------------------------------------------------------------------ errors

BAD = [
    ("", "needs at least one circle"),
    ("0.01 0.01", "circle 1 needs 3 numbers"),
    ("0.01 0.01 -1", "radius of circle 1 must be > 0"),
    ("0.01 0.01 0.005 0.02 0.02 0", "radius of circle 2 must be > 0"),
    ("0.01 0.01 0.005 bodies clump", "bodies must be atom, molecule or auto"),
    ("0.01 0.01 0.005 thickness 0", "thickness must be > 0"),
    ("0.01 0.01 0.005 radius 3", "unknown keyword 'radius'"),
]


@pytest.mark.parametrize("args,message", BAD, ids=[m for _, m in BAD])
def test_bad_arguments(lmp, args, message):
    deck = cd.packing_deck("sq", [(0.04, 0.04, 0.01)], n=10).replace(
        "compute circ all rock/circle 0.04 0.04 0.01", f"compute bad all rock/circle {args}\n"
        "compute circ all rock/circle 0.04 0.04 0.01")
    res = lmp(deck, check=False, subdir="bad")
    msg = res.error_message()
    assert msg is not None and "rock/circle" in msg and message in msg, res.output[-800:]


@pytest.mark.parametrize("dim,style,args,message", [
    (2, "sphere", "0 0 0.01 bodies molecule", "bodies molecule requires molecule IDs"),
    (3, "sphere", "0 0 0.01", "requires a 2d simulation"),
    (2, "bond", "0 0 0.01", "requires atom attributes radius and rmass"),
], ids=["no-molecule", "3d", "no-radius"])
def test_bad_setup(lmp, dim, style, args, message):
    deck = f"""
dimension {dim}
units si
atom_style {style}
region box block -1 1 -1 1 -0.5 0.5
create_box 1 box
compute bad all rock/circle {args}
"""
    res = lmp(deck, check=False, subdir="badsetup")
    msg = res.error_message()
    assert msg is not None and "rock/circle" in msg and message in msg, res.output[-800:]


def servo_block(monkeypatch):
    """test_wall's servo-confined hexagonal block at 24 x 41 disks: (module, a, row height h,
    lattice width W, height H)."""
    from rockdem_tools import wall_decks as tw
    monkeypatch.setattr(tw, "NXS", 24)
    monkeypatch.setattr(tw, "NYS", 41)
    a = tw.A
    h = a * math.sqrt(3) / 2
    return tw, a, h, (tw.NXS - 0.5) * a, (tw.NYS - 1) * h


def test_circle_stress_equals_servo_wall_stress(lmp, monkeypatch):
    """A bonded hexagonal block compressed between platens with servo side walls (fix rock/wall):
    in the interior the circle stresses equal the wall stresses (wall force over the block's
    lattice width NX a, or height NY h) within 3 %."""
    tw, a, h, W, H = servo_block(monkeypatch)
    spots = ((0.5, 0.5), (0.4, 0.35), (0.6, 0.65))
    circles = " ".join(f"{W * fx} {H * fy} {0.25 * W}" for fx, fy in spots)
    deck = tw.confined_specimen(steps=8000, extra=f"compute circ all rock/circle {circles}\n")
    deck = deck.replace("thermo_style custom step f_left[10]",
                        "thermo_style custom step c_circ[1][1] c_circ[1][2] c_circ[2][1] c_circ[2][2] "
                        "c_circ[3][1] c_circ[3][2] f_left[10]")
    th = lmp(deck).thermo()
    # force of the disks on the walls over the lattice width / height (thickness 1)
    side = 0.5 * (-th["f_left[1]"][-1] + th["f_right[1]"][-1]) / (tw.NYS * h)
    axial = 0.5 * (th["f_top[2]"][-1] - th["f_bot[2]"][-1]) / (tw.NXS * a)
    errs = []
    for k in (1, 2, 3):
        errs.append(abs(th[f"c_circ[{k}][1]"][-1] / side - 1))
        errs.append(abs(th[f"c_circ[{k}][2]"][-1] / axial - 1))
    print(f"circle vs wall stresses: max rel err {max(errs):.3e} (side {side:.4g}, axial {axial:.4g})")
    assert max(errs) < 0.03


def test_rigid_clump_circle_stress_in_a_servo_confined_block(lmp, monkeypatch):
    """The servo-confined block of the test above made of rigid two-disk clumps (rock/clump mode
    existing, fix rock/rigid; bonds only between clumps). Checks of the clump-aware stress
    (each clump's external contacts and bonds, branch from the clump centroid):
    - a circle holding every body returns the walls' force moments exactly (static
      equilibrium: sum over bodies = sum over the wall contacts of x f), within 0.5 %;
    - section equilibrium: small circles tiling the width on three horizontal lines average
      to the axial wall stress within 2 % on each line. The field itself is not uniform: the
      clumps all lie along one lattice direction (60 deg), the block is anisotropic and the
      load runs diagonally (on a line sigma_yy goes from 1.10 to 0.84 of the mean), so single
      interior circles read 4-6 % above the wall stress where the first test reads 1.2 %;
    - taking the members as free disks misses the rigid bodies' internal forces: > 10 % off."""
    tw, a, h, W, H = servo_block(monkeypatch)
    spots = ((0.5, 0.5), (0.4, 0.35), (0.6, 0.65))
    big = 2 * H
    circles = " ".join(f"{W * fx} {H * fy} {0.25 * W}" for fx, fy in spots) + f" {W / 2} {H / 2} {big}"
    NR = 6
    circles += "".join(f" {(k + 0.5) * W / NR} {H * fy} {W / (2 * NR)}" for fy in (0.3, 0.5, 0.7) for k in range(NR))
    extra = (f"compute circ all rock/circle {circles}\n"
             f"compute cfree all rock/circle {circles} bodies atom\n")
    deck = tw.confined_specimen(steps=8000, extra=extra)
    # clumps: the two basis disks of each lattice cell (neighbours at distance a)
    bonds = tw.bond_all(0.999 * a, 1.001 * a)
    assert bonds in deck
    deck = deck.replace(bonds, "variable mid atom floor((id+1)/2)\nset group all mol v_mid\n"
                        "rock/clump all mode existing infile clumps.rigid group clumped\n"
                        f"rock/bonds all all 1 gap {1e-3 * a}\n")
    dyn = "fix damp all rock/damping 0.7\nfix nve all nve/sphere disc\n"
    assert dyn in deck
    deck = deck.replace(dyn, "fix rb clumped rock/rigid damping 0.7 molecule infile clumps.rigid\n")
    cols = " ".join(f"c_circ[{k}][{j}]" for k in range(1, 5 + 3 * NR) for j in (1, 2)) + \
        " c_cfree[1][1] c_cfree[1][2] f_left[3] f_right[3] f_bot[4] f_top[4]"
    deck = deck.replace("thermo_style custom step f_left[10]", f"thermo_style custom step {cols} f_left[10]")
    th = lmp(deck).thermo()
    last = {k: v[-1] for k, v in th.items()}
    side = 0.5 * (-last["f_left[1]"] + last["f_right[1]"]) / (tw.NYS * h)
    axial = 0.5 * (last["f_top[2]"] - last["f_bot[2]"]) / (tw.NXS * a)
    assert axial > 3 * side > 0, "the block must be loaded axially well past the confinement"
    # the walls' force moments (compression positive) over the big circle's area
    area = math.pi * big ** 2
    mxx = (last["f_left[3]"] * last["f_left[1]"] + last["f_right[3]"] * last["f_right[1]"]) / area
    myy = (last["f_bot[4]"] * last["f_bot[2]"] + last["f_top[4]"] * last["f_top[2]"]) / area
    glob = (last["c_circ[4][1]"] / mxx - 1, last["c_circ[4][2]"] / myy - 1)
    errs = []
    for k in (1, 2, 3):
        errs.append(last[f"c_circ[{k}][1]"] / side - 1)
        errs.append(last[f"c_circ[{k}][2]"] / axial - 1)
    rows = []
    for r in range(3):
        row = [last[f"c_circ[{5 + r * NR + k}][2]"] / axial for k in range(NR)]
        rows.append(sum(row) / NR - 1)
        print(f"line {r}: sigma_yy / axial wall stress " + " ".join(f"{v:.3f}" for v in row))
    free = max(abs(last["c_cfree[1][1]"] / side - 1), abs(last["c_cfree[1][2]"] / axial - 1))
    print(f"rigid clumps: all bodies vs wall moments {glob[0]:+.2e} {glob[1]:+.2e}; line means "
          f"{', '.join(f'{e:+.3f}' for e in rows)}; interior "
          f"circles vs wall stresses {', '.join(f'{e:+.3f}' for e in errs)}; members as free "
          f"disks {free:.3f}")
    assert max(abs(g) for g in glob) < 0.005
    assert max(abs(e) for e in rows) < 0.02
    assert free > 0.10
