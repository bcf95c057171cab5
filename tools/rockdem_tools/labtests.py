"""Derived quantities of the laboratory tests (doc/lab-procedures.md sections 1, 2): pure functions on
numpy arrays, no LAMMPS.

Conventions (rock mechanics, doc/lab-procedures.md): compression positive for stress and strain. The
axial strain grows as the platens close; the lateral strain is negative when the specimen
bulges; the 2D volumetric strain is axial + lateral. Stresses may be in any unit (the decks
write MPa); results come back in the unit given.

"X % of peak" for E, nu and the lateral strain is measured on the stress *increase* over
`base`, the stress when axial loading starts (default: the first sample). For a uniaxial test
(first sample ~ 0) that is X % of the UCS; for a biaxial test started from the isotropic state
sigma3 it is X % of the peak deviator sigma1 - sigma3 (ISRM practice: the modulus comes from
the deviatoric curve). The peak itself, sigma_ci and the stop rule use the axial stress
sigma1 as it is (the stop rule's `base` defaults to 0, which is the reference's logic:
stop when sigma1 < 0.7 x peak sigma1).

Defaults and why:
- E and nu: *tangent* at 50 % of peak, by a least-squares line through every pre-peak sample
  whose stress increase lies in (50 +- 10) % of the peak increase (`band` = 0.1). A DEM curve is
  noisy and nearly linear up to ~ 50 %, so a local fit is robust and needs no smoothing; the
  secant (first sample -> 50 % point) is also computed and reported (`method="secant"`).
- sigma_ci: the stress where the crack count, counted from the first sample, first reaches
  2 % of its value at the peak (reference definition), linearly interpolated between samples.
- post-peak truncation and stop rule: frac = 0.7 of peak, then strain > 2 x strain at peak.

Every error is a DerivationError, which is both a ValueError (for Python callers) and a
ToolError (the command line prints it as one line and exits 1).
"""
import math
from dataclasses import dataclass

import numpy as np

from . import ToolError


class DerivationError(ToolError, ValueError):
    """A derivation is impossible on the data given (empty, no peak, missing column, ...)."""


# columns of the decks' time-series files
COMPRESSION_COLUMNS = ("step", "time", "axial_strain", "lateral_strain", "axial_stress_MPa",
                       "lateral_stress_MPa", "cracks_total", "cracks_tension", "cracks_shear")
BRAZILIAN_COLUMNS = ("step", "time", "displacement", "force_N_per_m", "cracks_total",
                     "cracks_tension", "cracks_shear")

DEFAULT_LEVEL = 0.5         # E and nu at 50 % of peak
DEFAULT_BAND = 0.1          # tangent fit over (50 +- 10) % of peak
DEFAULT_METHOD = "tangent"
DEFAULT_CI_FRACTION = 0.02  # sigma_ci: 2 % of the crack count at peak
DEFAULT_LATERAL_LEVEL = 0.8  # lateral strain at 80 % of peak
DEFAULT_FRAC = 0.7          # post-peak: stop below 0.7 x peak ...
DEFAULT_STRAIN_FACTOR = 2.0  # ... and past 2 x the strain at peak
DEFAULT_MIN_DROP = 0.05     # "post-peak reached": fell >= 5 % of the peak after it
DEFAULT_SPLIT_FRAC = 0.3    # Brazilian split: the force below 0.3 x the peak


# ------------------------------------------------------------------------------ input checks

def _array(x, name, min_len=1):
    try:
        a = np.asarray(x, dtype=float).ravel()
    except (TypeError, ValueError):
        raise DerivationError(f"{name}: not an array of numbers")
    if a.size < min_len:
        raise DerivationError(f"{name} is empty" if a.size == 0 else
                              f"{name} has {a.size} sample(s), need at least {min_len}")
    return a


def _same_length(**arrays):
    sizes = {k: v.size for k, v in arrays.items()}
    if len(set(sizes.values())) > 1:
        raise DerivationError("arrays of different lengths: " +
                              ", ".join(f"{k} {n}" for k, n in sizes.items()))


def as_series(data, required=(), what="time series"):
    """Dict column -> float array from a dict (of lists/arrays) or a numpy structured array.

    Checks that every column in `required` is present, that all columns have the same
    non-zero length; raises DerivationError naming the missing columns and those available.
    """
    if data is None:
        raise DerivationError(f"{what}: no data")
    if isinstance(data, np.ndarray) and data.dtype.names:
        d = {n: np.asarray(data[n], dtype=float).ravel() for n in data.dtype.names}
    elif isinstance(data, dict):
        d = {}
        for k, v in data.items():
            try:
                d[k] = np.asarray(v, dtype=float).ravel()
            except (TypeError, ValueError):
                raise DerivationError(f"{what}: column '{k}' is not numeric")
    else:
        raise DerivationError(f"{what}: expected a dict of columns or a structured array, got "
                              f"{type(data).__name__}")
    missing = [c for c in required if c not in d]
    if missing:
        raise DerivationError(f"{what}: missing column(s) {', '.join(missing)} (has: "
                              f"{', '.join(d) or 'none'})")
    if not d:
        raise DerivationError(f"{what}: no columns")
    sizes = {k: v.size for k, v in d.items()}
    if len(set(sizes.values())) > 1:
        raise DerivationError(f"{what}: columns of different lengths " +
                              ", ".join(f"{k} {n}" for k, n in sizes.items()))
    if next(iter(sizes.values())) == 0:
        raise DerivationError(f"{what} is empty (no samples)")
    return d


# ------------------------------------------------------------------------------------ peak

@dataclass
class Peak:
    """Peak of a loading curve: value, sample index, and whether the record went past it
    (the curve fell by at least min_drop x (value - base) after the maximum)."""
    value: float
    index: int
    post_peak: bool
    drop: float          # largest fall after the peak, as a fraction of (value - base)
    base: float = 0.0

    def level(self, fraction):
        """Stress at `fraction` of the peak increase over base."""
        return self.base + fraction * (self.value - self.base)


def find_peak(stress, min_drop=DEFAULT_MIN_DROP, base=0.0, require_post_peak=False):
    """Global maximum of `stress` -> Peak(value, index, post_peak, drop, base).

    post_peak is True when the stress after the maximum fell by at least
    min_drop x (peak - base): the test went past its peak (a record still rising, or whose
    maximum is its last sample, has post_peak False). NaNs are ignored.
    Raises DerivationError if the array is empty or all NaN, if the peak does not exceed base
    (nothing was loaded), or, with require_post_peak, if no post-peak was recorded.
    """
    s = _array(stress, "stress")
    if not np.any(np.isfinite(s)):
        raise DerivationError("stress has no finite value")
    k = int(np.nanargmax(s))
    pk = float(s[k])
    if not pk > base:
        raise DerivationError(f"no peak: the stress never exceeds its base {base:g} "
                              f"(maximum {pk:g})")
    after = s[k + 1:]
    after = after[np.isfinite(after)]
    drop = float((pk - after.min()) / (pk - base)) if after.size else 0.0
    post = drop >= min_drop
    if require_post_peak and not post:
        raise DerivationError(
            f"no post-peak: the stress never fell {100 * min_drop:g} % below its maximum "
            f"{pk:g} (sample {k} of {s.size}): the test stopped before the peak")
    return Peak(pk, k, post, drop, float(base))


def _base(stress, base):
    return float(stress[0]) if base is None else float(base)


def _peak_for(stress, base, peak):
    if peak is None:
        return find_peak(stress, base=base)
    if not isinstance(peak, Peak):
        raise DerivationError("peak must be a Peak from find_peak")
    return peak


# ----------------------------------------------------------------------------- crossings

def first_crossing(y, level, stop=None):
    """First index i (<= stop) with y[i] >= level, and the fractional position t in
    [i-1, i] where the linear interpolant reaches `level` (t = i when y[0] >= level).
    Returns (i, t). Raises DerivationError if y never reaches level before stop."""
    y = np.asarray(y, dtype=float)
    n = y.size if stop is None else min(y.size, stop + 1)
    hit = np.nonzero(y[:n] >= level)[0]
    if hit.size == 0:
        raise DerivationError(f"the curve never reaches {level:g} before sample {n - 1}")
    i = int(hit[0])
    if i == 0:
        return 0, 0.0
    y0, y1 = y[i - 1], y[i]
    w = (level - y0) / (y1 - y0) if y1 != y0 else 1.0
    return i, (i - 1) + float(w)


def interp_at(x, t):
    """Value of x at fractional index t (linear between samples)."""
    x = np.asarray(x, dtype=float)
    i = int(math.floor(t))
    if i >= x.size - 1:
        return float(x[-1])
    w = t - i
    return float((1.0 - w) * x[i] + w * x[i + 1])


def value_at_level(x, stress, level, base=None, peak=None):
    """x at the first pre-peak crossing of `level` x the peak increase over base (linear
    interpolation between samples), e.g. the lateral strain at 80 % of peak."""
    s = _array(stress, "stress")
    x = _array(x, "x")
    _same_length(x=x, stress=s)
    base = _base(s, base)
    pk = _peak_for(s, base, peak)
    if not 0.0 < level <= 1.0:
        raise DerivationError(f"level must be in (0, 1], got {level}")
    _, t = first_crossing(s, pk.level(level), stop=pk.index)
    return interp_at(x, t)


def lateral_strain_at(lateral_strain, stress, level=DEFAULT_LATERAL_LEVEL, base=None,
                      peak=None):
    """Lateral strain at `level` (default 80 %) of peak, pre-peak (the parametric study's
    "dilation" figure; negative when the specimen bulges)."""
    return value_at_level(lateral_strain, stress, level, base=base, peak=peak)


# ------------------------------------------------------------------------- E and nu

def _band_samples(s, pk, level, band):
    lo, hi = pk.level(level - band), pk.level(level + band)
    idx = np.arange(pk.index + 1)
    sel = idx[(s[:pk.index + 1] >= lo) & (s[:pk.index + 1] <= hi) &
              np.isfinite(s[:pk.index + 1])]
    return sel, lo, hi


def _check_level_band(level, band):
    if not 0.0 < level < 1.0:
        raise DerivationError(f"level must be in (0, 1), got {level}")
    if not 0.0 < band < min(level, 1.0 - level) + 1e-12:
        raise DerivationError(f"band must be in (0, {min(level, 1 - level):g}], got {band}")


def _slope(x, y):
    xm, ym = x.mean(), y.mean()
    sxx = np.sum((x - xm) ** 2)
    if sxx <= 0:
        raise DerivationError("all samples of the fit have the same abscissa")
    return float(np.sum((x - xm) * (y - ym)) / sxx)


def _chord(x, y, s, pk, lo, hi):
    """Slope dy/dx between the interpolated first crossings of lo and hi."""
    _, ta = first_crossing(s, lo, stop=pk.index)
    _, tb = first_crossing(s, hi, stop=pk.index)
    dx = interp_at(x, tb) - interp_at(x, ta)
    if dx == 0:
        raise DerivationError("zero strain change across the fitting band")
    return (interp_at(y, tb) - interp_at(y, ta)) / dx


def youngs_modulus(strain, stress, level=DEFAULT_LEVEL, method=DEFAULT_METHOD,
                   band=DEFAULT_BAND, base=None, peak=None):
    """Young's modulus at `level` of peak, in stress units per unit strain.

    method "tangent" (default): slope of the least-squares line stress(strain) through the
    pre-peak samples whose stress lies in [level - band, level + band] x the peak increase
    over base (with fewer than 3 such samples: the chord between the interpolated crossings
    of the band edges). method "secant": (stress_level - base) / (strain_level - strain[0]),
    strain_level interpolated at the first crossing of the level.
    """
    s = _array(stress, "stress", 2)
    e = _array(strain, "strain", 2)
    _same_length(strain=e, stress=s)
    base = _base(s, base)
    pk = _peak_for(s, base, peak)
    if method == "secant":
        if not 0.0 < level <= 1.0:
            raise DerivationError(f"level must be in (0, 1], got {level}")
        _, t = first_crossing(s, pk.level(level), stop=pk.index)
        de = interp_at(e, t) - e[0]
        if de == 0:
            raise DerivationError("zero strain at the secant level")
        return float((pk.level(level) - base) / de)
    if method != "tangent":
        raise DerivationError(f"method must be 'tangent' or 'secant', got '{method}'")
    _check_level_band(level, band)
    sel, lo, hi = _band_samples(s, pk, level, band)
    if sel.size >= 3:
        return _slope(e[sel], s[sel])
    return _chord(e, s, s, pk, lo, hi)


def poisson_ratio(axial_strain, lateral_strain, stress, level=DEFAULT_LEVEL,
                  method=DEFAULT_METHOD, band=DEFAULT_BAND, base=None, peak=None):
    """2D Poisson's ratio nu = -d(lateral strain)/d(axial strain) at `level` of peak.

    tangent (default): least-squares slope of lateral vs axial strain over the same band of
    samples as youngs_modulus; secant: -(lat_level - lat[0]) / (ax_level - ax[0]).
    With compression positive, a bulging specimen has negative lateral strain and nu > 0.
    """
    s = _array(stress, "stress", 2)
    ea = _array(axial_strain, "axial_strain", 2)
    el = _array(lateral_strain, "lateral_strain", 2)
    _same_length(axial_strain=ea, lateral_strain=el, stress=s)
    base = _base(s, base)
    pk = _peak_for(s, base, peak)
    if method == "secant":
        if not 0.0 < level <= 1.0:
            raise DerivationError(f"level must be in (0, 1], got {level}")
        _, t = first_crossing(s, pk.level(level), stop=pk.index)
        da = interp_at(ea, t) - ea[0]
        if da == 0:
            raise DerivationError("zero axial strain at the secant level")
        return float(-(interp_at(el, t) - el[0]) / da)
    if method != "tangent":
        raise DerivationError(f"method must be 'tangent' or 'secant', got '{method}'")
    _check_level_band(level, band)
    sel, lo, hi = _band_samples(s, pk, level, band)
    if sel.size >= 3:
        return -_slope(ea[sel], el[sel])
    return -_chord(ea, el, s, pk, lo, hi)


# ------------------------------------------------------------------------ crack initiation

def crack_initiation(stress, cracks, fraction=DEFAULT_CI_FRACTION, peak=None, strain=None,
                     from_start=True):
    """Crack-initiation stress sigma_ci: the stress at which the crack count first reaches
    `fraction` (default 2 %) of its value at the peak (reference definition).

    Counts are taken relative to the first sample when from_start (cracks made before axial
    loading, e.g. during consolidation, do not count). The crossing is interpolated linearly
    between the two samples around it. Returns a dict: sigma_ci, index (first sample at or
    past the threshold), threshold (cracks), cracks_at_peak, strain (if given), ratio
    sigma_ci / peak.
    """
    s = _array(stress, "stress")
    c = _array(cracks, "cracks")
    _same_length(stress=s, cracks=c)
    if strain is not None:
        strain = _array(strain, "strain")
        _same_length(stress=s, strain=strain)
    if not 0.0 < fraction <= 1.0:
        raise DerivationError(f"fraction must be in (0, 1], got {fraction}")
    pk = peak if peak is not None else find_peak(s)
    if from_start:
        c = c - c[0]
    # a cumulative count: enforce monotonicity against round-off in averaged output
    c = np.maximum.accumulate(c)
    n_pk = float(c[pk.index])
    if n_pk <= 0:
        raise DerivationError("no cracks before the peak: sigma_ci is undefined")
    thr = fraction * n_pk
    i, t = first_crossing(c, thr, stop=pk.index)
    out = {"sigma_ci": interp_at(s, t), "index": i, "threshold": thr,
           "cracks_at_peak": n_pk, "ratio": interp_at(s, t) / pk.value}
    if strain is not None:
        out["strain"] = interp_at(strain, t)
    return out


# --------------------------------------------------------------------- post-peak and stop

def post_peak_end(strain, stress, frac=DEFAULT_FRAC, margin=0.0, base=0.0):
    """End (exclusive index) of the curve to keep: up to the first post-peak sample where
    stress - base < frac x (peak - base), then on while strain < strain there + margin.
    Returns (end, dropped): dropped False (end = len) when the stress never fell so low."""
    s = _array(stress, "stress")
    e = _array(strain, "strain")
    _same_length(strain=e, stress=s)
    if not 0.0 < frac < 1.0:
        raise DerivationError(f"frac must be in (0, 1), got {frac}")
    pk = find_peak(s, base=base)
    after = np.nonzero(s[pk.index:] < pk.level(frac))[0]
    if after.size == 0:
        return s.size, False
    j = pk.index + int(after[0])
    if margin > 0:
        beyond = np.nonzero(e[j:] >= e[j] + margin)[0]
        j = j + int(beyond[0]) if beyond.size else s.size - 1
    return j + 1, True


def truncate_post_peak(series, frac=DEFAULT_FRAC, margin=0.0, strain="axial_strain",
                       stress="axial_stress_MPa", base=0.0):
    """Copy of a series dict cut after the post-peak drop below frac x peak (+ margin of
    strain): every column sliced the same way."""
    d = as_series(series, (strain, stress))
    end, _ = post_peak_end(d[strain], d[stress], frac=frac, margin=margin, base=base)
    return {k: v[:end] for k, v in d.items()}


def should_stop(strain, stress, frac=DEFAULT_FRAC, strain_factor=DEFAULT_STRAIN_FACTOR,
                base=0.0, min_peak=None):
    """The stop rule on the record so far (reference logic): True when the last stress is
    below frac x peak (increase over base) after the peak, and the last strain exceeds
    strain_factor x the strain at the peak. min_peak: ignore peaks not above it (start-up
    noise)."""
    s = _array(stress, "stress")
    e = _array(strain, "strain")
    _same_length(strain=e, stress=s)
    k = int(np.nanargmax(s))
    pk = s[k]
    if not pk > base or (min_peak is not None and pk <= min_peak):
        return False
    return bool(s[-1] - base < frac * (pk - base) and e[-1] > strain_factor * e[k])


class StopCriterion:
    """Incremental stop rule for a driver that reads samples as they come.

        stop = StopCriterion(frac=0.7, strain_factor=2.0)
        for strain, stress in samples:
            if stop.update(strain, stress):
                break

    update() tracks the running peak and returns True once stress < frac x peak (increase
    over base) after the peak with strain > strain_factor x strain at peak. fraction_done()
    estimates progress toward the stop for a progress bar.
    """

    def __init__(self, frac=DEFAULT_FRAC, strain_factor=DEFAULT_STRAIN_FACTOR, base=0.0,
                 min_peak=None):
        if not 0.0 < frac < 1.0:
            raise DerivationError(f"frac must be in (0, 1), got {frac}")
        if strain_factor < 1.0:
            raise DerivationError(f"strain_factor must be >= 1, got {strain_factor}")
        self.frac, self.strain_factor, self.base, self.min_peak = frac, strain_factor, base, \
            min_peak
        self.peak = -math.inf
        self.strain_at_peak = 0.0
        self.strain = self.stress = None
        self.samples = 0
        self.stopped = False

    def update(self, strain, stress):
        strain, stress = float(strain), float(stress)
        self.samples += 1
        self.strain, self.stress = strain, stress
        if math.isfinite(stress) and stress > self.peak:
            self.peak, self.strain_at_peak = stress, strain
        pk = self.peak
        if not pk > self.base or (self.min_peak is not None and pk <= self.min_peak):
            return False
        if stress - self.base < self.frac * (pk - self.base) and \
                strain > self.strain_factor * self.strain_at_peak:
            self.stopped = True
        return self.stopped

    @property
    def post_peak(self):
        """True once the stress has fallen below the peak by more than 5 % of it."""
        return self.stress is not None and self.peak > self.base and \
            self.stress - self.base < (1 - DEFAULT_MIN_DROP) * (self.peak - self.base)

    def fraction_done(self, expected_peak_strain=None):
        """Rough progress in [0, 1]: strain / (strain_factor x strain at peak) once past the
        peak; before it, strain / (strain_factor x expected_peak_strain) if an expectation is
        given (e.g. from an earlier seed), else None."""
        if self.stopped:
            return 1.0
        if self.strain is None:
            return 0.0
        ref = self.strain_at_peak if self.post_peak else expected_peak_strain
        if not ref:
            return None
        return float(min(max(self.strain / (self.strain_factor * ref), 0.0), 0.99))


# ------------------------------------------------------------------------------ Brazilian

def tensile_strength(fmax, diameter, thickness=1.0):
    """Brazilian tensile strength sigma_t = 2 Fmax / (pi D t). Fmax is the force on the whole
    thickness t (N); the decks' force per metre of thickness with t = 1 m is the same number.
    Units follow the inputs (N, m -> Pa)."""
    if not (diameter > 0 and thickness > 0):
        raise DerivationError(f"diameter and thickness must be > 0, got D={diameter}, "
                              f"t={thickness}")
    if not math.isfinite(fmax) or fmax <= 0:
        raise DerivationError(f"peak force must be a positive number, got {fmax}")
    return 2.0 * fmax / (math.pi * diameter * thickness)


def brazilian_split(F, cracks, nsplit, split_frac=DEFAULT_SPLIT_FRAC):
    """Index of the row at which the disk split, and of the peak before it, or (None, None).
    The split is the first row where the force is below split_frac x the running peak (the
    disk has lost most of its load), bonds have broken since that peak and at least nsplit
    cracks have formed in all: the rule of inputs/brazilian.lmp, which then freezes Fmax (jaws
    that close on the two halves load them again, and that load is not the disk's tensile
    strength)."""
    F, c = np.asarray(F, float), np.asarray(cracks, float)
    if F.shape != c.shape:
        raise DerivationError(f"force and crack columns differ in length ({F.size}, {c.size})")
    if not (0.0 < split_frac < 1.0):
        raise DerivationError(f"split_frac = {split_frac} must be in (0, 1)")
    if not (nsplit >= 0):
        raise DerivationError(f"nsplit = {nsplit} must be >= 0 (cracks a split needs)")
    k = 0
    for i in range(F.size):
        if F[i] > F[k]:
            k = i
        elif F[k] > 0 and F[i] < split_frac * F[k] and c[i] > c[k] and c[i] - c[0] >= nsplit:
            return i, k
    return None, None


def derive_brazilian(series, diameter, thickness=1.0, force="force_N_per_m",
                     displacement="displacement", min_drop=DEFAULT_MIN_DROP, nsplit=None,
                     split_frac=DEFAULT_SPLIT_FRAC, cracks="cracks_total"):
    """Derived values of a Brazilian test from its time series. The force column is per
    metre of thickness (the decks' force_N_per_m), so sigma_t = 2 Fmax / (pi D) for any t;
    `thickness` only scales the reported total force. Returns a dict (SI + MPa).

    nsplit (the deck's RESULT split_cracks_required) turns on the split rule of
    brazilian_split: Fmax is the peak before the split, and the largest force after it is
    reported as force_after_split_N_per_m. Without it (logs of decks older than that rule),
    or when no split is found, Fmax is the peak of the whole record."""
    d = as_series(series, (force,), "Brazilian time series")
    F = d[force]
    pk = find_peak(F, min_drop=min_drop)
    split = None
    if nsplit is not None and cracks in d:
        split, k = brazilian_split(F, d[cracks], nsplit, split_frac)
        if split is not None:
            pk = Peak(float(F[k]), k, True, float(1.0 - F[split] / F[k]))
    sig_t = tensile_strength(pk.value, diameter, 1.0)
    out = {"Fmax_N_per_m": pk.value, "Fmax_N": pk.value * thickness,
           "sigma_t_MPa": sig_t * 1e-6, "peak_index": pk.index, "post_peak": pk.post_peak,
           "diameter_m": float(diameter), "thickness_m": float(thickness),
           "split_rule": nsplit is not None and cracks in d, "split_index": split,
           "split_frac": float(split_frac)}
    if split is not None:
        out["force_after_split_N_per_m"] = float(np.max(F[split:]))
        for k in ("step", "displacement"):
            if k in d:
                out[f"{k}_at_split"] = float(d[k][split])
    if displacement in d:
        out["displacement_at_peak_m"] = float(d[displacement][pk.index])
    for k in ("step", "time"):
        if k in d:
            out[f"{k}_at_peak"] = float(d[k][pk.index])
    for k in ("cracks_total", "cracks_tension", "cracks_shear"):
        if k in d:
            out[f"{k}_at_peak"] = float(d[k][pk.index] - d[k][0])
            out[f"{k}_final"] = float(d[k][-1] - d[k][0])
    return out


# -------------------------------------------------------------------- compression (all)

def derive_compression(series, level=DEFAULT_LEVEL, method=DEFAULT_METHOD, band=DEFAULT_BAND,
                       ci_fraction=DEFAULT_CI_FRACTION, lateral_level=DEFAULT_LATERAL_LEVEL,
                       frac=DEFAULT_FRAC, base=None, min_drop=DEFAULT_MIN_DROP,
                       stress="axial_stress_MPa", lateral_stress="lateral_stress_MPa",
                       axial_strain="axial_strain", lateral_strain="lateral_strain",
                       cracks="cracks_total"):
    """Every derived value of a uniaxial / biaxial compression test from its time series.

    Stresses in the series' unit (the decks write MPa; E then comes out in MPa, reported
    also as E_GPa assuming MPa input). Values that cannot be derived (no cracks before the
    peak, no lateral strain column, ...) are None, with the reason under "notes"; a series
    without a peak or without the axial columns raises DerivationError.
    """
    d = as_series(series, (axial_strain, stress), "compression time series")
    s, ea = d[stress], d[axial_strain]
    b = _base(s, base)
    pk = find_peak(s, min_drop=min_drop, base=b)
    notes = []
    out = {"peak_MPa": pk.value, "peak_index": pk.index, "post_peak": pk.post_peak,
           "post_peak_drop": pk.drop, "strain_at_peak": float(ea[pk.index]), "base_MPa": b,
           "level": level, "method": method, "band": band, "samples": int(s.size)}
    if lateral_stress in d:
        ls = d[lateral_stress]
        out["sigma3_at_peak_MPa"] = float(ls[pk.index])
        out["sigma3_mean_prepeak_MPa"] = float(np.mean(ls[:pk.index + 1]))
    for k in ("step", "time"):
        if k in d:
            out[f"{k}_at_peak"] = float(d[k][pk.index])

    def attempt(key, fn):
        try:
            out[key] = fn()
        except DerivationError as e:
            out[key] = None
            notes.append(f"{key}: {e}")

    attempt("E_MPa", lambda: youngs_modulus(ea, s, level, method, band, b, pk))
    attempt("E_tangent_MPa", lambda: youngs_modulus(ea, s, level, "tangent", band, b, pk))
    attempt("E_secant_MPa", lambda: youngs_modulus(ea, s, level, "secant", band, b, pk))
    for k in ("E", "E_tangent", "E_secant"):
        out[f"{k}_GPa"] = None if out[f"{k}_MPa"] is None else out[f"{k}_MPa"] * 1e-3
    if lateral_strain in d:
        el = d[lateral_strain]
        attempt("nu", lambda: poisson_ratio(ea, el, s, level, method, band, b, pk))
        attempt("nu_tangent", lambda: poisson_ratio(ea, el, s, level, "tangent", band, b, pk))
        attempt("nu_secant", lambda: poisson_ratio(ea, el, s, level, "secant", band, b, pk))
        attempt("lateral_strain_at_level",
                lambda: lateral_strain_at(el, s, lateral_level, b, pk))
        out["lateral_level"] = lateral_level
        out["lateral_strain_at_peak"] = float(el[pk.index])
        out["volumetric_strain_at_peak"] = float(ea[pk.index] + el[pk.index])
        vol = ea + el
        kv = int(np.argmax(vol[:pk.index + 1]))
        out["max_compaction_volumetric_strain"] = float(vol[kv])
        out["stress_at_max_compaction_MPa"] = float(s[kv])
    else:
        for k in ("nu", "nu_tangent", "nu_secant", "lateral_strain_at_level"):
            out[k] = None
        notes.append(f"no column '{lateral_strain}': nu and lateral strain not derived")
    if cracks in d:
        def ci():
            r = crack_initiation(s, d[cracks], ci_fraction, pk, ea)
            out["ci_strain"] = r["strain"]
            out["ci_threshold"] = r["threshold"]
            out["cracks_at_peak"] = r["cracks_at_peak"]
            return r["sigma_ci"]
        attempt("sigma_ci_MPa", ci)
        c = d[cracks] - d[cracks][0]
        out.setdefault("cracks_at_peak", float(c[pk.index]))
        out["cracks_final"] = float(c[-1])
        for m in ("cracks_tension", "cracks_shear"):
            if m in d:
                out[f"{m}_at_peak"] = float(d[m][pk.index] - d[m][0])
                out[f"{m}_final"] = float(d[m][-1] - d[m][0])
    else:
        out["sigma_ci_MPa"] = None
        notes.append(f"no column '{cracks}': sigma_ci not derived")
    out["ci_fraction"] = ci_fraction
    out["sigma_ci_ratio"] = None if out["sigma_ci_MPa"] is None else \
        out["sigma_ci_MPa"] / pk.value
    end, dropped = post_peak_end(ea, s, frac=frac, base=0.0)
    out["post_peak_frac"] = frac
    out["post_peak_end_index"] = int(end)
    out["reached_frac"] = bool(dropped)
    out["notes"] = notes
    return out
