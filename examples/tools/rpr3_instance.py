#!/usr/bin/env python3
"""Generates examples/rpr3: forward kinematics of a planar 3-RPR parallel robot.

Base anchors A_i (world frame), platform anchors B_i (platform frame), leg lengths rho_i.
Unknowns: platform position (x, y) and orientation (c, s) = (cos phi, sin phi). With
R = [[c, -s], [s, c]] the legs give |(x,y) + R B_i - A_i|^2 = rho_i^2, expanded into
    x^2 + y^2 + |B_i|^2 c^2 + |B_i|^2 s^2 + 2 bx x c - 2 by x s + 2 bx y s + 2 by y c
      - 2 ax x - 2 ay y - 2 (ax bx + ay by) c - 2 (ay bx - ax by) s = rho^2 - |A_i|^2
plus c^2 + s^2 = 1. The problem has at most 6 (complex) solutions.

Real solutions are counted by sweeping phi: for each phi legs 1 and 2 put (x, y) on two
circles (centres A_i - R B_i, radii rho_i); on each of the two intersection branches the
residual of leg 3 is tracked and its sign changes are refined by Newton on the 4-variable
system. A multi-start Newton run cross-checks the count. Random instances (fixed seeds)
are tried until one has 6 real solutions.
"""

import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numeric  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.dirname(HERE)


def leg_residuals(inst, v):
    x, y, c, s = v
    out = []
    for (ax, ay), (bx, by), rho in zip(inst["A"], inst["B"], inst["rho"]):
        ex = x + c * bx - s * by - ax
        ey = y + s * bx + c * by - ay
        out.append(ex * ex + ey * ey - rho * rho)
    out.append(c * c + s * s - 1)
    return out


def leg_jacobian(inst, v):
    x, y, c, s = v
    rows = []
    for (ax, ay), (bx, by), _ in zip(inst["A"], inst["B"], inst["rho"]):
        ex = x + c * bx - s * by - ax
        ey = y + s * bx + c * by - ay
        rows.append([2 * ex, 2 * ey, 2 * (ex * bx + ey * by), 2 * (-ex * by + ey * bx)])
    rows.append([0.0, 0.0, 2 * c, 2 * s])
    return rows


def _branches(inst, phi):
    """The two (x, y) on legs 1 and 2 at orientation phi, or None."""
    c, s = math.cos(phi), math.sin(phi)
    cen = []
    for (ax, ay), (bx, by) in zip(inst["A"][:2], inst["B"][:2]):
        cen.append((ax - (c * bx - s * by), ay - (s * bx + c * by)))
    r1, r2 = inst["rho"][0], inst["rho"][1]
    dx, dy = cen[1][0] - cen[0][0], cen[1][1] - cen[0][1]
    dd = math.hypot(dx, dy)
    if dd == 0 or dd > r1 + r2 or dd < abs(r1 - r2):
        return None
    t = (r1 * r1 - r2 * r2 + dd * dd) / (2 * dd)
    h = math.sqrt(max(r1 * r1 - t * t, 0.0))
    mx, my = cen[0][0] + t * dx / dd, cen[0][1] + t * dy / dd
    return [(mx - h * dy / dd, my + h * dx / dd), (mx + h * dy / dd, my - h * dx / dd)]


def _leg3(inst, x, y, phi):
    return leg_residuals(inst, (x, y, math.cos(phi), math.sin(phi)))[2]


def _add(sols, v):
    for w in sols:
        if max(abs(a - b) for a, b in zip(v, w)) < 1e-7:
            return False
    sols.append(v)
    return True


def _refine(inst, v):
    r, nf = numeric.newton(lambda u: leg_residuals(inst, u), lambda u: leg_jacobian(inst, u),
                           v, tol=1e-13, max_iter=50)
    return r


def sweep_solutions(inst, steps):
    sols = []
    prev = None
    for k in range(steps + 1):
        phi = 2 * math.pi * k / steps
        br = _branches(inst, phi)
        cur = None if br is None else [(p, _leg3(inst, p[0], p[1], phi)) for p in br]
        if prev is not None and cur is not None:
            for b in range(2):
                (p0, f0), (p1, f1) = prev[b], cur[b]
                if f0 == 0 or f0 * f1 < 0:
                    w = f0 / (f0 - f1) if f0 != f1 else 0.5
                    ph = phi - (1 - w) * 2 * math.pi / steps
                    guess = (p0[0] + w * (p1[0] - p0[0]), p0[1] + w * (p1[1] - p0[1]),
                             math.cos(ph), math.sin(ph))
                    r = _refine(inst, guess)
                    if r is not None:
                        _add(sols, r)
        prev = cur
    return sols


def multistart_solutions(inst, starts, rng, box):
    sols = []
    for _ in range(starts):
        ph = rng.uniform(-math.pi, math.pi)
        v = (rng.uniform(*box[0]), rng.uniform(*box[1]), math.cos(ph), math.sin(ph))
        r = _refine(inst, v)
        if r is not None:
            _add(sols, r)
    return sols


def random_instance(rng):
    a = [(0.0, 0.0), (round(rng.uniform(3, 6), 2), 0.0),
         (round(rng.uniform(-1, 5), 2), round(rng.uniform(2, 6), 2))]
    b = [(0.0, 0.0), (round(rng.uniform(1, 5), 2), 0.0),
         (round(rng.uniform(-1, 4), 2), round(rng.uniform(1, 5), 2))]
    px, py, phi = rng.uniform(0, 5), rng.uniform(0, 5), rng.uniform(-math.pi, math.pi)
    inst = {"A": a, "B": b, "rho": [0, 0, 0]}
    c, s = math.cos(phi), math.sin(phi)
    rho = []
    for (ax, ay), (bx, by) in zip(a, b):
        rho.append(round(math.hypot(px + c * bx - s * by - ax, py + s * bx + c * by - ay), 4))
    inst["rho"] = rho
    return inst


def xy_box(inst):
    """Intersection of the boxes of the discs |(x,y) - A_i| <= rho_i + |B_i|, rounded out."""
    lo = [-math.inf, -math.inf]
    hi = [math.inf, math.inf]
    for (ax, ay), (bx, by), rho in zip(inst["A"], inst["B"], inst["rho"]):
        r = rho + math.hypot(bx, by)
        for k, a in enumerate((ax, ay)):
            lo[k] = max(lo[k], a - r)
            hi[k] = min(hi[k], a + r)
    return [(math.floor(lo[k] * 100) / 100, math.ceil(hi[k] * 100) / 100) for k in range(2)]


def cuik_text(inst, seed):
    box = xy_box(inst)
    lines = ["% Planar 3-RPR parallel robot, forward kinematics (direct position analysis).",
             "%% Generated by examples/tools/rpr3_instance.py (seed %d); do not edit." % seed,
             "% Base anchors A_i, platform anchors B_i (platform frame), leg lengths rho_i.",
             "% Unknowns: platform position (x, y), orientation (c, s) = (cos phi, sin phi).",
             "% Leg i: |(x,y) + R(c,s) B_i - A_i|^2 = rho_i^2, expanded into monomials.",
             "% Expected: 6 real solutions (the maximum for this robot).",
             "", "[CONSTANTS]"]
    for i in range(3):
        (ax, ay), (bx, by), rho = inst["A"][i], inst["B"][i], inst["rho"][i]
        n = i + 1
        lines += [" ax%d := %r" % (n, ax), " ay%d := %r" % (n, ay),
                  " bx%d := %r" % (n, bx), " by%d := %r" % (n, by),
                  " rho%d := %r" % (n, rho),
                  " nb%d := bx%d^2 + by%d^2" % (n, n, n),
                  " k%d := ax%d*bx%d + ay%d*by%d" % (n, n, n, n, n),
                  " m%d := ay%d*bx%d - ax%d*by%d" % (n, n, n, n, n),
                  " e%d := rho%d^2 - ax%d^2 - ay%d^2" % (n, n, n, n)]
    lines += ["", "[SYSTEM VARS]",
              " x : [%r, %r]" % box[0], " y : [%r, %r]" % box[1],
              " c : [-1, 1]", " s : [-1, 1]", "", "[SYSTEM EQS]", " c^2 + s^2 = 1;"]
    for n in range(1, 4):
        (ax, ay), (bx, by) = inst["A"][n - 1], inst["B"][n - 1]
        nb, k, m = bx * bx + by * by, ax * bx + ay * by, ay * bx - ax * by
        # (written sign, value of the constant factor, monomial); zero terms are dropped
        terms = [("+", 1, "x^2"), ("+", 1, "y^2"), ("+", nb, "nb{n}*c^2"),
                 ("+", nb, "nb{n}*s^2"), ("+", bx, "2*bx{n}*x*c"), ("-", by, "2*by{n}*x*s"),
                 ("+", bx, "2*bx{n}*y*s"), ("+", by, "2*by{n}*y*c"), ("-", ax, "2*ax{n}*x"),
                 ("-", ay, "2*ay{n}*y"), ("-", k, "2*k{n}*c"), ("-", m, "2*m{n}*s")]
        text = " ".join("%s %s" % (sg, mono.format(n=n)) for sg, val, mono in terms if val != 0)
        lines.append(" " + text[2:] + " = e%d;" % n)
    lines += ["", "[SEARCH]", " DEPTH FIRST", ""]
    return "\n".join(lines)


def build(max_seeds=5000):
    for seed in range(1, max_seeds + 1):
        inst = random_instance(random.Random(seed))
        sols = sweep_solutions(inst, 2000)
        if len(sols) == 6:
            break
    else:
        raise RuntimeError("no instance with 6 real solutions")
    fine = sweep_solutions(inst, 200000)
    multi = multistart_solutions(inst, 3000, random.Random(7), xy_box(inst))
    all_sols = []
    for v in fine + multi:
        _add(all_sols, v)
    print("rpr3 seed %d: sweep %d, multistart %d, union %d"
          % (seed, len(fine), len(multi), len(all_sols)), file=sys.stderr)
    with open(os.path.join(EXAMPLES, "rpr3", "rpr3.cuik"), "w") as f:
        f.write(cuik_text(inst, seed))
    all_sols.sort(key=lambda v: math.atan2(v[3], v[2]))
    return {"seed": seed, "instance": inst, "sweep_count": len(fine),
            "multistart_count": len(multi), "box": xy_box(inst),
            "points": [dict(zip(("x", "y", "c", "s"), v)) for v in all_sols]}


if __name__ == "__main__":
    d = build()
    print(d["seed"], d["instance"], len(d["points"]))
