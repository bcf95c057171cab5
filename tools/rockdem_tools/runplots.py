"""The pictures of one lab-test run (`tools/rockdem plot RUN_DIR`): the load curve, the crack
count against the same strain or displacement, the rose diagram of the cracks and the crack
map on the specimen at the peak and at the end, grains coloured and platens drawn.

A run folder is what a deck writes: timeseries.txt (compression, Brazilian, direct shear) or
beam.txt (beam), cracks.txt, final.dump, peak.dump (the chunk end after the peak; else the
frame of dump.particles nearest to it) and log.lammps with the RESULT lines. Plotting only: the
numbers come from rockdem_tools.io, .labtests and .cracks.
"""
from pathlib import Path

import numpy as np

from . import ToolError
from . import cracks as ck
from . import io as rio
from . import plots

FIGURES = ("curve.png", "cracks.png", "rose.png", "crack_map.png")


def run_kind(run_dir):
    """compression, brazilian, directshear or beam, from the files and columns of a run."""
    d = Path(run_dir)
    if (d / "beam.txt").is_file():
        return "beam"
    if not (d / "timeseries.txt").is_file():
        raise ToolError(f"{d}: no timeseries.txt or beam.txt: not the folder of a lab-test run")
    cols = rio.read_series(d / "timeseries.txt")
    if "shear_stress_MPa" in cols:
        return "directshear"
    if "force_N_per_m" in cols:
        return "brazilian"
    if "axial_stress_MPa" in cols:
        return "compression"
    raise ToolError(f"{d}/timeseries.txt: columns {', '.join(cols)} are of no known test")


def _results(d, log=None):
    """RESULT lines of the run's log (default RUN_DIR/log.lammps; none: {})."""
    log = Path(log) if log else d / "log.lammps"
    return rio.read_results(log) if log.is_file() else {}


def _lateral(ser, res):
    """Lateral strain a spalling fragment does not move, and what it is: the side walls' gap
    under confinement, else the mid-width gauge (disks at 1/4 and 3/4 of the width, mid-height),
    else the outer bands (decks older than the gauge)."""
    confined = float(res.get("sigma3_MPa", 0.0) or 0.0) > 0.0
    if confined and "lateral_strain_walls" in ser:
        return ser["lateral_strain_walls"], "lateral strain (side-wall gap)"
    if "lateral_strain_gauge" in ser:
        return ser["lateral_strain_gauge"], "lateral strain (mid-width gauge, mid-height)"
    return ser["lateral_strain"], "lateral strain (outer disks, mid-height)"


def _curve(kind, ser, res):
    """x (for the load curve and the crack count), its label, and the peak row."""
    if kind == "compression":
        return 100 * ser["axial_strain"], "axial strain (%)", int(np.argmax(ser["axial_stress_MPa"]))
    if kind == "brazilian":
        k = int(np.argmax(ser["force_N_per_m"]))
        if res.get("peak_step") is not None:
            k = int(np.argmin(np.abs(ser["step"] - float(res["peak_step"]))))
        return 1e3 * ser["displacement"], "platen displacement (mm)", k
    if kind == "directshear":
        s0 = float(res.get("shear_start_step", ser["step"][0]))
        sel = ser["step"] >= s0
        k = int(np.nonzero(sel)[0][0] + np.argmax(ser["shear_stress_MPa"][sel]))
        return ser["shear_disp_mm"], "shear displacement (mm)", k
    return ser["defl_bot_mm"], "deflection of the lower face (mm)", \
        int(np.argmax(ser["notch_stress_MPa"]))


def _finish(fig, ax, path):
    """Grid and legend of a one-axes figure; write it and close it."""
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plots.plt.close(fig)
    return path


def plot_load_curve(kind, ser, res, path):
    """The test's load curve. Compression: axial stress against axial, lateral and volumetric
    strain on one strain axis, which the axial curve spans (a lateral or volumetric curve that
    runs past minus the largest axial strain is cut there, and the cut is said)."""
    plt = plots.plt
    fig, ax = plt.subplots(figsize=(7.5, 5.4), dpi=120)
    x, xlabel, k = _curve(kind, ser, res)
    if kind == "compression":
        sa = ser["axial_stress_MPa"]
        el, lname = _lateral(ser, res)
        ea = ser["axial_strain"]
        ax.plot(100 * ea, sa, color="k", lw=1.4, label="axial strain")
        ax.plot(100 * el, sa, color="#1f77b4", lw=1.1, ls="--", label=lname)
        ax.plot(100 * (ea + el), sa, color="#2ca02c", lw=1.0, ls=":",
                label="volumetric strain (axial + lateral, compaction +)")
        ax.plot(100 * ea[k], sa[k], "o", color="#ff7f0e", label=f"peak {sa[k]:.4g} MPa")
        hi = 100 * float(np.nanmax(ea))
        lo = min(0.0, 100 * float(np.nanmin(np.concatenate([el, ea + el]))))
        if lo < -hi:
            lo = -hi
            ax.text(0.01, 0.01, "lateral / volumetric strain beyond the left edge after "
                    "failure (cut at minus the largest axial strain)", transform=ax.transAxes,
                    fontsize=7, color="0.35")
        ax.set_xlim(lo - 0.03 * (hi - lo), hi + 0.03 * (hi - lo))
        ax.axvline(0.0, color="0.6", lw=0.6)
        ax.set_xlabel("strain (%; lateral negative when the specimen widens)")
        ax.set_ylabel("axial stress $\\sigma_1$ (MPa)")
        s3 = float(res.get("sigma3_MPa", 0.0) or 0.0)
        test = f"biaxial, $\\sigma_3$ = {s3:g} MPa," if s3 > 0 else "uniaxial"
        ax.set_title(f"{test} compression: stress against strain")
    elif kind == "brazilian":
        F = ser["force_N_per_m"] / 1e3
        ax.plot(x, F, color="k", lw=1.4, label="platen force")
        st = float(res.get("sigma_t_MPa", np.nan))
        ax.plot(x[k], F[k], "o", color="#ff7f0e",
                label=f"Fmax {F[k]:.4g} kN/m ($\\sigma_t$ = {st:.4g} MPa)")
        sp = float(res.get("split_step", 0) or 0)
        if sp > 0:
            j = int(np.argmin(np.abs(ser["step"] - sp)))
            ax.plot(x[j], F[j], "v", color="#d62728", label="split (the peak is frozen here)")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("force (kN per m of thickness)")
        ax.set_title(f"Brazilian test ({res.get('jaws', 'flat')} platens): force against "
                     "displacement")
    elif kind == "directshear":
        s0 = float(res.get("shear_start_step", ser["step"][0]))
        sel = ser["step"] >= s0
        ax.plot(x[sel], ser["shear_stress_MPa"][sel], color="k", lw=1.4, label="shear stress")
        ax.plot(x[k], ser["shear_stress_MPa"][k], "o", color="#ff7f0e",
                label=f"peak {ser['shear_stress_MPa'][k]:.4g} MPa")
        ax.plot(x[sel], ser["normal_stress_MPa"][sel], color="#1f77b4", lw=1.0, ls="--",
                label="normal stress")
        ax2 = ax.twinx()
        ax2.plot(x[sel], ser["dilation_mm"][sel], color="#2ca02c", lw=1.0, ls=":",
                 label="dilation")
        ax2.set_ylabel("dilation: rise of the platen (mm)")
        ax2.legend(loc="lower right", fontsize=8)
        ax.set_xlabel(xlabel)
        ax.set_ylabel("stress (MPa)")
        ax.set_title(f"direct shear at $\\sigma_n$ = {float(res.get('sigma_n_MPa', np.nan)):g} "
                     "MPa: stress against shear displacement")
    else:
        sn = ser["notch_stress_MPa"]
        ax.plot(ser["defl_bot_mm"], sn, color="k", lw=1.4, label="lower face")
        ax.plot(ser["defl_top_mm"], sn, color="#1f77b4", lw=1.1, ls="--", label="upper face")
        ax.plot(x[k], sn[k], "o", color="#ff7f0e", label=f"peak {sn[k]:.4g} MPa")
        ax.set_xlabel("mid-span deflection (mm)")
        ax.set_ylabel("notch stress (MPa)")
        ax.set_title("axially compressed beam: notch stress against deflection")
    return _finish(fig, ax, path)


def plot_crack_count(kind, ser, res, path):
    """Cumulative tension, shear and total cracks against the load curve's strain or
    displacement (from the series' crack columns, counted from the first row)."""
    plt = plots.plt
    x, xlabel, k = _curve(kind, ser, res)
    sel = np.ones(x.size, bool)
    if kind == "directshear":
        sel = ser["step"] >= float(res.get("shear_start_step", ser["step"][0]))
    fig, ax = plt.subplots(figsize=(7.5, 5.0), dpi=120)
    c0 = {m: ser[f"cracks_{m}"][sel][0] for m in ("total", "tension", "shear")}
    for m, col, ls in (("total", "k", "-"), ("tension", plots.MODE_COLORS[1], "--"),
                       ("shear", plots.MODE_COLORS[2], ":")):
        c = ser[f"cracks_{m}"][sel] - c0[m]
        ax.plot(x[sel], c, color=col, ls=ls, lw=1.3, label=f"{m} ({int(c[-1])})")
    ax.axvline(x[k], color="#ff7f0e", lw=1.0, label="peak")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("cracks (cumulative, from the start of loading)")
    ax.set_title("crack count")
    return _finish(fig, ax, path)


def plot_rose(cracks, path, nbins=18, title=None):
    """Rose of the crack orientations by mode, stacked; the convention and the radial unit on
    the figure."""
    plt = plots.plt
    edges, rose = ck.rose_bins(cracks, nbins)
    fig = plt.figure(figsize=(6.4, 6.6), dpi=120)
    ax = fig.add_subplot(projection="polar")
    plots._rose_on(ax, edges, rose)
    ax.set_xticks(np.radians(np.arange(0, 360, 30)))
    ax.set_xticklabels([f"{a % 180:d}°" for a in range(0, 360, 30)], fontsize=8)
    ax.set_ylabel("cracks per bin", labelpad=28)
    ax.legend(loc="lower left", bbox_to_anchor=(-0.12, -0.12), fontsize=8,
              title="crack mode")
    ax.set_title(title or f"crack orientations ({int(rose['total'].sum())} cracks, "
                 f"{180 // nbins}° bins)", pad=16)
    fig.text(0.5, 0.015, "angle of the crack line (normal to the broken bond's axis), "
             "counter-clockwise from +x; 0-180° drawn twice (axial data)", ha="center",
             fontsize=7.5, color="0.3")
    fig.savefig(path)
    plt.close(fig)
    return path


def _frames(d, ser, k):
    """(peak snapshot, its label), (end snapshot, its label); the peak one may be None."""
    end = rio.read_dump(d / "final.dump", last_only=True)[-1] if (d / "final.dump").is_file() \
        else None
    peak_step = int(ser["step"][k])
    peak = None
    if (d / "peak.dump").is_file():
        peak = rio.read_dump(d / "peak.dump", last_only=True)[-1]
    elif (d / "dump.particles").is_file():
        snaps = rio.read_dump(d / "dump.particles")
        if snaps:
            peak = min(snaps, key=lambda s: abs(s.step - peak_step))
    if end is None and (d / "dump.particles").is_file():
        end = rio.read_dump(d / "dump.particles", last_only=True)[-1]
    if end is None:
        raise ToolError(f"{d}: no final.dump or dump.particles: no specimen to draw cracks on")
    return peak, peak_step, end


def _draw_specimen(ax, snap, kind, scale=1e3):
    """Disks coloured by grain (molecule ID, free disks grey), platens drawn: the walls of
    compression and Brazilian tests as thick lines at the top and bottom of the disks, the
    platen and support disks of the direct-shear and beam decks in dark grey."""
    from matplotlib.collections import EllipseCollection
    a = snap.atoms
    xy = np.column_stack([a["x"], a["y"]]) * scale
    d = 2.0 * a["radius"] * scale
    mol = a["mol"] if "mol" in a.dtype.names else np.zeros(len(a), int)
    typ = a["type"] if "type" in a.dtype.names else np.ones(len(a), int)
    counts = np.bincount(mol[mol > 0]) if np.any(mol > 0) else np.zeros(1, int)
    grain = (mol > 0) & (counts[np.clip(mol, 0, None)] > 1)
    rng = np.random.default_rng(7)
    palette = plots.plt.get_cmap("tab20")(np.arange(20))[:, :3]
    hues = palette[rng.permutation(max(int(mol.max()) + 1, 1)) % 20] if mol.size else palette
    face = np.tile([0.86, 0.86, 0.86], (len(a), 1))
    face[grain] = 0.45 * hues[mol[grain] % len(hues)] + 0.55
    solid = typ >= 3 if kind == "beam" else np.zeros(len(a), bool)
    if kind == "directshear":
        solid = mol == mol.max()         # the platen is the last molecule
    face[solid] = [0.25, 0.25, 0.25]
    ax.add_collection(EllipseCollection(d, d, np.zeros(len(d)), units="xy", offsets=xy,
                                        offset_transform=ax.transData, facecolors=face,
                                        edgecolors="#9a9a9a", linewidths=0.2))
    if kind in ("compression", "brazilian"):
        rock = ~solid
        lo = float(np.min(a["y"][rock] - a["radius"][rock])) * scale
        hi = float(np.max(a["y"][rock] + a["radius"][rock])) * scale
        x0, x1 = float(xy[:, 0].min()), float(xy[:, 0].max())
        pad = 0.1 * (x1 - x0)
        for y in (lo, hi):
            ax.plot([x0 - pad, x1 + pad], [y, y], color="0.15", lw=3.5, solid_capstyle="butt")
    return xy, grain.mean() if len(a) else 0.0


def plot_crack_map(cracks, kind, peak, peak_step, end, path, scale=1e3):
    """Two panels: the specimen at the peak (when a snapshot of it is there) and at the end,
    the cracks formed up to each snapshot's step drawn on it, coloured by mode."""
    plt = plots.plt
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    panels = [(peak, f"at the peak (step {peak.step}; peak row {peak_step})")] if peak else []
    panels.append((end, f"at the end (step {end.step})"))
    fig, axes = plt.subplots(1, len(panels), figsize=(6.2 * len(panels), 6.8), dpi=120,
                             squeeze=False)
    for ax, (snap, label) in zip(axes[0], panels):
        xy, share = _draw_specimen(ax, snap, kind, scale)
        cr = cracks[np.asarray(cracks["step"]) <= snap.step] if len(cracks) else cracks
        counts = ck.counts_by_mode(cr)
        for mode, color in plots.MODE_COLORS.items():
            sel = np.asarray(cr["mode"]) == mode if len(cr) else np.zeros(0, bool)
            if np.any(sel):
                ax.add_collection(LineCollection(plots.crack_segments(cr[sel]) * scale,
                                                 colors=color, linewidths=1.5, zorder=3))
        pad = 0.05 * max(np.ptp(xy[:, 0]), np.ptp(xy[:, 1]), 1e-12)
        ax.set_xlim(xy[:, 0].min() - pad, xy[:, 0].max() + pad)
        ax.set_ylim(xy[:, 1].min() - pad, xy[:, 1].max() + pad)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.set_title(f"{label}\n{counts['total']} cracks, {len(snap)} disks")
        handles = [Line2D([], [], color=plots.MODE_COLORS[m], lw=2,
                          label=f"{plots.MODE_LABELS[m]} crack ({counts[plots.MODE_LABELS[m]]})")
                   for m in (1, 2)]
        handles += [Patch(facecolor="#b7c7e6", edgecolor="#9a9a9a",
                          label=f"grain of 2+ disks (one colour each; {100 * share:.0f} % of "
                                "disks)"),
                    Patch(facecolor="#dbdbdb", edgecolor="#9a9a9a", label="free disk")]
        if kind in ("compression", "brazilian"):
            handles.append(Line2D([], [], color="0.15", lw=3.5, label="platen"))
        else:
            handles.append(Patch(facecolor="#404040", label="platen / support disks"))
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=2,
                  fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def plot_run(run_dir, outdir=None, log=None):
    """Write FIGURES for the run in run_dir into outdir (default run_dir); returns their
    paths. log: the run's LAMMPS log (default RUN_DIR/log.lammps), for its RESULT lines."""
    d = Path(run_dir)
    if not d.is_dir():
        raise ToolError(f"run folder {d} does not exist")
    out = Path(outdir) if outdir else d
    out.mkdir(parents=True, exist_ok=True)
    kind = run_kind(d)
    ser = rio.read_series(d / ("beam.txt" if kind == "beam" else "timeseries.txt"))
    res = _results(d, log)
    cracks = rio.read_cracks(d / "cracks.txt")
    _, _, k = _curve(kind, ser, res)
    peak, peak_step, end = _frames(d, ser, k)
    return [plot_load_curve(kind, ser, res, out / FIGURES[0]),
            plot_crack_count(kind, ser, res, out / FIGURES[1]),
            plot_rose(cracks, out / FIGURES[2]),
            plot_crack_map(cracks, kind, peak, peak_step, end, out / FIGURES[3])]
