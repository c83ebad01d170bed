#!/usr/bin/env python3
"""CONTACT fixtures of the S1002 wheel on the S&C benchmark crossing (profiles/measured/
uk_crossing.slcs, 56E1 1:9.25), with an independent check of CONTACT's rail surface.

Writes the CONTACT inputs of docs/reference/contact/uk/, runs CONTACT one case at a time,
trims the outputs as make_fixtures.py does and writes docs/reference/contact/uk_cases.csv (one
row per case and contact patch). For every case it also computes the undeformed vertical gap
between the wheel and the rail from the slice files themselves (each neighbouring slice alone
and their linear blend at fixed lateral position) and compares it with the gap CONTACT's
result implies (README.md in this folder: "The S&C benchmark crossing").

Python 3 standard library only. Usage (from anywhere):

    make_uk_fixtures.py --contact /path/to/contact_linux64 [--repo REPO] [--only NAME,...]
                        [--keep DIR [--reuse]]

"""

import argparse
import csv
import math
import os
import re
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_fixtures as mf  # noqa: E402  (constants, output parsing and trimming)

OUT_DIR = "docs/reference/contact/uk"
TABLE = "docs/reference/contact/uk_cases.csv"
RAIL = "profiles/measured/uk_crossing.slcs"
WHEEL = mf.WHEEL
# The benchmark's slice set is in metres with z down and y = 0 on the rail centre: SCALE 1000
# (profile y, z; the .slcs scales its own x positions), MIRRORZ -1 (no mirroring: z down is
# CONTACT's convention), RAILY0 = 750 mm = the track y of the wheel's tape circle at Y = 0
# (FBDIST/2 - FBPOS), as in CONTACT's testbank input mbench_brute.inp: Y is the wheel's
# lateral position over the rail centre, positive to the field side.
RAILY0 = 750.0
LOAD_N = 90000.0
DX, DS = 0.20, 0.05  # element sizes, mm (README: grid)

# Cases: (x mm along the slice set, lateral shift Y of the wheelset mm, positive to the field
# side). The wing rail alone at -300 and -150 mm; the transfer around 250 mm (with Y = 0 the
# gaps of wing and nose are equal there; the nose's gauge corner, rising, takes the flange
# root); the nose alone from 275 mm. 0, 125, 950, 1000 and 1100 mm are kept where CONTACT's
# surface departs from the slices (README.md), to document it.
POSITIONS = [-300, -150, 250, 300, 400, 600, 800, 900, 1300, 225, 275, 0, 125, 950, 1000, 1100]
SHIFTS = {-300: (-3.0, 3.0), 250: (-3.0, 3.0), 400: (-3.0, 3.0), 800: (-3.0, 3.0)}

TOL_GAP = 0.05  # mm: CONTACT's surface "matches the slices" when its gap is within this
WINDOW = 3.0  # mm either side of a patch's lateral extent where the slices' gap is sought


def case_name(x, y):
    return f"uk_x{x}_y0" if y == 0 else f"uk_x{x}_y{y:+g}"


# Cases on a coarser grid (factor on DX and DS): the wide patch of the wheel's tread on the
# wing's top at Y = -3 mm did not finish in 150 s on the standard grid nor on a 1.5x coarser
# one at the machine's load (README: timing).
GRID_FACTOR = {"uk_x-300_y-3": 2.0}


def cases():
    """(name, x mm, Y mm, grid factor)."""
    c = []
    for x in sorted(POSITIONS):
        for y in (0.0,) + tuple(SHIFTS.get(x, ())):
            n = case_name(x, y)
            c.append((n, x, y, GRID_FACTOR.get(n, 1.0)))
    return c


def inp_text(name, x, yws, dx=DX, ds=DS):
    rel = os.path.relpath(RAIL, OUT_DIR)
    whl = os.path.relpath(WHEEL, OUT_DIR)
    return f"""% frogbench contact fixture '{name}': S1002 wheel on the S&C benchmark crossing
% (uk_crossing.slcs, 56E1 1:9.25) at x = {x} mm, Y = {yws} mm, vertical load 90 kN,
% E = 210 GPa, nu = 0.3 (both bodies). Written by tools/contact-fixtures/make_uk_fixtures.py.

  1 MODULE
 1200100    C-P-B-T-N-F-S   CONFIG, PVTIME, BOUND,  TANG,   NORM,   FORCE,  STRESS
 0052033    V-L-D-C-M-Z-E   VARFRC, FRCLAW, DISCNS, INFLCF, MATER,  ZTRACK, EWHEEL
 0001321    H-G-I-A-O-W-R     HEAT, GAUSEI, IESTIM, MATFIL, OUTPUT, FLOW,   RETURN
    999     100    30    1     1e-5  400000  MAXGS , MAXIN , MAXNR , MAXOUT, EPS, NPOT_MAX
  {mf.MU:.3f}   {mf.MU:.3f}                                 FSTAT, FKIN
  {mf.NU:.3f}   {mf.NU:.3f}   {mf.G_MPA:.4f}  {mf.G_MPA:.4f}      POISS 1,2,  GG 1,2
  {dx:.4f}   {ds:.4f}   1.000   90d   8.0   4.0    DX, DS, DQREL, A_SEP, D_SEP, D_COMB
   -1.0   {RAILY0:.3f}   0.000   0.000                 GAUGHT, RAILY0, RAILZ0, CANT
  '{rel}'   0   1000.0   0.0  -1   RFNAME, MIRRORY, SCALE, SMOOTH, MIRRORZ
     0.0    0.0   0.000   0.0   0.0   0.000     DY, DZ, ROLL, VY, VZ, VROLL
  {mf.FBDIST:.1f}  {mf.FBPOS:.1f}   {mf.R_NOM:.1f}                         FBDIST, FBPOS, NOMRAD
  '{whl}'   0    1.0   0.0  -1   WFNAME, MIRRORY, SCALE, SMOOTH
  {x:.3f}  {yws:.4f}  {LOAD_N:.0f}.  0.0  0.0  0.0      S, Y, FZ, ROLL, YAW, PITCH
  {mf.VS:.1f}  0.0  0.0  0.0  0.0  {-mf.VS / mf.R_NOM:.10f}   VS, VY, VZ, VROLL, VYAW, VPITCH

  0 MODULE
"""


# ---------------------------------------------------------------------------------------------
# The undeformed gap from the slice files, independently of CONTACT.
#
# The wheel: the .prw points with y mirrored (CONTACT's wheel frame: tape circle at y = 0, flange
# at y < 0) and z the radius increment (flange positive), so that the wheel's lowest point over
# rail y = Y + y_w lies at z = Z_WS + z_w(y_w) (z down) and, a distance dx along the track from
# the wheel's axle, at z = Z_WS - R0 + sqrt((R0 + z_w)^2 - dx^2). The rail: each slice's top
# surface (the smallest z over every segment spanning y), split at the flangeway floor (the
# polyline's deepest points) into the nose (gauge side) and the wing (field side). Between two
# slices the rail is their linear blend at fixed y (where both have the body).

YSTEP = 0.05  # lateral grid of the gap, mm
DXS = [0.5 * k for k in range(-120, 121)]  # longitudinal offsets from the axle, mm


def read_slcs(path):
    """[(x mm, [(y mm, z mm), ...]), ...] of a metre-unit .slcs (z down)."""
    base = os.path.dirname(path)
    out = []
    for l in open(path).read().splitlines():
        m = re.match(r"^\s*(-?\d+\.\d+)\s+'([^']+)'", l)
        if not m:
            continue
        pts = []
        for q in open(os.path.join(base, m.group(2))):
            t = q.split()
            if len(t) >= 2 and re.match(r"^[-+]?\d", t[0]):
                pts.append((float(t[0]) * 1000.0, float(t[1]) * 1000.0))
        out.append((float(m.group(1)) * 1000.0, pts))
    return out


def read_prw(path):
    """Wheel points (y_w, z_w) in CONTACT's wheel frame, mm (y mirrored: the file has mirror.y)."""
    pts, on = [], False
    for l in open(path):
        s = l.strip()
        if s.startswith("point.begin"):
            on = True
            continue
        if s.startswith("point.end"):
            break
        if on and s and not s.startswith("!"):
            t = s.split()
            pts.append((-float(t[0]), float(t[1])))
    return pts


def top_on_grid(pts, y0, n, lower):
    """Envelope of a polyline on the grid y0 + i*YSTEP: the smallest z (lower=True: the rail's
    top, z down) or the largest z (the wheel's lowest points) over the segments spanning y."""
    g = [None] * n
    for (ya, za), (yb, zb) in zip(pts, pts[1:]):
        if ya > yb:
            ya, za, yb, zb = yb, zb, ya, za
        i0 = max(0, math.ceil((ya - y0) / YSTEP - 1e-9))
        i1 = min(n - 1, math.floor((yb - y0) / YSTEP + 1e-9))
        for i in range(i0, i1 + 1):
            y = y0 + i * YSTEP
            z = za if yb == ya else za + (zb - za) * (y - ya) / (yb - ya)
            if g[i] is None or (z < g[i] if lower else z > g[i]):
                g[i] = z
    return g


def split_bodies(x, pts):
    """{body: points} of one slice: nose and wing split at the flangeway floor, or one body."""
    zmax = max(p[1] for p in pts)
    if zmax > 50.0:  # nose and wing in one polyline, the flangeway floor at z = 55 mm
        deep = [i for i, p in enumerate(pts) if p[1] >= zmax - 1e-6]
        k = deep[len(deep) // 2]
        return {"nose": pts[: k + 1], "wing": pts[k:]}, pts[k][0]
    return ({"wing": pts} if x < 118.0 else {"nose": pts}), None


class SliceGap:
    def __init__(self, repo):
        self.slices = read_slcs(os.path.join(repo, RAIL))
        self.wheel = read_prw(os.path.join(repo, WHEEL))
        self.cache = {}

    def bracket(self, x):
        xs = [s[0] for s in self.slices]
        k = max(i for i, u in enumerate(xs) if u <= x)
        return k, min(k + 1, len(xs) - 1)

    def split_y(self, x):
        """Lateral position of the flangeway floor at x (linear between slices), or None."""
        k0, k1 = self.bracket(x)
        (u0, p0), (u1, p1) = self.slices[k0], self.slices[k1]
        s0, s1 = split_bodies(u0, p0)[1], split_bodies(u1, p1)[1]
        if s0 is None or s1 is None:
            return s0 if s1 is None else s1
        t = 0.0 if u1 == u0 else (x - u0) / (u1 - u0)
        return s0 + t * (s1 - s0)

    def rail_grid(self, k, y0, n):
        key = (k, y0, n)
        if key not in self.cache:
            u, pts = self.slices[k]
            bodies, _ = split_bodies(u, pts)
            self.cache[key] = {b: top_on_grid(p, y0, n, True) for b, p in bodies.items()}
        return self.cache[key]

    def rail_z(self, x, y, body):
        """Height (z down, mm) of the body's top at (x, y): the linear blend of the two slices
        around x at fixed y (the one slice that has the body there if only one has)."""
        k0, k1 = self.bracket(x)
        u0, u1 = self.slices[k0][0], self.slices[k1][0]
        t = 0.0 if u1 == u0 else (x - u0) / (u1 - u0)
        zs = []
        for k in (k0, k1):
            pts = split_bodies(*self.slices[k])[0].get(body)
            zs.append(top_on_grid(pts, y, 1, True)[0] if pts else None)
        if zs[0] is None or zs[1] is None:
            return zs[0] if zs[1] is None else zs[1]
        return zs[0] + t * (zs[1] - zs[0])

    def gaps(self, x, yws, model):
        """{body: (gap mm, dx mm, y mm, z_rail mm)}: the smallest vertical distance between the
        wheel at Z_WS = 0 and the rail body, and where (rail frame; dx from the axle). The
        smallest gap over dx at every lateral grid point is kept in self.last_profile.
        model: 'blend' (linear between the slices around x + dx), 'before' or 'after' (the
        slice just before or after x alone, as a prismatic rail)."""
        ylo = min(p[0] for p in self.wheel) + yws
        yhi = max(p[0] for p in self.wheel) + yws
        y0 = math.floor(ylo / YSTEP) * YSTEP
        n = int((yhi - y0) / YSTEP) + 1
        wz = top_on_grid([(p[0] + yws, p[1]) for p in self.wheel], y0, n, False)
        r0 = mf.R_NOM
        best, prof = {}, {}
        kb, ka = self.bracket(x)
        # A prismatic rail is nearest the wheel under the axle (dx = 0).
        for dx in DXS if model == "blend" else [0.0]:
            xx = x + dx
            if model == "blend":
                k0, k1 = self.bracket(xx)
                u0, u1 = self.slices[k0][0], self.slices[k1][0]
                t = 0.0 if u1 == u0 else (xx - u0) / (u1 - u0)
                g0, g1 = self.rail_grid(k0, y0, n), self.rail_grid(k1, y0, n)
            else:
                k0 = kb if model == "before" else ka
                t, g0 = 0.0, self.rail_grid(k0, y0, n)
                g1 = g0
            for b in set(g0) | set(g1):
                a, c = g0.get(b), g1.get(b)
                for i in range(n):
                    w = wz[i]
                    if w is None:
                        continue
                    za = a[i] if a else None
                    zc = c[i] if c else None
                    if za is None and zc is None:
                        continue
                    if za is None or zc is None:
                        # The body exists in one slice only (it begins or ends between them):
                        # take that slice where the other has no surface.
                        zr = za if zc is None else zc
                    else:
                        zr = za + t * (zc - za)
                    r = r0 + w
                    zw = -r0 + math.sqrt(r * r - dx * dx)
                    gap = zr - zw
                    col = prof.setdefault(b, [None] * n)
                    if col[i] is None or gap < col[i][0]:
                        col[i] = (gap, dx, y0 + i * YSTEP, zr)
        self.last_profile = prof
        for b, col in prof.items():
            best[b] = min(c for c in col if c is not None)
        return best

    @staticmethod
    def window_min(prof, body, ylo, yhi):
        """The smallest gap of a body over the lateral window [ylo, yhi] of a gap profile."""
        c = [g for g in prof.get(body, []) if g is not None and ylo <= g[2] <= yhi]
        return min(c) if c else None


TIMEOUT_S = int(os.environ.get("UK_TIMEOUT_S", "240"))  # a case CONTACT has not solved by then is recorded as unsolved


def run_contact(binary, work, name, text):
    """make_fixtures.run_contact with a time limit: None when CONTACT did not finish (the false
    contacts of its surface near the shape changes can make a case take many minutes)."""
    inp, out = os.path.join(work, name + ".inp"), os.path.join(work, name + ".out")
    stop = os.path.join(work, name + ".timeout")
    if mf.REUSE and os.path.exists(inp) and open(inp).read() == text:
        if os.path.exists(stop):
            return None
        if os.path.exists(out) and "TOTAL FORCES" in open(out).read():
            return mf.parse_out(out)
    if os.path.exists(stop):
        os.remove(stop)
    with open(inp, "w") as f:
        f.write(text)
    for old in os.listdir(work):
        if old.startswith(name + ".") and (old.endswith(".mat") or old.endswith(".out")):
            os.remove(os.path.join(work, old))
    try:
        p = subprocess.run([binary, "2", name], cwd=work, capture_output=True, text=True,
                           timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        open(stop, "w").write(f"not solved within {TIMEOUT_S} s\n")
        return None
    if p.returncode != 0 or not os.path.exists(out) or "ended succesfully" not in p.stdout:
        sys.exit(f"CONTACT failed on {name}:\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
    return mf.parse_out(out)


def first_touch(path):
    """CONTACT's wheelset height at its first Newton step (NR 0): where the undeformed
    surfaces of its rail and wheel just touch, mm."""
    for l in open(path):
        m = re.search(r"\b0, NR,\s+z_ws, Fz:\s+(\S+)", l)
        if m:
            return float(m.group(1))
    return float("nan")


COLUMNS = [
    "case", "wheel_file", "rail_file", "x_mm", "lateral_shift_mm", "wheel_y_mm", "load_kn",
    "patch", "body", "normal_force_kn", "vertical_force_sum_kn", "approach_mm",
    "max_pressure_mpa", "width_mm", "length_mm", "area_mm2", "area_ratio", "smooth",
    "x_contact_mm", "y_rail_mm",
    "z_rail_mm", "s_wheel_mm", "contact_angle_deg", "z_ws_mm", "z_ws_first_touch_mm",
    "gap_contact_mm", "gap_slices_mm", "gap_before_mm", "gap_after_mm", "gap_diff_mm",
    "z_rail_slices_mm", "z_rail_diff_mm",
    "x_gap_slices_mm", "y_gap_slices_mm", "z_gap_slices_mm", "gap_slices_nose_mm",
    "gap_slices_wing_mm", "surface_matches", "mismatch", "dx_mm", "dy_mm",
]


def fmt(v):
    if isinstance(v, float):
        return "" if math.isnan(v) else f"{v + 0.0:.6g}"
    return "" if v is None else str(v)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--contact", required=True)
    ap.add_argument("--repo", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    ap.add_argument("--only")
    ap.add_argument("--keep", help="keep the raw run folder here")
    ap.add_argument("--reuse", action="store_true", help="reuse outputs in --keep of unchanged inputs")
    a = ap.parse_args()
    mf.REUSE = a.reuse
    repo = os.path.abspath(a.repo)
    binary = os.path.abspath(a.contact)
    os.chdir(repo)
    root = a.keep or tempfile.mkdtemp(prefix="contact-uk-fixtures-")
    work = os.path.join(root, OUT_DIR)
    os.makedirs(work, exist_ok=True)
    os.makedirs(OUT_DIR, exist_ok=True)
    dst = os.path.join(root, "profiles")
    if not os.path.lexists(dst):
        os.symlink(os.path.join(repo, "profiles"), dst)
    only = set(a.only.split(",")) if a.only else None
    geo = SliceGap(repo)
    rows, version, t_all = [], "", time.time()
    for name, x, yws, gf in cases():
        if only and name not in only:
            continue
        t0 = time.time()
        text = inp_text(name, x, yws, DX * gf, DS * gf)
        res = run_contact(binary, work, name, text)
        dt = time.time() - t0
        with open(os.path.join(OUT_DIR, name + ".inp"), "w") as f:
            f.write(text)
        sg, prof = {}, {}
        for m in ("blend", "before", "after"):
            sg[m] = geo.gaps(x, yws, m)
            prof[m] = geo.last_profile
        if res is None:
            # Unsolved within the time limit: one row without CONTACT's results.
            print(f"{name:14s} CONTACT did not finish in {TIMEOUT_S} s", flush=True)
            r = {k: float("nan") for k in COLUMNS}
            gb = min(sg["blend"].items(), key=lambda kv: kv[1][0])
            r.update(case=name, wheel_file=WHEEL, rail_file=RAIL, x_mm=x, lateral_shift_mm=yws,
                     wheel_y_mm=yws, load_kn=LOAD_N / 1000.0, patch=0, body=gb[0],
                     gap_slices_mm=gb[1][0], x_gap_slices_mm=x + gb[1][1],
                     y_gap_slices_mm=gb[1][2], z_gap_slices_mm=-gb[1][3],
                     gap_before_mm=sg["before"].get(gb[0], (float("nan"),))[0],
                     gap_after_mm=sg["after"].get(gb[0], (float("nan"),))[0],
                     gap_slices_nose_mm=sg["blend"].get("nose", (float("nan"),))[0],
                     gap_slices_wing_mm=sg["blend"].get("wing", (float("nan"),))[0],
                     surface_matches="no",
                     mismatch=f"CONTACT unsolved after {TIMEOUT_S} s")
            rows.append(r)
            continue
        head, patches, version = res
        mf.trim_out(os.path.join(work, name + ".out"), os.path.join(OUT_DIR, name + ".out"))
        zws = head["Z_WS"]
        z_first = first_touch(os.path.join(work, name + ".out"))
        ysplit = geo.split_y(x)
        fz_sum = sum(p["FN"] * math.cos(p["DELTCP(TR)"]) for p in patches) / 1000.0
        case_rows, bodies_hit, ok, why, windows = [], set(), True, [], []
        for k, p in enumerate(patches):
            mat = mf.parse_mat(os.path.join(work, f"{name}.0001{chr(ord('a') + k)}.mat"))
            els = mat["els"]
            ix, iy = [e[0] for e in els], [e[1] for e in els]
            # The patch's shape: one region without holes along either axis, an area near the
            # ellipse's over its width and length, the pressure peak in its middle half
            # laterally: "smooth" (a Hertz-like patch on smoothly curved profiles); otherwise a
            # conformal or edge-loaded patch whose width is not a robust measure.
            cells = set((e[0], e[1]) for e in els)
            holes = any(max(v) - min(v) + 1 != len(v) for v in (
                [[a for a, b in cells if b == j] for j in set(iy)]
                + [[b for a, b in cells if a == i] for i in set(ix)]))
            w_p, l_p = (max(iy) - min(iy) + 1) * mat["dy"], (max(ix) - min(ix) + 1) * mat["dx"]
            ratio = len(els) * mat["dx"] * mat["dy"] / (0.25 * math.pi * w_p * l_p)
            peak = max(els, key=lambda e: e[4])
            frac = (peak[1] - min(iy) + 0.5) / (max(iy) - min(iy) + 1)
            smooth = not holes and ratio >= 0.85 and 0.3 <= frac <= 0.7
            y_r = p["YCP(R)"]
            if ysplit is None:
                body = next(iter(sg["blend"]))
            else:
                body = "nose" if y_r < ysplit else "wing"
            bodies_hit.add(body)
            delta = p["DELTCP(TR)"]
            g_c = zws - p["APPROACH"] / math.cos(delta)
            # The slices' smallest gap on the patch's body within a window around the patch
            # (its lateral extent on the rail and WINDOW mm either side): two patches may lie
            # on one body.
            half = 0.5 * (max(iy) - min(iy) + 1) * mat["dy"] * math.cos(delta) + WINDOW
            win = (y_r - half, y_r + half)
            gb = geo.window_min(prof["blend"], body, *win)
            g_s = gb[0] if gb else float("nan")
            windows.append((body, win))
            diff = g_c - g_s
            if not abs(diff) <= TOL_GAP:
                ok = False
                why.append(f"{body} gap {diff:+.3f} mm")
            # The rail height CONTACT reports at its contact reference point against the
            # slices' there (positive: CONTACT's surface higher).
            zs = geo.rail_z(x + p["XCP(TR)"], y_r, body)
            dz = float("nan") if zs is None else zs - p["ZCP(R)"]
            if not abs(dz) <= TOL_GAP:
                ok = False
                why.append(f"{body} rail height at CONTACT's point {dz:+.3f} mm")
            case_rows.append(dict(
                case=name, wheel_file=WHEEL, rail_file=RAIL, x_mm=x, lateral_shift_mm=yws,
                wheel_y_mm=yws, load_kn=LOAD_N / 1000.0, patch=k + 1, body=body,
                normal_force_kn=p["FN"] / 1000.0, vertical_force_sum_kn=fz_sum,
                approach_mm=p["APPROACH"], max_pressure_mpa=p["PMAX"],
                width_mm=(max(iy) - min(iy) + 1) * mat["dy"],
                length_mm=(max(ix) - min(ix) + 1) * mat["dx"],
                area_mm2=len(els) * mat["dx"] * mat["dy"],
                x_contact_mm=x + p["XCP(TR)"], y_rail_mm=y_r, z_rail_mm=-p["ZCP(R)"],
                s_wheel_mm=p["YCP(W)"], contact_angle_deg=-math.degrees(delta),
                z_ws_mm=zws, z_ws_first_touch_mm=z_first,
                gap_contact_mm=g_c, gap_slices_mm=g_s,
                gap_before_mm=(geo.window_min(prof["before"], body, *win) or (float("nan"),))[0],
                gap_after_mm=(geo.window_min(prof["after"], body, *win) or (float("nan"),))[0],
                gap_diff_mm=diff, z_rail_slices_mm=float("nan") if zs is None else -zs,
                z_rail_diff_mm=dz,
                x_gap_slices_mm=(x + gb[1]) if gb else float("nan"),
                y_gap_slices_mm=gb[2] if gb else float("nan"),
                z_gap_slices_mm=-gb[3] if gb else float("nan"),
                area_ratio=ratio, smooth="yes" if smooth else "no",
                dx_mm=mat["dx"], dy_mm=mat["dy"],
            ))
        if abs(fz_sum - LOAD_N / 1000.0) > 0.1:
            ok = False
            why.append(f"CONTACT's iteration on the wheelset height ended at {fz_sum:.1f} kN")
        # A body the slices put into contact at CONTACT's final height (overlap beyond the
        # tolerance) but CONTACT does not touch.
        for b, col in prof["blend"].items():
            out = [c for c in col if c is not None and zws - c[0] > TOL_GAP
                   and not any(wb == b and lo <= c[2] <= hi for wb, (lo, hi) in windows)]
            if out:
                g, _, yb, _ = min(out)
                ok = False
                why.append(f"{b} patch missing: slices overlap {zws - g:.3f} mm at y {yb:.1f}")
        for r in case_rows:
            r["gap_slices_nose_mm"] = sg["blend"].get("nose", (float("nan"),))[0]
            r["gap_slices_wing_mm"] = sg["blend"].get("wing", (float("nan"),))[0]
            r["surface_matches"] = "yes" if ok else "no"
            r["mismatch"] = "; ".join(why)
        rows += case_rows
        for r in case_rows:
            print(f"{name:14s} p{r['patch']} {r['body']:4s} FN={r['normal_force_kn']:7.2f} kN "
                  f"pmax={r['max_pressure_mpa']:6.0f} W={r['width_mm']:5.2f} L={r['length_mm']:5.2f} "
                  f"y={r['y_rail_mm']:7.2f} delta={r['contact_angle_deg']:6.2f} "
                  f"gapC={r['gap_contact_mm']:7.3f} gapS={r['gap_slices_mm']:7.3f} "
                  f"({r['gap_before_mm']:7.3f},{r['gap_after_mm']:7.3f}) diff={r['gap_diff_mm']:+.3f} "
                  f"{r['surface_matches']} {r['mismatch']} [{dt:.1f} s]", flush=True)
        if not patches:
            print(f"{name:14s} no contact patch", flush=True)
    print(f"CONTACT {version}; {time.time() - t_all:.0f} s in all; load: {os.getloadavg()}")
    if only and os.path.exists(TABLE):
        with open(TABLE, newline="") as f:
            old = [r for r in csv.DictReader(f) if r["case"] not in only]
        new = [{k: fmt(v) for k, v in r.items()} for r in rows]
        by = {}
        for r in old + new:
            by.setdefault(r["case"], []).append(r)
        out = [r for c in cases() for r in by.get(c[0], [])]
    else:
        out = [{k: fmt(v) for k, v in r.items()} for r in rows]
    with open(TABLE, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        w.writeheader()
        w.writerows(out)


if __name__ == "__main__":
    main()
