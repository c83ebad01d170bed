#!/usr/bin/env python3
"""Builds the EN 13674-1 rail-head contours of profiles/rails/rail_arcs.txt as tangent arc chains
from the figures of the EN drawings and prints them in that file's format.

The figures (crown radius and the width between its tangent points, the second radius and the
width between its tangent points, the gauge-corner radius, the 1:20 flank, the fillet radius
under the head, the 1:2.75 head underside and where it meets the centre line) are those of the
public Swift package rohrbecka/EN13674 (Sources/EN13674/Profiles/P54E1.swift, P60E1.swift,
P54E2.swift, P56E1.swift); its code is not used. (60E2, with four crown arcs, is not built
here.) The chain is built as the EN drawings define it:
each arc starts where the previous element ends, with the same tangent (its centre on the
previous arc's normal there), the gauge-corner arc runs until its tangent has the flank's
1:20 slope, and the fillet is tangent to the flank and to the underside.

Left half, upright rail, mm: x lateral (0 on the centre line, negative outwards), z up (0 at the
crown). Python 3 standard library only.

    en13674_chain.py            print every head
    en13674_chain.py --check    compare with profiles/rails/rail_arcs.txt (exit 1 on a difference
                                above 1e-4 mm, the file's printed precision)
"""

import math
import os
import re
import sys

# name: (legacy name, rail height, crown R, crown tangent width, second R, its tangent width,
#        gauge-corner R, fillet R, underside meets the centre line at z = -zu)
HEADS = {
    "54E1": ("UIC54", 159.0, 300.0, 20.024, 80.0, 49.727, 13.0, 3.0, 49.4),
    "60E1": ("UIC60", 172.0, 300.0, 20.456, 80.0, 52.053, 13.0, 3.0, 51.0),
    "54E2": ("UIC54E", 161.0, 300.0, 18.946, 80.0, 46.310, 13.0, 2.0, 51.4),
    "56E1": ("BS 113A", 158.75, 305.0, 11.787, 80.0, 51.235, 12.7, 3.0, 49.21),
}
FLANK = 20.0  # the flank falls 20 per 1 outwards (1:20)
UNDERSIDE = 2.75  # the head underside rises 1 per 2.75 outwards (1:2.75)


def chain(rc, w1, r2, w2, r3, rf, zu):
    """The elements of one head: a list of ("ARC", R, centre, from, to) and ("LINE", from, to)."""
    c1 = (0.0, -rc)
    x1 = -w1 / 2.0
    p1 = (x1, c1[1] + math.sqrt(rc * rc - x1 * x1))
    # The second arc is tangent to the crown at p1: its centre lies on the crown's normal there.
    c2 = (p1[0] + r2 * (c1[0] - p1[0]) / rc, p1[1] + r2 * (c1[1] - p1[1]) / rc)
    x2 = -w2 / 2.0
    p2 = (x2, c2[1] + math.sqrt(r2 * r2 - (x2 - c2[0]) ** 2))
    c3 = (p2[0] + r3 * (c2[0] - p2[0]) / r2, p2[1] + r3 * (c2[1] - p2[1]) / r2)
    # The gauge-corner arc ends where its tangent falls 20 per 1 outwards.
    n = math.hypot(1.0, FLANK)
    p3 = (c3[0] - r3 * FLANK / n, c3[1] + r3 / n)
    # Fillet: the circle of radius rf inside both the flank (through p3) and the underside
    # (through (0, -zu)), tangent to each.
    n1 = (FLANK / n, -1.0 / n)
    m = math.hypot(UNDERSIDE, 1.0)
    n2 = (1.0 / m, UNDERSIDE / m)
    b1 = rf + p3[0] * n1[0] + p3[1] * n1[1]
    b2 = rf - zu * n2[1]
    det = n1[0] * n2[1] - n1[1] * n2[0]
    cf = ((b1 * n2[1] - n1[1] * b2) / det, (n1[0] * b2 - b1 * n2[0]) / det)
    t1 = (cf[0] - rf * n1[0], cf[1] - rf * n1[1])
    t2 = (cf[0] - rf * n2[0], cf[1] - rf * n2[1])
    return [
        ("ARC", rc, c1, (0.0, 0.0), p1),
        ("ARC", r2, c2, p1, p2),
        ("ARC", r3, c3, p2, p3),
        ("LINE", p3, t1),
        ("ARC", rf, cf, t1, t2),
        ("LINE", t2, (0.0, -zu)),
    ]


def half_width(elements, depth):
    """Half width of the head at `depth` below the crown, on the gauge-corner arc or the flank."""
    _, r3, c3, _, p3 = elements[2]
    if -depth >= p3[1]:
        return -(c3[0] - math.sqrt(r3 * r3 - (-depth - c3[1]) ** 2))
    return -(p3[0] - (p3[1] + depth) / FLANK)


def pt(p):
    return "(%9.4f,%9.4f)" % p


def block(name):
    legacy, height, rc, w1, r2, w2, r3, rf, zu = HEADS[name]
    els = chain(rc, w1, r2, w2, r3, rf, zu)
    lines = [
        f"==== {name} ({legacy})   (rail height {height:g} mm; head top arcs + 1:20 flank + fillet "
        "+ 1:2.75 head underside)"
    ]
    for e in els:
        if e[0] == "ARC":
            lines.append(f"  ARC  R={e[1]:7.3f}  centre={pt(e[2])}  from {pt(e[3])} to {pt(e[4])}")
        else:
            lines.append(f"  LINE                                   from {pt(e[1])} to {pt(e[2])}")
    hw = half_width(els, 14.0)
    lines.append(
        f"  half head width at z=-14 mm (gauge point height): {hw:.4f} mm  (full {2 * hw:.3f} mm)"
    )
    return els, lines


def check(path):
    text = open(path).read()
    bad = 0
    for name in HEADS:
        els, _ = block(name)
        before = bad
        m = re.search(r"^==== " + re.escape(name) + r"\b.*?\n((?:  (?:ARC|LINE).*\n)+)", text, re.M)
        if not m:
            print(f"{name}: not in {path}")
            bad += 1
            continue
        rows = m.group(1).splitlines()
        for e, row in zip(els, rows):
            got = [float(v) for v in re.findall(r"-?\d+\.\d+", row)]
            want = [e[1], *e[2], *e[3], *e[4]] if e[0] == "ARC" else [*e[1], *e[2]]
            d = max(abs(a - b) for a, b in zip(got, want))
            if d > 1.01e-4 or len(got) != len(want):
                print(f"{name}: {row.strip()} differs by {d:.5f} mm")
                bad += 1
        print(f"{name}: {len(rows)} elements, {'same' if bad == before else 'DIFFERENT'}")
    return bad


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    if "--check" in sys.argv:
        sys.exit(1 if check(os.path.join(here, "../../profiles/rails/rail_arcs.txt")) else 0)
    for name in HEADS:
        print("\n".join(block(name)[1]))
