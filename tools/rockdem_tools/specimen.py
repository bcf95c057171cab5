"""Specimen report: counts, porosity, coordination, clump sizes from the data file
written by inputs/genesis.lmp and the GENESIS lines of its log; a PNG of the disks coloured by
clump with the bonds drawn. Pure functions on arrays + one plotting function."""
import json
import math
import re
from pathlib import Path

import numpy as np

from . import ToolError



class SpecimenError(ToolError, ValueError):
    pass


def read_data_file(path):
    """Atoms (id, type, x, y, diameter, molecule) and bonds (type, id1, id2) of a LAMMPS data
    file written with atom_style bpm/sphere (genesis) or hybrid sphere bond (older specimens):
    the style is the comment of the Atoms header."""
    path = Path(path)
    if not path.exists():
        raise SpecimenError(f"no data file {path}")
    lines = path.read_text().splitlines()
    atoms, bonds = [], []
    section, style = None, "hybrid"
    for line in lines:
        s = line.split("#")[0].strip()
        if not s:
            continue
        head = s.split()[0]
        if head in ("Atoms", "Velocities", "Bonds", "Masses", "Pair", "Bond"):
            section = head
            if head == "Atoms" and "#" in line:
                style = line.split("#", 1)[1].split()[0] if line.split("#", 1)[1].split() \
                    else style
            continue
        if re.match(r"^[A-Z][a-z]", s):
            section = None
            continue
        p = s.split()
        if section == "Atoms" and len(p) >= 8:
            if style == "bpm/sphere":
                # id molecule type diameter density x y z
                atoms.append((int(p[0]), int(p[2]), float(p[5]), float(p[6]), float(p[3]),
                              int(p[1])))
            else:
                # id type x y z diameter density molecule (hybrid sphere bond)
                atoms.append((int(p[0]), int(p[1]), float(p[2]), float(p[3]), float(p[5]),
                              int(p[7])))
        elif section == "Bonds" and len(p) >= 4:
            bonds.append((int(p[1]), int(p[2]), int(p[3])))
    if not atoms:
        raise SpecimenError(f"{path}: no Atoms section with bpm/sphere or hybrid sphere bond "
                            f"columns")
    a = np.array(atoms, dtype=[("id", "i8"), ("type", "i4"), ("x", "f8"), ("y", "f8"),
                               ("d", "f8"), ("mol", "i8")])
    b = np.array(bonds, dtype=[("type", "i4"), ("i", "i8"), ("j", "i8")]) if bonds else \
        np.zeros(0, dtype=[("type", "i4"), ("i", "i8"), ("j", "i8")])
    return a, b


def genesis_values(log):
    out = {}
    for line in Path(log).read_text().splitlines():
        m = re.match(r"GENESIS (\w+) (\S+)", line)    # not the "GENESIS note: ..." lines
        if m:
            try:
                out[m.group(1)] = float(m.group(2))
            except ValueError:
                out[m.group(1)] = m.group(2)
    return out


def summarize(atoms, bonds, genesis=None):
    """Counts and distributions. A clump is a molecule ID shared by two or more disks."""
    mols, counts = np.unique(atoms["mol"], return_counts=True)
    multi = mols[counts >= 2]
    sizes = counts[counts >= 2]
    in_clump = np.isin(atoms["mol"], multi)
    # clump diameter: twice the radius of gyration of its disk centres plus the mean radius,
    # and the diameter of the circle of equal area (both reported)
    eq_d, extent_d = [], []
    for m in multi:
        sel = atoms["mol"] == m
        r = atoms["d"][sel] / 2
        eq_d.append(2 * math.sqrt(np.sum(r * r)))
        cx, cy = atoms["x"][sel].mean(), atoms["y"][sel].mean()
        reach = np.max(np.hypot(atoms["x"][sel] - cx, atoms["y"][sel] - cy) + r)
        extent_d.append(2 * reach)
    hist = {int(k): int(v) for k, v in zip(*np.unique(sizes, return_counts=True))} if len(sizes) else {}
    out = {"disks": int(len(atoms)), "clumps": int(len(multi)),
           "disks_in_clumps": int(in_clump.sum()), "free_disks": int((~in_clump).sum()),
           "clumped_share": float(in_clump.sum()) / max(len(atoms), 1),
           "bonds": int(len(bonds)),
           "bonds_per_disk": 2.0 * len(bonds) / max(len(atoms), 1),
           "clump_size_histogram": hist,
           "mean_clump_size": float(sizes.mean()) if len(sizes) else 0.0,
           "mean_clump_diameter_mm": float(np.mean(eq_d) * 1e3) if eq_d else 0.0,
           "mean_clump_extent_mm": float(np.mean(extent_d) * 1e3) if extent_d else 0.0,
           "radius_min_mm": float(atoms["d"].min() / 2 * 1e3),
           "radius_max_mm": float(atoms["d"].max() / 2 * 1e3)}
    if genesis:
        for k in ("porosity", "target_porosity", "isotropic_stress_Pa", "target_stress_Pa",
                  "floaters", "floaters_frac", "coordination", "seconds", "set", "seed",
                  "width_m", "height_m", "clump_order", "clump_retake", "clump_max"):
            if k in genesis:
                out[k] = genesis[k]
    return out


def report(spec_dir, out=None):
    """specimen.json + specimen.png in out (default the specimen folder)."""
    spec_dir = Path(spec_dir)
    out = Path(out) if out else spec_dir
    atoms, bonds = read_data_file(spec_dir / "specimen.data")
    log = spec_dir / "genesis.log"
    g = genesis_values(log) if log.exists() else {}
    s = summarize(atoms, bonds, g)
    out.mkdir(parents=True, exist_ok=True)
    (out / "specimen.json").write_text(json.dumps(s, indent=2) + "\n")
    from .plots import plot_specimen
    plot_specimen(atoms, bonds, out / "specimen.png",
                  title=f"{s.get('set', 'specimen')}: {s['disks']} disks, {s['clumps']} clumps, "
                        f"{s['bonds']} bonds")
    return s
