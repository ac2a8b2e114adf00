"""Reference points for the cyclohexane and cyclooctane examples.

Ideal chair (cyclohexane) and crown (cyclooctane) conformations are built from their
symmetric coordinates (atoms on a circle of radius R, heights alternating +-h) and moved to
the example frame (p1 at the origin, p2 on +X, p3 in the XY plane with y > 0). Points of the
positive-dimensional families come from Newton projections of random starts and, for the
cyclohexane boat/twist-boat curve, from tracing the whole curve by predictor-corrector
continuation (which also shows that it is one closed loop).
"""

import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cuikfile  # noqa: E402
import numeric  # noqa: E402

EXAMPLES = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def _dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def _unit(a):
    n = math.sqrt(_dot(a, a))
    return [v / n for v in a]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def to_frame(atoms):
    """Coordinates in the frame p1 = 0, p2 on +X, p3 in the XY plane with y > 0."""
    e1 = _unit(_sub(atoms[1], atoms[0]))
    v = _sub(atoms[2], atoms[0])
    e2 = _unit([v[i] - _dot(v, e1) * e1[i] for i in range(3)])
    e3 = _cross(e1, e2)
    return [[_dot(_sub(p, atoms[0]), e) for e in (e1, e2, e3)] for p in atoms]


def symmetric_ring(n):
    """Atoms on a circle with alternating heights: chair (n=6) or crown (n=8)."""
    d2 = 8.0 / 3.0
    # 1-3 pairs share the height: chord of angle 4*pi/n equals sqrt(d2).
    rad = math.sqrt(d2) / (2 * math.sin(2 * math.pi / n))
    # bonds: horizontal chord of 2*pi/n and vertical 2h give length 1.
    h = 0.5 * math.sqrt(1 - (2 * rad * math.sin(math.pi / n)) ** 2)
    return [[rad * math.cos(2 * math.pi * k / n), rad * math.sin(2 * math.pi * k / n),
             h if k % 2 == 0 else -h] for k in range(n)]


def atoms_to_point(atoms):
    pt = {}
    for k in range(3, len(atoms)):
        for c, v in zip("xyz", atoms[k]):
            pt["%s%d" % (c, k + 1)] = v
    return pt


def mirror(pt):
    return {k: (-v if k.startswith("z") else v) for k, v in pt.items()}


def _vec(system, pt):
    return [pt[v] for v in system.variables]


def _dist(a, b):
    return max(abs(x - y) for x, y in zip(a, b))


def random_projections(system, count, rng, tol=1e-14):
    """Newton (minimum-norm Gauss-Newton) projections of random points of the box."""
    func, jac = numeric.system_functions(system)
    out = []
    tries = 0
    while len(out) < count and tries < 50 * count:
        tries += 1
        x0 = [rng.uniform(*system.ranges[v]) for v in system.variables]
        x, _ = numeric.newton(func, jac, x0, tol=tol, max_iter=80, max_step=0.3)
        if x is None:
            continue
        if all(system.ranges[v][0] <= val <= system.ranges[v][1]
               for v, val in zip(system.variables, x)):
            out.append(dict(zip(system.variables, x)))
    return out


def trace_curve(system, start, step=0.04, max_steps=20000):
    """Traces a 1-D solution curve from `start`; returns the list of points (closed loop)."""
    func, jac = numeric.system_functions(system)
    x = _vec(system, start)
    n = len(x)
    # initial tangent: null vector of J, normalised by an arbitrary reference row
    ref = [1.0] * n
    pts = [list(x)]
    tan = None
    length = 0.0
    for it in range(max_steps):
        j = jac(x)
        row = tan if tan is not None else ref
        t = numeric.gauss_newton_step(j + [row], [0.0] * len(j) + [-1.0])
        nt = math.sqrt(sum(v * v for v in t))
        t = [v / nt for v in t]
        if tan is not None and sum(a * b for a, b in zip(t, tan)) < 0:
            t = [-v for v in t]
        tan = t
        pred = [a + step * b for a, b in zip(x, t)]

        def f_aug(y, pred=pred, t=t):
            return func(y) + [sum((a - b) * c for a, b, c in zip(y, pred, t))]

        def j_aug(y, t=t):
            return jac(y) + [list(t)]

        y, _ = numeric.newton(f_aug, j_aug, pred, tol=1e-14, max_iter=30)
        if y is None:
            raise RuntimeError("continuation corrector failed at step %d" % it)
        length += math.sqrt(sum((a - b) ** 2 for a, b in zip(y, x)))
        x = y
        pts.append(list(x))
        if length > 10 * step and _dist(x, pts[0]) < 0.6 * step:
            return pts, length
    raise RuntimeError("curve did not close")


def cyclohexane_data(rng_seed=3):
    system = cuikfile.parse_file(os.path.join(EXAMPLES, "cyclohexane", "cyclohexane.cuik"))
    chair = atoms_to_point(to_frame(symmetric_ring(6)))
    chairs = [numeric.refine_point(system, chair), numeric.refine_point(system, mirror(chair))]
    # Classify random Newton projections: full rank -> isolated, rank 8 -> the curve.
    rng = random.Random(rng_seed)
    isolated, on_curve = [], []
    for pt in random_projections(system, 300, rng):
        rank, _ = numeric.numerical_rank(numeric.jacobian_at(system, pt), 1e-7)
        vec = _vec(system, pt)
        if rank == len(system.variables):
            if all(_dist(vec, _vec(system, q)) > 1e-6 for q in isolated):
                isolated.append(pt)
        else:
            on_curve.append(pt)
    pts, length = trace_curve(system, on_curve[0])
    # every other random projection that landed on the curve must be on the traced loop
    def near_loop(pt):
        v = _vec(system, pt)
        return min(_dist(v, q) for q in pts)
    max_off = max(near_loop(p) for p in on_curve)
    samples = [dict(zip(system.variables, pts[k]))
               for k in range(0, len(pts) - 1, max(1, (len(pts) - 1) // 24))]
    mirror_off = max(near_loop(mirror(p)) for p in samples)
    return {"system": system, "chairs": chairs, "isolated_found": isolated,
            "random_projections": len(on_curve) + 0, "curve_samples": samples,
            "curve_length": length, "curve_points": len(pts),
            "max_distance_random_curve_points_to_loop": max_off,
            "max_distance_mirrored_samples_to_loop": mirror_off,
            "z_range_on_curve": (min(p[system.variables.index("z4")] for p in pts),
                                 max(p[system.variables.index("z4")] for p in pts))}


def cyclooctane_data(rng_seed=5, count=8):
    system = cuikfile.parse_file(os.path.join(EXAMPLES, "cyclooctane", "cyclooctane.cuik"))
    crown = atoms_to_point(to_frame(symmetric_ring(8)))
    crowns = [numeric.refine_point(system, crown), numeric.refine_point(system, mirror(crown))]
    rng = random.Random(rng_seed)
    others = random_projections(system, count, rng)
    return {"system": system, "crowns": crowns, "others": others}
