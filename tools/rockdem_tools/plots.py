"""PNG plots of ROCKDEM runs (matplotlib, Agg backend; no display needed).

Plotting only: numbers come from rockdem_tools.cracks / rockdem_tools.io.
"""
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
