"""Malformed input: every ROCKDEM style must stop with a LAMMPS ERROR that names the style and
the offending argument, a non-zero exit code, and neither hang nor crash.

Each case is a small 2-disk deck; the regex is searched in the first ERROR line of the output.
"""
import re
import subprocess

import pytest

from rockdem_tools.decks import header, two_disks

EC = 1.4e9
GOOD_PAIR = f"pair_style rock/contact\npair_coeff * * {EC} 2.5 0.5\n"
GOOD_BSTYLE = "bond_style rock/pbond seed 5"
GOOD_BCOEFF = f"bond_coeff 1 {EC} 2.5 1.0 6.8e6 0 6.8e6 0"
TAIL = """
fix nve all nve/sphere disc
fix 2d all enforce2d
timestep 1e-7
thermo 5
"""


def bond_deck(bcoeff=GOOD_BCOEFF, bstyle=GOOD_BSTYLE, pair=GOOD_PAIR, hdr=None, extra="",
              run=10):
    """Two bonded disks; `bcoeff` may be a full bond_coeff line or just its arguments."""
    if not bcoeff.startswith("bond_coeff"):
        bcoeff = "bond_coeff " + bcoeff
    return ((hdr if hdr is not None else header()) + two_disks() + pair + f"""
{bstyle}
{bcoeff}
create_bonds single/bond 1 1 2
""" + TAIL + extra + f"\nrun {run}\n")


def pair_deck(pstyle="pair_style rock/contact", pcoeff=f"pair_coeff * * {EC} 2.5 0.5",
              hdr=None, extra="", run=10):
    """Two unbonded touching disks under the contact law only."""
    return ((hdr if hdr is not None else header()) + two_disks() + f"""
{pstyle}
{pcoeff}
""" + TAIL + extra + f"\nrun {run}\n")


def deck_3d(styles):
    """A 3d box with two spheres (hybrid sphere bond), then `styles`, then a short run."""
    return f"""
dimension 3
units si
atom_style hybrid sphere bond
boundary f f f
newton on
comm_modify vel yes
atom_modify map array
special_bonds lj/coul 1 1 1
region box block -0.05 0.05 -0.05 0.05 -0.05 0.05
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
create_atoms 1 single 0.0 0.0 0.0
create_atoms 1 single 0.002 0.0 0.0
set type 1 diameter 0.002
set type 1 density 2650
{styles}
fix nve all nve/sphere
timestep 1e-7
run 10
"""


NO_GHOST_VEL = header().replace("comm_modify vel yes", "comm_modify vel no")

# atom_style bond only: no radius, omega or torque
BOND_ONLY = f"""
dimension 2
units si
atom_style bond
boundary f f p
newton on
comm_modify vel yes
atom_modify map array
special_bonds lj/coul 1 1 1
region box block -0.05 0.05 -0.05 0.05 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4
create_atoms 1 single 0.0 0.0 0.0
create_atoms 1 single 0.002 0.0 0.0
mass 1 1.0e-2
{GOOD_BSTYLE}
{GOOD_BCOEFF}
create_bonds single/bond 1 1 2
fix nve all nve
fix 2d all enforce2d
timestep 1e-7
run 10
"""

# two bonded disks of one rigid clump (same molecule ID under fix rigid/small molecule)
RIGID_CLUMP = header() + two_disks() + GOOD_PAIR + f"""
{GOOD_BSTYLE}
{GOOD_BCOEFF}
create_bonds single/bond 1 1 2
set atom 1 mol 1
set atom 2 mol 1
neigh_modify exclude molecule/intra all
fix rb all rigid/small molecule
fix 2d all enforce2d
timestep 1e-7
run 10
"""

# no rock style at all: fix rock/timestep has nothing to estimate
NO_ROCK_STYLES = header() + two_disks() + """
pair_style gran/hooke 1.0e6 NULL 0.0 NULL 0.5 0
pair_coeff * *
fix ts all rock/timestep
""" + TAIL + "\nrun 10\n"

B = r"Bond style rock/pbond"
P = r"Pair style rock/contact"
BC = "1 1.4e9 2.5 1.0 6.8e6 0 6.8e6 0"      # valid bond_coeff arguments

CASES = [
    # ---- bond_coeff ------------------------------------------------------------------------
    ("bc-nargs", bond_deck("1 1.4e9 2.5 1.0 6.8e6 0 6.8e6"),
     B + r": bond_coeff needs 8 or more arguments .*got 7"),
    ("bc-Ec-zero", bond_deck("1 0 2.5 1.0 6.8e6 0 6.8e6 0"),
     B + r": Ec \(argument 2\) must be > 0, got 0"),
    ("bc-Ec-neg", bond_deck("1 -1e9 2.5 1.0 6.8e6 0 6.8e6 0"),
     B + r": Ec \(argument 2\) must be > 0, got -1(e\+?0?9|000000000)\b"),
    ("bc-knks-zero", bond_deck("1 1.4e9 0 1.0 6.8e6 0 6.8e6 0"),
     B + r": kn/ks \(argument 3\) must be > 0, got 0"),
    ("bc-knks-neg", bond_deck("1 1.4e9 -2.5 1.0 6.8e6 0 6.8e6 0"),
     B + r": kn/ks \(argument 3\) must be > 0, got -2.5"),
    ("bc-lambda-zero", bond_deck("1 1.4e9 2.5 0 6.8e6 0 6.8e6 0"),
     B + r": lambda \(argument 4\) must be > 0, got 0"),
    ("bc-lambda-neg", bond_deck("1 1.4e9 2.5 -0.5 6.8e6 0 6.8e6 0"),
     B + r": lambda \(argument 4\) must be > 0, got -0.5"),
    ("bc-sigma_mean-zero", bond_deck("1 1.4e9 2.5 1.0 0 0 6.8e6 0"),
     B + r": sigma_mean \(argument 5\) must be > 0, got 0"),
    ("bc-sigma_sd-neg", bond_deck("1 1.4e9 2.5 1.0 6.8e6 -1 6.8e6 0"),
     B + r": sigma_sd \(argument 6\) must be >= 0, got -1"),
    ("bc-tau_mean-zero", bond_deck("1 1.4e9 2.5 1.0 6.8e6 0 0 0"),
     B + r": tau_mean \(argument 7\) must be > 0, got 0"),
    ("bc-tau_sd-neg", bond_deck("1 1.4e9 2.5 1.0 6.8e6 0 6.8e6 -1"),
     B + r": tau_sd \(argument 8\) must be >= 0, got -1"),
    ("bc-phi-neg", bond_deck(BC + " phi -1"),
     B + r": phi must be in \[0, 90\) degrees, got -1"),
    ("bc-phi-90", bond_deck(BC + " phi 90"),
     B + r": phi must be in \[0, 90\) degrees, got 90"),
    ("bc-beta-neg", bond_deck(BC + " beta -0.1"),
     B + r": beta must be in \[0, 1\], got -0.1"),
    ("bc-beta-big", bond_deck(BC + " beta 1.5"),
     B + r": beta must be in \[0, 1\], got 1.5"),
    ("bc-thickness-zero", bond_deck(BC + " thickness 0"),
     B + r": thickness must be > 0, got 0"),
    ("bc-thickness-neg", bond_deck(BC + " thickness -1"),
     B + r": thickness must be > 0, got -1"),
    ("bc-unknown-kw", bond_deck(BC + " foo 1"),
     B + r": unknown bond_coeff keyword 'foo'"),
    ("bc-kw-no-value", bond_deck(BC + " phi"),
     r"Illegal bond_coeff rock/pbond phi command: missing argument"),
    # ---- bond_style -------------------------------------------------------------------------
    ("bs-seed-zero", bond_deck(bstyle="bond_style rock/pbond seed 0"),
     B + r": seed must be a positive integer, got 0"),
    ("bs-seed-neg", bond_deck(bstyle="bond_style rock/pbond seed -3"),
     B + r": seed must be a positive integer, got -3"),
    ("bs-unknown-kw", bond_deck(bstyle="bond_style rock/pbond foo 1"),
     B + r": unknown keyword 'foo'"),
    ("bs-seed-no-value", bond_deck(bstyle="bond_style rock/pbond seed"),
     r"Illegal bond_style rock/pbond seed command: missing argument"),
    # ---- bond run-time requirements ---------------------------------------------------------
    ("bond-3d", deck_3d(f"{GOOD_BSTYLE}\n{GOOD_BCOEFF}\ncreate_bonds single/bond 1 1 2"),
     B + r" requires a 2d simulation \(dimension 2\)"),
    ("bond-no-radius", BOND_ONLY,
     B + r" requires atom attributes radius, omega and torque"),
    ("bond-no-ghost-vel", bond_deck(pair="", hdr=NO_GHOST_VEL),
     B + r" requires ghost atoms to store velocity \(comm_modify vel yes\)"),
    ("bond-special-not-111", bond_deck(extra="special_bonds lj/coul 0 1 1"),
     B + r" requires special_bonds lj/coul 1 1 1"),
    ("bond-special-coul", bond_deck(extra="special_bonds lj 1 1 1 coul 0 0 0"),
     B + r" requires special_bonds lj/coul 1 1 1"),
    ("bond-in-rigid-clump", RIGID_CLUMP,
     B + r": 1 bond\(s\) join two disks of one rigid clump"),
    # ---- pair_coeff / pair_style ------------------------------------------------------------
    ("pc-nargs", pair_deck(pcoeff=f"pair_coeff * * {EC} 2.5"),
     P + r": pair_coeff needs 5 arguments \(I J Ec kn/ks mu\), got 4"),
    ("pc-nargs-extra", pair_deck(pcoeff=f"pair_coeff * * {EC} 2.5 0.5 7"),
     P + r": pair_coeff needs 5 arguments \(I J Ec kn/ks mu\), got 6"),
    ("pc-Ec-zero", pair_deck(pcoeff="pair_coeff * * 0 2.5 0.5"),
     P + r": Ec \(argument 3\) must be > 0, got 0"),
    ("pc-Ec-neg", pair_deck(pcoeff="pair_coeff * * -1e9 2.5 0.5"),
     P + r": Ec \(argument 3\) must be > 0, got -1(e\+?0?9|000000000)\b"),
    ("pc-knks-zero", pair_deck(pcoeff=f"pair_coeff * * {EC} 0 0.5"),
     P + r": kn/ks \(argument 4\) must be > 0, got 0"),
    ("pc-knks-neg", pair_deck(pcoeff=f"pair_coeff * * {EC} -1 0.5"),
     P + r": kn/ks \(argument 4\) must be > 0, got -1"),
    ("pc-mu-neg", pair_deck(pcoeff=f"pair_coeff * * {EC} 2.5 -0.1"),
     P + r": mu \(argument 5\) must be >= 0, got -0.1"),
    ("ps-unknown-kw", pair_deck(pstyle="pair_style rock/contact foo 1"),
     P + r": unknown keyword 'foo'"),
    ("ps-thickness-zero", pair_deck(pstyle="pair_style rock/contact thickness 0"),
     P + r": thickness must be > 0, got 0"),
    ("ps-thickness-neg", pair_deck(pstyle="pair_style rock/contact thickness -2"),
     P + r": thickness must be > 0, got -2"),
    ("ps-thickness-no-value", pair_deck(pstyle="pair_style rock/contact thickness"),
     r"Illegal pair_style rock/contact thickness command: missing argument"),
    ("pair-3d", deck_3d(GOOD_PAIR),
     P + r" requires a 2d simulation \(dimension 2\)"),
    ("pair-no-ghost-vel", pair_deck(hdr=NO_GHOST_VEL),
     P + r" requires ghost atoms to store velocity \(comm_modify vel yes\)"),
    # ---- fix rock/damping -------------------------------------------------------------------
    ("damp-alpha-neg", bond_deck(extra="fix d all rock/damping -0.1"),
     r"Fix rock/damping: alpha must be in \[0, 1\), got -0.1"),
    ("damp-alpha-one", bond_deck(extra="fix d all rock/damping 1.0"),
     r"Fix rock/damping: alpha must be in \[0, 1\), got 1"),
    ("damp-rot-alpha", bond_deck(extra="fix d all rock/damping 0.7 rotation 1.2"),
     r"Fix rock/damping: rotation alpha must be in \[0, 1\), got 1.2"),
    ("damp-unknown-kw", bond_deck(extra="fix d all rock/damping 0.7 foo 1"),
     r"Fix rock/damping: unknown keyword 'foo'"),
    ("damp-missing-alpha", bond_deck(extra="fix d all rock/damping"),
     r"Illegal fix rock/damping \(alpha\) command: missing argument"),
    # ---- fix rock/crack ---------------------------------------------------------------------
    ("crack-every-zero", bond_deck(extra="fix c all rock/crack every 0"),
     r"Fix rock/crack every: the interval must be a positive integer, got 0"),
    ("crack-unknown-kw", bond_deck(extra="fix c all rock/crack foo 1"),
     r"Fix rock/crack: unknown keyword 'foo'"),
    ("crack-bad-file", bond_deck(extra="fix c all rock/crack file no/such/dir/cracks.txt"),
     r"Fix rock/crack: cannot open crack file no/such/dir/cracks.txt"),
    ("crack-two-instances",
     bond_deck(extra="fix c1 all rock/crack every 1\nfix c2 all rock/crack every 1"),
     r"Fix rock/crack: only one instance is allowed"),
    # ---- fix rock/timestep ------------------------------------------------------------------
    ("ts-safety-zero", bond_deck(extra="fix ts all rock/timestep safety 0"),
     r"Fix rock/timestep: safety must be in \(0, 1\], got 0"),
    ("ts-safety-big", bond_deck(extra="fix ts all rock/timestep safety 1.5"),
     r"Fix rock/timestep: safety must be in \(0, 1\], got 1.5"),
    ("ts-every-neg", bond_deck(extra="fix ts all rock/timestep every -1"),
     r"Fix rock/timestep: every must be >= 0 .*got -1"),
    ("ts-unknown-kw", bond_deck(extra="fix ts all rock/timestep foo 1"),
     r"Fix rock/timestep: unknown keyword 'foo'"),
    ("ts-no-rock-styles", NO_ROCK_STYLES,
     r"Fix rock/timestep needs pair_style rock/contact or bond_style rock/pbond"),
    ("ts-check-neg", bond_deck(extra="fix ts all rock/timestep check -1"),
     r"Fix rock/timestep: check must be >= 0 .*got -1"),
    ("ts-action-bad", bond_deck(extra="fix ts all rock/timestep action maybe"),
     r"Fix rock/timestep action: expected error, reduce or warn, got 'maybe'"),
    # ---- accepted without effect ------------------------------------------------------------
    ("crack-no-pbond", pair_deck(extra="fix c all rock/crack every 1"),
     r"Fix rock/crack records the bonds that bond_style rock/pbond breaks, and there is no "
     r"rock/pbond bond style \(bond style: none\)"),
    ("circle-outside-box", bond_deck(extra="compute cc all rock/circle 1.0 1.0 0.01\n"
                                           "thermo_style custom step c_cc[1][1]"),
     r"Compute rock/circle cc: circle 1 \(x 1 y 1 r 0.01\) lies wholly outside the box"),
    # ---- overflow, coincident and deeply overlapping disks --------------------------------
    ("pc-Ec-1e308", pair_deck(pcoeff="pair_coeff * * 1e308 2.5 0.5"),
     P + r": argument .1e308. is out of range \(valid: magnitude <= 1e\+100\)"),
    ("bc-Ec-1e308", bond_deck("1 1e308 2.5 1.0 6.8e6 0 6.8e6 0"),
     B + r": argument .1e308. is out of range \(valid: magnitude <= 1e\+100\)"),
    ("bc-sigma-1e308", bond_deck("1 1.4e9 2.5 1.0 1e308 0 6.8e6 0"),
     B + r": argument .1e308. is out of range \(valid: magnitude <= 1e\+100\)"),
    ("pair-coincident", header() + two_disks(gap=-2e-3) + GOOD_PAIR + TAIL + "\nrun 10\n",
     P + r": atoms 1 and 2 are at the same position at step 0"),
    ("pair-deep-overlap", header() + two_disks(gap=-1e-3) + GOOD_PAIR + TAIL + "\nrun 10\n",
     P + r": atoms 1 and 2 overlap by 1 of the smaller radius at the setup .*valid: <= 0.5"),
    ("pair-overlap-kw", pair_deck(pstyle="pair_style rock/contact overlap 3"),
     P + r": overlap must be in \(0, 2\] .*got 3"),
    ("bonds-coincident", header() + two_disks(gap=-2e-3) + GOOD_PAIR + GOOD_BSTYLE + "\n" +
     GOOD_BCOEFF + "\nneighbor 1e-4 bin\nrock/bonds all all 1 gap 1e-5\n",
     r"rock/bonds: atoms 1 and 2 are at the same position: they cannot be bonded"),
]


def check_error(res, pattern):
    tail = res.output[-3000:]
    assert "Segmentation fault" not in res.output and "signal" not in res.output.lower(), \
        f"LAMMPS crashed (rc {res.returncode}):\n{tail}"
    assert 0 < res.returncode < 128, f"expected an ERROR exit, got rc {res.returncode}:\n{tail}"
    msg = res.error_message()
    assert msg is not None, f"rc {res.returncode} but no 'ERROR:' line:\n{tail}"
    assert re.search(pattern, msg), f"ERROR message {msg!r} does not match {pattern!r}"


def run_case(lmp, deck, np_ranks=1):
    try:
        return lmp(deck, np_ranks=np_ranks, check=False, timeout=60)
    except subprocess.TimeoutExpired:
        pytest.fail(f"LAMMPS on {np_ranks} rank(s) did not stop within 60 s (hang) instead of "
                    "reporting an ERROR")


@pytest.mark.parametrize("deck,pattern", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_malformed_input_is_a_clear_error(lmp, deck, pattern):
    check_error(run_case(lmp, deck), pattern)


# run-time checks and error->one paths must also stop cleanly on 2 ranks (no deadlock)
MPI_IDS = ["bond-in-rigid-clump", "bond-special-not-111", "crack-two-instances",
           "crack-bad-file", "bc-Ec-zero", "ts-no-rock-styles", "pair-coincident",
           "pair-deep-overlap"]
MPI_CASES = [c for c in CASES if c[0] in MPI_IDS]


@pytest.mark.parametrize("deck,pattern", [c[1:] for c in MPI_CASES],
                         ids=[c[0] + "-np2" for c in MPI_CASES])
def test_malformed_input_is_a_clear_error_on_two_ranks(lmp, deck, pattern):
    check_error(run_case(lmp, deck, np_ranks=2), pattern)
