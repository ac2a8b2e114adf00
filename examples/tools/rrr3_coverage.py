#!/usr/bin/env python3
"""Completeness check of the 3-RRR robot's singularity surfaces (examples/rrr3_sing).

  rrr3_coverage.py inverse rrr3_sing_ising.boxes [SAMPLES]
  rrr3_coverage.py forward rrr3_sing_fsing.boxes [SAMPLES]

Samples configurations of the singular set from the geometry alone, independently of the
solver, and counts how many lie in no box (over all six box coordinates: the three proximal
angles and the platform's x, y and angle; angles compared modulo 2*pi). Branch-and-prune is
complete, so the count must be 0.
- inverse: a leg stretched or folded (|B_i - O_i| = 1.5 + rho_i or |1.5 - rho_i|) at a random
  platform angle and direction of that leg, the other two legs in random assembly modes
  (configurations where they cannot reach are skipped);
- forward: a random platform position and assembly modes; the platform angle where the three
  distal lines become concurrent or parallel is found by scanning and bisecting their
  determinant (singular_checks.rrr3_det).
Plain python3.
"""
import math
import random
import re
import sys

from singular_checks import B, LP, O, RHO, rrr3_det

TWO_PI = 2 * math.pi
TOL = 1e-7
BIN = 0.05  # width of the platform-angle bins of the box index


def read_boxes(path):
    boxes = []
    for line in open(path):
        if line.startswith('{'):
            boxes.append([(float(a), float(b)) for a, b in re.findall(r'\[([^,\]]+),([^\]]+)\]', line)])
    return boxes


def angle_in(a, lo, hi):
    """a in [lo, hi] modulo 2*pi."""
    if hi - lo >= TWO_PI:
        return True
    k = math.floor((a - lo + TOL) / TWO_PI)
    a -= k * TWO_PI
    return lo - TOL <= a <= hi + TOL


class BoxIndex:
    """The boxes bucketed by their platform-angle range (coordinate 5)."""

    def __init__(self, boxes):
        self.boxes = boxes
        self.bins = {}
        for k, b in enumerate(boxes):
            lo, hi = b[5]
            for j in range(math.floor(lo / BIN), math.floor(hi / BIN) + 1):
                self.bins.setdefault(j, []).append(k)

    def contains(self, q):
        t = q[5]
        for j in {math.floor(t / BIN), math.floor((t + TWO_PI) / BIN), math.floor((t - TWO_PI) / BIN)}:
            for k in self.bins.get(j, ()):
                b = self.boxes[k]
                if all(angle_in(q[i], *b[i]) for i in (0, 1, 2, 5)) and \
                   all(b[i][0] - TOL <= q[i] <= b[i][1] + TOL for i in (3, 4)):
                    return True
        return False


def anchor(i, x, y, t):
    return (x + math.cos(t) * B[i][0] - math.sin(t) * B[i][1],
            y + math.sin(t) * B[i][0] + math.cos(t) * B[i][1])


def proximal_angle(i, x, y, t, mode):
    """Leg i's proximal angle reaching the platform anchor, in assembly mode +-1; None if out of reach."""
    bx, by = anchor(i, x, y, t)
    d = math.hypot(bx - O[i][0], by - O[i][1])
    c = (LP * LP + d * d - RHO[i] ** 2) / (2 * LP * d)
    if not -1 <= c <= 1:
        return None
    return math.atan2(by - O[i][1], bx - O[i][0]) + mode * math.acos(c)


def inverse_sample(rng):
    i = rng.randrange(3)
    stretched = rng.random() < 0.5
    reach = LP + RHO[i] if stretched else abs(LP - RHO[i])
    phi, t = rng.uniform(-math.pi, math.pi), rng.uniform(-math.pi, math.pi)
    bx, by = O[i][0] + reach * math.cos(phi), O[i][1] + reach * math.sin(phi)
    # The platform origin from anchor i: (bx, by) = (x, y) + R(t) b_i.
    x = bx - (math.cos(t) * B[i][0] - math.sin(t) * B[i][1])
    y = by - (math.sin(t) * B[i][0] + math.cos(t) * B[i][1])
    r = []
    for j in range(3):
        if j == i:
            # Stretched: the proximal link points at the anchor; folded: away from it when the
            # distal link is the longer one.
            r.append(phi if stretched or LP > RHO[i] else phi + math.pi)
        else:
            a = proximal_angle(j, x, y, t, rng.choice((-1, 1)))
            if a is None:
                return None
            r.append(a)
    return r + [x, y, t]


def forward_sample(rng):
    x, y, t0 = rng.uniform(-2, 5), rng.uniform(-2, 5), rng.uniform(-math.pi, math.pi)
    modes = [rng.choice((-1, 1)) for _ in range(3)]

    def pose(t):
        r = [proximal_angle(j, x, y, t, modes[j]) for j in range(3)]
        return None if None in r else r

    def det(t):
        r = pose(t)
        return None if r is None else rrr3_det(r, x, y, t)

    step = 0.01
    prev_t, prev = t0, det(t0)
    for k in range(1, 101):
        t = t0 + k * step
        cur = det(t)
        if prev is not None and cur is not None and (prev < 0) != (cur < 0):
            lo, hi, flo = prev_t, t, prev
            for _ in range(60):
                mid = (lo + hi) / 2
                fm = det(mid)
                if (fm < 0) == (flo < 0):
                    lo, flo = mid, fm
                else:
                    hi = mid
            t = (lo + hi) / 2
            return pose(t) + [x, y, math.remainder(t, TWO_PI)]
        prev_t, prev = t, cur
    return None


def main():
    kind, path = sys.argv[1], sys.argv[2]
    samples = int(sys.argv[3]) if len(sys.argv) > 3 else 2000
    sample = {'inverse': inverse_sample, 'forward': forward_sample}[kind]
    index = BoxIndex(read_boxes(path))
    rng = random.Random(1)
    found = missed = tries = 0
    worst = None
    while found + missed < samples and tries < 200 * samples:
        tries += 1
        q = sample(rng)
        if q is None:
            continue
        q[5] = math.remainder(q[5], TWO_PI)
        if index.contains(q):
            found += 1
        else:
            missed += 1
            worst = worst or q
    print(f'{kind}: {len(index.boxes)} boxes; {found + missed} sampled singular configurations, '
          f'{missed} in no box')
    if missed:
        print('first missed:', ' '.join(f'{v:.6f}' for v in worst))
        sys.exit(1)


if __name__ == '__main__':
    main()
