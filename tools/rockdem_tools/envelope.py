"""Peak-strength envelopes from (sigma3, sigma1) peaks: Mohr-Coulomb and Hoek-Brown (s = 1).

Rock-mechanics convention: compression positive, sigma1 >= sigma3; any stress unit (the
report uses MPa). A Brazilian tensile strength sigma_t enters as the point
(sigma3 = -sigma_t, sigma1 = 0) when `sigma_t` is given and `include_tension` is True.

- Mohr-Coulomb: least squares of sigma1 = a + b sigma3, b = (1 + sin phi)/(1 - sin phi),
  a = 2 c cos phi / (1 - sin phi)  =>  sin phi = (b - 1)/(b + 1), c = a (1 - sin phi)/(2 cos phi).
- Hoek-Brown, s = 1: sigma1 = sigma3 + sigma_ci sqrt(m_b sigma3 / sigma_ci + 1), least
  squares in sigma1 for m_b with sigma_ci fixed (default: the mean uniaxial peak, i.e. the
  UCS) or for (sigma_ci, m_b) together (free_sigma_ci=True). Where the root's argument is
  negative (tension beyond -sigma_ci/m_b) the model is taken as sigma1 = sigma3. The
  Brazilian point's residual is measured along sigma3: HB uniaxial tensile strength
  sigma_ci (sqrt(m_b^2 + 4) - m_b)/2 against sigma_t.
- Non-linearity: secant friction angles between successive confinement levels (low: the
  two lowest levels, i.e. from the UCS to the first confined level; high: the two highest)
  and the MC vs HB residuals.
"""
import math
from dataclasses import dataclass, field

import numpy as np

from .labtests import DerivationError


def _points(sigma3, sigma1, sigma_t=None, include_tension=True, min_points=2):
    s3 = np.asarray(sigma3, dtype=float).ravel()
    s1 = np.asarray(sigma1, dtype=float).ravel()
    if s3.size != s1.size:
        raise DerivationError(f"sigma3 and sigma1 differ in length ({s3.size} vs {s1.size})")
    ok = np.isfinite(s3) & np.isfinite(s1)
    s3, s1 = s3[ok], s1[ok]
    if sigma_t is not None and include_tension:
        if not (math.isfinite(sigma_t) and sigma_t > 0):
            raise DerivationError(f"sigma_t must be a positive number, got {sigma_t}")
        s3 = np.append(s3, -float(sigma_t))
        s1 = np.append(s1, 0.0)
    if s3.size < min_points:
        raise DerivationError(f"envelope fit needs at least {min_points} (sigma3, sigma1) "
                              f"points, got {s3.size}")
    if np.ptp(s3) <= 0:
        raise DerivationError("envelope fit needs at least two different sigma3 values "
                              f"(all are {s3[0]:g})")
    return s3, s1


def _r2(y, res):
    sst = float(np.sum((y - y.mean()) ** 2))
    return 1.0 - float(np.sum(res ** 2)) / sst if sst > 0 else 1.0


def mc_from_line(a, b):
    """(c, phi_deg) from sigma1 = a + b sigma3. Raises if b <= 1 (no positive friction)."""
    if not b > 1.0:
        raise DerivationError(f"Mohr-Coulomb slope b = {b:.4g} <= 1: sigma1 does not grow "
                              "faster than sigma3, no positive friction angle")
    sphi = (b - 1.0) / (b + 1.0)
    phi = math.asin(sphi)
    return a * (1.0 - sphi) / (2.0 * math.cos(phi)), math.degrees(phi)


def mc_line(c, phi_deg):
    """(a, b) of sigma1 = a + b sigma3 for cohesion c and friction angle phi (deg)."""
    p = math.radians(phi_deg)
    sp = math.sin(p)
    return 2.0 * c * math.cos(p) / (1.0 - sp), (1.0 + sp) / (1.0 - sp)


def mohr_coulomb(sigma3, c, phi_deg):
    a, b = mc_line(c, phi_deg)
    return a + b * np.asarray(sigma3, dtype=float)


def hoek_brown(sigma3, sigma_ci, m_b, s=1.0):
    """sigma1 = sigma3 + sigma_ci sqrt(m_b sigma3 / sigma_ci + s); the root's argument is
    clipped at 0 (sigma1 = sigma3 beyond the HB tensile limit)."""
    s3 = np.asarray(sigma3, dtype=float)
    arg = np.maximum(m_b * s3 / sigma_ci + s, 0.0)
    return s3 + sigma_ci * np.sqrt(arg)


def hb_tensile_strength(sigma_ci, m_b, s=1.0):
    """Uniaxial tensile strength of the HB envelope: -sigma3 where sigma1 = 0,
    sigma_ci (sqrt(m_b^2 + 4 s) - m_b) / 2."""
    return sigma_ci * (math.sqrt(m_b * m_b + 4.0 * s) - m_b) / 2.0


def _hb_residuals(s3, s1, tens, ci, m, s):
    """Fitted - measured: in sigma1 for compression points; for the Brazilian point
    (sigma1 = 0, sigma3 = -sigma_t) in sigma3, as HB tensile strength vs sigma_t (the sigma1
    residual there is flat once the point lies beyond the HB tensile limit)."""
    r = hoek_brown(s3, ci, m, s) - s1
    if np.any(tens):
        r = np.where(tens, s3 + hb_tensile_strength(ci, m, s), r)
    return r


def friction_angle_from_slope(b):
    """Friction angle (deg) of a local slope b = d sigma1 / d sigma3 (nan if b <= 1)."""
    return math.degrees(math.asin((b - 1.0) / (b + 1.0))) if b > 1.0 else float("nan")


def hb_equivalent_mc(sigma_ci, m_b, sigma3_max, s=1.0, a=0.5):
    """(c, phi_deg): the Mohr-Coulomb line equivalent to the Hoek-Brown envelope over
    sigma_t < sigma3 < sigma3_max, by the closed forms of Hoek, Carranza-Torres and Corkum
    (2002) that RocLab uses (doc/lab-procedures.md section 1, "Envelope"), with
    sigma3n = sigma3_max/sigma_ci:
      k = 6 a m_b (s + m_b sigma3n)^(a-1)
      sin phi = k / (2 (1+a)(2+a) + k)
      c = sigma_ci ((1+2a) s + (1-a) m_b sigma3n) (s + m_b sigma3n)^(a-1)
          / ((1+a)(2+a) sqrt(1 + k / ((1+a)(2+a))))
    Units of c: those of sigma_ci. The reference's sigma_ci 12.27 MPa, m_b 5.48 over
    sigma3_max 3 MPa give c 2.90 MPa, phi 36.1 deg."""
    if not (sigma_ci > 0 and m_b > 0 and sigma3_max > 0 and s >= 0):
        raise DerivationError(f"Hoek-Brown equivalent: sigma_ci = {sigma_ci}, m_b = {m_b} and "
                              f"sigma3_max = {sigma3_max} must be > 0")
    s3n = sigma3_max / sigma_ci
    base = (s + m_b * s3n) ** (a - 1.0)
    k = 6.0 * a * m_b * base
    q = (1.0 + a) * (2.0 + a)
    phi = math.degrees(math.asin(k / (2.0 * q + k)))
    c = sigma_ci * ((1.0 + 2.0 * a) * s + (1.0 - a) * m_b * s3n) * base / (q * math.sqrt(1.0 + k / q))
    return c, phi


def hb_tangent_friction_angle(sigma3, sigma_ci, m_b):
    """Friction angle (deg) of the HB envelope's tangent at sigma3:
    d sigma1/d sigma3 = 1 + m_b / (2 sqrt(m_b sigma3/sigma_ci + 1))."""
    arg = m_b * sigma3 / sigma_ci + 1.0
    if arg <= 0:
        return float("nan")
    return friction_angle_from_slope(1.0 + m_b / (2.0 * math.sqrt(arg)))


@dataclass
class MohrCoulombFit:
    c: float
    phi_deg: float
    a: float               # intercept: the MC uniaxial strength
    b: float               # slope (passive coefficient)
    r2: float
    rms: float
    residuals: list        # fitted - measured sigma1, per point
    n: int
    includes_tension: bool
    sigma3: list = field(default_factory=list)
    sigma1: list = field(default_factory=list)

    def predict(self, sigma3):
        return self.a + self.b * np.asarray(sigma3, dtype=float)

    def as_dict(self):
        return {k: getattr(self, k) for k in ("c", "phi_deg", "a", "b", "r2", "rms",
                                              "residuals", "n", "includes_tension")}


@dataclass
class HoekBrownFit:
    m_b: float
    sigma_ci: float
    free_sigma_ci: bool
    r2: float
    rms: float
    residuals: list
    n: int
    includes_tension: bool
    s: float = 1.0

    def predict(self, sigma3):
        return hoek_brown(sigma3, self.sigma_ci, self.m_b, self.s)

    def as_dict(self):
        return {k: getattr(self, k) for k in ("m_b", "sigma_ci", "free_sigma_ci", "s", "r2",
                                              "rms", "residuals", "n", "includes_tension")}


def fit_mohr_coulomb(sigma3, sigma1, sigma_t=None, include_tension=True):
    """Least-squares Mohr-Coulomb line through the peaks (plus the Brazilian point if
    sigma_t is given and include_tension). Returns a MohrCoulombFit."""
    s3, s1 = _points(sigma3, sigma1, sigma_t, include_tension)
    A = np.column_stack([np.ones_like(s3), s3])
    (a, b), *_ = np.linalg.lstsq(A, s1, rcond=None)
    c, phi = mc_from_line(float(a), float(b))
    res = a + b * s3 - s1
    return MohrCoulombFit(c, phi, float(a), float(b), _r2(s1, res),
                          float(np.sqrt(np.mean(res ** 2))), res.tolist(), int(s3.size),
                          bool(sigma_t is not None and include_tension), s3.tolist(),
                          s1.tolist())


def uniaxial_strength(sigma3, sigma1, tol=1e-9):
    """Mean sigma1 of the points with |sigma3| <= tol x max(1, max|sigma3|), or None."""
    s3 = np.asarray(sigma3, dtype=float).ravel()
    s1 = np.asarray(sigma1, dtype=float).ravel()
    ok = np.isfinite(s3) & np.isfinite(s1)
    s3, s1 = s3[ok], s1[ok]
    sel = np.abs(s3) <= tol * max(1.0, float(np.max(np.abs(s3))) if s3.size else 1.0)
    return float(np.mean(s1[sel])) if np.any(sel) else None


def fit_hoek_brown(sigma3, sigma1, sigma_ci=None, free_sigma_ci=False, sigma_t=None,
                   include_tension=True, s=1.0):
    """Least-squares Hoek-Brown (s = 1) fit of the peaks; returns a HoekBrownFit.

    sigma_ci fixed (default): the given value, else the mean uniaxial peak of the data
    (points at sigma3 = 0); m_b alone is fitted. free_sigma_ci=True fits sigma_ci and m_b
    together (needs points at >= 2 confinements; 3 for a residual).
    """
    from scipy.optimize import least_squares

    s3, s1 = _points(sigma3, sigma1, sigma_t, include_tension,
                     min_points=3 if free_sigma_ci else 2)
    comp = s3 >= 0
    tens = (s3 < 0) & (s1 == 0)

    def resid(ci, m):
        return _hb_residuals(s3, s1, tens, ci, m, s)

    if free_sigma_ci:
        # Hoek's linearisation: (s1 - s3)^2 = s sigma_ci^2 + m sigma_ci s3 on compression points
        y = (s1[comp] - s3[comp]) ** 2
        if np.ptp(s3[comp]) > 0:
            slope, icpt = np.polyfit(s3[comp], y, 1)
        else:
            slope, icpt = 0.0, float(np.mean(y))
        ci0 = math.sqrt(icpt / s) if icpt > 0 else float(np.max(s1))
        m0 = max(slope / ci0, 1e-3) if ci0 > 0 else 1.0
        r = least_squares(lambda p: resid(p[0], p[1]), [ci0, m0],
                          bounds=([1e-12 * max(1.0, np.max(s1)), 0.0], [np.inf, np.inf]),
                          x_scale="jac")
        ci, m = float(r.x[0]), float(r.x[1])
    else:
        ci = sigma_ci
        if ci is None:
            ci = uniaxial_strength(sigma3, sigma1)
            if ci is None:
                raise DerivationError("Hoek-Brown fit: no uniaxial point (sigma3 = 0) to take "
                                      "sigma_ci from: pass sigma_ci or free_sigma_ci=True")
        ci = float(ci)
        if not ci > 0:
            raise DerivationError(f"Hoek-Brown fit: sigma_ci must be > 0, got {ci}")
        conf = comp & (s3 > 0)
        if not np.any(conf) and not np.any(tens):
            raise DerivationError("Hoek-Brown fit: no point with sigma3 != 0 to fit m_b")
        y = ((s1[conf] - s3[conf]) ** 2 - s * ci ** 2) / ci
        x = s3[conf]
        m0 = float(np.sum(x * y) / np.sum(x * x)) if np.any(conf) else 1.0
        m0 = max(m0, 1e-3)
        r = least_squares(lambda p: resid(ci, p[0]), [m0], bounds=([0.0], [np.inf]))
        m = float(r.x[0])
    res = _hb_residuals(s3, s1, tens, ci, m, s)
    return HoekBrownFit(m, ci, bool(free_sigma_ci), _r2(s1, res),
                        float(np.sqrt(np.mean(res ** 2))), res.tolist(), int(s3.size),
                        bool(sigma_t is not None and include_tension), s)


def confinement_levels(sigma3, sigma1, rtol=1e-6):
    """Group points by sigma3 (within rtol x the range): (levels, mean sigma1, sd, counts),
    sorted by sigma3."""
    s3 = np.asarray(sigma3, dtype=float).ravel()
    s1 = np.asarray(sigma1, dtype=float).ravel()
    ok = np.isfinite(s3) & np.isfinite(s1)
    s3, s1 = s3[ok], s1[ok]
    if s3.size == 0:
        return (np.array([]),) * 3 + (np.array([], dtype=int),)
    order = np.argsort(s3, kind="stable")
    s3, s1 = s3[order], s1[order]
    tol = rtol * max(1.0, float(np.ptp(s3)))
    groups, cur = [], [0]
    for i in range(1, s3.size):
        if s3[i] - s3[cur[0]] <= tol:
            cur.append(i)
        else:
            groups.append(cur)
            cur = [i]
    groups.append(cur)
    lv = np.array([s3[g].mean() for g in groups])
    mean = np.array([s1[g].mean() for g in groups])
    sd = np.array([s1[g].std(ddof=1) if len(g) > 1 else 0.0 for g in groups])
    cnt = np.array([len(g) for g in groups])
    return lv, mean, sd, cnt


def secant_friction_angles(sigma3, sigma1):
    """Secant friction angles (deg) between successive confinement levels (means of the
    points at each level): list of (sigma3_lo, sigma3_hi, phi_deg)."""
    lv, mean, _, _ = confinement_levels(sigma3, sigma1)
    out = []
    for i in range(lv.size - 1):
        b = (mean[i + 1] - mean[i]) / (lv[i + 1] - lv[i])
        out.append((float(lv[i]), float(lv[i + 1]), friction_angle_from_slope(b)))
    return out


def nonlinearity(sigma3, sigma1, mc=None, hb=None, min_drop_deg=2.0):
    """Is the peak envelope non-linear? From the compression peaks (no tension point):

    phi_low_deg: secant friction angle between the two lowest confinement levels (from the
    UCS to the first confined level when a uniaxial test is present); phi_high_deg: between
    the two highest; nonlinear: phi_low - phi_high >= min_drop_deg (needs >= 3 levels, else
    None); rms_mc / rms_hb and their ratio (HB better when < 1); HB tangent friction angles
    at the lowest and highest sigma3.
    """
    lv, _, _, _ = confinement_levels(sigma3, sigma1)
    if lv.size < 2:
        raise DerivationError("non-linearity check needs peaks at >= 2 confinement levels, "
                              f"got {lv.size}")
    sec = secant_friction_angles(sigma3, sigma1)
    out = {"levels": lv.tolist(), "secant_phi_deg": [p for _, _, p in sec],
           "phi_low_deg": sec[0][2], "phi_high_deg": sec[-1][2],
           "low_range": [sec[0][0], sec[0][1]], "high_range": [sec[-1][0], sec[-1][1]]}
    out["nonlinear"] = bool(out["phi_low_deg"] - out["phi_high_deg"] >= min_drop_deg) \
        if lv.size >= 3 else None
    out["min_drop_deg"] = min_drop_deg
    if mc is None:
        mc = fit_mohr_coulomb(sigma3, sigma1)
    if hb is None:
        try:
            hb = fit_hoek_brown(sigma3, sigma1)
        except DerivationError:
            hb = fit_hoek_brown(sigma3, sigma1, free_sigma_ci=True) if lv.size >= 3 else None
    out["rms_mc"] = mc.rms
    if hb is not None:
        out["rms_hb"] = hb.rms
        out["rms_ratio_hb_mc"] = hb.rms / mc.rms if mc.rms > 0 else None
        out["hb_tangent_phi_low_deg"] = hb_tangent_friction_angle(lv[0], hb.sigma_ci, hb.m_b)
        out["hb_tangent_phi_high_deg"] = hb_tangent_friction_angle(lv[-1], hb.sigma_ci,
                                                                   hb.m_b)
    return out


def fit_envelope(sigma3, sigma1, sigma_t=None, include_tension=False, sigma_ci=None,
                 min_drop_deg=2.0):
    """MC and HB fits and the non-linearity check in one dict (JSON-ready).

    include_tension (default False) decides whether the Brazilian point enters the MC and HB
    fits (compression peaks alone is the usual practice: a straight MC line through the
    tensile point lowers phi); the other variant is reported too when sigma_t is given.
    """
    mc = fit_mohr_coulomb(sigma3, sigma1, sigma_t, include_tension)
    try:
        hb = fit_hoek_brown(sigma3, sigma1, sigma_ci=sigma_ci, sigma_t=sigma_t,
                            include_tension=include_tension)
    except DerivationError:
        hb = None
    out = {"mohr_coulomb": mc.as_dict(), "hoek_brown": hb.as_dict() if hb else None,
           "include_tension": bool(include_tension and sigma_t is not None)}
    lv, _, _, _ = confinement_levels(sigma3, sigma1)
    if lv.size >= 3:
        try:
            out["hoek_brown_free"] = fit_hoek_brown(sigma3, sigma1, free_sigma_ci=True,
                                                    sigma_t=sigma_t,
                                                    include_tension=include_tension).as_dict()
        except DerivationError:
            out["hoek_brown_free"] = None
    if sigma_t is not None:
        alt = not include_tension
        try:
            out["mohr_coulomb_alt"] = fit_mohr_coulomb(sigma3, sigma1, sigma_t, alt).as_dict()
        except DerivationError:
            out["mohr_coulomb_alt"] = None
        try:
            out["hoek_brown_alt"] = fit_hoek_brown(sigma3, sigma1, sigma_ci=sigma_ci,
                                                   sigma_t=sigma_t,
                                                   include_tension=alt).as_dict()
        except DerivationError:
            out["hoek_brown_alt"] = None
    if lv.size >= 2:
        s3c = np.asarray(sigma3, float)
        s1c = np.asarray(sigma1, float)
        mc_c = mc if not out["include_tension"] else fit_mohr_coulomb(s3c, s1c)
        try:
            hb_c = fit_hoek_brown(s3c, s1c, sigma_ci=sigma_ci)
        except DerivationError:
            hb_c = None
        out["nonlinearity"] = nonlinearity(s3c, s1c, mc_c, hb_c, min_drop_deg)
    return out
