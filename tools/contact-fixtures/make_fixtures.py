#!/usr/bin/env python3
"""Writes CONTACT inputs for frogbench's contact fixtures, runs CONTACT, parses its output and
writes docs/reference/contact/cases.csv (README.md in this folder says how and what).

Python 3 standard library only. Usage:

    make_fixtures.py --contact /path/to/contact_linux64 [--repo REPO] [--frogbench BIN]
                     [--only NAME,...] [--keep DIR [--reuse]]

--frogbench re-exports frogbench's reference nose (docs/reference/contact/profiles/ref_nose.slcs)
with that CLI first; without it the committed export is used. --only runs the named cases and
merges their rows into the committed cases.csv (the other cases keep theirs).
"""

import argparse
import concurrent.futures
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

OUT_DIR = "docs/reference/contact"

# Material: E = 210 GPa, nu = 0.3 for both bodies (frogbench's MaterialPair::steel()).
E_MPA, NU = 210000.0, 0.3
G_MPA = E_MPA / (2.0 * (1.0 + NU))
MU = 0.3
VS = 2000.0  # rolling speed, mm/s
R_NOM = 460.0  # nominal wheel radius, mm
FBDIST, FBPOS = 1360.0, -70.0  # flange-back distance and its position in the wheel profile, mm
TAPE_Y_TRACK = 0.5 * FBDIST - FBPOS  # track y of the wheel's tape circle at Y_WS = 0: 750 mm
WHEEL = "profiles/measured/MBench_S1002_v3.prw"

# Rail slice sets: file (repo-relative), CONTACT's MIRRORZ (frogbench's export has z up; the
# testbank .prr files z down), RAILY0 (track y of the rail profile's origin, mm).
RAILS = {
    "ref_nose": dict(file=OUT_DIR + "/profiles/ref_nose.slcs", mirrorz=1, raily0=717.5),
    "cross_nose": dict(file="profiles/measured/cross_nose.slcs", mirrorz=-1, raily0=750.0),
    "cross+wing": dict(file="profiles/measured/cross+wing.slcs", mirrorz=-1, raily0=750.0),
}

# Element sizes (DX, DS) in mm per rail set, chosen from probe runs (README: grid convergence).
GRID = {"ref_nose": (0.20, 0.025), "cross_nose": (0.20, 0.05), "cross+wing": (0.20, 0.05)}

# Creep levels: frogbench's (Kalker) xi and eta targets; CONTACT's creepages are the negatives.
XI_LEVELS = [("xi005", 0.0005), ("xi02", 0.002), ("xi1", 0.01)]
ETA_LEVEL = ("eta02", 0.002)


# frogbench's nose: wheelset positions (x mm, Y_WS mm) where the wheel touches the nose in the
# full crossing (default session, `frogbench contact at --lateral-mm Y_WS`, 90 kN). At 200 mm
# the centred wheel rides on the wing; the nose is touched only by the flange on its gauge
# corner, from Y_WS = +6 mm. At 300 mm nose contact starts at Y_WS = +2 (0.1 kN), shares the
# load with the wing at +3 and carries it alone from +4. From 450 mm the centred wheel is on
# the nose. CONTACT sees the nose alone (the export's wing set is deleted): it carries 90 kN.
FBNOSE = [(200, 6.0), (200, 7.0), (300, 3.0), (300, 4.0), (300, 5.0),
          (450, -2.0), (450, 0.0), (450, 2.0), (700, -2.0), (700, 0.0), (700, 2.0)]
# The nose case of the grid check, the creep cases and the committed pressure field.
FBNOSE_BASE = (450, 0.0)


def fbnose_name(x, y):
    return f"fbnose_x{x}_y0" if y == 0 else f"fbnose_x{x}_y{y:+g}"


def cases():
    """(name, rail key, x mm, Y_WS mm, problem, xi target, eta target, grid factor)."""
    c = []
    for x, y in FBNOSE:
        # The flange contacts at 200 mm (60-70 degrees, 180-245 kN normal, patches up to 80 mm
        # long) on a 2x coarser grid: on the standard one each takes over 6 minutes.
        gf = 2 if x == 200 else 1
        c.append((fbnose_name(x, y), "ref_nose", x, y, "normal", 0, 0, gf))
    c.append((fbnose_name(*FBNOSE_BASE) + "_fine", "ref_nose", *FBNOSE_BASE, "normal", 0, 0, 0.5))
    for x in (-50, 0, 50):
        c.append((f"tbnose_x{x}_y0", "cross_nose", x, 0.0, "normal", 0, 0, 1))
    c.append(("tbnose_x0_y+3", "cross_nose", 0, 3.0, "normal", 0, 0, 1))
    for x, y in ((0, 16.0), (60, 13.0), (100, 0.0), (300, 0.0)):
        c.append((f"cw_x{x}_y{y:.0f}", "cross+wing", x, y, "normal", 0, 0, 1))
    for base, rail, x, y in ((fbnose_name(*FBNOSE_BASE), "ref_nose", *FBNOSE_BASE),
                             ("tbnose_x0_y0", "cross_nose", 0, 0.0)):
        for tag, xi in XI_LEVELS:
            c.append((f"{base}_{tag}", rail, x, y, "creep", xi, 0.0, 1))
        c.append((f"{base}_{ETA_LEVEL[0]}", rail, x, y, "creep", 0.0, ETA_LEVEL[1], 1))
    return c


def inp_text(name, rail, x, yws, tang, vy, vpitch, dx, ds):
    r = RAILS[rail]
    rel = os.path.relpath(r["file"], OUT_DIR)
    whl = os.path.relpath(WHEEL, OUT_DIR)
    t = 3 if tang else 0
    return f"""% frogbench contact fixture '{name}': S1002 wheel on {os.path.basename(r['file'])}
% at s = {x} mm, Y_WS = {yws} mm, vertical load 90 kN, E = 210 GPa, nu = 0.3 (both bodies).
% Written by tools/contact-fixtures/make_fixtures.py; field names as in CONTACT's examples.

  1 MODULE
 120{t}100    C-P-B-T-N-F-S   CONFIG, PVTIME, BOUND,  TANG,   NORM,   FORCE,  STRESS
 0052033    V-L-D-C-M-Z-E   VARFRC, FRCLAW, DISCNS, INFLCF, MATER,  ZTRACK, EWHEEL
 0001321    H-G-I-A-O-W-R     HEAT, GAUSEI, IESTIM, MATFIL, OUTPUT, FLOW,   RETURN
    999     100    30    1     1e-5  400000  MAXGS , MAXIN , MAXNR , MAXOUT, EPS, NPOT_MAX
  {MU:.3f}   {MU:.3f}                                 FSTAT, FKIN
  {NU:.3f}   {NU:.3f}   {G_MPA:.4f}  {G_MPA:.4f}      POISS 1,2,  GG 1,2
  {dx:.4f}   {ds:.4f}   1.000   90d   8.0   4.0    DX, DS, DQREL, A_SEP, D_SEP, D_COMB
   -1.0   {r['raily0']:.3f}   0.000   0.000                 GAUGHT, RAILY0, RAILZ0, CANT
  '{rel}'   0    1.0   0.0  {r['mirrorz']}   RFNAME, MIRRORY, SCALE, SMOOTH, MIRRORZ
     0.0    0.0   0.000   0.0   0.0   0.000     DY, DZ, ROLL, VY, VZ, VROLL
  {FBDIST:.1f}  {FBPOS:.1f}   {R_NOM:.1f}                         FBDIST, FBPOS, NOMRAD
  '{whl}'   0    1.0   0.0  -1   WFNAME, MIRRORY, SCALE, SMOOTH
  {x:.3f}  {yws:.4f}  90000.  0.0  0.0  0.0      S, Y, FZ, ROLL, YAW, PITCH
  {VS:.1f}  {vy:.6f}  0.0  0.0  0.0  {vpitch:.10f}   VS, VY, VZ, VROLL, VYAW, VPITCH

  0 MODULE
"""


NUM = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eEdD][-+]?\d+)?$")


def labelled_values(lines):
    """Pairs of (label line, value line) -> dict label: float (first occurrence wins)."""
    d = {}
    for a, b in zip(lines, lines[1:]):
        la, lb = a.split(), b.split()
        if not la or len(la) != len(lb) or any(NUM.match(t) for t in la):
            continue
        if not all(NUM.match(t) for t in lb):
            continue
        for k, v in zip(la, lb):
            d.setdefault(k, float(v.replace("D", "E").replace("d", "e")))
    return d


def parse_out(path):
    """Wheelset totals and per-patch dicts from a CONTACT .out of one case."""
    lines = open(path).read().splitlines()
    starts = [i for i, l in enumerate(lines) if "DATA FOR CONTACT PATCH" in l]
    head = labelled_values(lines[: starts[0]] if starts else lines)
    patches = []
    for k, s in enumerate(starts):
        e = starts[k + 1] if k + 1 < len(starts) else len(lines)
        patches.append(labelled_values(lines[s:e]))
    version = next((l.strip(" |") for l in lines if "Version:" in l), "")
    return head, patches, version


def parse_mat(path):
    """Grid and contact elements (x, s, pn) of a CONTACT .mat file (contact coordinates, mm, MPa)."""
    rows = [l.split() for l in open(path) if l.strip() and not l.lstrip().startswith("%")]
    mx, my = int(rows[3][0]), int(rows[3][1])
    xl, yl, dx, dy = (float(v) for v in rows[3][2:6])
    els = []
    for r in rows[6:]:
        i, pn = int(r[0]), float(r[4])
        if pn > 0.0:
            ix, iy = (i - 1) % mx, (i - 1) // mx
            els.append((ix, iy, xl + (ix + 0.5) * dx, yl + (iy + 0.5) * dy, pn))
    return dict(mx=mx, my=my, dx=dx, dy=dy, els=els)


REUSE = False  # --reuse: keep a scratch folder's output when its .inp is the same text


def run_contact(binary, work, name, text):
    inp, out = os.path.join(work, name + ".inp"), os.path.join(work, name + ".out")
    if REUSE and os.path.exists(out) and os.path.exists(inp) and open(inp).read() == text:
        return parse_out(out)
    with open(inp, "w") as f:
        f.write(text)
    for old in os.listdir(work):
        if old.startswith(name + ".") and old.endswith(".mat"):
            os.remove(os.path.join(work, old))
    p = subprocess.run([binary, "2", name], cwd=work, capture_output=True, text=True)
    if p.returncode != 0 or not os.path.exists(out) or "ended succesfully" not in p.stdout:
        sys.exit(f"CONTACT failed on {name}:\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
    return parse_out(out)


def trim_out(src, dst):
    """Copies a .out without the contact-area pictures and the performance timers."""
    keep, skip = [], False
    for l in open(src).read().splitlines():
        if "FORM OF THE CONTACT" in l:
            skip = True
            keep.append(l + "   [picture removed by make_fixtures.py]")
            continue
        if skip and ("X  -->" in l):
            skip = False
            continue
        if "Performance timers" in l or l.startswith("Parallel run"):
            skip = True
            continue
        if skip and "program ended" in l:
            skip = False
        if not skip:
            keep.append(l)
    open(dst, "w").write("\n".join(keep) + "\n")


def body_of(rail, x, y):
    if rail != "cross+wing":
        return "nose"
    # cross+wing: nose top ends at y = 23.3 + x/10, wing top starts at y = 73.0 + x/10 (mm).
    return "nose" if y < 48.0 + 0.1 * x else "wing"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--contact", required=True)
    ap.add_argument("--repo", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    ap.add_argument("--frogbench")
    ap.add_argument("--only")
    ap.add_argument("--keep", help="keep the raw run folder here")
    ap.add_argument("--reuse", action="store_true", help="reuse outputs in --keep of unchanged inputs")
    a = ap.parse_args()
    global REUSE
    REUSE = a.reuse
    repo = os.path.abspath(a.repo)
    binary = os.path.abspath(a.contact)
    os.chdir(repo)
    if a.frogbench:
        prof = os.path.join(OUT_DIR, "profiles")
        os.makedirs(prof, exist_ok=True)
        subprocess.run([a.frogbench, "export", "--format", "slcs", "--out", prof + "/ref",
                        "--step-mm", "10", "--wing", "--date", "2026-12-17"], check=True)
        # The export writes each set's slices into a new numbered folder (<stem>.vN/) and
        # removes the earlier ones: only the nose set is kept.
        for d in os.listdir(prof):
            if d == "ref_wing" or d.startswith("ref_wing.v"):
                shutil.rmtree(os.path.join(prof, d))
        os.remove(prof + "/ref_wing.slcs")
    # CONTACT runs in a scratch copy of the layout so that the relative paths in the .inp hold.
    root = a.keep or tempfile.mkdtemp(prefix="contact-fixtures-")
    work = os.path.join(root, OUT_DIR)
    os.makedirs(work, exist_ok=True)
    for link, target in (("profiles", "profiles"), (OUT_DIR + "/profiles", OUT_DIR + "/profiles")):
        dst = os.path.join(root, link)
        if not os.path.lexists(dst):
            os.symlink(os.path.join(repo, target), dst)
    only = set(a.only.split(",")) if a.only else None
    todo = [c for c in cases() if not only or c[0] in only]
    calib = {}

    def calibrate(base, rail, x, yws):
        # Free rolling on a 2x coarser grid: CONTACT's creepages there, the rolling radius and
        # the contact angle, from which VPITCH and VY follow (CONTACT's creepage = rail minus
        # wheel velocity over V; linear in VPITCH and VY).
        if base not in calib:
            dx, ds = (2 * v for v in GRID[rail])
            nm = base + "_calib"
            _, pp, _ = run_contact(binary, work, nm, inp_text(nm, rail, x, yws, True, 0.0, -VS / R_NOM, dx, ds))
            calib[base] = max(pp, key=lambda q: q["FN"])
        return calib[base]

    def one(case):
        name, rail, x, yws, problem, xi_t, eta_t, gf = case
        dx, ds = (v * gf for v in GRID[rail])
        vy, vp = 0.0, -VS / R_NOM
        if problem == "creep":
            p0 = calibrate(name.rsplit("_", 1)[0], rail, x, yws)
            vp += (-xi_t - p0["CKSI"]) * (-VS / (R_NOM + p0["ZCP(W)"]))
            vy += (-eta_t - p0["CETA"]) * (-VS) / math.cos(p0["DELTCP(TR)"])
        text = inp_text(name, rail, x, yws, problem == "creep", vy, vp, dx, ds)
        head, patches, version = run_contact(binary, work, name, text)
        shutil.copy(os.path.join(work, name + ".inp"), os.path.join(OUT_DIR, name + ".inp"))
        trim_out(os.path.join(work, name + ".out"), os.path.join(OUT_DIR, name + ".out"))
        out = []
        for k, p in enumerate(patches):
            mat = parse_mat(os.path.join(work, f"{name}.0001{chr(ord('a') + k)}.mat"))
            els = mat["els"]
            ix = [e[0] for e in els]
            iy = [e[1] for e in els]
            if name == fbnose_name(*FBNOSE_BASE) and k == 0:
                with open(os.path.join(OUT_DIR, f"pressure_{name}.csv"), "w") as f:
                    f.write(f"# CONTACT pressure field, case {name} (see README.md): element centres\n")
                    f.write("# in CONTACT's contact frame of the patch (x rolling direction, y along the\n")
                    f.write("# inclined tangent, field side positive; origin = contact reference point)\n")
                    f.write("x_mm,y_mm,p_mpa\n")
                    for e in els:
                        f.write(f"{e[2]:.4f},{e[3]:.4f},{e[4]:.3f}\n")
            y_r = p["YCP(R)"]
            r = dict(
                case=name, problem=problem,
                wheel_file=WHEEL, rail_file=RAILS[rail]["file"], x_mm=x,
                x_contact_mm=x + p["XCP(TR)"],
                wheel_y_mm=round(yws + TAPE_Y_TRACK - RAILS[rail]["raily0"], 6),
                load_kn=90.0, mu=MU if problem == "creep" else 0.0,
                xi=-p.get("CKSI", 0.0), eta=-p.get("CETA", 0.0), phi_per_mm=-p.get("CPHI", 0.0),
                patch=k + 1, body=body_of(rail, x, y_r),
                normal_force_kn=p["FN"] / 1000.0, approach_mm=p["APPROACH"],
                max_pressure_mpa=p["PMAX"],
                width_mm=(max(iy) - min(iy) + 1) * mat["dy"],
                length_mm=(max(ix) - min(ix) + 1) * mat["dx"],
                area_mm2=len(els) * mat["dx"] * mat["dy"],
                y_rail_mm=y_r, z_rail_mm=-p["ZCP(R)"],
                y_pmax_mm=y_r + max(els, key=lambda e: e[4])[3] * math.cos(p["DELTCP(TR)"]),
                s_wheel_mm=p["YCP(W)"],
                contact_angle_deg=-math.degrees(p["DELTCP(TR)"]),
                fx_n=-p["FX"], fy_n=-p["FS"], mz_nm=-p["MN"] / 1000.0,
                dx_mm=mat["dx"], dy_mm=mat["dy"],
            )
            out.append(r)
            print(f"{name:28s} p{k+1} {r['body']:4s} FN={p['FN']:9.1f} pmax={p['PMAX']:8.1f} "
                  f"y_r={y_r:8.3f} delta={r['contact_angle_deg']:7.2f} "
                  f"L={r['length_mm']:.2f} W={r['width_mm']:.2f} "
                  f"xi={r['xi']:.3e} eta={r['eta']:.3e} fx={r['fx_n']:.1f} fy={r['fy_n']:.1f}", flush=True)
        return out, version

    # Calibrations first (shared by the creep levels), then the cases two at a time.
    for c in todo:
        if c[4] == "creep":
            calibrate(c[0].rsplit("_", 1)[0], c[1], c[2], c[3])
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as ex:
        results = list(ex.map(one, todo))
    rows = [r for rs, _ in results for r in rs]
    version = results[-1][1] if results else ""
    table = os.path.join(OUT_DIR, "cases.csv")
    if only:
        # Merge: the rows of the cases run replace theirs; the other cases of cases() keep the
        # committed rows (as text); rows of cases no longer in cases() are dropped.
        fmt = [{k: (f"{v + 0.0:.6g}" if isinstance(v, float) else str(v)) for k, v in r.items()}
               for r in rows]
        with open(table, newline="") as f:
            old = list(csv.DictReader(f))
        by_case = {}
        for r in old:
            if r["case"] not in only:
                by_case.setdefault(r["case"], []).append(r)
        for r in fmt:
            by_case.setdefault(r["case"], []).append(r)
        missing = [c[0] for c in cases() if c[0] not in by_case]
        if missing:
            sys.exit(f"cases.csv has no rows for {', '.join(missing)}: run them too")
        merged = [r for c in cases() for r in by_case[c[0]]]
        with open(table, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
            w.writeheader()
            w.writerows(merged)
        print("CONTACT", version)
        return
    with open(table, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v + 0.0:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    print("CONTACT", version)


if __name__ == "__main__":
    main()
