"""Deck fragments shared by the tests and the benchmarks (2D, SI units, thickness 1 m)."""

HEADER = """
dimension 2
units si
atom_style hybrid sphere bond
boundary {boundary}
newton {newton}
comm_modify vel yes {comm_extra}
atom_modify map array
special_bonds lj/coul 1 1 1
"""


def header(newton="on", boundary="f f p", comm_extra=""):
    return HEADER.format(newton=newton, boundary=boundary, comm_extra=comm_extra)


def two_disks(radius=1.0e-3, gap=0.0, density=2650.0, box=0.05):
    """Two disks on the x axis, centres 2R + gap apart, bonded (bond type 1)."""
    d = 2 * radius + gap
    return f"""
region box block -{box} {box} -{box} {box} -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
create_atoms 1 single 0.0 0.0 0.0
create_atoms 1 single {d} 0.0 0.0
set type 1 diameter {2 * radius}
set type 1 density/disc {density}
group d1 id 1
group d2 id 2
"""


def hex_lattice(a, nx, ny, radius=None, density=2650.0, xlo=0.0, margin_y=None):
    """Hexagonal packing with nearest distance a, rows along x: nx columns, ny rows.
    The box is periodic-ready in x (length nx a); y spans the rows plus a margin."""
    import math
    radius = radius if radius is not None else a / 2
    h = a * math.sqrt(3) / 2
    my = margin_y if margin_y is not None else 2 * a
    lines = [f"lattice hex {a} origin 0 0 0",
             f"region box block 0 {nx * a} {-my} {(ny - 1) * h + my} -0.5 0.5 units box",
             "create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 8",
             f"region rows block 0 {nx * a} {-0.1 * a} {(ny - 1) * h + 0.1 * a} -0.5 0.5 units box",
             "create_atoms 1 region rows",
             f"set type 1 diameter {2 * radius}",
             f"set type 1 density/disc {density}"]
    return "\n".join(lines) + "\n", h


def bond_all(rmin, rmax, btype=1):
    """create_bonds many needs 1-2 special weights of 0 while it runs; rock/pbond needs 1."""
    return (f"special_bonds lj/coul 0 1 1\n"
            f"create_bonds many all all {btype} {rmin} {rmax}\n"
            f"special_bonds lj/coul 1 1 1\n")
