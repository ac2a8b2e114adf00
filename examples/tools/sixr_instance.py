#!/usr/bin/env python3
"""Generates examples/sixr: inverse kinematics of a general 6R arm in vector form.

Conventions (modified Denavit-Hartenberg, Craig): z_i is the unit axis of joint i, x_i the
unit common normal from z_i to z_(i+1). Link parameters: a_i = distance from z_i to
z_(i+1) along x_i, alpha_i = twist from z_i to z_(i+1) about x_i, d_i = offset along z_i
from x_(i-1) to x_i, theta_i = joint angle from x_(i-1) to x_i about z_i. The base frame
gives x_0 = (1,0,0), z_1 = (0,0,1) (alpha_0 = a_0 = 0); the tool point is O_6 + a6*x_6.
Then
    z_(i+1) = cos(alpha_i) z_i + sin(alpha_i) (x_i x z_i)        (rotation about x_i)
    x_i = cos(theta_i) x_(i-1) + sin(theta_i) (z_i x x_(i-1))    (rotation about z_i)
    p   = sum_(i=1..6) d_i z_i + sum_(i=1..6) a_i x_i.
The target pose gives z_6, x_6 and p; the unknowns are z_2..z_5 and x_1..x_5 (27 scalars)
with equations |x_i|^2 = 1, x_i . z_i = 0, the 3 rotation components per link i=1..5 (the
last equated to the known z_6), the redundant |z_i|^2 = 1 (i=2..5) and the linear position
loop. theta_6 is then the angle from x_5 to x_6 about z_6 (no equation needed).

The script picks random DH parameters and joint angles (fixed seeds), computes the target by
forward kinematics, counts the real inverse-kinematics solutions by multi-start
Gauss-Newton on the joint angles, keeps the first instance with >= 8 real solutions, writes
examples/sixr/sixr.cuik and returns the data for expected.json (see make_expected.py).
"""

import json
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numeric  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.dirname(HERE)


# ---- small 3-vector helpers -----------------------------------------------------------------
def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def axpy(s, a, b):
    return [s * a[k] + b[k] for k in range(3)]


def rotate(v, axis, ang):
    """Rotation of v about the unit axis (v need not be orthogonal to it)."""
    c, s = math.cos(ang), math.sin(ang)
    k = cross(axis, v)
    d = dot(axis, v)
    return [c * v[i] + s * k[i] + (1 - c) * d * axis[i] for i in range(3)]


# ---- kinematics ---------------------------------------------------------------------------
def forward(dh, theta):
    """Returns (z[1..6], x[0..6], origins O[1..6], tool point p); lists are 0-padded."""
    alpha, a, d = dh["alpha"], dh["a"], dh["d"]
    x = [[1.0, 0.0, 0.0]] + [None] * 6
    z = [None, [0.0, 0.0, 1.0]] + [None] * 5
    o = [None] * 7
    origin = [0.0, 0.0, 0.0]
    for i in range(1, 7):
        if i > 1:
            z[i] = rotate(z[i - 1], x[i - 1], alpha[i - 1])
            origin = axpy(a[i - 1], x[i - 1], origin)
        x[i] = rotate(x[i - 1], z[i], theta[i - 1])
        o[i] = origin
        origin = axpy(d[i], z[i], origin)
    p = axpy(a[6], x[6], origin)
    return z, x, o, p


def residual(dh, theta, target):
    z, x, _, p = forward(dh, theta)
    return ([z[6][k] - target["z6"][k] for k in range(3)]
            + [x[6][k] - target["x6"][k] for k in range(3)]
            + [p[k] - target["p"][k] for k in range(3)])


def jacobian(dh, theta):
    """Geometric Jacobian of (z6, x6, p) with respect to the six joint angles."""
    z, x, o, p = forward(dh, theta)
    cols = []
    for i in range(1, 7):
        dz6 = cross(z[i], z[6])
        dx6 = cross(z[i], x[6])
        dp = cross(z[i], [p[k] - o[i][k] for k in range(3)])
        cols.append(dz6 + dx6 + dp)
    return [[cols[j][r] for j in range(6)] for r in range(9)]


def wrap(t):
    return math.atan2(math.sin(t), math.cos(t))


def solve_ik(dh, target, starts, rng):
    """Multi-start Gauss-Newton; returns (distinct solutions, hit counts)."""
    sols, hits = [], []
    for _ in range(starts):
        t0 = [rng.uniform(-math.pi, math.pi) for _ in range(6)]
        t, nf = numeric.newton(lambda t: residual(dh, t, target), lambda t: jacobian(dh, t),
                               t0, tol=1e-13, max_iter=50, max_step=0.5)
        if t is None:
            continue
        t = [wrap(v) for v in t]
        for k, s in enumerate(sols):
            if max(abs(wrap(u - v)) for u, v in zip(s, t)) < 1e-6:
                hits[k] += 1
                break
        else:
            sols.append(t)
            hits.append(1)
    return sols, hits


def random_instance(rng):
    alpha = [0.0] + [rng.choice([-1, 1]) * rng.uniform(0.35, math.pi - 0.35) for _ in range(5)]
    a = [0.0] + [round(rng.uniform(0.2, 1.0), 3) for _ in range(5)] + [round(rng.uniform(0.0, 0.4), 3)]
    d = [0.0] + [round(rng.uniform(-0.8, 0.8), 3) for _ in range(6)]
    alpha = [round(v, 4) for v in alpha]
    theta = [rng.uniform(-math.pi, math.pi) for _ in range(6)]
    return {"alpha": alpha, "a": a, "d": d}, theta


# ---- .cuik generation ---------------------------------------------------------------------
def _vec(name, known=None):
    """A vector as three (text, value) items: variables have value None."""
    if known is None:
        return [("%s_%s" % (name, c), None) for c in "xyz"]
    return [("%s%s" % (name, c), known[k]) for k, c in enumerate("xyz")]


def _mono(sign, *items):
    """Monomial text, or None if a known factor is exactly zero."""
    texts = []
    for text, val in items:
        if val is not None and val == 0.0:
            return None
        texts.append(text)
    return (sign, "*".join(texts))


def _equation(monos, rhs):
    monos = [m for m in monos if m is not None]
    out = ""
    for sign, text in monos:
        out += (" - " if sign < 0 else (" + " if out else "")) + text
    if out.startswith(" - "):
        out = "-" + out[3:]
    return " %s = %s;" % (out.strip(), rhs)


def cuik_text(dh, target, seed, theta):
    fmt = lambda v: repr(float(v))  # noqa: E731  (round-trip exact decimal)
    lines = ["% General 6R inverse kinematics in vector (quadratic) form.",
             "%% Generated by examples/tools/sixr_instance.py (seed %d); do not edit." % seed,
             "% Unknowns: joint axes z2..z5 and common normals x1..x5 (unit vectors).",
             "% Known: z1 = (0,0,1), x0 = (1,0,0) (base); z6, x6, tool point p (target pose).",
             "% Planted joint angles: " + " ".join("%.12f" % t for t in theta),
             "", "[CONSTANTS]"]
    for i in range(1, 6):
        lines.append(" al%d := %s" % (i, fmt(dh["alpha"][i])))
    for i in range(1, 6):
        lines.append(" ca%d := cos(al%d)" % (i, i))
        lines.append(" sa%d := sin(al%d)" % (i, i))
    for i in range(1, 7):
        lines.append(" a%d := %s" % (i, fmt(dh["a"][i])))
    for i in range(1, 7):
        lines.append(" d%d := %s" % (i, fmt(dh["d"][i])))
    lines += [" z1x := 0", " z1y := 0", " z1z := 1"]
    for name in ("z6", "x6", "p"):
        for k, c in enumerate("xyz"):
            lines.append(" %s%s := %s" % (name, c, fmt(target[name][k])))
    for c in "xyz":
        lines.append(" rhs%s := p%s - d1*z1%s - d6*z6%s - a6*x6%s" % (c, c, c, c, c))
    lines += ["", "[SYSTEM VARS]"]
    for i in range(1, 6):
        if i >= 2:
            lines.append(" " + "  ".join("z%d_%s : [-1,1]" % (i, c) for c in "xyz"))
        lines.append(" " + "  ".join("x%d_%s : [-1,1]" % (i, c) for c in "xyz"))
    lines += ["", "[SYSTEM EQS]"]
    z = {1: _vec("z1", [0.0, 0.0, 1.0]), 6: _vec("z6", target["z6"])}
    for i in range(2, 6):
        z[i] = _vec("z%d" % i)
    x = {i: _vec("x%d" % i) for i in range(1, 6)}
    lines.append(" % unit common normals and normals orthogonal to their joint axis")
    for i in range(1, 6):
        lines.append(_equation([(1, "%s^2" % x[i][k][0]) for k in range(3)], "1"))
        lines.append(_equation([_mono(1, x[i][k], z[i][k]) for k in range(3)], "0"))
    lines.append(" % redundant unit joint axes")
    for i in range(2, 6):
        lines.append(_equation([(1, "%s^2" % z[i][k][0]) for k in range(3)], "1"))
    lines.append(" % z(i+1) = ca_i*z_i + sa_i*(x_i cross z_i)")
    for i in range(1, 6):
        ca, sa = ("ca%d" % i, None), ("sa%d" % i, None)
        for k in range(3):
            k1, k2 = (k + 1) % 3, (k + 2) % 3
            monos = [_mono(-1, ca, z[i][k]),
                     _mono(-1, sa, x[i][k1], z[i][k2]),
                     _mono(1, sa, x[i][k2], z[i][k1])]
            if i < 5:
                lines.append(_equation([_mono(1, z[i + 1][k])] + monos, "0"))
            else:
                lines.append(_equation(monos, "-" + z[6][k][0]))
    lines.append(" % position loop: sum d_i z_i + a_i x_i = p")
    for k, c in enumerate("xyz"):
        monos = [_mono(1, ("d%d" % i, None), z[i][k]) for i in range(2, 6)]
        monos += [_mono(1, ("a%d" % i, None), x[i][k]) for i in range(1, 6)]
        lines.append(_equation(monos, "rhs%s" % c))
    lines += ["", "[SEARCH]", " DEPTH FIRST", ""]
    return "\n".join(lines)


def to_point(dh, theta):
    z, x, _, _ = forward(dh, theta)
    pt = {}
    for i in range(1, 6):
        for k, c in enumerate("xyz"):
            if i >= 2:
                pt["z%d_%s" % (i, c)] = z[i][k]
            pt["x%d_%s" % (i, c)] = x[i][k]
    return pt


def build(min_real=8, scan_starts=400, final_starts=4000, max_seeds=200):
    """Finds the instance, writes sixr.cuik, returns the expected.json entry data."""
    for seed in range(1, max_seeds + 1):
        rng = random.Random(seed)
        dh, theta = random_instance(rng)
        z, x, _, p = forward(dh, theta)
        target = {"z6": z[6], "x6": x[6], "p": p}
        sols, _ = solve_ik(dh, target, scan_starts, random.Random(1000 + seed))
        print("seed %d: %d real solutions (%d starts)" % (seed, len(sols), scan_starts),
              file=sys.stderr)
        if len(sols) >= min_real:
            break
    sols, hits = solve_ik(dh, target, final_starts, random.Random(99))
    print("seed %d final: %d real solutions, hits %s" % (seed, len(sols), hits), file=sys.stderr)
    path = os.path.join(EXAMPLES, "sixr", "sixr.cuik")
    with open(path, "w") as f:
        f.write(cuik_text(dh, target, seed, theta))
    planted = [wrap(t) for t in theta]
    order = sorted(range(len(sols)), key=lambda k: sols[k])
    return {
        "seed": seed, "dh": dh, "theta_planted": planted, "target": target,
        "solutions_theta": [sols[k] for k in order], "hits": [hits[k] for k in order],
        "starts": final_starts,
        "points": [to_point(dh, sols[k]) for k in order],
        "planted_point": to_point(dh, planted),
    }


if __name__ == "__main__":
    data = build()
    json.dump({k: v for k, v in data.items() if k != "points"}, sys.stdout, indent=1)
