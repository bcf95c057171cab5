#!/usr/bin/env python3
"""bench stability: numerical stability stress tests. Writes
bench/results/stability.json.

Cases (each a small deck built here; tests/integration/test_stability.py runs short versions):
- energy balance: a bonded hexagonal specimen compressed by two frictionless platens to past
  its peak, locally damped, frictional contacts, bonds breaking; over the whole run
  work of the walls = stored (bond + contact + wall-contact springs) + dissipated (local
  damping, friction slip, energy of the failed bonds) + kinetic (translation + disc rotation);
  no NaN, no lost atom.
- time step: undamped bonded lattice with random velocities at 0.9 and 1.1 x the critical step
  of fix rock/timestep (and a scan up to where it really diverges): the first stays bounded,
  the second is warned about at the setup, before any step.
- stiffness contrast: bond modulus 100 x the contact modulus, kn/ks = 10, undamped, at the
  recommended step: bounded energy.
- clumps: one-disk and large rigid clumps mixed, damped, under the platens: no NaN, no lost
  atom, bounded kinetic energy.
- grazing wall contacts: a disk sliding at a grazing angle along a frictional wall and across
  a convex vertex, undamped: the energy never grows.

Run with `tools/rockdem bench stability [--steps N] [--nx N --ny N]`."""
import argparse
import json
import math
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

from rockdem_tools.runner import run_lammps    # noqa: E402
from rockdem_tools.decks import header           # noqa: E402

A = 0.5e-3          # disk diameter = lattice spacing
EC = 1.4e9


def lattice(nx, ny, a=A, density=2650.0, diameter=None):
    """nx x ny hexagonal block of (touching) disks, box shrink-wrapped (nothing is lost)."""
    h = a * math.sqrt(3) / 2
    return f"""
lattice hex {a} origin 0.25 0.25 0
region box block 0 {nx * a} 0 {ny * h} -0.5 0.5 units box
create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 12
create_atoms 1 box
mass 1 1.0
set type 1 diameter {diameter or a}
set type 1 density/disc {density}
""", h


def energy_balance_deck(nx=16, ny=28, steps=1_000_000, speed=None, every=None, seed=5,
                        sigc=6.8e6, mu=0.5):
    """Platens close at `speed` (total, m/s; default: past the peak at about 2/3 of the run)."""
    body, h = lattice(nx, ny)
    height = ny * h
    dt_guess = 1.1e-7     # about 0.8 x critical for this lattice (the deck reports the real one)
    if speed is None:
        speed = 3.0e-4 * height / 0.014 / (steps * dt_guess)    # 3e-4 m closure at 14 mm
    every = every or max(steps // 100, 100)
    return header(boundary="s s p") + body + f"""
pair_style rock/contact
pair_coeff * * {EC} 2.5 {mu}
bond_style rock/pbond seed {seed}
bond_coeff 1 {EC} 2.5 1.0 {sigc} {0.25 * sigc} {sigc} {0.25 * sigc}
neighbor {0.1 * A} bin
rock/bonds all all 1 gap {1e-3 * A}
compute xl all reduce min x
compute xh all reduce max x
compute yl all reduce min y
compute yh all reduce max y
thermo_style custom step c_xl c_xh c_yl c_yh
run 0 post no
variable kw equal {2 * EC}
variable y0 equal $(c_yl-{A / 2})
variable y1 equal $(c_yh+{A / 2})
variable x0 equal $(c_xl-{A})
variable x1 equal $(c_xh+{A})
fix bot all rock/wall kn ${{kw}} ks 0 mu 0 points ${{x0}} ${{y0}} ${{x1}} ${{y0}} velocity 0 {speed / 2} ramp 2000
fix top all rock/wall kn ${{kw}} ks 0 mu 0 points ${{x1}} ${{y1}} ${{x0}} ${{y1}} velocity 0 {-speed / 2} ramp 2000
fix ts all rock/timestep
fix crk all rock/crack
fix damp all rock/damping 0.7 energy yes
fix nve all nve/sphere disc
fix 2d all enforce2d
run 0 post no
timestep $(f_ts)
compute ke all ke
compute pa all property/atom radius omegaz
variable erot atom 0.25*mass*c_pa[1]*c_pa[1]*c_pa[2]*c_pa[2]
compute er all reduce sum v_erot
compute cp all pair rock/contact
variable W equal f_bot[11]+f_top[11]
variable S equal ebond+evdwl+f_bot+f_top
variable D equal f_damp+c_cp[1]+f_crk[4]
variable K equal c_ke+c_er
variable err equal (v_W-v_S-v_D-v_K)/(abs(v_W)+1e-300)
variable sa equal (f_top[10]+f_bot[10])/2
thermo_style custom step atoms pe v_W v_S v_D v_K f_damp c_cp[1] f_crk[4] f_crk[1] v_sa v_err
thermo_modify format float %.12g lost error
thermo {every}
run {steps}
print "NATOMS $(atoms)"
"""


def energy_balance(tmp, nx=16, ny=28, steps=1_000_000):
    t0 = time.time()
    res = run_lammps(energy_balance_deck(nx, ny, steps), tmp / "balance", timeout=3600)
    th = res.thermo()
    W, S, D, K = th["v_W"], th["v_S"], th["v_D"], th["v_K"]
    loaded = W > 0.05 * W.max()
    rel = np.abs(W - S - D - K)[loaded] / W[loaded]
    sa = th["v_sa"]
    vals = np.column_stack([th[k] for k in th])
    return {
        "energy_balance_rel_err": float(rel.max()),
        "energy_balance_rel_err_final": float(abs(W[-1] - S[-1] - D[-1] - K[-1]) / W[-1]),
        "steps": int(th["Step"][-1] - th["Step"][0]),
        "nan": bool(not np.all(np.isfinite(vals)) or "nan" in res.output.lower()),
        "lost_atoms": int(th["Atoms"][0] - th["Atoms"][-1]),
        "disks": int(th["Atoms"][0]),
        "work_walls_J": float(W[-1]),
        "stored_J": float(S[-1]),
        "dissipated_damping_J": float(th["f_damp"][-1]),
        "dissipated_friction_J": float(th["c_cp[1]"][-1]),
        "released_bonds_J": float(th["f_crk[4]"][-1]),
        "kinetic_J": float(K[-1]),
        "cracks": int(th["f_crk[1]"][-1]),
        "peak_stress_MPa": float(sa.max() * 1e-6),
        "final_over_peak_stress": float(sa[-1] / sa.max()),
        "seconds": time.time() - t0,
    }


def vibration_deck(nx, ny, factor, steps, ebar_over_ec=1.0, knks=2.5, seed=11, every=0,
                   action="warn"):
    """Undamped bonded lattice (unbreakable), random velocities, dt = factor x critical. The
    disks are 1 % smaller than the spacing, so that no contact (friction) takes energy out.
    action warn: the run goes on past the critical step (the bench measures where it diverges;
    the default, error, stops it at the setup)."""
    body, _ = lattice(nx, ny, diameter=0.99 * A)
    return header(boundary="s s p") + body + f"""
pair_style rock/contact
pair_coeff * * {EC} {knks} 0.5
bond_style rock/pbond seed 3
bond_coeff 1 {ebar_over_ec * EC} {knks} 1.0 1e20 0 1e20 0
neighbor {0.1 * A} bin
rock/bonds all all 1 gap {0.02 * A}
fix ts all rock/timestep every {every} action {action}
fix nve all nve/sphere disc
fix 2d all enforce2d
compute ke all ke
compute pa all property/atom radius omegaz
variable erot atom 0.25*mass*c_pa[1]*c_pa[1]*c_pa[2]*c_pa[2]
compute er all reduce sum v_erot
variable E equal c_ke+c_er+pe
run 0 post no
timestep $({factor}*f_ts[1])
variable vx atom 1e-3*normal(0,1,{seed + 1})
variable vy atom 1e-3*normal(0,1,{seed + 2})
velocity all set v_vx v_vy NULL
thermo_style custom step pe v_E c_ke f_ts[2]
thermo_modify format float %.12g lost ignore
thermo {max(steps // 200, 1)}
print "RUN_START"
run {steps}
"""


def vibration(tmp, name, nx, ny, factor, steps, **kw):
    res = run_lammps(vibration_deck(nx, ny, factor, steps, **kw), tmp / name, check=False,
                     timeout=1800)
    out = res.output
    warned_crit = "exceeds the critical step" in out
    # the warning is printed at the setup of the run, before its first step
    start = out.find("RUN_START")
    wpos = out.find("exceeds the critical step", start)
    first_row = out.find("\n   Step", start)
    try:
        th = res.thermo()
        E = th["v_E"]
        e0 = E[0]
        finite = np.all(np.isfinite(E))
        growth = float(np.nanmax(np.abs(E - e0)) / e0) if finite else float("inf")
        # secular drift: last fifth against first fifth of the run, averaged (the Verlet
        # energy fluctuates by O((omega dt)^2) about its shadow value)
        q = max(len(E) // 5, 1)
        drift = float(abs(E[-q:].mean() - E[:q].mean()) / e0) if finite else float("inf")
    except Exception:
        finite, growth, drift = False, float("inf"), float("inf")
    return {"factor": factor, "warned_critical": warned_crit,
            "warned_safe": "above the safe step" in out,
            "error": res.error_message(),
            "warned_before_first_step": bool(warned_crit and 0 <= wpos < first_row),
            "max_rel_energy_change": growth, "rel_energy_drift": drift,
            "diverged": bool(not finite or growth > 1.0 or res.returncode != 0)}


def clumps_deck(nx, ny, steps, speed=0.05):
    body, h = lattice(nx, ny)
    return header(boundary="s s p") + body + f"""
pair_style rock/contact
pair_coeff * * {EC} 2.5 0.5
bond_style rock/pbond seed 8
bond_coeff 1 {EC} 2.5 1.0 6.8e6 1.7e6 6.8e6 1.7e6
neighbor {0.1 * A} bin
# large clumps (stamp radius 2.5 disks, some up to 4) and a part left as one-disk clumps
# (the tag order leaves one-disk clumps where a disk's later contacts find one free disk)
rock/clump all radius {1.25 * A} sd {0.75 * A} seed 4 fraction 0.6 order tag infile clumps.rigid group clumped
rock/bonds all all 1 gap {1e-3 * A}
group free subtract all clumped
compute yl all reduce min y
compute yh all reduce max y
compute xl all reduce min x
compute xh all reduce max x
thermo_style custom step c_xl c_xh c_yl c_yh
run 0 post no
variable kw equal {2 * EC}
fix bot all rock/wall kn ${{kw}} ks 0 mu 0 points $(c_xl-{A}) $(c_yl-{A / 2}) $(c_xh+{A}) $(c_yl-{A / 2}) velocity 0 {speed / 2} ramp 1000
fix top all rock/wall kn ${{kw}} ks 0 mu 0 points $(c_xh+{A}) $(c_yh+{A / 2}) $(c_xl-{A}) $(c_yh+{A / 2}) velocity 0 {-speed / 2} ramp 1000
fix rb clumped rock/rigid damping 0.7 molecule infile clumps.rigid
fix nve free nve/sphere disc
fix damp free rock/damping 0.7
fix 2d all enforce2d
fix ts all rock/timestep
fix crk all rock/crack
run 0 post no
timestep $(f_ts)
compute ke all ke
variable sa equal (f_top[10]+f_bot[10])/2
thermo_style custom step atoms c_ke v_sa f_crk[1] f_ts[2]
thermo_modify format float %.12g lost error
thermo {max(steps // 100, 1)}
run {steps}
"""


def clumps(tmp, nx=16, ny=28, steps=40000):
    res = run_lammps(clumps_deck(nx, ny, steps), tmp / "clumps", timeout=1800)
    th = res.thermo()
    vals = np.column_stack([th[k] for k in th])
    import re
    m = re.search(r"(\d+) clumps.*?\((\d+) of one disk, (\d+) of 2 or more disks.*?max (\d+) disks",
                  res.output, re.S)
    return {"nan": bool(not np.all(np.isfinite(vals))), "lost_atoms": int(th["Atoms"][0] - th["Atoms"][-1]),
            "steps": steps, "one_disk_clumps": int(m.group(2)) if m else None,
            "rigid_clumps": int(m.group(3)) if m else None,
            "largest_clump_disks": int(m.group(4)) if m else None,
            "max_ke_J": float(th["c_ke"].max()), "peak_stress_MPa": float(th["v_sa"].max() * 1e-6),
            "cracks": int(th["f_crk[1]"][-1])}


def grazing_deck(angle_deg=2.0, steps=20000, mu=0.5, bend_deg=-3.0, g=2.0e4):
    """One disk pressed onto a frictional polyline wall (a constant force m g down) and thrown
    along it at a grazing angle, across a vertex where the wall bends by bend_deg (< 0: convex),
    no damping: kinetic + rotational + wall-spring + the force's potential m g y."""
    r, v = 1e-3, 0.5
    th = math.radians(angle_deg)
    m = 2650 * math.pi * r * r
    xv = 0.4e-3    # the vertex, just ahead of the disk
    yend = 0.05 * math.tan(math.radians(bend_deg))
    return header(boundary="f f p") + f"""
region box block -0.02 0.06 -0.02 0.02 -0.5 0.5 units box
create_box 1 box
mass 1 1.0
create_atoms 1 single 0.0 {r - 1e-7} 0 units box
set type 1 diameter {2 * r}
set type 1 density/disc 2650
pair_style rock/contact
pair_coeff * * {EC} 2.5 {mu}
fix w all rock/wall kn {2 * EC} ks {2 * EC / 2.5} mu {mu} points -0.02 0 {xv} 0 {xv + 0.05} {yend}
fix push all addforce 0 {-m * g} 0
fix nve all nve/sphere disc
fix 2d all enforce2d
velocity all set {v * math.cos(th)} {-v * math.sin(th)} 0 units box
compute ke all ke
compute pa all property/atom radius omegaz
variable erot atom 0.25*mass*c_pa[1]*c_pa[1]*c_pa[2]*c_pa[2]
compute er all reduce sum v_erot
variable yy equal xcm(all,y)
variable E equal c_ke+c_er+f_w+{m * g}*v_yy
# fix rock/timestep leaves walls out: 0.1 sqrt(m / kn) of the wall contact
timestep {0.1 * math.sqrt(m / EC)}
thermo_style custom step v_E c_ke c_er f_w f_w[9] v_yy
thermo_modify format float %.15g
thermo 10
run {steps}
"""


def grazing(tmp, steps=20000):
    out = {}
    for name, ang, mu, bend in (("convex_mu0.5", 2.0, 0.5, -3.0), ("convex_mu0", 2.0, 0.0, -3.0),
                                ("concave_mu0.5", 2.0, 0.5, 3.0), ("flat_0.2deg_mu0.5", 0.2, 0.5, 0.0)):
        th = run_lammps(grazing_deck(ang, steps, mu, bend), tmp / name).thermo()
        E = th["v_E"]
        # energy scale: the largest kinetic energy of the run (the potential's zero is
        # arbitrary); gain = the largest rise of E above any earlier value
        ke = (th["c_ke"] + th["c_er"]).max()
        touched = th["f_w[9]"] > 0
        out[name] = {"max_energy_gain_rel": float(np.max(E - np.minimum.accumulate(E)) / ke),
                     "final_energy_change_rel": float((E[-1] - E[0]) / ke),
                     "fraction_of_steps_in_contact": float(touched.mean()),
                     "friction": mu, "bend_deg": bend, "angle_deg": ang}
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=1_000_000, help="long energy-balance run")
    ap.add_argument("--nx", type=int, default=16)
    ap.add_argument("--ny", type=int, default=28)
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "stability.json"))
    a = ap.parse_args()
    t0 = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        out = {"benchmark": "stability"}
        vib = [vibration(tmp, f"dt{f}", 12, 14, f, 20000) for f in (0.9, 1.1, 1.5, 1.8, 1.9, 2.0)]
        out["timestep"] = vib
        out["dt_over_crit_warned"] = bool(vib[1]["warned_critical"]
                                          and vib[1]["warned_before_first_step"])
        out["dt_0.9_bounded"] = bool(not vib[0]["diverged"])
        div = [v["factor"] for v in vib if v["diverged"]]
        out["dt_first_diverging_factor"] = div[0] if div else None
        out["stiffness_contrast"] = vibration(tmp, "contrast", 12, 14, 0.8, 20000,
                                              ebar_over_ec=100.0, knks=10.0)
        out["stiffness_contrast"]["ebar_over_ec"] = 100.0
        out["stiffness_contrast"]["kn_over_ks"] = 10.0
        out["clumps"] = clumps(tmp)
        out["grazing_wall"] = grazing(tmp)
        bal = energy_balance(tmp, a.nx, a.ny, a.steps)
        out.update({k: bal[k] for k in ("energy_balance_rel_err", "steps", "nan", "lost_atoms")})
        out["energy_balance"] = bal
    out["seconds"] = time.time() - t0
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps({k: out[k] for k in ("energy_balance_rel_err", "dt_over_crit_warned", "steps",
                                          "nan", "lost_atoms", "dt_first_diverging_factor")},
                     indent=1))


if __name__ == "__main__":
    main()
