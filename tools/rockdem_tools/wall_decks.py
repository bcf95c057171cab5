"""Small wall decks shared by the tests and the benchmarks (2D, SI units, thickness 1 m):
disks between two platens, a bonded block under servo-controlled confinement, and a bonded
beam under load-ratio control."""
import math

from .decks import bond_all, header

R = 1.0e-3
EC = 1.4e9
A = 2 * R
NXS, NYS = 10, 21    # confined block: disks per row, rows
NX, NY = 40, 8       # load-ratio beam


def bonded_hex_block(nx, ny):
    """nx x ny just-touching disks of diameter A on a hexagonal lattice, all bonded (strong
    bonds), in a box with 4 A of room around them."""
    h = A * math.sqrt(3) / 2
    return f"""
lattice hex {A} origin 0 0 0
region box block {-4 * A} {nx * A + 4 * A} {-4 * A} {ny * h + 4 * A} -0.5 0.5 units box
create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 8
region rows block {-0.1 * A} {nx * A - 0.1 * A} {-0.1 * A} {(ny - 1) * h + 0.1 * A} INF INF units box
create_atoms 1 region rows
set type 1 diameter {A}
set type 1 density/disc 2650
pair_style rock/contact
pair_coeff * * {EC} 2.5 0.5
bond_style rock/pbond seed 5
bond_coeff 1 {EC} 2.5 1.0 1e12 0 1e12 0
""" + bond_all(0.999 * A, 1.001 * A)


def disks_between_platens(newton="on"):
    """Three separate disks between a fixed floor and a platen that moves down."""
    return header(newton=newton) + f"""
region box block -0.02 0.02 -0.02 0.02 -0.5 0.5
create_box 1 box
create_atoms 1 single -0.005 {R} 0
create_atoms 1 single 0.0 {R} 0
create_atoms 1 single 0.006 {0.9 * R} 0
set atom 3 diameter {1.8 * R}
set atom 1*2 diameter {2 * R}
set type 1 density/disc 2650
pair_style rock/contact
pair_coeff * * {EC} 2.5 0.5
fix floor all rock/wall kn {2 * EC} ks {EC} mu 0.5 points -0.015 0 0.015 0
fix top all rock/wall kn {2 * EC} ks {EC} mu 0.5 points 0.015 {2 * R} -0.015 {2 * R} velocity 0.003 -0.01 ramp 100
fix nve all nve/sphere disc
fix 2d all enforce2d
compute fsum all reduce sum fx fy
timestep 2e-8
thermo_style custom step f_floor[1] f_floor[2] f_top[1] f_top[2] c_fsum[1] c_fsum[2] f_top[6] f_top[7] f_top[8] f_top[9] f_floor[9] f_top[10]
thermo_modify format float %.15g
thermo 100
"""



def confined_specimen(newton="on", sigma3=1.0e6, speed=0.03, vmax=0.5, steps=12000, extra=""):
    """A bonded hexagonal block between two platens moving together and two side walls
    servo-controlled on sigma3 (stress length = the current platen gap)."""
    return (header(newton=newton) + bonded_hex_block(NXS, NYS)
            + confined_dynamics(sigma3, speed, vmax, extra) + f"\nrun {steps}\n")


def confined_dynamics(sigma3, speed, vmax, extra=""):
    h = A * math.sqrt(3) / 2
    top = (NYS - 1) * h + R
    right = (NXS - 0.5) * A + R
    return f"""
fix bot all rock/wall kn {2 * EC} ks 0 mu 0 points {-2 * A} {-R} {right + 2 * A} {-R} velocity 0 {speed}
fix top all rock/wall kn {2 * EC} ks 0 mu 0 points {right + 2 * A} {top} {-2 * A} {top} velocity 0 {-speed}
variable gap equal f_top[4]-f_bot[4]
fix left all rock/wall kn {2 * EC} ks 0 mu 0 points {-R} {top + 2 * A} {-R} {-R - 2 * A} length v_gap servo sigma {sigma3} alpha 0.5 vmax {vmax}
fix right all rock/wall kn {2 * EC} ks 0 mu 0 points {right} {-R - 2 * A} {right} {top + 2 * A} length v_gap servo sigma {sigma3} alpha 0.5 vmax {vmax}
fix damp all rock/damping 0.7
fix nve all nve/sphere disc
fix 2d all enforce2d
fix ts all rock/timestep
timestep 1e-7
{extra}
thermo_style custom step f_left[10] f_right[10] f_top[10] f_bot[10] f_left[7] f_right[7] f_left[1] f_right[1] f_top[2] f_bot[2] v_gap
thermo_modify format float %.15g
thermo 50
"""



def loadratio_beam_deck(steps=30000, extra=""):
    h = A * math.sqrt(3) / 2
    height = (NY - 1) * h + A          # beam height, outer fibre to outer fibre
    top = (NY - 1) * h
    right = (NX - 0.5) * A
    xc = 0.5 * right
    return header() + bonded_hex_block(NX, NY) + f"""
# supports: short fixed segments under the beam; bearing: the disks at the top centre
fix s1 all rock/wall kn {2 * EC} ks 0 mu 0 points {0.1 * right - 2 * A} {-R} {0.1 * right + 2 * A} {-R}
fix s2 all rock/wall kn {2 * EC} ks 0 mu 0 points {0.9 * right - 2 * A} {-R} {0.9 * right + 2 * A} {-R}
fix left all rock/wall kn {2 * EC} ks 0 mu 0 points {-R} {top + 2 * A} {-R} {-2 * A} length {height} servo sigma 0 alpha 0.5 vmax 0.2
fix right all rock/wall kn {2 * EC} ks 0 mu 0 points {right + R} {-2 * A} {right + R} {top + 2 * A} length {height} servo sigma 0 alpha 0.5 vmax 0.2
region rbear block {xc - 1.1 * A} {xc + 1.1 * A} {top - 0.1 * A} INF INF INF units box
group bear region rbear
variable fv equal -(f_s1[2]+f_s2[2])
fix lr bear rock/loadratio walls left right ratio 3.0 height {height} step 2e4 every 100 tol 0.1 measure v_fv
fix damp all rock/damping 0.7
fix nve all nve/sphere disc
fix 2d all enforce2d
timestep 1e-7
{extra}
thermo_style custom step f_lr[1] f_lr[2] f_lr[3] f_lr[4] f_lr[5] f_lr[6] f_left[10] f_right[10]
thermo_modify format float %.15g
thermo 100
run {steps}
"""

