#!/usr/bin/env python3
"""Checks `.boxes` files of `cuik workspace` / `cuik singularities` against the geometry.

  singular_checks.py welding_ws  welding_ws_ws.boxes     # centres on r = 1.3 or 3.3
  singular_checks.py arm3r       arm3r_ws_ws.boxes       # centres on r = 3.3, 1.3 or 0.7
  singular_checks.py fivebar_f   fivebar_sing_fsing.boxes  # shins aligned
  singular_checks.py fivebar_i   fivebar_sing_ising.boxes  # foot 0.6 or 2.6 from a hip
  singular_checks.py rrr3_f      rrr3_sing_fsing.boxes   # distal lines concurrent/parallel
  singular_checks.py rrr3_i      rrr3_sing_ising.boxes   # a leg stretched or folded

Prints the worst value over the box centres and, for rrr3_f, the same measure at random regular
configurations for scale. Plain python3.
"""
import math
import random
import re
import sys


def centres(path):
    out = []
    for line in open(path):
        if line.startswith('{'):
            out.append([(float(a) + float(b)) / 2
                        for a, b in re.findall(r'\[([^,\]]+),([^\]]+)\]', line)])
    return out


def circles(boxes, radii):
    return max(min(abs(math.hypot(c[0], c[1]) - r) for r in radii) for c in boxes)


def fivebar_forward(boxes, h=0.2, lt=1.0):
    worst = 0.0
    for t1, t2, x, y in boxes:
        k1 = (-h + lt * math.cos(t1), lt * math.sin(t1))
        k2 = (h + lt * math.cos(t2), lt * math.sin(t2))
        worst = max(worst, abs((k1[0] - x) * (k2[1] - y) - (k1[1] - y) * (k2[0] - x)))
    return worst


def fivebar_inverse(boxes, h=0.2):
    return max(min(abs(math.hypot(x - hip, y) - r) for hip in (-h, h) for r in (0.6, 2.6))
               for _, _, x, y in boxes)


LP = 1.5
E = [(0, 0), (3.71, 0), (2.27, 3.48)]
ACT = [math.pi / 4, 3 * math.pi / 4, -math.pi / 2]
O = [(e[0] - LP * math.cos(a), e[1] - LP * math.sin(a)) for e, a in zip(E, ACT)]
B = [(0, 0), (3.42, 0), (2.13, 1.26)]
RHO = [4.1879, 3.529, 1.5759]


def rrr3_det(r, x, y, t):
    """Determinant of the three distal lines (unit normals): 0 when concurrent or parallel."""
    rows = []
    for i in range(3):
        ex, ey = O[i][0] + LP * math.cos(r[i]), O[i][1] + LP * math.sin(r[i])
        bx = x + math.cos(t) * B[i][0] - math.sin(t) * B[i][1]
        by = y + math.sin(t) * B[i][0] + math.cos(t) * B[i][1]
        n = math.hypot(bx - ex, by - ey)
        nx, ny = -(by - ey) / n, (bx - ex) / n
        rows.append((nx, ny, nx * ex + ny * ey))
    (a, b, c), (d, e, f), (g, h, k) = rows
    return a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g)


def rrr3_regular(count=300, seed=1):
    rng = random.Random(seed)
    values = []
    while len(values) < count:
        x, y, t = rng.uniform(-2, 5), rng.uniform(-2, 5), rng.uniform(-math.pi, math.pi)
        r = []
        for i in range(3):
            bx = x + math.cos(t) * B[i][0] - math.sin(t) * B[i][1]
            by = y + math.sin(t) * B[i][0] + math.cos(t) * B[i][1]
            d = math.hypot(bx - O[i][0], by - O[i][1])
            if not abs(LP - RHO[i]) < d < LP + RHO[i]:
                break
            c = (LP * LP + d * d - RHO[i] ** 2) / (2 * LP * d)
            r.append(math.atan2(by - O[i][1], bx - O[i][0]) + rng.choice([-1, 1]) * math.acos(c))
        if len(r) == 3:
            values.append(abs(rrr3_det(r, x, y, t)))
    values.sort()
    return values[len(values) // 2]


def main():
    kind, path = sys.argv[1], sys.argv[2]
    boxes = centres(path)
    if kind == 'welding_ws':
        print(len(boxes), 'boxes, worst distance to a circle', circles(boxes, (1.3, 3.3)))
    elif kind == 'arm3r':
        print(len(boxes), 'boxes, worst distance to a circle', circles(boxes, (0.7, 1.3, 3.3)))
    elif kind == 'fivebar_f':
        print(len(boxes), 'boxes, worst |(K1-F) x (K2-F)|', fivebar_forward(boxes))
    elif kind == 'fivebar_i':
        print(len(boxes), 'boxes, worst distance to a circle', fivebar_inverse(boxes))
    elif kind == 'rrr3_f':
        worst = max(abs(rrr3_det(c[0:3], c[3], c[4], c[5])) for c in boxes)
        print(len(boxes), 'boxes, worst |det| of the distal lines', worst,
              '(median at regular configurations', rrr3_regular(), ')')
    elif kind == 'rrr3_i':
        worst = 0.0
        for c in boxes:
            x, y, t = c[3], c[4], c[5]
            off = []
            for i in range(3):
                bx = x + math.cos(t) * B[i][0] - math.sin(t) * B[i][1]
                by = y + math.sin(t) * B[i][0] + math.cos(t) * B[i][1]
                d = math.hypot(bx - O[i][0], by - O[i][1])
                off.append(min(abs(d - (LP + RHO[i])), abs(d - abs(LP - RHO[i]))))
            worst = max(worst, min(off))
        print(len(boxes), 'boxes, worst distance of a leg from stretched/folded', worst)
    else:
        sys.exit('unknown kind ' + kind)


if __name__ == '__main__':
    main()
