"""Decks and readers for compute rock/circle, shared by tests/integration/test_circle.py and
bench/circle.py.

Homogeneous state: a periodic (p p p, triclinic-ready) hexagonal lattice of equal,
just-touching, fully bonded disks, deformed by `fix deform ... remap v` with every disk
moving on the matching affine velocity field (and spinning with its rotation part). The
lattice is centrosymmetric, so the affine motion is an exact equilibrium: every disk stays
force-free and the stress is uniform. The boundary stress is the box virial
(`compute pressure NULL virial`, compression positive), and the closed-form lattice
elasticity (tests/integration/test_lattice_elasticity.py) gives a third check.
"""
import math
from pathlib import Path

import numpy as np

from .decks import header

A = 0.002          # disk diameter = lattice spacing (m)
EC = 1.4e9         # bond and contact modulus (Pa)
KRATIO = 2.5
MU = 0.5
DT = 1.0e-7
NX, NY = 30, 18    # lattice cells (x: a, y: a sqrt 3, 2 disks each): 1080 disks
LX = NX * A
LY = NY * A * math.sqrt(3.0)

COLUMNS = ["sxx", "syy", "sxy", "s1", "s3", "angle", "porosity", "coordination",
           "dvxdx", "dvxdy", "dvydx", "dvydy", "nbody"]



def strain_rates(e1, e2, theta_deg, steps, dt=DT):
    """Symmetric strain-rate tensor reaching principal strains e1 (along theta) and e2."""
    t = math.radians(theta_deg)
    c, s = math.cos(t), math.sin(t)
    time = steps * dt
    d1, d2 = e1 / time, e2 / time
    dxx = d1 * c * c + d2 * s * s
    dyy = d1 * s * s + d2 * c * c
    dxy = (d1 - d2) * c * s
    return dxx, dyy, dxy


def circles_arg(circles):
    return " ".join(f"{x:.10g} {y:.10g} {r:.10g}" for x, y, r in circles)


def lattice_deck(circles, e1=-2e-4, e2=-1e-4, theta=0.0, steps=2000, newton="on",
                 extra_computes="", thermal=0.0, nx=NX, ny=NY, stress_atom=False,
                 molecules=None, thickness=None, every=None, circle_opts="", bonds=True, jiggle=0.0):
    """Bonded hex lattice in a periodic triclinic box, deformed affinely to principal strains
    e1 (along theta degrees) and e2 over `steps` steps, then measured.

    Writes circ.txt (compute rock/circle rows, every `every` steps, default at the end),
    box.txt (pxx pyy pxy of compute pressure NULL virial, compression positive, and the box
    edges) and, with stress_atom, sa.txt (per circle: sum of stress/atom over the circle
    region, tension positive, stress x area). `thermal` adds random velocities (m/s, rms
    per component, the same on any rank count); `molecules` = 'atom' (one per disk) or
    'pair' (two neighbouring disks) sets molecule IDs; extra_computes are added verbatim;
    `jiggle` displaces every disk at random by up to that much before bonding.
    """
    lx, ly = nx * A, ny * A * math.sqrt(3.0)
    dxx, dyy, dxy = strain_rates(e1, e2, theta, steps)
    every = every or steps
    # shear needs a triclinic box; bond rock/pbond cannot run in one yet (its
    # equilibrium_distance() takes the lamda coordinates of Comm::setup for box ones)
    triclinic = abs(dxy) > 0.0
    if triclinic and bonds:
        raise ValueError("a sheared (triclinic) box needs bonds=False")
    region = (f"region box prism 0 {nx} 0 {ny} -0.5 0.5 0 0 0" if triclinic else
              f"region box block 0 {nx} 0 {ny} -0.5 0.5")
    tilt = f" xy erate {2 * dxy:.17g}" if triclinic else ""
    # random displacements (seeded per atom by its coordinates: the same on any rank count)
    jig = f"displace_atoms all random {jiggle} {jiggle} 0 7411 units box\n" if jiggle else ""
    pt = "" if thickness is None else f" thickness {thickness}"
    deck = header(newton=newton, boundary="p p p") + f"""
lattice hex {A} origin 0.25 0.25 0
{region}
create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 8
create_atoms 1 box
{jig}set type 1 diameter {A}
set type 1 density/disc 2650
pair_style rock/contact{pt}
pair_coeff * * {EC} {KRATIO} {MU}
"""
    if bonds:
        deck += f"""bond_style rock/pbond seed 5
bond_coeff 1 {EC} {KRATIO} 1.0 1e15 0 1e15 0{pt}
special_bonds lj/coul 0 1 1
create_bonds many all all 1 {0.999 * A} {1.001 * A}
special_bonds lj/coul 1 1 1
"""
    if molecules == "atom":
        deck += "variable mid atom id\nset group all mol v_mid\n"
    elif molecules == "pair":
        deck += "variable mid atom floor((id+1)/2)\nset group all mol v_mid\n"
    deck += f"""
fix nve all nve/sphere disc
fix 2d all enforce2d
timestep {DT}
variable xc equal {lx / 2}
variable yc equal {ly / 2}
variable vx atom {dxx:.17g}*(x-v_xc)+{2 * dxy:.17g}*(y-v_yc)
variable vy atom {dyy:.17g}*(y-v_yc)
velocity all set v_vx v_vy NULL units box
set group all omega 0 0 {-dxy:.17g}
"""
    if thermal > 0.0:
        # rms `thermal` per component on top of the affine field; loop geom: rank-independent
        mass = 2650.0 * math.pi * (A / 2) ** 2
        temp = mass * thermal ** 2 / 1.380649e-23
        deck += f"velocity all create {temp:.10g} 4928 dist gaussian loop geom sum yes\n"
    deck += f"""
fix def all deform 1 x erate {dxx:.17g} y erate {dyy:.17g}{tilt} remap v flip no
compute circ all rock/circle {circles_arg(circles)}{circle_opts}
compute p all pressure NULL virial
variable lx equal lx
variable ly equal ly
variable xy equal xy
fix oc all ave/time 1 1 {every} c_circ[*] mode vector file circ.txt format " %.17g"
fix ob all ave/time 1 1 {every} c_p[1] c_p[2] c_p[4] v_lx v_ly v_xy file box.txt format " %.17g"
{extra_computes}
"""
    if stress_atom:
        deck += "compute sa all stress/atom NULL virial\n"
        names = []
        for k, (x, y, r) in enumerate(circles, 1):
            deck += (f"region rc{k} cylinder z {x:.10g} {y:.10g} {r:.10g} INF INF units box\n"
                     f"compute ra{k} all reduce/region rc{k} sum c_sa[1] c_sa[2] c_sa[4]\n")
            names += [f"c_ra{k}[1]", f"c_ra{k}[2]", f"c_ra{k}[3]"]
        deck += f"fix os all ave/time 1 1 {every} {' '.join(names)} file sa.txt format \" %.17g\"\n"
    deck += f"thermo {steps}\nrun {steps}\n"
    return deck


def read_vector_file(path):
    """fix ave/time mode vector file -> {step: array(rows, cols)}."""
    out, step, rows, nrows = {}, None, [], 0
    for line in Path(path).read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        parts = line.split()
        if step is None or len(rows) == nrows:
            step, nrows, rows = int(parts[0]), int(parts[1]), []
            if nrows == 0:
                out[step] = np.zeros((0, 0))
                step = None
            continue
        rows.append([float(p) for p in parts[1:]])
        if len(rows) == nrows:
            out[step] = np.array(rows)
    return out


def read_scalar_file(path):
    """fix ave/time scalar file -> {step: array(values)}."""
    out = {}
    for line in Path(path).read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        parts = line.split()
        out[int(parts[0])] = np.array([float(p) for p in parts[1:]])
    return out


def last(d):
    return d[max(d)]


def closed_form_stress(exx, eyy, exy, kn, ks, t=1.0):
    """Compression-positive stress of the hex lattice for small strain (tension positive
    strains), 2D isotropic with E = 2 sqrt3 kn (kn + ks) / (t (3 kn + ks)),
    nu = (kn - ks) / (3 kn + ks)."""
    e = 2 * math.sqrt(3) * kn * (kn + ks) / (t * (3 * kn + ks))
    nu = (kn - ks) / (3 * kn + ks)
    c = e / (1 - nu * nu)
    sxx = c * (exx + nu * eyy)
    syy = c * (eyy + nu * exx)
    sxy = e / (1 + nu) * exy
    return -sxx, -syy, -sxy


def box_strain(lx, ly, xy, lx0=LX, ly0=LY):
    """Small-strain tensor of the periodic box (upper-triangular deformation)."""
    exx = lx / lx0 - 1
    eyy = ly / ly0 - 1
    exy = 0.5 * xy / ly0
    return exx, eyy, exy


def packing_deck(kind, circles, a=A, n=40, circle_opts=""):
    """Regular packing of just-touching disks of diameter a: kind 'hex' (porosity
    1 - pi/(2 sqrt 3) = 0.0931) or 'sq' (1 - pi/4 = 0.2146), n cells a side, bonded to
    nearest neighbours; measured once (run 0) into circ.txt."""
    lat = "hex" if kind == "hex" else "sq"
    return header(newton="on", boundary="p p p") + f"""
lattice {lat} {a} origin 0.25 0.25 0
region box block 0 {n} 0 {n} -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 8
create_atoms 1 box
set type 1 diameter {a}
set type 1 density/disc 2650
pair_style rock/contact
pair_coeff * * {EC} {KRATIO} {MU}
bond_style rock/pbond seed 5
bond_coeff 1 {EC} {KRATIO} 1.0 1e15 0 1e15 0
special_bonds lj/coul 0 1 1
create_bonds many all all 1 {0.999 * a} {1.001 * a}
special_bonds lj/coul 1 1 1
fix nve all nve/sphere disc
fix 2d all enforce2d
timestep {DT}
compute circ all rock/circle {circles_arg(circles)}{circle_opts}
fix oc all ave/time 1 1 1 c_circ[*] mode vector file circ.txt format " %.17g"
run 0
"""
