"""Pure functions on crack records (numpy structured arrays from io.read_cracks): counts,
rose binning, loading stages (A before peak, B at peak, C post-peak, D residual), per-stage
roses, fracture-set statistics and the before/after-peak split.

Modes: 1 = tension, 2 = shear (fix rock/crack). Crack angles are orientations: an angle
and the same angle + 180 deg are the same crack, so angles are folded to [0, 180).
"""
import numpy as np

from . import MODE_NAMES


def fold_angles(angles):
    """Fold orientations in degrees to [0, 180)."""
    a = np.mod(np.asarray(angles, dtype=float), 180.0)
    # np.mod can return 180.0 for tiny negative inputs (round-off): map it to 0
    return np.where(a >= 180.0, 0.0, a)


def counts_by_mode(cracks):
    """{'total': n, 'tension': n1, 'shear': n2} (other mode numbers under 'mode<k>')."""
    modes = np.asarray(cracks["mode"], dtype=int)
    out = {"total": int(modes.size)}
    for m, name in MODE_NAMES.items():
        out[name] = int(np.count_nonzero(modes == m))
    for m in sorted(set(modes.tolist()) - set(MODE_NAMES)):
        out[f"mode{m}"] = int(np.count_nonzero(modes == m))
    return out


def counts_vs_step(cracks, steps=None):
    """Cumulative crack counts at each step of `steps` (default: the steps at which cracks
    happened, sorted and unique). A crack at step s counts at every step >= s.

    Returns (steps, {'total': array, 'tension': array, 'shear': array}).
    """
    cs = np.asarray(cracks["step"], dtype=np.int64)
    modes = np.asarray(cracks["mode"], dtype=int)
    if steps is None:
        steps = np.unique(cs)
    steps = np.asarray(steps)
    out = {}
    for name, sel in [("total", np.ones(cs.size, bool))] + \
            [(n, modes == m) for m, n in MODE_NAMES.items()]:
        s = np.sort(cs[sel])
        out[name] = np.searchsorted(s, steps, side="right")
    return steps, out


def rose_bins(cracks, nbins=18, weights=None):
    """Rose-diagram histogram of crack orientations folded to [0, 180), per mode.

    Returns (edges, {'total': counts, 'tension': counts, 'shear': counts}) with
    nbins + 1 edges from 0 to 180 deg. weights: None (count) or a field name such as
    'size' (length-weighted rose).
    """
    if nbins < 1:
        raise ValueError("nbins must be >= 1")
    edges = np.linspace(0.0, 180.0, nbins + 1)
    a = fold_angles(cracks["angle"])
    w = None if weights is None else np.asarray(cracks[weights], dtype=float)
    idx = np.minimum((a / (180.0 / nbins)).astype(int), nbins - 1)
    modes = np.asarray(cracks["mode"], dtype=int)
    out = {}
    for name, sel in [("total", np.ones(a.size, bool))] + \
            [(n, modes == m) for m, n in MODE_NAMES.items()]:
        out[name] = np.bincount(idx[sel], weights=None if w is None else w[sel],
                                minlength=nbins)[:nbins]
    return edges, out


def summary(cracks, nbins=6):
    """Plain-dict summary of a crack log (JSON-ready)."""
    c = counts_by_mode(cracks)
    out = {"counts": c}
    if c["total"]:
        st = np.asarray(cracks["step"])
        out["first_step"] = int(st.min())
        out["last_step"] = int(st.max())
        out["mean_size"] = float(np.mean(cracks["size"]))
        edges, rose = rose_bins(cracks, nbins)
        out["rose"] = {"edges_deg": edges.tolist(),
                       **{k: v.astype(int).tolist() for k, v in rose.items()}}
        out["mean_fold_angle_deg"] = float(np.mean(fold_angles(cracks["angle"])))
    return out


# ---------------------------------------------------------------------------------------
# loading stages, per-stage roses, fracture sets (doc/lab-procedures.md sections 3-4)
#
# Step convention (the same as counts_vs_step): a crack logged at step s happened during the
# step that ends at s, so the state sampled at step s already contains it. A stage is a
# half-open step interval (lo, hi]: the cracks with lo < step <= hi. None is unbounded.

STAGE_NAMES = ("A", "B", "C", "D")
DEFAULT_STAGE_PRE = 0.9        # B begins where the stress first reaches 0.9 x peak ...
DEFAULT_STAGE_POST = 0.9       # ... and ends where it first falls below 0.9 x peak after it
DEFAULT_STAGE_RESIDUAL = 0.7   # D (residual) begins below 0.7 x peak (the stop-rule fraction)
DEFAULT_SETS = ((0.0, 45.0), (45.0, 90.0), (90.0, 180.0))


def _in_range(steps, lo, hi):
    sel = np.ones(steps.size, bool)
    if lo is not None:
        sel &= steps > lo
    if hi is not None:
        sel &= steps <= hi
    return sel


def stage_ranges(boundaries, names=STAGE_NAMES, first=None, last=None):
    """Explicit stages from boundary steps: with boundaries [b1, b2, b3] and names A..D,
    A = (first, b1], B = (b1, b2], C = (b2, b3], D = (b3, last] (first/last None:
    unbounded). Returns {name: (lo, hi)}. len(names) must be len(boundaries) + 1 and the
    boundaries non-decreasing."""
    b = [None if v is None else int(v) for v in boundaries]
    if len(names) != len(b) + 1:
        raise ValueError(f"{len(b)} boundaries need {len(b) + 1} stage names, "
                         f"got {len(names)}")
    edges = [first] + b + [last]
    known = [v for v in edges if v is not None]
    if any(y < x for x, y in zip(known, known[1:])):
        raise ValueError(f"stage boundaries must be non-decreasing, got {edges}")
    return {n: (edges[k], edges[k + 1]) for k, n in enumerate(names)}


def stage_bounds(steps, stress, pre=DEFAULT_STAGE_PRE, post=DEFAULT_STAGE_POST,
                 residual=DEFAULT_STAGE_RESIDUAL, base=0.0, x=None, x_factor=None,
                 overrides=None):
    """Loading stages A (before peak), B (at peak), C (post-peak), D (residual) from a
    stress series sampled at `steps` (compression, or shear-stress magnitude, positive).

    With P the maximum of `stress` (sample kp) and level(f) = base + f (P - base):
      b1 = step of the first sample (<= kp) with stress >= level(pre)
      b2 = step of the first sample after kp with stress < level(post)
      b3 = step of the first sample at or after b2 with stress < level(residual) and, when
           `x` (e.g. the shear displacement) and `x_factor` are given, x >= x_factor x x[kp]
           (the stop rule of doc/lab-procedures.md section 3)
      A = (steps[0], b1], B = (b1, b2], C = (b2, b3], D = (b3, steps[-1]]
    A boundary never reached is steps[-1] (the later stages are then empty; `reached` says
    which). Needs 0 < pre <= 1 and 0 < residual <= post <= 1. `overrides` {name: (lo, hi)}
    replaces computed stages by explicit step ranges (None = unbounded).

    Returns a JSON-ready dict: peak, peak_index, peak_step, levels {pre, post, residual},
    boundaries [b1, b2, b3], reached {pre, post, residual}, ranges {A..D: [lo, hi]}.
    """
    st = np.asarray(steps, dtype=np.int64).ravel()
    s = np.asarray(stress, dtype=float).ravel()
    if st.size == 0 or st.size != s.size:
        raise ValueError(f"steps and stress must be non-empty and of one length "
                         f"({st.size} vs {s.size})")
    if not (0.0 < pre <= 1.0):
        raise ValueError(f"pre must be in (0, 1], got {pre}")
    if not (0.0 < residual <= post <= 1.0):
        raise ValueError(f"need 0 < residual <= post <= 1, got residual {residual}, "
                         f"post {post}")
    if not np.any(np.isfinite(s)):
        raise ValueError("stress has no finite value")
    kp = int(np.nanargmax(s))
    pk = float(s[kp])
    if not pk > base:
        raise ValueError(f"no peak: the stress never exceeds its base {base:g}")

    def level(f):
        return base + f * (pk - base)

    i1 = int(np.nonzero(s[:kp + 1] >= level(pre))[0][0])
    after = np.nonzero(s[kp + 1:] < level(post))[0]
    i2 = kp + 1 + int(after[0]) if after.size else None
    i3 = None
    if i2 is not None:
        cond = s[i2:] < level(residual)
        if x is not None and x_factor is not None:
            xv = np.asarray(x, dtype=float).ravel()
            if xv.size != s.size:
                raise ValueError(f"x has {xv.size} samples, stress {s.size}")
            cond &= xv[i2:] >= x_factor * xv[kp]
        hit = np.nonzero(cond)[0]
        i3 = i2 + int(hit[0]) if hit.size else None
    last = int(st[-1])
    b = [int(st[i1]), last if i2 is None else int(st[i2]), last if i3 is None else int(st[i3])]
    ranges = {k: list(v) for k, v in
              stage_ranges(b, STAGE_NAMES, first=int(st[0]), last=last).items()}
    for k, v in (overrides or {}).items():
        lo, hi = v
        ranges[k] = [None if lo is None else int(lo), None if hi is None else int(hi)]
    return {"peak": pk, "peak_index": kp, "peak_step": int(st[kp]),
            "levels": {"pre": level(pre), "post": level(post), "residual": level(residual)},
            "boundaries": b,
            "reached": {"pre": True, "post": i2 is not None, "residual": i3 is not None},
            "ranges": ranges}


def _ranges_of(stages):
    """{name: (lo, hi)} from a stage_bounds dict or a plain mapping of ranges."""
    r = stages["ranges"] if isinstance(stages, dict) and "ranges" in stages else stages
    return {k: (v[0], v[1]) for k, v in r.items()}


def split_stages(cracks, stages, cumulative=False):
    """{stage name: crack sub-array}: the cracks with lo < step <= hi of each stage
    (`stages`: a stage_bounds dict or {name: (lo, hi)}). cumulative=True: every crack from
    the lower bound of the first stage up to the end of each stage (the state *at* the end
    of the stage, e.g. for roses drawn at points A, B, C, D of the curve)."""
    ranges = _ranges_of(stages)
    cs = np.asarray(cracks["step"], dtype=np.int64)
    lo0 = next(iter(ranges.values()))[0] if ranges else None
    out = {}
    for name, (lo, hi) in ranges.items():
        out[name] = cracks[_in_range(cs, lo0 if cumulative else lo, hi)]
    return out


def stage_roses(cracks, stages, nbins=18, weights=None, cumulative=False):
    """Rose binning (rose_bins) per stage and mode: (edges, {stage: {'total', 'tension',
    'shear': counts}})."""
    edges = None
    out = {}
    for name, sub in split_stages(cracks, stages, cumulative).items():
        edges, out[name] = rose_bins(sub, nbins, weights)
    if edges is None:
        edges = np.linspace(0.0, 180.0, nbins + 1)
    return edges, out


def axial_mean(angles, weights=None):
    """Mean orientation of axial data (a line at theta is the line at theta + 180 deg):
    the doubled-angle method. Each angle theta becomes the unit vector at 2 theta; the mean
    orientation is half the direction of their (weighted) resultant, folded to [0, 180),
    and R = |resultant| / sum(weights) in [0, 1] measures the concentration (1: all
    parallel, 0: no preferred orientation, the mean is then undefined).
    Returns (mean_deg, R); (nan, nan) for no data."""
    a = np.radians(fold_angles(angles)).ravel()
    w = np.ones(a.size) if weights is None else np.asarray(weights, dtype=float).ravel()
    wsum = float(w.sum())
    if a.size == 0 or wsum <= 0.0:
        return float("nan"), float("nan")
    c = float(np.sum(w * np.cos(2 * a)))
    s = float(np.sum(w * np.sin(2 * a)))
    r = float(np.hypot(c, s) / wsum)
    mean = float(fold_angles(np.degrees(0.5 * np.arctan2(s, c))))
    return mean, r


def _set_label(lo, hi):
    return f"{lo:g}-{hi:g}"


def fracture_sets(cracks, sets=DEFAULT_SETS, weights=None):
    """Fracture-set statistics (direct-shear chapter): for each orientation range [lo, hi)
    of `sets` (degrees, on the folded angles; default [0,45), [45,90), [90,180)) the count
    (total, tension, shear), the axial mean orientation `mean_deg` with its concentration
    `R` (axial_mean: doubled angles; it stays inside a range up to 90 deg wide), and the
    plain arithmetic mean `arith_mean_deg` of the folded angles for comparison (the two
    differ only at second order for a narrow set). Empty sets have None for the means.
    Returns {"lo-hi": {...}} in the order of `sets`."""
    a = fold_angles(cracks["angle"])
    modes = np.asarray(cracks["mode"], dtype=int)
    w = None if weights is None else np.asarray(cracks[weights], dtype=float)
    out = {}
    for lo, hi in sets:
        if not (0.0 <= lo < hi <= 180.0):
            raise ValueError(f"orientation set [{lo}, {hi}) must satisfy 0 <= lo < hi <= 180")
        sel = (a >= lo) & (a < hi)
        d = {"range_deg": [float(lo), float(hi)], "count": int(sel.sum())}
        for m, name in MODE_NAMES.items():
            d[name] = int(np.count_nonzero(sel & (modes == m)))
        if d["count"]:
            mean, r = axial_mean(a[sel], None if w is None else w[sel])
            d["mean_deg"], d["R"] = mean, r
            d["arith_mean_deg"] = float(np.average(a[sel], weights=None if w is None
                                                   else w[sel]))
        else:
            d["mean_deg"] = d["R"] = d["arith_mean_deg"] = None
        out[_set_label(lo, hi)] = d
    return out


def _ratio(t, s):
    return None if s == 0 else t / s


def peak_split_counts(cracks, peak_step):
    """Tension and shear counts before (step <= peak_step) and after (step > peak_step)
    the peak, and the tension/shear ratios (None when there is no shear crack)."""
    cs = np.asarray(cracks["step"], dtype=np.int64)
    before = counts_by_mode(cracks[cs <= peak_step])
    after = counts_by_mode(cracks[cs > peak_step])
    return {"peak_step": int(peak_step), "before": before, "after": after,
            "tension_per_shear_before": _ratio(before["tension"], before["shear"]),
            "tension_per_shear_after": _ratio(after["tension"], after["shear"])}


def stage_summary(cracks, stages, nbins=18, sets=DEFAULT_SETS, cumulative=False):
    """JSON-ready crack analytics per stage: ranges, counts by mode, roses and fracture
    sets per stage, plus the before/after-peak counts when `stages` is a stage_bounds dict."""
    ranges = _ranges_of(stages)
    edges, roses = stage_roses(cracks, ranges, nbins, cumulative=cumulative)
    parts = split_stages(cracks, ranges, cumulative)
    out = {"cumulative": bool(cumulative), "edges_deg": edges.tolist(), "stages": {}}
    for name, (lo, hi) in ranges.items():
        out["stages"][name] = {"steps": [lo, hi], "counts": counts_by_mode(parts[name]),
                               "rose": {k: v.astype(int).tolist()
                                        for k, v in roses[name].items()},
                               "sets": fracture_sets(parts[name], sets)}
    if isinstance(stages, dict) and "peak_step" in stages:
        out["peak"] = {k: stages[k] for k in ("peak", "peak_step", "levels", "reached")}
        out["peak_split"] = peak_split_counts(cracks, stages["peak_step"])
    out["sets"] = fracture_sets(cracks, sets)
    return out


def origin_radius(cracks, centre, radius, n=5):
    """Where a Brazilian disk began to break: the median distance of its first n cracks (in
    step order) from the disk's centre, over the disk's radius (0 = centre, 1 = rim): small
    when the disk splits from its centre, as the test's formula assumes, about 0.8-1 when it
    begins to break next to a platen. None when there are no cracks."""
    if not (radius > 0):
        raise ValueError(f"radius = {radius} must be > 0")
    if n < 1:
        raise ValueError(f"n = {n} must be >= 1")
    if cracks.size == 0:
        return None
    first = cracks[np.argsort(np.asarray(cracks["step"]), kind="stable")[:n]]
    r = np.hypot(np.asarray(first["x"], float) - centre[0], np.asarray(first["y"], float) - centre[1])
    return float(np.median(r) / radius)
