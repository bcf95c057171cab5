"""PNG plots of ROCKDEM runs (matplotlib, Agg backend; no display needed).

Plotting only: numbers come from rockdem_tools.cracks / rockdem_tools.io.
"""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt    # noqa: E402
import numpy as np    # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection    # noqa: E402
from matplotlib.lines import Line2D    # noqa: E402

from . import cracks as ck    # noqa: E402

MODE_COLORS = {1: "#d62728", 2: "#1f5fd6"}    # tension red, shear blue
MODE_LABELS = {1: "tension", 2: "shear"}


def crack_segments(cracks):
    """(n, 2, 2) array of segment end points: centred at (x, y), length = size,
    orientation = angle (deg, ccw from +x)."""
    a = np.radians(np.asarray(cracks["angle"], dtype=float))
    h = 0.5 * np.asarray(cracks["size"], dtype=float)
    x = np.asarray(cracks["x"], dtype=float)
    y = np.asarray(cracks["y"], dtype=float)
    dx, dy = h * np.cos(a), h * np.sin(a)
    return np.stack([np.stack([x - dx, y - dy], -1), np.stack([x + dx, y + dy], -1)], 1)


def plot_crack_map(cracks, snapshot, path, title=None, scale=1e3, unit="mm"):
    """Disks of a dump snapshot as light circles, cracks as segments coloured by mode."""
    atoms = snapshot.atoms
    fig, ax = plt.subplots(figsize=(7.5, 7.5), dpi=130)
    pts = [crack_segments(cracks).reshape(-1, 2) * scale] if len(cracks) else []
    if len(atoms):
        xy = np.column_stack([atoms["x"], atoms["y"]]) * scale
        d = 2.0 * atoms["radius"] * scale if "radius" in atoms.dtype.names else \
            np.full(len(atoms), 0.01 * np.ptp(xy[:, 0]))
        ax.add_collection(EllipseCollection(d, d, np.zeros(len(d)), units="xy", offsets=xy,
                                            offset_transform=ax.transData,
                                            facecolors="#e4e4e4", edgecolors="#b0b0b0",
                                            linewidths=0.3))
        pts.append(xy)
    if pts:
        # the disks and every crack (a crack of a disk that has left the dump is drawn too)
        allp = np.vstack(pts)
        pad = 0.03 * max(np.ptp(allp[:, 0]), np.ptp(allp[:, 1]), 1e-12)
        ax.set_xlim(allp[:, 0].min() - pad, allp[:, 0].max() + pad)
        ax.set_ylim(allp[:, 1].min() - pad, allp[:, 1].max() + pad)
    handles = []
    counts = ck.counts_by_mode(cracks)
    for mode, color in MODE_COLORS.items():
        sel = np.asarray(cracks["mode"]) == mode
        if np.any(sel):
            ax.add_collection(LineCollection(crack_segments(cracks[sel]) * scale, colors=color,
                                             linewidths=1.6, zorder=3))
        handles.append(Line2D([], [], color=color, lw=2,
                              label=f"{MODE_LABELS[mode]} ({counts[MODE_LABELS[mode]]})"))
    ax.set_aspect("equal")
    ax.set_xlabel(f"x ({unit})")
    ax.set_ylabel(f"y ({unit})")
    # legend under the axes: it must not hide cracks near the plate's corners
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2,
              frameon=False, title="cracks (segment = bond diameter, at the failure point)")
    ax.set_title(title or f"cracks on the disks of step {snapshot.step} "
                 f"({len(atoms)} disks, {counts['total']} cracks)")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def plot_force_cracks(thermo, cracks, path, force="v_F", title=None, width=None):
    """Two panels against step: pulling force (thermo column `force`, N/m -> kN/m; with
    the plate `width` in m, also nominal stress in MPa on the right axis) and cumulative
    crack counts by mode (from the crack log, exact steps)."""
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.5, 6.5), dpi=130, sharex=True)
    step = thermo["Step"]
    F = thermo[force]
    a1.plot(step, F / 1e3, color="k", lw=1.4)
    k = int(np.argmax(F))
    a1.plot(step[k], F[k] / 1e3, "o", color="#ff7f0e",
            label=f"peak {F[k] / 1e3:.1f} kN/m at step {int(step[k])}")
    a1.set_ylabel("pulling force (kN per m thickness)")
    a1.legend(loc="upper left")
    a1.grid(alpha=0.3)
    if width:
        # kN/m / m = kPa -> MPa
        a1.secondary_yaxis("right", functions=(lambda f: f / width / 1e3,
                                               lambda s: s * width * 1e3)) \
            .set_ylabel("nominal stress F / W (MPa)")
    steps = np.arange(int(step.min()), int(step.max()) + 1,
                      max(1, int((step.max() - step.min()) // 2000)))
    _, cum = ck.counts_vs_step(cracks, steps)
    a2.plot(steps, cum["total"], color="k", lw=1.4, label=f"total ({cum['total'][-1]})")
    a2.plot(steps, cum["tension"], color=MODE_COLORS[1], lw=1.2,
            label=f"tension ({cum['tension'][-1]})")
    a2.plot(steps, cum["shear"], color=MODE_COLORS[2], lw=1.2,
            label=f"shear ({cum['shear'][-1]})")
    a2.set_xlabel("step")
    a2.set_ylabel("cracks (cumulative)")
    a2.legend(loc="upper left")
    a2.grid(alpha=0.3)
    a1.set_title(title or "pulling force and crack count")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def plot_rose(cracks, path, nbins=18, title=None):
    """Rose diagram of crack orientations, folded to [0, 180) and mirrored, per mode."""
    edges, rose = ck.rose_bins(cracks, nbins)
    width = np.radians(180.0 / nbins)
    centres = np.radians(0.5 * (edges[:-1] + edges[1:]))
    fig = plt.figure(figsize=(6, 6), dpi=130)
    ax = fig.add_subplot(projection="polar")
    bottom = np.zeros(nbins)
    for mode, color in MODE_COLORS.items():
        c = rose[MODE_LABELS[mode]].astype(float)
        for off in (0.0, np.pi):
            ax.bar(centres + off, c, width=width, bottom=bottom, color=color, alpha=0.8,
                   edgecolor="white", lw=0.5, label=MODE_LABELS[mode] if off == 0 else None)
        bottom = bottom + c
    ax.set_title(title or f"crack orientations ({int(rose['total'].sum())} cracks, "
                 f"{180 // nbins} deg bins)")
    ax.legend(loc="lower left", bbox_to_anchor=(-0.1, -0.1))
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path



def _rose_on(ax, edges, rose, modes=(1, 2), rmax=None):
    """Stacked rose bars of `rose` (rose_bins output) for `modes` on a polar axes,
    mirrored through the centre (orientations are axial)."""
    nbins = len(edges) - 1
    width = np.radians(180.0 / nbins)
    centres = np.radians(0.5 * (np.asarray(edges[:-1]) + np.asarray(edges[1:])))
    bottom = np.zeros(nbins)
    for mode in modes:
        c = np.asarray(rose[MODE_LABELS[mode]], dtype=float)
        for off in (0.0, np.pi):
            ax.bar(centres + off, c, width=width, bottom=bottom, color=MODE_COLORS[mode],
                   alpha=0.8, edgecolor="white", lw=0.5,
                   label=MODE_LABELS[mode] if off == 0 else None)
        bottom = bottom + c
    if rmax:
        ax.set_ylim(0, rmax)
    ax.set_xticks(np.radians(np.arange(0, 360, 45)))
    ax.tick_params(labelsize=7)
    return bottom


STAGE_LABELS = {"A": "A: before peak", "B": "B: at peak", "C": "C: post-peak",
                "D": "D: residual"}


def plot_stage_roses(cracks, stages, path, nbins=18, cumulative=False, by_mode=False,
                     title=None):
    """Rose diagrams of crack orientation per loading stage (`stages`: a
    cracks.stage_bounds dict or {name: (lo, hi)} step ranges, half-open (lo, hi]).

    by_mode False: one panel per stage (2 columns: 2x2 for A-D), tension and shear stacked.
    by_mode True: one column per stage, rows tension and shear. All panels share one radial
    scale so that stages compare by size; cumulative=True draws every crack up to the end of
    each stage (the rose *at* A, B, C, D)."""
    edges, roses = ck.stage_roses(cracks, stages, nbins, cumulative=cumulative)
    ranges = ck._ranges_of(stages)
    names = list(ranges)
    if by_mode:
        nrow, ncol = 2, max(len(names), 1)
        panels = [(r, c, names[c], (mode,)) for r, mode in enumerate((1, 2))
                  for c in range(len(names))]
        rmax = max([float(np.max(roses[n][MODE_LABELS[m]], initial=0)) for n in names
                    for m in (1, 2)] + [1.0])
    else:
        ncol = 2 if len(names) > 1 else 1
        nrow = max(1, -(-len(names) // ncol))
        panels = [(k // ncol, k % ncol, n, (1, 2)) for k, n in enumerate(names)]
        rmax = max([float(np.max(roses[n]["total"], initial=0)) for n in names] + [1.0])
    fig = plt.figure(figsize=(3.6 * ncol, (4.1 if by_mode else 3.8) * nrow + 0.6), dpi=120)
    for r, c, name, modes in panels:
        ax = fig.add_subplot(nrow, ncol, r * ncol + c + 1, projection="polar")
        _rose_on(ax, edges, roses[name], modes, rmax=1.05 * rmax)
        lo, hi = ranges[name]
        n = int(sum(np.sum(roses[name][MODE_LABELS[m]]) for m in modes))
        what = MODE_LABELS[modes[0]] if len(modes) == 1 else "cracks"
        span = f"steps {'start' if (cumulative or lo is None) else lo}-" \
               f"{'end' if hi is None else hi}"
        ax.set_title(f"{STAGE_LABELS.get(name, name)}\n{n} {what}, {span}", fontsize=8.5)
    handles = [Line2D([], [], color=MODE_COLORS[m], lw=6, label=MODE_LABELS[m])
               for m in (1, 2)]
    fig.legend(handles=handles, loc="lower center", ncol=2, frameon=False)
    fig.suptitle(title or f"crack orientations per loading stage "
                 f"({'cumulative' if cumulative else 'cracks formed in each stage'}, "
                 f"{180.0 / nbins:g} deg bins)", fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    fig.savefig(path)
    plt.close(fig)
    return path


def plot_stage_curve(steps, stress, stages, path, ylabel="stress", title=None):
    """The stress series with the stage boundaries of a cracks.stage_bounds dict shaded
    (A-D), the peak marked: a check that the stages fall where intended."""
    st = np.asarray(steps, dtype=float)
    fig, ax = plt.subplots(figsize=(7.5, 4.5), dpi=120)
    ax.plot(st, stress, color="k", lw=1.2)
    shades = ["#e8f0ff", "#ffe9d6", "#e6f5e6", "#f0e6f5"]
    for k, (name, (lo, hi)) in enumerate(ck._ranges_of(stages).items()):
        lo = st[0] if lo is None else lo
        hi = st[-1] if hi is None else hi
        if hi > lo:
            ax.axvspan(lo, hi, color=shades[k % len(shades)], zorder=0)
            ax.text(0.5 * (lo + hi), ax.get_ylim()[1], name, ha="center", va="top")
    if isinstance(stages, dict) and "peak_step" in stages:
        ax.plot(stages["peak_step"], stages["peak"], "o", color="#ff7f0e")
    ax.set_xlabel("step")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.set_title(title or "loading stages")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path

# ---------------------------------------------------------------------------------------
# lab tests (records of rockdem_tools.report: {"series": {...}, "derived": {...}, ...})

def _level_colors(levels):
    """Colour per confinement level (viridis, low = dark)."""
    levels = sorted(set(levels))
    cmap = plt.get_cmap("viridis")
    n = max(len(levels) - 1, 1)
    return {lv: cmap(0.85 * i / n) for i, lv in enumerate(levels)}


def _sigma3_label(s3):
    return "uniaxial" if abs(s3) < 1e-12 else f"$\\sigma_3$ = {s3:g} MPa"


def plot_stress_strain(tests, path, title=None):
    """Two panels for every compression test: (left) axial stress against axial strain
    (right of zero) and against lateral strain (left of zero, negative when bulging), peak and
    sigma_ci marked; (right) volumetric strain (2D: axial + lateral) against axial strain.
    Strains in %. One colour per confinement level, one line per seed."""
    comp = [t for t in tests if t["kind"] == "compression"]
    colors = _level_colors([t["sigma3_MPa"] for t in comp])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 5.2), dpi=120)
    seen = set()
    for t in comp:
        s, d = t["series"], t["derived"]
        col = colors[t["sigma3_MPa"]]
        lab = None if t["sigma3_MPa"] in seen else _sigma3_label(t["sigma3_MPa"])
        seen.add(t["sigma3_MPa"])
        ea = 100 * s["axial_strain"]
        sa = s["axial_stress_MPa"]
        a1.plot(ea, sa, color=col, lw=1.0, label=lab)
        k = d["peak_index"]
        a1.plot(ea[k], sa[k], "o", ms=3.5, color=col)
        if "lateral_strain" in s:
            el = 100 * s["lateral_strain"]
            a1.plot(el, sa, color=col, lw=1.0, ls="--")
            a2.plot(ea, ea + el, color=col, lw=1.0, label=lab)
        if d.get("sigma_ci_MPa") is not None and d.get("ci_strain") is not None:
            a1.plot(100 * d["ci_strain"], d["sigma_ci_MPa"], "x", ms=5, color=col)
    a1.axvline(0.0, color="0.5", lw=0.6)
    a1.set_xlabel("lateral strain (%)  |  axial strain (%)")
    a1.set_ylabel("axial stress $\\sigma_1$ (MPa)")
    a1.grid(alpha=0.3)
    h = [Line2D([], [], color="k", lw=1.0, label="axial strain"),
         Line2D([], [], color="k", lw=1.0, ls="--", label="lateral strain"),
         Line2D([], [], color="k", marker="o", ls="", ms=4, label="peak"),
         Line2D([], [], color="k", marker="x", ls="", ms=5, label="$\\sigma_{ci}$ (2 % cracks)")]
    leg = a1.legend(handles=h, loc="lower center", fontsize=8)
    a1.add_artist(leg)
    a1.legend(loc="upper left", fontsize=8)
    a2.axhline(0.0, color="0.5", lw=0.6)
    a2.set_xlabel("axial strain (%)")
    a2.set_ylabel("volumetric strain $\\varepsilon_a + \\varepsilon_l$ (%, compaction +)")
    a2.grid(alpha=0.3)
    if a2.lines:
        a2.legend(loc="lower left", fontsize=8)
    fig.suptitle(title or "compression tests: stress-strain (compression positive)")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def plot_cracks_vs_strain(tests, path, title=None):
    """Crack count (from the start of loading; total solid, tension dashed, shear dotted)
    against axial strain for every compression test, one colour per confinement level."""
    comp = [t for t in tests if t["kind"] == "compression" and "cracks_total" in t["series"]]
    colors = _level_colors([t["sigma3_MPa"] for t in comp])
    fig, ax = plt.subplots(figsize=(7.5, 5.2), dpi=120)
    seen = set()
    for t in comp:
        s, d = t["series"], t["derived"]
        col = colors[t["sigma3_MPa"]]
        lab = None if t["sigma3_MPa"] in seen else _sigma3_label(t["sigma3_MPa"])
        seen.add(t["sigma3_MPa"])
        ea = 100 * s["axial_strain"]
        ax.plot(ea, s["cracks_total"] - s["cracks_total"][0], color=col, lw=1.2, label=lab)
        for key, ls in (("cracks_tension", "--"), ("cracks_shear", ":")):
            if key in s:
                ax.plot(ea, s[key] - s[key][0], color=col, lw=0.8, ls=ls)
        k = d["peak_index"]
        ax.plot(ea[k], s["cracks_total"][k] - s["cracks_total"][0], "o", ms=3.5, color=col)
    h = [Line2D([], [], color="k", lw=1.2, label="total"),
         Line2D([], [], color="k", lw=0.8, ls="--", label="tension"),
         Line2D([], [], color="k", lw=0.8, ls=":", label="shear"),
         Line2D([], [], color="k", marker="o", ls="", ms=4, label="at peak stress")]
    leg = ax.legend(handles=h, loc="center left", fontsize=8)
    ax.add_artist(leg)
    if comp:
        ax.legend(loc="upper left", fontsize=8)
    ax.set_xlabel("axial strain (%)")
    ax.set_ylabel("cracks (cumulative, from the start of axial loading)")
    ax.grid(alpha=0.3)
    ax.set_title(title or "crack count vs axial strain")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def plot_brazilian(tests, path, diameter_unit=1e3, title=None):
    """Force per metre of thickness against platen displacement for every Brazilian test,
    with the crack count on a second axis."""
    br = [t for t in tests if t["kind"] == "brazilian"]
    fig, ax = plt.subplots(figsize=(7.5, 5.2), dpi=120)
    ax2 = ax.twinx()
    cmap = plt.get_cmap("tab10")
    for i, t in enumerate(br):
        s, d = t["series"], t["derived"]
        x = s["displacement"] * diameter_unit if "displacement" in s else \
            np.arange(s["force_N_per_m"].size)
        col = cmap(i % 10)
        ax.plot(x, s["force_N_per_m"] / 1e3, color=col, lw=1.2,
                label=f"seed {t['seed']}: $\\sigma_t$ = {d['sigma_t_MPa']:.2f} MPa")
        k = d["peak_index"]
        ax.plot(x[k], s["force_N_per_m"][k] / 1e3, "o", ms=4, color=col)
        if "cracks_total" in s:
            ax2.plot(x, s["cracks_total"] - s["cracks_total"][0], color=col, lw=0.7, ls=":")
    ax.set_xlabel("platen displacement (mm)" if br and "displacement" in br[0]["series"]
                  else "sample")
    ax.set_ylabel("force (kN per m thickness)")
    ax2.set_ylabel("cracks (dotted)")
    ax.grid(alpha=0.3)
    if br:
        ax.legend(loc="upper left", fontsize=8)
    ax.set_title(title or "Brazilian tests: force and cracks vs displacement")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def plot_envelope(points, path, mc=None, hb=None, sigma_t=None, lab=None, reference=None,
                  title=None, hb_mc=None):
    """sigma1 against sigma3 (MPa): model peaks (`points`: list of (sigma3, sigma1)), the
    Brazilian point (-sigma_t, 0), the fitted Mohr-Coulomb line (dict with a, b, c, phi_deg)
    and Hoek-Brown curve (dict with sigma_ci, m_b); `lab` / `reference`: dicts with optional
    sigma_c_MPa, sigma_t_MPa, c_MPa, phi_deg, m_b drawn as grey lines/markers; `hb_mc`: the
    Mohr-Coulomb line equivalent to the HB fit (dict with c, phi_deg, sigma3_max)."""
    from . import envelope as env
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    fig, ax = plt.subplots(figsize=(7.5, 6), dpi=120)
    s3max = max(float(pts[:, 0].max()) if pts.size else 1.0, 1.0)
    lo = -(sigma_t or 0.0) * 1.2 if sigma_t else 0.0
    for d in (lab or {}), (reference or {}):
        if d.get("sigma_t_MPa"):
            lo = min(lo, -1.2 * d["sigma_t_MPa"])
    x = np.linspace(lo, 1.15 * s3max, 300)
    if pts.size:
        ax.plot(pts[:, 0], pts[:, 1], "o", color="k", ms=4, label="model peaks")
    if sigma_t:
        ax.plot([-sigma_t], [0.0], "s", color="k", ms=5, label="model Brazilian")
    if mc:
        ax.plot(x, mc["a"] + mc["b"] * x, color="#d62728", lw=1.4,
                label=f"MC least squares: c = {mc['c']:.2f} MPa, "
                      f"$\\varphi$ = {mc['phi_deg']:.1f}$^\\circ$")
    if hb_mc and hb_mc.get("c") is not None:
        a, b = env.mc_line(hb_mc["c"], hb_mc["phi_deg"])
        ax.plot(x, a + b * x, color="#2ca02c", lw=1.4, ls="-.",
                label=f"MC equivalent of HB over $\\sigma_t$..{hb_mc['sigma3_max']:g} MPa: "
                      f"c = {hb_mc['c']:.2f} MPa, $\\varphi$ = {hb_mc['phi_deg']:.1f}$^\\circ$")
    if hb:
        xh = x[x >= -hb["sigma_ci"] / hb["m_b"]] if hb["m_b"] > 0 else x
        ax.plot(xh, env.hoek_brown(xh, hb["sigma_ci"], hb["m_b"]), color="#1f5fd6", lw=1.4,
                label=f"HB fit: $m_b$ = {hb['m_b']:.2f}, $\\sigma_{{ci}}$ = "
                      f"{hb['sigma_ci']:.2f} MPa")
    for d, name, ls, mk in ((lab, "lab", "--", "D"), (reference, "reference model", ":", "^")):
        if not d:
            continue
        if d.get("c_MPa") and d.get("phi_deg"):
            a, b = env.mc_line(d["c_MPa"], d["phi_deg"])
            ax.plot(x, a + b * x, color="0.45", lw=1.0, ls=ls,
                    label=f"{name} MC (c {d['c_MPa']:g}, $\\varphi$ {d['phi_deg']:g}$^\\circ$)")
        if d.get("m_b") and d.get("sigma_c_MPa"):
            xh = x[x >= -d["sigma_c_MPa"] / d["m_b"]]
            ax.plot(xh, env.hoek_brown(xh, d["sigma_c_MPa"], d["m_b"]), color="0.7", lw=1.0,
                    ls=ls, label=f"{name} HB ($m_b$ {d['m_b']:g})")
        if d.get("sigma_c_MPa"):
            ax.plot([0.0], [d["sigma_c_MPa"]], mk, color="0.45", ms=5, mfc="none",
                    label=f"{name} UCS {d['sigma_c_MPa']:g} MPa")
        if d.get("sigma_t_MPa"):
            ax.plot([-d["sigma_t_MPa"]], [0.0], mk, color="0.45", ms=5, mfc="none")
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.axvline(0.0, color="0.5", lw=0.6)
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(-0.03 * ax.get_ylim()[1], ax.get_ylim()[1])
    ax.set_xlabel("$\\sigma_3$ (MPa)")
    ax.set_ylabel("$\\sigma_1$ at peak (MPa)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=7.5)
    ax.set_title(title or "peak-strength envelope")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def plot_fit_convergence(candidates, keys, path, title=None):
    """A fit's convergence: misfit per candidate, and each target's normalised residual
    (candidates: [{"k", "misfit", "rho": [per key]}]; |rho| <= 1 is within tolerance)."""
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.5, 7), dpi=120, sharex=True)
    ks = [c["k"] for c in candidates]
    a1.semilogy(ks, [max(c["misfit"], 1e-6) for c in candidates], "ko-",
                label="misfit (sum of rho squared)")
    a1.set_ylabel("misfit")
    a1.legend()
    if title:
        a1.set_title(title)
    a2.axhspan(-1, 1, color="0.9", label="within tolerance")
    for i, k in enumerate(keys):
        a2.plot(ks, [c["rho"][i] for c in candidates], "o-", label=k)
    a2.axhline(0, color="k", lw=0.5)
    a2.set_xlabel("candidate")
    a2.set_ylabel("normalised residual rho (tolerances)")
    a2.set_xticks(ks)
    a2.legend(fontsize=8, ncol=3)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


# ------------------------------------------------------------ the axially compressed beam (rockdem_tools.beam)


def plot_beam(folder, figdir, summary, data, envelope=None):
    from .beam import CIRCLE_NAMES, DILATION_LOCI, ONSET_FIT, peak_index
    from . import io as rio
    ser, cr, geo, res = data
    os.makedirs(figdir, exist_ok=True)
    kp = peak_index(ser)
    figs = {}
    R = summary["ratio_target"]
    st = ser["step"]

    fig, ax = plt.subplots(figsize=(7, 4), dpi=120)
    ax.plot(st, ser["force_ratio"], lw=0.8, label="measured  $\\sigma_{xx} h t / F_v$")
    ax.axhspan(0.98 * R, 1.02 * R, color="g", alpha=0.15, label="R $\\pm$ 2 %")
    w = summary["load_ratio_window"]
    ax.axvline(w["from_step"], color="k", ls=":", lw=0.8)
    ax.axvline(w["to_step"], color="r", ls="--", lw=0.8, label="peak")
    ax.set_ylim(0.8 * R, 1.2 * R)
    ax.set_xlabel("step")
    ax.set_ylabel("force ratio")
    ax.legend(fontsize=8)
    ax.set_title(f"force ratio: mean {w['mean']:.4f}, max |dev| {100 * w['max_rel_dev']:.2f} %"
                 " (loading window)")
    fig.tight_layout()
    figs["force_ratio"] = os.path.join(figdir, "force_ratio.png")
    fig.savefig(figs["force_ratio"])
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    ax.plot(ser["defl_top_mm"], ser["notch_stress_MPa"], label="top gauge")
    ax.plot(ser["defl_bot_mm"], ser["notch_stress_MPa"], label="bottom gauge")
    ax.plot(ser["defl_top_mm"][kp], ser["notch_stress_MPa"][kp], "r*", ms=10, label="peak")
    ax.set_xlabel("deflection at mid-span (mm, downward positive)")
    ax.set_ylabel("notch stress $P/A + M y / I$ (MPa)")
    ax.legend()
    fig.tight_layout()
    figs["notch_stress_deflection"] = os.path.join(figdir, "notch_stress_deflection.png")
    fig.savefig(figs["notch_stress_deflection"])
    plt.close(fig)

    fig, axs = plt.subplots(1, 2, figsize=(12, 4.5), dpi=120)
    sn, dl = ser["notch_stress_MPa"][:kp + 1], 1e3 * ser["dilation_mm"][:kp + 1]
    on = summary["dilation_onset_MPa"]
    fitd = summary["dilation_onset_fit"]
    for ax, zoom in zip(axs, (False, True)):
        ax.plot(sn, dl, lw=0.8, label="to peak")
        if "slope_mm_per_MPa" in fitd and zoom:
            sel = (sn >= ONSET_FIT[0] * sn[-1]) & (sn <= ONSET_FIT[1] * sn[-1])
            a, b = np.polyfit(sn[sel], dl[sel], 1)
            ax.plot(sn, a * sn + b, "k:", lw=0.8, label="linear fit 10-40 % of peak")
            keep = sn <= (on if on is not None else sn[-1])
            lo, hi = float(np.min(dl[keep])), float(np.max(dl[keep]))
            pad = 0.5 * (hi - lo) + 1e-3
            ax.set_ylim(lo - pad, hi + pad)
        if on is not None:
            ax.axvline(on, color="r", ls="--", label=f"onset {on:.2f} MPa")
        ax.set_xlabel("notch stress (MPa)")
        ax.set_ylabel("dilation: top - bottom deflection ($\\mu$m)")
        ax.set_title("zoom on the pre-onset range" if zoom else "to the peak")
        ax.legend(fontsize=8)
    fig.tight_layout()
    figs["dilation"] = os.path.join(figdir, "dilation.png")
    fig.savefig(figs["dilation"])
    plt.close(fig)

    fig, axs = plt.subplots(2, 4, figsize=(14, 7), dpi=110)
    s3max = max(1.0, max(float(np.nanmax(ser[f"c{i}_s3_MPa"][:kp + 1])) for i in range(1, 8)))
    s3 = np.linspace(0, 1.1 * s3max, 50)
    for i, ax in enumerate(axs.flat):
        if i >= 7:
            ax.axis("off")
            continue
        a1, a3 = ser[f"c{i + 1}_s1_MPa"], ser[f"c{i + 1}_s3_MPa"]
        ax.plot(a3[:kp + 1], a1[:kp + 1], lw=0.8, label="path to peak")
        ax.plot(a3[kp:], a1[kp:], lw=0.6, color="0.6", label="post-peak")
        ax.plot(a3[kp], a1[kp], "r*", ms=8)
        if envelope:
            c, phi = envelope.get("c_MPa"), envelope.get("phi_deg")
            if c is not None and phi is not None:
                sp = math.sin(math.radians(phi))
                ax.plot(s3, 2 * c * math.cos(math.radians(phi)) / (1 - sp) + (1 + sp) / (1 - sp)
                        * s3, "k--", lw=0.8, label=f"peak envelope c={c:.2f}, $\\phi$={phi:.1f}")
            loc = DILATION_LOCI.get(summary["set"])
            if loc and envelope.get("sigma_c_MPa"):
                ax.plot(s3, loc[0] * envelope["sigma_c_MPa"] + loc[1] * s3, "m:", lw=1.0,
                        label=f"dilation locus {loc[0]}$\\sigma_c$+{loc[1]}$\\sigma_3$")
        ax.set_title(f"{i + 1}: {CIRCLE_NAMES[i]}", fontsize=9)
        ax.set_xlabel("$\\sigma_3$ (MPa)")
        ax.set_ylabel("$\\sigma_1$ (MPa)")
        if i == 0:
            ax.legend(fontsize=6)
    fig.tight_layout()
    figs["stress_paths"] = os.path.join(figdir, "stress_paths.png")
    fig.savefig(figs["stress_paths"])
    plt.close(fig)

    # crack patterns at the ends of the stages (cumulative), on the nearest dump snapshot
    dpath = os.path.join(folder, "dump.particles")
    if cr is not None and os.path.exists(dpath):
        snaps = rio.read_dump(dpath)
        for name, stg in summary["stages"].items():
            hi = stg["steps"][1]
            if not snaps or hi is None:
                continue
            snap = min(snaps, key=lambda s: abs(s.step - hi))
            sub = cr[np.asarray(cr["step"]) <= hi]
            path = os.path.join(figdir, f"cracks_{name}.png")
            plot_crack_map(sub, snap, path, title=f"stage {name}: cracks to step {hi} "
                                 f"(tension {stg['tension']}, shear {stg['shear']} in stage)")
            figs[f"cracks_{name}"] = path
    return figs


# ------------------------------------------------------------ the direct-shear series (rockdem_tools.directshear)


def plot_shear_series(runs, path):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.5, 8), dpi=120, sharex=True)
    cmap = plt.get_cmap("viridis")
    for k, (r, ser) in enumerate(runs):
        c = cmap(k / max(1, len(runs) - 1))
        lab = f"{r['sigma_n_MPa']:g} MPa"
        a1.plot(ser["shear_disp_mm"], ser["shear_stress_MPa"], color=c, lw=1.2, label=lab)
        a1.plot(r["shear_disp_at_peak_mm"], r["peak_shear_MPa"], "o", color=c, ms=4)
        a2.plot(ser["shear_disp_mm"], ser["dilation_mm"] * 1e3, color=c, lw=1.2, label=lab)
    a1.set_ylabel("shear stress (MPa)")
    a1.legend(title="normal stress", fontsize=8)
    a1.grid(alpha=0.3)
    a2.set_ylabel("dilation of the platen (um)")
    a2.set_xlabel("shear displacement (mm)")
    a2.grid(alpha=0.3)
    a1.set_title("direct shear: shear stress and dilation vs shear displacement")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def plot_shear_envelope(runs, c, phi, path):
    s = np.array([r["sigma_n_MPa"] for r in runs])
    t = np.array([r["peak_shear_MPa"] for r in runs])
    dil = np.array([r["dilation_at_peak_mm"] for r in runs]) * 1e3
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.5), dpi=120)
    a1.plot(s, t, "o", color="k", label="peak")
    xs = np.linspace(0, max(s.max(), 1e-3) * 1.1, 50)
    a1.plot(xs, c + xs * math.tan(math.radians(phi)), "-", color="#d62728",
            label=f"fit: c = {c:.3g} MPa, phi = {phi:.3g} deg")
    a1.set_xlabel("normal stress (MPa)")
    a1.set_ylabel("peak shear stress (MPa)")
    a1.legend()
    a1.grid(alpha=0.3)
    a1.set_title("peak-strength envelope")
    a2.plot(s, dil, "o-", color="#1f5fd6")
    a2.set_xlabel("normal stress (MPa)")
    a2.set_ylabel("dilation at peak (um)")
    a2.grid(alpha=0.3)
    a2.set_title("dilation at peak")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def plot_shear_cracks_circle(runs, path):
    """Crack counts by mode vs shear displacement; sigma1 angle vs displacement and the
    sigma1-sigma3 path at the centre circle, peaks marked."""
    fig, axs = plt.subplots(1, 3, figsize=(15, 4.8), dpi=120)
    cmap = plt.get_cmap("viridis")
    for k, (r, ser) in enumerate(runs):
        c = cmap(k / max(1, len(runs) - 1))
        lab = f"{r['sigma_n_MPa']:g} MPa"
        x = ser["shear_disp_mm"]
        axs[0].plot(x, ser["cracks_tension"] - ser["cracks_tension"][0], color=c, lw=1.2,
                    label=f"{lab} tension")
        axs[0].plot(x, ser["cracks_shear"] - ser["cracks_shear"][0], color=c, lw=1.2, ls="--")
        kp = int(np.argmin(np.abs(ser["step"] - r["stage_steps"]["B"])))
        axs[1].plot(x, ser["circle_angle_deg"], color=c, lw=1.0, label=lab)
        axs[1].plot(x[kp], ser["circle_angle_deg"][kp], "o", color=c)
        axs[2].plot(ser["circle_s3_MPa"], ser["circle_s1_MPa"], color=c, lw=1.0, label=lab)
        axs[2].plot(ser["circle_s3_MPa"][kp], ser["circle_s1_MPa"][kp], "o", color=c)
    axs[0].set_xlabel("shear displacement (mm)")
    axs[0].set_ylabel("cracks (solid tension, dashed shear)")
    axs[0].legend(fontsize=7)
    axs[1].set_xlabel("shear displacement (mm)")
    axs[1].set_ylabel("sigma1 direction (deg ccw from +x)")
    axs[2].set_xlabel("sigma3 (MPa)")
    axs[2].set_ylabel("sigma1 (MPa)")
    axs[2].set_title("stress path, centre circle (o = peak)")
    axs[1].set_title("sigma1 orientation, centre circle (o = peak)")
    axs[0].set_title("cracks since the start of shearing")
    for a in axs:
        a.grid(alpha=0.3)
    axs[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


# ------------------------------------------------------------ a specimen (rockdem_tools.specimen)


def plot_specimen(atoms, bonds, path, title=None, scale=1e3):
    from matplotlib.collections import LineCollection, PatchCollection
    from matplotlib.patches import Circle

    mols, counts = np.unique(atoms["mol"], return_counts=True)
    multi = set(mols[counts >= 2].tolist())
    rng = np.random.default_rng(7)
    colour = {m: rng.uniform(0.25, 0.95, 3) for m in multi}
    x, y, r = atoms["x"] * scale, atoms["y"] * scale, atoms["d"] / 2 * scale
    faces = [colour[m] if m in multi else (0.85, 0.85, 0.85) for m in atoms["mol"]]
    fig, ax = plt.subplots(figsize=(6, 6 * max(1.0, (y.max() - y.min()) / max(x.max() - x.min(), 1e-12))
                                    ** 0.5))
    pc = PatchCollection([Circle((a, b), c) for a, b, c in zip(x, y, r)], facecolors=faces,
                         edgecolors="0.4", linewidths=0.2)
    ax.add_collection(pc)
    if len(bonds):
        pos = {int(i): (a, b) for i, a, b in zip(atoms["id"], x, y)}
        segs = [(pos[int(i)], pos[int(j)]) for i, j in zip(bonds["i"], bonds["j"])
                if int(i) in pos and int(j) in pos]
        ax.add_collection(LineCollection(segs, colors="k", linewidths=0.3))
    ax.set_xlim(x.min() - r.max(), x.max() + r.max())
    ax.set_ylim(y.min() - r.max(), y.max() + r.max())
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title(title or "specimen: clumps coloured, free disks grey, bonds black")
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


# ------------------------------------------------------------ a parametric study (rockdem_tools.sweep)


def plot_sweep_study(name, entry, path):
    vals = entry["values"]
    numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals)
    x = np.asarray(vals, float) if numeric else np.arange(len(vals))
    fig, axs = plt.subplots(2, 2, figsize=(9, 7))
    panels = (("ratio_t_c", "sigma_t / sigma_c"), ("lateral_strain_80", "lateral strain at 80 % peak"),
              ("sigma_c_MPa", "sigma_c (MPa)"), ("sigma_t_MPa", "sigma_t (MPa)"))
    for ax, (q, lab) in zip(axs.flat, panels):
        m = np.array([np.nan if a is None else a for a in entry[q]["mean"]], float)
        s = np.array([np.nan if a is None else a for a in entry[q]["sd"]], float)
        ax.errorbar(x, m, yerr=s, marker="o", capsize=3)
        ax.set_ylabel(lab)
        ax.set_xlabel(entry["parameter"])
        if not numeric:
            ax.set_xticks(x)
            ax.set_xticklabels([str(v) for v in vals])
        ax.grid(alpha=0.3)
    fig.suptitle(f"{name}: {entry['base']}, {entry['seeds']} seeds per point "
                 f"(mean +- sd), {entry['width_mm']:g} x {entry['height_mm']:g} mm")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ------------------------------------------------------------ benchmarks (bench/*.py)


def plot_bench_pareto(res, path, xlabel="wall time (s)"):
    """Run time against error of one parameter's values, the default marked (bench pareto)."""
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.plot(res["wall_s"], res["error"], "o-", color="C0")
    for v, w, e in zip(res["values"], res["wall_s"], res["error"]):
        ax.annotate(f"{v:g}", (w, e), textcoords="offset points", xytext=(4, 4), fontsize=8)
    if res["default"] in res["values"]:
        k = res["values"].index(res["default"])
        ax.plot([res["wall_s"][k]], [res["error"][k]], "s", ms=11, mfc="none", color="C3",
                label=f"default {res['parameter']} = {res['default']:g}")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(res["error_definition_short"])
    ax.set_yscale("symlog", linthresh=1e-4)
    ax.set_title(f"run time against error: {res['parameter']}")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_bench_resolution(res, path, set_name):
    """Three panels against the disks (log): sigma_c and sigma_t mean +- sd over the seeds, and
    the CPU seconds of one test; the decks' default size marked."""
    rows = res["sizes"]
    n = [r["disks"] for r in rows]
    fig, axs = plt.subplots(1, 3, figsize=(13, 4))
    for ax, key, label in ((axs[0], "sigma_c", "UCS sigma_c (MPa)"),
                           (axs[1], "sigma_t", "Brazilian sigma_t (MPa)")):
        xs = [x for x, r in zip(n, rows) if r[key + "_mean"] is not None]
        m = [r[key + "_mean"] for r in rows if r[key + "_mean"] is not None]
        sd = [r[key + "_sd"] or 0.0 for r in rows if r[key + "_mean"] is not None]
        ax.errorbar(xs, m, yerr=sd, fmt="o-", capsize=4)
        for x, r in zip(n, rows):
            if r[key + "_mean"] is not None:
                ax.annotate(f"{r['seeds']} seed{'s' if r['seeds'] > 1 else ''}",
                            (x, r[key + "_mean"]), textcoords="offset points", xytext=(5, 5),
                            fontsize=7)
        ax.set_ylabel(label)
    cpu = [r["ucs_cpu_s"] for r in rows]
    axs[2].plot(n, cpu, "o-", label="UCS")
    axs[2].plot(n, [r["genesis_cpu_s"] for r in rows], "s--", label="genesis")
    bz = [(x, r["braz_cpu_s"]) for x, r in zip(n, rows) if r["braz_cpu_s"]]
    axs[2].plot([b[0] for b in bz], [b[1] for b in bz], "^:", label="Brazilian")
    axs[2].set_yscale("log")
    axs[2].set_ylabel("CPU seconds (1 rank)")
    axs[2].legend()
    for ax in axs:
        ax.set_xscale("log")
        ax.set_xlabel("disks")
        ax.grid(alpha=0.3)
        if res["default"]:
            ax.axvline(res["default"], color="C3", lw=0.8, ls="--")
    fig.suptitle(f"resolution: {res.get('set', set_name)} specimens W x 2W, same strain rate "
                 f"(dashed: the decks' default size)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_bench_time_to_answer(sets, path):
    """CPU seconds against the largest shift of the means, per lever (bench time-to-answer)."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for s, marker in zip(sets, "os^D"):
        for name, L in s["levers"].items():
            if L["max_rel_err"] is None:
                continue
            ax.plot(L["cpu_s"], 100 * L["max_rel_err"], marker, label=f"{s['set']}: {name}")
    ax.axhline(1.0, color="grey", lw=0.8, ls="--", label="1 % of the slow reference")
    ax.set_xlabel("CPU time of the ensemble's tests (s)")
    ax.set_ylabel("largest shift of sigma_c, E, sigma_t means (%)")
    ax.set_title("time to answer: CPU against error, per lever")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_bench_platen_speed(out, err, default, q, path):
    """Wall time of one test against the error, per platen speed (bench quasistatic)."""
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.loglog(out["wall_s"], [max(e, 1e-4) for e in err], "o-", label="UCS: sigma_c, E")
    for v, w, e in zip(out["values"], out["wall_s"], err):
        ax.annotate(f"{v:g}", (w, max(e, 1e-4)), textcoords="offset points", xytext=(4, 4), fontsize=8)
        if abs(v - default) < 1e-12:
            ax.plot([w], [max(e, 1e-4)], "r*", ms=14, label=f"deck default {default:g} m/s")
    if "brazilian" in out:
        b = out["brazilian"]
        ax.loglog(b["wall_s"], [max(e, 1e-4) for e in b["error"]], "s--", label="Brazilian: sigma_t")
    ax.axhline(0.01, color="gray", lw=0.8, ls=":")
    ax.set_xlabel("wall time of one test (s, this machine)")
    ax.set_ylabel("relative error vs slowest run")
    ax.set_title(f"platen speed (m/s): {q['set']} {q['width_mm']:g} x {q['height_mm']:g} mm")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
