#!/usr/bin/env python3
"""Measures the S&C benchmark crossing '56E1-R245-1:9.25' (profiles/measured/uk_crossing.slcs,
CONTACT testbank) for frogbench's 1:9.25 56E1 design (profiles/crossings/ref_1in9_25_56e1_bspline.toml)
and compares its plain-rail slice with the 56E1 head of profiles/rails/rail_arcs.txt.

The slices are in metres, z down, y = 0 near the rail centre, gauge side at -y. Here everything
is in mm with z up and z = 0 the nominal rail top (the plain rail's top, as in the files), so the
gauge line (14 mm below the top) is z = -14.

    measure.py            the rail fit, the per-slice table and the summary
    measure.py --summary  the rail fit and the summary only

What it prints:
- the 56E1 head against the plain-rail slice Crossing_1 (upright, 1:40, 1:20; RMS distance of the
  slice points above z = -14 mm to the head contour, both placed by frogbench's rule: highest
  point z = 0, gauge point y = 0), and the best rigid fit (shift and tilt free);
- per slice: nose top, the nose's two edges on the gauge line, its width there, wing top, wing
  edge, flangeway;
- the theoretical point TP: the nose's width on the gauge line against x, fitted by a straight
  line over the slices where the nose top is at least 5 mm above the gauge line and extrapolated
  to zero width, with its standard error and its spread over fit ranges and levels;
- the crossing angle (right-angle measure and centre-line measure), the knuckle, the
  flangeway, the nose tip, the x of full nose height and the nose width there, and the wing
  raise at the design's control sections.

Python 3 with numpy.
"""

import math
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "../.."))
SLCS = os.path.join(REPO, "profiles/measured/uk_crossing.slcs")
ARCS = os.path.join(REPO, "profiles/rails/rail_arcs.txt")
GAUGE = -14.0  # gauge line, mm (14 mm below the nominal top)


def read_slices():
    """[(x_mm, slice number, points (n, 2) as (y, z up) in mm)] in the file's order."""
    out = []
    folder = os.path.dirname(SLCS)
    for line in open(SLCS):
        m = re.match(r"\s*(-?[\d.]+)\s+'(uk_crossing/Crossing_(\d+)\.txt)'", line)
        if m:
            a = np.loadtxt(os.path.join(folder, m.group(2))) * 1000.0
            a[:, 1] *= -1.0
            out.append((float(m.group(1)) * 1000.0, int(m.group(3)), a))
    return out


def head_contour(name, ds=0.05):
    """The upright head `name` of rail_arcs.txt, both halves, gauge side (x < 0) first, mm."""
    text = open(ARCS).read()
    m = re.search(r"^==== " + name + r"\b.*?\n((?:  (?:ARC|LINE).*\n)+)", text, re.M)
    rows = m.group(1).splitlines()[:-1]  # the underside line never carries a wheel
    half = [np.array([[0.0, 0.0]])]
    for row in rows:
        v = [float(t) for t in re.findall(r"-?\d+\.\d+", row)]
        if row.strip().startswith("ARC"):
            r, c, p, q = v[0], v[1:3], v[3:5], v[5:7]
            a0 = math.atan2(p[1] - c[1], p[0] - c[0])
            a1 = math.atan2(q[1] - c[1], q[0] - c[0])
            while a1 - a0 > math.pi:
                a1 -= 2 * math.pi
            while a1 - a0 < -math.pi:
                a1 += 2 * math.pi
            n = max(2, int(abs(a1 - a0) * r / ds))
            t = np.linspace(a0, a1, n)[1:]
            half.append(np.c_[c[0] + r * np.cos(t), c[1] + r * np.sin(t)])
        else:
            p, q = np.array(v[0:2]), np.array(v[2:4])
            n = max(2, int(np.hypot(*(q - p)) / ds))
            half.append(p + np.linspace(0, 1, n)[1:, None] * (q - p))
    half = np.vstack(half)
    return np.vstack([half[::-1], half[1:] * [-1.0, 1.0]])


def crossings(p, level):
    """Lateral positions (ascending along the polyline) where it crosses z = level."""
    y, z = p[:, 0], p[:, 1] - level
    out = []
    for i in range(len(y) - 1):
        if z[i] == 0.0:
            out.append(y[i])
        elif z[i] * z[i + 1] < 0.0:
            out.append(y[i] + (y[i + 1] - y[i]) * z[i] / (z[i] - z[i + 1]))
    return out


def distances(points, poly):
    """Distance of every point to the polyline, mm."""
    a, b = poly[:-1], poly[1:]
    ab = b - a
    l2 = (ab**2).sum(1)
    ap = points[:, None, :] - a[None]
    t = np.clip((ap * ab[None]).sum(2) / l2[None], 0.0, 1.0)
    d = ap - t[..., None] * ab[None]
    return np.sqrt((d**2).sum(2)).min(1)


def tilted(p, theta):
    """Rotated by theta (rad, positive: the field side up, the rail leaning to the gauge side)."""
    c, s = math.cos(theta), math.sin(theta)
    return p @ np.array([[c, s], [-s, c]])


def frogbench_placed(p):
    """Shifted to frogbench's rail placement: highest point z = 0, gauge point y = 0."""
    p = p - [0.0, p[:, 1].max()]
    return p - [crossings(p, GAUGE)[0], 0.0]


def nelder_mead(f, x0, step, iters=300):
    n = len(x0)
    s = [np.array(x0, float)] + [np.array(x0, float) + np.eye(n)[i] * step[i] for i in range(n)]
    fs = [f(v) for v in s]
    for _ in range(iters):
        o = np.argsort(fs)
        s, fs = [s[i] for i in o], [fs[i] for i in o]
        c = np.mean(s[:-1], 0)
        xr = c + (c - s[-1])
        fr = f(xr)
        if fr < fs[0]:
            xe = c + 2 * (c - s[-1])
            fe = f(xe)
            s[-1], fs[-1] = (xe, fe) if fe < fr else (xr, fr)
        elif fr < fs[-2]:
            s[-1], fs[-1] = xr, fr
        else:
            xc = c + 0.5 * (s[-1] - c)
            fc = f(xc)
            if fc < fs[-1]:
                s[-1], fs[-1] = xc, fc
            else:
                s = [s[0] + 0.5 * (v - s[0]) for v in s]
                fs = [f(v) for v in s]
    i = int(np.argmin(fs))
    return s[i], fs[i]


def rail_fit(slices):
    head = head_contour("56E1")
    plain = slices[0][2]
    print("56E1 (rail_arcs.txt) against the plain-rail slice Crossing_1 (x = %.0f mm)" % slices[0][0])
    m = frogbench_placed(plain)
    sel = m[m[:, 1] >= GAUGE]
    for label, n in [("upright", 0.0), ("1:40", 40.0), ("1:20", 20.0)]:
        th = math.atan(1.0 / n) if n else 0.0
        d = distances(sel, frogbench_placed(tilted(head, th)))
        print(
            f"  {label:8s} frogbench placement: RMS {math.sqrt((d**2).mean()):.4f} mm, "
            f"largest {d.max():.4f} mm ({len(sel)} points above z = -14 mm)"
        )
    raw = plain[plain[:, 1] >= plain[:, 1].max() + GAUGE]

    def rms(v):
        return math.sqrt((distances(raw, tilted(head, v[0]) + [v[1], v[2]]) ** 2).mean())

    v, r = nelder_mead(rms, [0.0, 0.0, 0.0], [0.01, 0.5, 0.5])
    incl = f"1:{1.0 / abs(math.tan(v[0])):.0f}" if v[0] else "0"
    print(
        f"  best rigid fit: tilt {v[0] * 1e3:+.4f} mrad ({incl}), head centre line at "
        f"y = {v[1]:+.4f} mm, dz {v[2]:+.4f} mm: RMS {r:.4f} mm"
    )


def measure(slices):
    """Per-slice measurements as dicts (mm)."""
    rows = []
    for x, k, p in slices:
        z = p[:, 1]
        lm = np.maximum.accumulate(z)
        rm = np.maximum.accumulate(z[::-1])[::-1]
        depth = np.minimum(lm, rm) - z
        g = int(np.argmax(depth))
        row = dict(x=x, k=k)
        if depth[g] > 10.0:  # nose rail, flangeway and wing rail: split at the groove bottom
            nose, wing = p[: g + 1], p[g:]
            cn, cw = crossings(nose, GAUGE), crossings(wing, GAUGE)
            row["nose_top"] = nose[:, 1].max()
            row["wing_top"] = wing[:, 1].max()
            row["wing_edge"] = cw[0] if cw else None
            # frogbench places a raised wing rail by its own gauge point, 14 mm below its top
            cg = crossings(wing, row["wing_top"] + GAUGE)
            row["wing_gauge_point"] = cg[0] if cg else None
            if len(cn) >= 2:
                row["nose_gauge"], row["nose_field"] = cn[0], cn[-1]
        else:  # one rail: before the nose the wing rail, after it the nose
            c = crossings(p, GAUGE)
            row["top"] = z.max()
            row["edge"] = c[0]
            row["field"] = c[-1] if len(c) > 1 else None
            row["own_gauge_point"] = crossings(p, z.max() + GAUGE)[0]
        rows.append(row)
    return rows


def fit_line(x, y):
    """Least squares y = a + b x: a, b, their covariance matrix, residual SD."""
    A = np.c_[np.ones_like(x), x]
    coef, res, _, _ = np.linalg.lstsq(A, y, rcond=None)
    r = y - A @ coef
    s2 = (r**2).sum() / max(len(x) - 2, 1)
    cov = s2 * np.linalg.inv(A.T @ A)
    return coef[0], coef[1], cov, math.sqrt(s2)


def zero_width_x(rows, level=GAUGE, min_rise=5.0, lo=-1e9, hi=1e9):
    """TP from the nose width at `level` over the slices where the nose top is at least
    `min_rise` mm above the gauge line: x of zero width, its standard error, slope, residual SD,
    number of slices."""
    xs, ws = [], []
    for r in rows:
        if "nose_top" in r and r["nose_top"] >= GAUGE + min_rise and lo <= r["x"] <= hi:
            c = [v for v in [r.get("nose_gauge"), r.get("nose_field")] if v is not None]
            if len(c) == 2 and level == GAUGE:
                xs.append(r["x"]), ws.append(c[1] - c[0])
    xs, ws = np.array(xs), np.array(ws)
    a, b, cov, sd = fit_line(xs, ws)
    x0 = -a / b
    # delta method for x0 = -a/b
    g = np.array([-1.0 / b, a / b**2])
    se = math.sqrt(g @ cov @ g)
    return x0, se, b, sd, len(xs), xs.min(), xs.max()


def width_at(rows, level, min_rise, slices):
    """As zero_width_x but measuring the width at another level (mm, z up)."""
    xs, ws = [], []
    for r, (_, _, p) in zip(rows, slices):
        if "nose_top" in r and r["nose_top"] >= level + min_rise:
            z = p[:, 1]
            lm = np.maximum.accumulate(z)
            rm = np.maximum.accumulate(z[::-1])[::-1]
            gi = int(np.argmax(np.minimum(lm, rm) - z))
            c = crossings(p[: gi + 1], level)
            if len(c) >= 2:
                xs.append(r["x"]), ws.append(c[-1] - c[0])
    xs, ws = np.array(xs), np.array(ws)
    a, b, _, _ = fit_line(xs, ws)
    return -a / b, b


def interp_x(xa, ya, xb, yb, y):
    return xa + (xb - xa) * (y - ya) / (yb - ya)


def summary(rows, slices):
    print("\nTheoretical point TP (nose width on the gauge line, z = -14 mm, extrapolated to 0)")
    x0, se, b, sd, n, xlo, xhi = zero_width_x(rows)
    print(
        f"  {n} slices x = {xlo:.1f} .. {xhi:.1f} mm (nose top >= 5 mm above the gauge line): "
        f"width = {b:.6f} (x {-x0:+.2f}) mm, residual SD {sd * 1e3:.1f} um; "
        f"TP at x = {x0:.3f} +- {se:.3f} mm (standard error)"
    )
    spread = []
    for lo, hi, label in [(0, 600, "first half"), (600, 1e9, "second half")]:
        v = zero_width_x(rows, lo=lo, hi=hi)
        spread.append(v[0])
        print(f"  {label:11s} (x {v[5]:.0f} .. {v[6]:.0f} mm, {v[4]} slices): TP at {v[0]:.2f} mm, slope 1:{1 / v[2]:.4f}")
    for rise in [2.0, 10.0]:
        v = zero_width_x(rows, min_rise=rise)
        spread.append(v[0])
        print(f"  nose top >= {rise:.0f} mm above the gauge line ({v[4]} slices): TP at {v[0]:.2f} mm")
    for level in [-13.0, -15.0]:
        v = width_at(rows, level, 5.0, slices)
        print(
            f"  width at z = {level:.0f} mm instead: zero at {v[0]:.2f} mm (the flank's lean moves it by "
            f"{v[0] - x0:+.2f} mm per mm of depth)"
        )
    print(f"  spread of TP over fit ranges and nose-top thresholds: {min(spread):.2f} .. {max(spread):.2f} mm")
    ram = 1.0 / b
    clm = 1.0 / (2.0 * math.tan(math.atan(b) / 2.0))
    print(f"  nose V: 1:{ram:.4f} right-angle measure = 1:{clm:.4f} centre-line measure")
    print(f"  1:9.25 centre-line measure is 1:{(18.5**2 - 1) / 37:.4f} right-angle measure")

    # wing edge lines
    ww = [(r["x"], r["wing_edge"]) for r in rows if r.get("wing_edge") is not None]
    xw, yw = np.array(ww).T
    a, bw, _, sdw = fit_line(xw, yw)
    print(f"\nWing rail edge on the gauge line beside the nose: y = {a:.3f} + x / {1 / bw:.4f} mm (SD {sdw * 1e3:.1f} um)")
    throat = [(r["x"], r["edge"]) for r in rows if "edge" in r and -470 < r["x"] < -60]
    xt, yt = np.array(throat).T
    at, bt, _, sdt = fit_line(xt, yt)
    through = np.median([r["nose_gauge"] for r in rows if "nose_gauge" in r])
    xk = (through - at) / bt
    print(f"  in the throat: y = {at:.3f} + x / {1 / bt:.3f} mm (SD {sdt * 1e3:.1f} um, {len(xt)} slices)")
    print(f"  through-route gauge line (the nose's gauge-side edge): y = {through:.3f} mm")
    print(f"  knuckle (throat line meets the through gauge line): x = {xk:.1f} mm, {xk - x0:.1f} mm from TP")
    xc = (a - at) / (bt - bw)
    print(f"  throat line meets the wing line at x = {xc:.1f} mm ({xc - x0:+.1f} mm from TP)")
    fw = [r["wing_edge"] - r["nose_field"] for r in rows if r.get("wing_edge") is not None and "nose_field" in r and r["nose_top"] >= GAUGE + 5]
    print(f"  flangeway (wing edge - nose field edge, {len(fw)} slices): {np.mean(fw):.3f} mm (range {min(fw):.3f} .. {max(fw):.3f})")
    print(f"  flangeway at TP (wing throat line - through gauge line): {at + bt * x0 - through:.3f} mm")
    fo = [r["wing_gauge_point"] - r["nose_field"] for r in rows if r.get("wing_gauge_point") is not None and "nose_field" in r and r["nose_top"] >= GAUGE + 5 and r["wing_top"] > 3.35 - 0.01]
    print(
        f"  flangeway to the raised wing rail's own gauge point (14 mm below its top; {len(fo)} slices "
        f"where the wing top is 3.35 mm): {np.mean(fo):.3f} mm (range {min(fo):.3f} .. {max(fo):.3f})"
    )
    throat = [(r["x"], r["own_gauge_point"]) for r in rows if "edge" in r and -470 < r["x"] < -60]
    xt, yt = np.array(throat).T
    at2, bt2, _, _ = fit_line(xt, yt)
    xk2 = (through - at2) / bt2
    print(
        f"  the same in the throat: y = {at2:.3f} + x / {1 / bt2:.3f} mm; knuckle at x = {xk2:.1f} mm "
        f"({xk2 - x0:.1f} mm from TP); at TP {at2 + bt2 * x0 - through:.3f} mm from the through gauge line"
    )

    print("\nNose tip and height")
    first = next(i for i, r in enumerate(rows) if "nose_top" in r)
    rp, rn = rows[first - 1], rows[first]
    print(
        f"  no nose at x = {rp['x']:.2f} mm; the nose's first slice x = {rn['x']:.2f} mm "
        f"({rn['x'] - x0:.1f} mm from TP): top {rn['nose_top']:.2f} mm, V there {(rn['x'] - x0) * b:.1f} mm wide"
    )
    nose = [r for r in rows if "nose_top" in r]
    for i in range(len(nose) - 1):
        if nose[i]["nose_top"] < GAUGE <= nose[i + 1]["nose_top"]:
            xg = interp_x(nose[i]["x"], nose[i]["nose_top"], nose[i + 1]["x"], nose[i + 1]["nose_top"], GAUGE)
            print(f"  nose top reaches the gauge line at x = {xg:.1f} mm ({xg - x0:.1f} mm from TP)")
        if nose[i]["nose_top"] < 0.0 <= nose[i + 1]["nose_top"]:
            xf = interp_x(nose[i]["x"], nose[i]["nose_top"], nose[i + 1]["x"], nose[i + 1]["nose_top"], 0.0)
            wf = (xf - x0) * b
            print(
                f"  full height (nose top at the nominal top z = 0) at x = {xf:.1f} mm "
                f"({xf - x0:.1f} mm from TP; slices {nose[i]['x']:.1f} and {nose[i + 1]['x']:.1f}), "
                f"nose {wf:.2f} mm wide there (= {(xf - x0) / 69.85:.3f} x 69.85 mm head width)"
            )
    after = [r for r in rows if "nose_top" in r or ("top" in r and r["x"] > rn["x"])]
    hi = max(after, key=lambda r: r.get("nose_top", r.get("top")))
    print(f"  highest nose top {hi.get('nose_top', hi.get('top')):.2f} mm at x = {hi['x']:.1f} mm")
    return x0, b


def wing_raise_at(rows, x):
    pts = [(r["x"], r.get("wing_top", r.get("top"))) for r in rows if "wing_top" in r or ("top" in r and r["x"] < 120)]
    xs, zs = np.array(pts).T
    return float(np.interp(x, xs, zs))


def nose_top_at(rows, x):
    pts = [(r["x"], r["nose_top"]) for r in rows if "nose_top" in r]
    xs, zs = np.array(pts).T
    return float(np.interp(x, xs, zs)) if xs[0] <= x <= xs[-1] else None


def main():
    slices = read_slices()
    rail_fit(slices)
    rows = measure(slices)
    if "--summary" not in sys.argv:
        print("\n   k       x   nose_top  gauge_edge  field_edge   width  wing_top  wing_edge  flangeway")
        for r in rows:
            if "nose_top" in r:
                w = r["nose_field"] - r["nose_gauge"] if "nose_field" in r else None
                fw = r["wing_edge"] - r["nose_field"] if "nose_field" in r and r["wing_edge"] is not None else None
                f = lambda v: f"{v:10.3f}" if v is not None else " " * 10
                print(f"{r['k']:4d} {r['x']:9.2f} {f(r['nose_top'])} {f(r.get('nose_gauge'))}  {f(r.get('nose_field'))} {f(w)} {f(r['wing_top'])} {f(r['wing_edge'])} {f(fw)}")
            elif -3000 < r["x"] < 3000:
                print(f"{r['k']:4d} {r['x']:9.2f}   top {r['top']:7.3f}  edge {r['edge']:9.3f}")
    x0, b = summary(rows, slices)
    alpha = 1.0 / b
    print("\nAt the design's control sections (x from TP; benchmark x = x_TP + x)")
    for name, mult in [("I", 0), ("II", 10), ("III", 20), ("V", 40), ("IV", 69.85)]:
        xd = mult * alpha
        xb = x0 + xd
        nt = nose_top_at(rows, xb)
        nts = f"{nt + 14.0:6.2f}" if nt is not None else "  none"
        print(
            f"  {name:3s} {mult:6.2f} alpha = {xd:7.1f} mm (benchmark x {xb:7.1f}): wing top {wing_raise_at(rows, xb):5.2f} mm, "
            f"nose top {nts} mm above the gauge line"
        )


if __name__ == "__main__":
    main()
