#!/usr/bin/env python3
"""Checks a `.boxes` file of `cuik workspace planar_parallel_ws.world --link end_effector`.

  planar_parallel_check.py planar_parallel_ws_ws.boxes

The critical set of the end effector's projection on (x, z) is sampled analytically from its two
kinds of points (the anchors are p - u for legs 1, 2 and p + u for leg 3, u the platform
direction): one leg at a limit L with its length stationary in the platform angle (p on a
circle of radius L + 1 or |L - 1| about the leg's pivot, u along p - pivot), or two legs at
limits (for each u, p on two circles), the other legs in range. Prints how many samples fall in
no box (a complete solver: 0) and the largest distance from a box centre to a sample. Plain
python3.
"""
import math
import re
import sys
from collections import defaultdict

PIVOT = [(-1.0, 0.0), (1.0, 0.0), (2.0, 0.0)]
SHORTEST = [math.sqrt(2), math.sqrt(2), 1.0]
LONGEST = [2.0, 2.0, 3.0]
SIDE = [-1.0, -1.0, 1.0]


def leg(i, p, u):
    return math.hypot(p[0] + SIDE[i] * u[0] - PIVOT[i][0], p[1] + SIDE[i] * u[1] - PIVOT[i][1])


def in_range(p, u, tol=1e-12):
    return all(SHORTEST[i] - tol <= leg(i, p, u) <= LONGEST[i] + tol for i in range(3))


def critical_samples(steps=4000):
    out = []
    for i in range(3):
        for limit in (SHORTEST[i], LONGEST[i]):
            for radius in (limit + 1, abs(limit - 1)):
                if radius < 1e-9:
                    continue
                for k in range(steps):
                    a = 2 * math.pi * k / steps
                    d = (math.cos(a), math.sin(a))
                    p = (PIVOT[i][0] + radius * d[0], PIVOT[i][1] + radius * d[1])
                    for s in (1, -1):
                        u = (s * d[0], s * d[1])
                        if abs(leg(i, p, u) - limit) < 1e-9 and in_range(p, u):
                            out.append(p)
    for i in range(3):
        for j in range(i + 1, 3):
            for li in (SHORTEST[i], LONGEST[i]):
                for lj in (SHORTEST[j], LONGEST[j]):
                    for k in range(steps):
                        f = 2 * math.pi * k / steps
                        u = (math.cos(f), math.sin(f))
                        a = (PIVOT[i][0] - SIDE[i] * u[0], PIVOT[i][1] - SIDE[i] * u[1])
                        b = (PIVOT[j][0] - SIDE[j] * u[0], PIVOT[j][1] - SIDE[j] * u[1])
                        d = math.hypot(b[0] - a[0], b[1] - a[1])
                        if d < 1e-12 or d > li + lj or d < abs(li - lj):
                            continue
                        along = (li * li - lj * lj + d * d) / (2 * d)
                        across = math.sqrt(max(0.0, li * li - along * along))
                        e = ((b[0] - a[0]) / d, (b[1] - a[1]) / d)
                        for s in (1, -1):
                            p = (a[0] + along * e[0] - s * across * e[1], a[1] + along * e[1] + s * across * e[0])
                            if in_range(p, u):
                                out.append(p)
    return out


def boxes_xz(path):
    out = []
    for line in open(path):
        m = re.findall(r'\[([^,\]]+),([^\]]+)\]', line)
        if line.startswith('{') and len(m) == 3:
            out.append(((float(m[0][0]), float(m[0][1])), (float(m[2][0]), float(m[2][1]))))
    return out


def main():
    samples, boxes = critical_samples(), boxes_xz(sys.argv[1])
    h = 0.1
    cell = lambda x, z: (math.floor(x / h), math.floor(z / h))
    near = defaultdict(list)
    for q in samples:
        near[cell(*q)].append(q)
    worst = 0.0
    for bx, bz in boxes:
        p = ((bx[0] + bx[1]) / 2, (bz[0] + bz[1]) / 2)
        kx, kz = cell(*p)
        best = min((math.hypot(p[0] - q[0], p[1] - q[1]) for dx in (-1, 0, 1) for dz in (-1, 0, 1)
                    for q in near[(kx + dx, kz + dz)]), default=math.inf)
        worst = max(worst, best)
    by_cell = defaultdict(list)
    for b in boxes:
        for kx in range(math.floor(b[0][0] / h), math.floor(b[0][1] / h) + 1):
            for kz in range(math.floor(b[1][0] / h), math.floor(b[1][1] / h) + 1):
                by_cell[(kx, kz)].append(b)
    missed = sum(1 for q in samples if not any(
        b[0][0] - 1e-6 <= q[0] <= b[0][1] + 1e-6 and b[1][0] - 1e-6 <= q[1] <= b[1][1] + 1e-6
        for b in by_cell[cell(*q)]))
    print(f"{len(samples)} critical samples, {len(boxes)} boxes: {missed} samples in no box, "
          f"box centres at most {worst:.4g} from a sample")
    return 1 if missed else 0


if __name__ == '__main__':
    sys.exit(main())
