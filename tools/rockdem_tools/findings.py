"""The nine findings of the reference's parametric study (doc/parameter-sets.md) next to what the sweeps
got: reads doc/results/parametric.json (tools/rockdem sweep --collect) and, for finding 9,
doc/results/calibration-ldb-clumped.json; writes a Markdown page with the numbers and a
verdict per finding, each by a rule stated on the page."""
import json
from pathlib import Path

from . import ToolError, envelope

# "unchanged" / "rises" are judged on the change of the mean from the first to the last
# value of the sweep, relative to the first value, against these thresholds
UNCHANGED = 0.25     # |change| below 25 % (the scatter of 3-10 seeds is 10-30 %)
MARKED = 0.5         # a marked rise: at least +50 %
TREND = 0.10         # a trend ("lower", "falls"): a change of more than 10 %


def _m(study, q):
    return [None if v is None else float(v) for v in study[q]["mean"]]


def _sd(study, q):
    return [None if v is None else float(v) for v in study[q]["sd"]]


def _rel(a, b):
    if a is None or b is None or a == 0:
        return None
    return (b - a) / abs(a)


def _lat(study):
    """Lateral strain magnitude at 80 % of peak (the decks write extension as negative)."""
    return [None if v is None else abs(v) for v in _m(study, "lateral_strain_80")]


def _fmt_series(study, q, fmt, absval=False):
    ms, ss = _m(study, q), _sd(study, q)
    out = []
    for v, m, s in zip(study["values"], ms, ss):
        if m is None:
            out.append(f"{v}: -")
        else:
            m = abs(m) if absval else m
            out.append(f"{v}: {m:{fmt}} ± {s:{fmt}}")
    return "; ".join(out)


def _pct(x):
    return "n/a" if x is None else f"{100 * x:+.0f} %"


def _verdict(ok):
    return "reproduced" if ok else ("**not reproduced**" if ok is not None else "no data")


def _se(study, q, i):
    """Standard error of the mean of point i (sd / sqrt(n), n the runs of that point)."""
    sd = _sd(study, q)[i]
    n = (study[q].get("n") or [study.get("seeds")] * len(study["values"]))[i]
    return None if sd is None or not n else sd / n ** 0.5


def _grains(par, name, kind):
    """A grain study built as the reference built its own (max disks per group, smaller disks
    so that the mean group diameter stays the plain disks'): its points, with the plain twin
    (clump_grains' cap 1) in front when the study itself does not hold it. None without data."""
    st = par.get("studies", {})
    s = st.get(name)
    if not s:
        return None
    base = st.get("clump_grains")
    if s["values"][0] != 1 and base and base["values"][0] == 1:
        s = dict(s, values=[1] + list(s["values"]))
        for q in ("ratio_t_c", "lateral_strain_80", "sigma_c_MPa", "sigma_t_MPa", "disks"):
            if q in s and q in base:
                s[q] = {k: [base[q][k][0]] + list(v) for k, v in s[q].items()
                        if k in base[q]}
    if s["values"][0] != 1:
        return None
    r, sc, stt, lat = (_m(s, "ratio_t_c"), _m(s, "sigma_c_MPa"), _m(s, "sigma_t_MPa"),
                       _lat(s))
    if None in (r[0], r[-1], sc[0], sc[-1], stt[0], stt[-1], lat[0], lat[-1]):
        return None
    disks = s.get("disks", {}).get("mean")
    per = "; ".join(
        f"{'plain' if v == 1 else f'max {v}'}: {r[i]:.3f} ± {_se(s, 'ratio_t_c', i):.3f}"
        + (f" ({disks[i]:.0f} disks)" if disks and disks[i] else "")
        for i, v in enumerate(s["values"]))
    return {"study": s, "ratio": r, "fc": sc[-1] / sc[0], "ft": stt[-1] / stt[0],
            "fl": lat[-1] / lat[0], "per": per, "kind": kind,
            "ratio_se": _se(s, "ratio_t_c", len(r) - 1)}


def evaluate(par, ldb=None):
    """List of findings: dicts with number, claim, got (text), verdict, rule."""
    st = par.get("studies", {})
    f = []

    def study(name):
        return st.get(name)

    # 1 plain disks
    s = study("plain_envelope")
    if s:
        r = _m(s, "ratio_t_c")[0]
        peaks = {0.0: _m(s, "sigma_c_MPa")[0]}
        for k in s:
            if k.startswith("peak_biaxial-") and k.endswith("MPa_MPa"):
                s3 = float(k[len("peak_biaxial-"):-len("MPa_MPa")])
                peaks[s3] = s[k]["mean"][0]
        got = f"sigma_t/sigma_c = {r:.3f} ± {_sd(s, 'ratio_t_c')[0]:.3f}"
        ok = r is not None and 0.18 <= r <= 0.32
        lin = None
        if len(peaks) >= 3 and all(v is not None for v in peaks.values()):
            s3 = sorted(peaks)
            s1 = [peaks[k] for k in s3]
            phis = [p for _, _, p in envelope.secant_friction_angles(s3, s1)]
            mc = envelope.fit_mohr_coulomb(s3, s1, include_tension=False)
            lin = abs(phis[0] - phis[-1]) < 5.0
            got += ("; peaks (sigma3: sigma1 MPa) " +
                    ", ".join(f"{a:g}: {b:.0f}" for a, b in zip(s3, s1)) +
                    f"; Mohr-Coulomb phi = {mc.phi_deg:.1f} deg, secant phi "
                    + " -> ".join(f"{p:.1f}" for p in phis) + " deg")
            ok = ok and lin and mc.phi_deg < 40.0
        f.append({"n": 1, "claim": "Plain disks (ldb-parametric): sigma_t/sigma_c about 0.25 "
                  "(accepted 0.18-0.32); linear envelope with a low friction angle (about 30 deg)",
                  "got": got, "ok": ok,
                  "rule": "ratio in [0.18, 0.32]; secant friction angles at low and high "
                  "confinement within 5 deg (linear) and MC phi < 40 deg"})
    # 1c the headline points with the Brazilian between curved (ISRM) jaws: how much of
    # findings 1 and 8 the reference's flat platens decide
    c, h = study("clump_headline_curved"), study("clump_headline")
    if c:
        rc, sc = _m(c, "ratio_t_c"), _m(c, "sigma_t_MPa")
        oc = _m(c, "braz_crack_origin_r") if "braz_crack_origin_r" in c else [None] * len(rc)

        def _o(x):
            return "n/a" if x is None else f"{x:.2f}"
        got = (f"plain disks sigma_t/sigma_c = {rc[0]:.3f} ± {_sd(c, 'ratio_t_c')[0]:.3f}, "
               f"sigma_t {sc[0]:.1f} ± {_sd(c, 'sigma_t_MPa')[0]:.1f} MPa; 3 mm clumps "
               f"{rc[-1]:.3f} ± {_sd(c, 'ratio_t_c')[-1]:.3f}, sigma_t {sc[-1]:.1f} ± "
               f"{_sd(c, 'sigma_t_MPa')[-1]:.1f} MPa ({c['seeds']} seeds, the specimens of "
               f"clump_headline)")
        if h:
            oh = _m(h, "braz_crack_origin_r") if "braz_crack_origin_r" in h else [None] * 2
            got += (f"; flat platens: sigma_t {_m(h, 'sigma_t_MPa')[0]:.1f} and "
                    f"{_m(h, 'sigma_t_MPa')[-1]:.1f} MPa (curved x "
                    f"{sc[0] / _m(h, 'sigma_t_MPa')[0]:.2f} and x "
                    f"{sc[-1] / _m(h, 'sigma_t_MPa')[-1]:.2f}); first cracks (median r/R of the "
                    f"first 5) curved {_o(oc[0])} and {_o(oc[-1])}, flat {_o(oh[0])} and "
                    f"{_o(oh[-1])}")
        f.append({"n": "1c", "claim": "Findings 1 and 8 (headline) with the Brazilian between "
                  "curved ISRM jaws instead of the reference's flat platens",
                  "got": got, "ok": None if None in (rc[0], rc[-1]) else
                  (0.18 <= rc[0] <= 0.32 and rc[-1] <= 0.10),
                  "rule": "plain-disk ratio in [0.18, 0.32] and clumped ratio <= 0.10, as 1 and 8"})
    # 2 friction
    s = study("friction")
    if s:
        dl, dr = _rel(_lat(s)[0], _lat(s)[-1]), _rel(_m(s, "ratio_t_c")[0], _m(s, "ratio_t_c")[-1])
        ok = None if dl is None or dr is None else (dl < 0 and abs(dr) < UNCHANGED)
        f.append({"n": 2, "claim": "Contact friction 0 -> 0.9: lateral strain falls slightly, "
                  "sigma_t/sigma_c unchanged",
                  "got": f"lateral strain {_pct(dl)}, ratio {_pct(dr)} "
                  f"(ratio {_fmt_series(s, 'ratio_t_c', '.3f')}; |lateral strain| "
                  f"{_fmt_series(s, 'lateral_strain_80', '.2e', True)})",
                  "ok": ok, "rule": f"lateral strain change < 0; |ratio change| < {UNCHANGED:.0%}"})
    # 3 stiffness ratio
    s = study("stiffness_ratio")
    if s:
        dl, dr = _rel(_lat(s)[0], _lat(s)[-1]), _rel(_m(s, "ratio_t_c")[0], _m(s, "ratio_t_c")[-1])
        ok = None if dl is None or dr is None else (dl > MARKED and abs(dr) < UNCHANGED)
        f.append({"n": 3, "claim": "Stiffness ratio kn/ks 1 -> 10: lateral strain rises markedly, "
                  "sigma_t/sigma_c nearly unchanged",
                  "got": f"lateral strain {_pct(dl)}, ratio {_pct(dr)} "
                  f"(ratio {_fmt_series(s, 'ratio_t_c', '.3f')}; |lateral strain| "
                  f"{_fmt_series(s, 'lateral_strain_80', '.2e', True)})",
                  "ok": ok, "rule": f"lateral strain change > +{MARKED:.0%}; |ratio change| < "
                  f"{UNCHANGED:.0%}"})
    # 4 strength ratio
    s = study("strength_ratio")
    if s:
        lat = _lat(s)
        vals = [float(v) for v in s["values"]]
        k10 = min(range(len(vals)), key=lambda i: abs(vals[i] - 10.0))
        up, flat = _rel(lat[0], lat[k10]), _rel(lat[k10], lat[-1])
        dr = _rel(_m(s, "ratio_t_c")[0], _m(s, "ratio_t_c")[-1])
        ok = None if None in (up, flat, dr) else (up > 0 and abs(flat) < abs(up) and
                                                  abs(dr) < UNCHANGED)
        f.append({"n": 4, "claim": "Bond strength ratio tau_c/sigma_c 1 -> 30: lateral strain "
                  "rises up to about 10, then flat; sigma_t/sigma_c unchanged",
                  "got": f"lateral strain 1 -> {vals[k10]:g}: {_pct(up)}, {vals[k10]:g} -> "
                  f"{vals[-1]:g}: {_pct(flat)}; ratio {_pct(dr)} (ratio "
                  f"{_fmt_series(s, 'ratio_t_c', '.3f')})",
                  "ok": ok, "rule": "rise to ~10 > 0 and larger than the change beyond; "
                  f"|ratio change| < {UNCHANGED:.0%}"})
    # 5 particle size
    s = study("particle_size")
    if s:
        # values are Rmin ascending: smaller particles = first value
        dr = _rel(_m(s, "ratio_t_c")[-1], _m(s, "ratio_t_c")[0])
        dl = _rel(_lat(s)[-1], _lat(s)[0])
        ok = None if dr is None or dl is None else (dr < -TREND and dl < -TREND)
        f.append({"n": 5, "claim": "Smaller particles lower sigma_t/sigma_c and the dilation",
                  "got": f"from the largest to the smallest Rmin: ratio {_pct(dr)}, lateral strain "
                  f"{_pct(dl)} (ratio {_fmt_series(s, 'ratio_t_c', '.3f')}; |lateral strain| "
                  f"{_fmt_series(s, 'lateral_strain_80', '.2e', True)})",
                  "ok": ok, "rule": f"both fall by more than {TREND:.0%} from the largest to "
                  "the smallest particles"})
    # 6 clusters
    s = study("cluster_size")
    if s:
        r = _m(s, "ratio_t_c")
        dl = _rel(_lat(s)[0], _lat(s)[-1])
        ok = None if r[-1] is None or dl is None else (dl > 0 and r[-1] < r[0] and
                                                       0.08 <= r[-1] <= 0.17)
        f.append({"n": 6, "claim": "Larger clusters raise the dilation and bring sigma_t/sigma_c "
                  "down to about 0.10-0.15",
                  "got": f"lateral strain {_pct(dl)}; ratio {_fmt_series(s, 'ratio_t_c', '.3f')}",
                  "ok": ok, "rule": "lateral strain rises; ratio falls to [0.08, 0.17] at the "
                  "largest cluster size"})
    # 6g clusters as the reference built them
    g = _grains(par, "cluster_grains", "cluster")
    if g:
        ok = g["fl"] > 1.0 and g["ratio"][-1] < g["ratio"][0] and 0.08 <= g["ratio"][-1] <= 0.17
        f.append({"n": "6g", "claim": "Finding 6 with the clusters built as the reference built "
                  "them (a cap on the disks per cluster, smaller disks: the mean group diameter "
                  "of the plain disks)",
                  "got": f"sigma_t/sigma_c ± standard error {g['per']}; largest clusters vs "
                  f"plain disks: lateral strain x {g['fl']:.2f}, sigma_c x {g['fc']:.2f}, "
                  f"sigma_t x {g['ft']:.2f}",
                  "ok": ok, "rule": "as 6: lateral strain rises; ratio falls to [0.08, 0.17] at "
                  "the largest clusters"})
    # 7 rotations fixed
    s = study("rotation_fixed")
    if s:
        sc = _m(s, "sigma_c_MPa")
        fac = None if None in sc else sc[-1] / sc[0]
        ok = None if fac is None else fac >= 3.0
        f.append({"n": 7, "claim": "Fixing all particle rotations raises the peak strength by "
                  "about an order of magnitude",
                  "got": f"sigma_c {_fmt_series(s, 'sigma_c_MPa', '.1f')} MPa: x "
                  f"{'n/a' if fac is None else f'{fac:.1f}'}",
                  "ok": ok, "rule": "sigma_c(fixed)/sigma_c(free) >= 3 (an order of "
                  "magnitude within a factor 3)"})
    # 7b the same at the calibrated clumped micro-parameters (the plain-disk twins of the
    # ldb-clumped specimens, rotations free and fixed)
    p0, p1 = study("ldb_clumped_plain"), study("ldb_clumped_plain_norotate")
    if p0 and p1:
        a, b = _m(p0, "sigma_c_MPa")[0], _m(p1, "sigma_c_MPa")[0]
        fac = None if None in (a, b) else b / a
        f.append({"n": "7b", "claim": "Finding 7 at the calibrated clumped set's micro-parameters "
                  "(plain disks, ldb-clumped without clumps)",
                  "got": f"sigma_c free {a:.1f} ± {_sd(p0, 'sigma_c_MPa')[0]:.1f} ({p0['seeds']} "
                  f"seeds), fixed {b:.1f} ± {_sd(p1, 'sigma_c_MPa')[0]:.1f} MPa ({p1['seeds']} "
                  f"seeds): x {'n/a' if fac is None else f'{fac:.1f}'}",
                  "ok": None if fac is None else fac >= 3.0,
                  "rule": "sigma_c(fixed)/sigma_c(free) >= 3, as 7"})
    # 8 clumps: the trend from clump_size; the headline (ratio at the largest clumps, the
    # factors over plain disks) from clump_headline when it was run (more seeds, the same
    # two end points)
    s, h = study("clump_size"), study("clump_headline")
    if s or h:
        hs = h or s
        sc, stt, r = _m(hs, "sigma_c_MPa"), _m(hs, "sigma_t_MPa"), _m(hs, "ratio_t_c")
        lat = _lat(hs)
        ok = None
        got = f"ratio {_fmt_series(s, 'ratio_t_c', '.3f')}" if s else ""
        if h:
            got += ("; " if got else "") + (
                f"headline ({h['seeds']} seeds): ratio {_fmt_series(h, 'ratio_t_c', '.3f')}")
        if None not in (sc[0], sc[-1], stt[0], stt[-1], lat[0], lat[-1]):
            fc, ft, fl = sc[-1] / sc[0], stt[-1] / stt[0], lat[-1] / lat[0]
            got += (f"; largest clumps vs plain disks: sigma_c x {fc:.1f}, sigma_t x {ft:.1f}, "
                    f"lateral strain x {fl:.1f}")
            ok = r[-1] <= 0.10 and fc > ft and fl > 1.0
        f.append({"n": 8, "claim": "Larger clumps: dilation up about tenfold, sigma_t/sigma_c down "
                  "to about 0.07 (headline: <= 0.10 at the largest size); sigma_c up > 20-fold, "
                  "sigma_t only 2-3-fold",
                  "got": got, "ok": ok,
                  "rule": "ratio <= 0.10 at the largest clumps; sigma_c rises more than sigma_t; "
                  "lateral strain rises (the factors are reported against 10, 20 and 2-3)"})
    # 8g clumps as the reference built them: the headline ratio with its standard error
    g = _grains(par, "clump_grains", "clump")
    if g:
        ok = g["ratio"][-1] <= 0.10 and g["fc"] > g["ft"] and g["fl"] > 1.0
        f.append({"n": "8g", "claim": "Finding 8 with the clumps built as the reference built "
                  "them (a cap on the disks per clump, smaller disks: the mean group diameter "
                  "of the plain disks): sigma_t/sigma_c about 0.07, sigma_c > 20-fold, "
                  "sigma_t 2-3-fold, dilation about tenfold",
                  "got": f"sigma_t/sigma_c ± standard error {g['per']}; largest clumps vs plain "
                  f"disks: sigma_c x {g['fc']:.2f}, sigma_t x {g['ft']:.2f}, lateral strain x "
                  f"{g['fl']:.2f}",
                  "ok": ok, "rule": "as 8: ratio <= 0.10 at the largest clumps; sigma_c rises "
                  "more than sigma_t; lateral strain rises (the factors reported against 20, "
                  "2-3 and 10)"})
    # 8b the same comparison at the calibrated clumped micro-parameters: the ldb-clumped
    # ensemble against its own specimens' plain-disk twins (ldb_clumped_plain: no clumps)
    p = study("ldb_clumped_plain")
    if p and ldb:
        sc0, st0 = _m(p, "sigma_c_MPa")[0], _m(p, "sigma_t_MPa")[0]
        sc1 = ldb.get("sigma_c_MPa", {}).get("mean")
        st1 = ldb.get("sigma_t_MPa", {}).get("mean")
        la0, la1 = _lat(p)[0], ldb.get("lateral_strain_80", {}).get("mean")
        ok, got = None, "no data"
        if None not in (sc0, st0, sc1, st1, la0, la1):
            fc, ft, fl = sc1 / sc0, st1 / st0, abs(la1) / la0
            r0, r1 = st0 / sc0, st1 / sc1
            got = (f"ldb-clumped micro-parameters, {p['seeds']} seeds each: plain disks sigma_c "
                   f"{sc0:.1f} ± {_sd(p, 'sigma_c_MPa')[0]:.1f}, sigma_t {st0:.2f} ± "
                   f"{_sd(p, 'sigma_t_MPa')[0]:.2f} MPa (ratio of means {r0:.3f}); clumped "
                   f"sigma_c {sc1:.1f}, sigma_t {st1:.2f} MPa (ratio of means {r1:.3f}): sigma_c "
                   f"x {fc:.1f}, sigma_t x {ft:.1f}, lateral strain at 80 % x {fl:.1f}")
            ok = r1 <= 0.10 and 1.5 <= ft <= 4.0 and fc >= 10.0 and fl >= 3.0
        f.append({"n": "8b", "claim": "Finding 8 read at the calibrated clumped set: clumps against "
                  "plain disks with the same micro-parameters (dilation about tenfold, sigma_c "
                  "> 20-fold, sigma_t 2-3-fold, ratio about 0.07)",
                  "got": got, "ok": ok,
                  "rule": "clumped ratio <= 0.10; sigma_t x 1.5-4; sigma_c x >= 10 and lateral "
                  "strain x >= 3 (the reference's 20 and 10 within a factor 2 and 3)"})
    # 9 clumped envelope (calibration ensemble)
    if ldb:
        nl = ldb.get("envelope_pooled", {}).get("nonlinearity", {})
        lo = ldb.get("phi_low_deg", {}).get("mean")
        hi = ldb.get("phi_high_deg", {}).get("mean")
        ok, got = None, "no envelope in the calibration ensemble"
        if lo is not None and hi is not None:
            ok = bool(ldb.get("envelope_nonlinear")) and lo > 45.0
            got = (f"ldb-clumped ensemble ({ldb.get('seeds')} seeds, sigma3 "
                   f"{', '.join(f'{v:g}' for v in nl.get('levels', []))} MPa): secant phi "
                   f"{lo:.1f} deg at low and {hi:.1f} deg at high confinement, non-linear "
                   f"{ldb.get('envelope_nonlinear')}")
        f.append({"n": 9, "claim": "With clumps the peak envelope is non-linear and the friction "
                  "angle realistic (> 45 deg at low confinement)", "got": got, "ok": ok,
                  "rule": "non-linear (secant phi falls by > 2 deg) and phi_low > 45 deg"})
    for x in f:
        x["verdict"] = _verdict(x["ok"])
    return f




def write(par_path, ldb_path, out_md, sweep_seconds=None, notes=None):
    par_path = Path(par_path)
    if not par_path.exists():
        raise ToolError(f"'{par_path}' not found (run tools/rockdem sweep ... --collect it)")
    par = _read_json(par_path, "a parametric summary")
    if not isinstance(par, dict) or not isinstance(par.get("studies"), dict) or \
            not par["studies"]:
        raise ToolError(f"'{par_path}' holds no studies (expected {{\"studies\": {{...}}}}, as "
                        "tools/rockdem sweep --collect writes)")
    if ldb_path and not Path(ldb_path).exists():
        raise ToolError(f"'{ldb_path}' not found (the ldb calibration summary)")
    ldb = _read_json(ldb_path, "a calibration summary") if ldb_path else None
    fs = evaluate(par, ldb)
    from .report import findings_markdown
    text = findings_markdown(par, fs, sweep_seconds)
    if notes:
        text += "\n" + Path(notes).read_text()
    Path(out_md).parent.mkdir(parents=True, exist_ok=True)
    Path(out_md).write_text(text)
    return fs


def _read_json(path, what):
    try:
        return json.loads(Path(path).read_text())
    except ValueError as e:
        raise ToolError(f"'{path}' is not {what} (not valid JSON: {e})") from None
