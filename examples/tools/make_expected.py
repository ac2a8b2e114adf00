#!/usr/bin/env python3
"""Computes the expected results of every example and writes examples/expected.json.

Also (re)generates the script-made example files (sixr/sixr.cuik, rpr3/rpr3.cuik,
stewart/stewart.world, sixr/sixr.world). Every
reference point is computed from the mechanism's geometry (closed form where one exists,
Newton otherwise); check_examples.py then verifies them against the .cuik files.

Usage: python3 examples/tools/make_expected.py [--worlds-only]   (a few minutes; the Stewart
platform's multi-start Newton takes most of it)
"""

import json
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cuikfile  # noqa: E402
import numeric  # noqa: E402
import rings  # noqa: E402
import rpr3_instance  # noqa: E402
import sixr_instance  # noqa: E402
import world_examples  # noqa: E402
import world_spatial  # noqa: E402

EXAMPLES = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def two_link(l1, l2, wx, wy):
    """Both solutions (u1, u2) of l1*u1 + l2*u2 = W with unit u1, u2 (elbow +1, -1)."""
    w2 = wx * wx + wy * wy
    w = math.sqrt(w2)
    # projection of l1*u1 on W and the perpendicular offset
    t = (w2 + l1 * l1 - l2 * l2) / (2 * w)
    h = math.sqrt(max(l1 * l1 - t * t, 0.0))
    ex, ey = wx / w, wy / w
    out = []
    for sign in (1, -1):
        u1 = ((t * ex - sign * h * ey) / l1, (t * ey + sign * h * ex) / l1)
        u2 = ((wx - l1 * u1[0]) / l2, (wy - l1 * u1[1]) / l2)
        out.append((u1, u2))
    return out


def welding_point(l1, l2, l3, x, y, u3, elbow):
    (u1, u2) = two_link(l1, l2, x - l3 * u3[0], y - l3 * u3[1])[0 if elbow > 0 else 1]
    return {"u1_x": u1[0], "u1_y": u1[1], "u2_x": u2[0], "u2_y": u2[1],
            "u3_x": u3[0], "u3_y": u3[1]}


def welding():
    l1, l2, l3 = 1.0, 1.0, 1.3
    th = math.pi / 2
    u3 = (math.cos(th), math.sin(th))
    e0 = {
        "file": "welding0D/welding0D.cuik", "dimension": 0, "solutions": 2,
        "why": ("u3 = (cos theta, sin theta) = (0,1) is fixed, so links 1-2 must reach the "
                "wrist W = P - l3*u3 = (0.25, 0.75); |W| = sqrt(0.625) = 0.7906 lies strictly "
                "between |l1-l2| = 0 and l1+l2 = 2, so the circles |u1| = 1 and "
                "|W - l1*u1| = l2 meet in exactly 2 points (elbow up / elbow down)."),
        "reference_points": [welding_point(l1, l2, l3, 0.25, 2.05, u3, s) for s in (1, -1)],
        "complete": True,
        "closed_form": ("u1 = W/2 +- sqrt(1 - |W|^2/4) * (-Wy, Wx)/|W|, u2 = W - u1, with "
                        "W = (0.25, 0.75): u1 = (0.125 -+ 0.75*sqrt(1.35), 0.375 +- "
                        "0.25*sqrt(1.35))"),
        "paper_simplified_system": ("eliminating u1 and u3: 0.5*u2_x + 1.5*u2_y = 0.625 and "
                                    "u2_x^2 + u2_y^2 = 1, with u2_x in [-0.75, 1] and u2_y in "
                                    "[-0.25, 1] (paper, Fig. 5)"),
        "note": ("The paper's Example 1 constants (l1 = l2 = 1, l3 = 1.3, x = 0.25, y = 2.05, "
                 "theta = pi/2) have real solutions, so they are used as given."),
    }
    xmax = math.sqrt((l1 + l2) ** 2 - (2.05 - l3) ** 2)
    pts1 = []
    for k in range(-6, 7):
        x = 0.3 * k
        for s in (1, -1):
            p = welding_point(l1, l2, l3, x, 2.05, u3, s)
            p["x"] = x
            pts1.append(p)
    for x in (-xmax, xmax):
        p = welding_point(l1, l2, l3, x, 2.05, u3, 1)
        p["x"] = x
        pts1.append(p)
    e1 = {
        "file": "welding1D/welding1D.cuik", "dimension": 1,
        "components": 1,
        "why": ("x free in [-2,2], orientation fixed: for |x| < xmax = sqrt(4 - 0.75^2) = "
                "1.8540 the wrist W = (x, 0.75) is reachable in two ways (elbow up/down); at "
                "x = +-xmax the arm is stretched and the two branches join, so the solution "
                "set is one smooth closed curve; xmax < 2, so the range does not cut it."),
        "x_extent": [-xmax, xmax],
        "sampler": ("for x in [-xmax, xmax]: u3 = (0,1), W = (x, yb - l3), (u1, u2) = the two "
                    "solutions of u1 + u2 = W with |u1| = |u2| = 1"),
        "reference_points": pts1,
    }
    pts2 = []
    for x in (-2.0, -1.0, 0.0, 0.5, 1.5, 2.3):
        for phi in (0.3, 0.9, math.pi / 2, 2.2):
            wx, wy = x - l3 * math.cos(phi), 2.05 - l3 * math.sin(phi)
            if math.hypot(wx, wy) < l1 + l2:
                for s in (1, -1):
                    p = welding_point(l1, l2, l3, x, 2.05, (math.cos(phi), math.sin(phi)), s)
                    p["x"] = x
                    pts2.append(p)
    phi_min = math.asin((2.05 - (l1 + l2)) / l3)
    # x-extent: maximise l3*cos(phi) + sqrt(4 - (yb - l3*sin(phi))^2) (golden section; the
    # function is unimodal on [phi_min, pi/2]); by symmetry the minimum is its opposite.
    xr = lambda p: l3 * math.cos(p) + math.sqrt(max(0.0, (l1 + l2) ** 2  # noqa: E731
                                                    - (2.05 - l3 * math.sin(p)) ** 2))
    lo, hi = phi_min, math.pi / 2
    g = (math.sqrt(5) - 1) / 2
    for _ in range(200):
        m1, m2 = hi - g * (hi - lo), lo + g * (hi - lo)
        lo, hi = (m1, hi) if xr(m1) < xr(m2) else (lo, m2)
    x_ext = xr((lo + hi) / 2)
    e2 = {
        "file": "welding2D/welding2D.cuik", "dimension": 2,
        "components": 1,
        "why": ("x and the tool orientation phi (u3 = (cos phi, sin phi)) are free: the region "
                "D of (x, phi) with |W| <= 2, W = (x - l3 cos phi, yb - l3 sin phi), is a disc "
                "(phi in [asin(0.05/1.3), pi - asin(0.05/1.3)], an x interval for each phi); over "
                "its interior there are two configurations, merging on its boundary, so the "
                "solution set is a smooth surface homeomorphic to a sphere. |W| > 0 always "
                "(yb > l3), so there is no singular point."),
        "phi_extent": [phi_min, math.pi - phi_min],
        "x_extent": [-x_ext, x_ext],
        "sampler": ("for (x, phi) with |W| < 2: u3 = (cos phi, sin phi), W = (x, yb) - l3*u3, "
                    "(u1, u2) = the two solutions of u1 + u2 = W"),
        "reference_points": pts2,
    }
    return [("welding0D", e0), ("welding1D", e1), ("welding2D", e2)]


def planar2r():
    (u1a, u2a), (u1b, u2b) = two_link(1.0, 0.8, 1.2, 0.5)
    pa = {"c1": u1a[0], "s1": u1a[1], "c2": u2a[0], "s2": u2a[1]}
    pb = {"c1": u1b[0], "s1": u1b[1], "c2": u2b[0], "s2": u2b[1]}
    up, down = (pa, pb) if pa["s1"] > 0 else (pb, pa)
    why = ("|p| = 1.3 lies strictly between l1-l2 = 0.2 and l1+l2 = 1.8: two configurations, "
           "theta1 = atan2(0.5,1.2) +- acos((1.69 + 1 - 0.64)/(2*1.3)) = 0.39479 +- 0.66299, "
           "i.e. theta1 = 1.05778 (s1 = 0.8710 > 0) and theta1 = -0.26820 (s1 = -0.2650 < 0)")
    return [("planar2r", {"file": "planar2r/planar2r.cuik", "dimension": 0, "solutions": 1,
                          "why": why + "; s1 >= 0 keeps only the first.",
                          "complete": True, "reference_points": [up],
                          "excluded_by_inequality": [down]}),
            ("planar2r_both", {"file": "planar2r/planar2r_both.cuik", "dimension": 0,
                               "solutions": 2, "why": why + ".", "complete": True,
                               "reference_points": [up, down]})]


def fourbar():
    a, b, c, d = 1.0, 3.2, 2.4, 3.0
    pts, modes = [], []
    for k in range(24):
        t = 2 * math.pi * k / 24
        px, py = a * math.cos(t), a * math.sin(t)
        # Q on circle(P, b) and circle(D, c): reuse two_link from D: (P - D) + b*v = c*w
        for sign, sol in zip((1, -1), two_link_circles(px, py, b, d, 0.0, c)):
            qx, qy = sol
            pts.append({"u_x": math.cos(t), "u_y": math.sin(t), "v_x": (qx - px) / b,
                        "v_y": (qy - py) / b, "w_x": (qx - d) / c, "w_y": qy / c})
            modes.append(sign)
    return [("fourbar", {
        "file": "fourbar/fourbar.cuik", "dimension": 1, "components": 2,
        "why": ("Grashof crank-rocker (a + b = 4.2 < c + d = 5.4, shortest link = crank): "
                "|P - D| ranges over [d-a, d+a] = [2, 4], strictly inside (|b-c|, b+c) = (0.8, "
                "5.6), so for every crank angle there are exactly two assemblies that never "
                "merge: two disjoint smooth closed curves, each a graph over the crank angle."),
        "sampler": ("for crank angle t: u = (cos t, sin t), P = a*u, Q = the two intersections "
                    "of circle(P, b) and circle(D = (d,0), c), v = (Q-P)/b, w = (Q-D)/c; the "
                    "assembly mode is the sign of cross(D - P, Q - P)"),
        "reference_points": pts,
        "assembly_mode_of_points": modes,
    })]


def two_link_circles(cx1, cy1, r1, cx2, cy2, r2):
    """The two intersection points of two circles (left of c1->c2 first)."""
    dx, dy = cx2 - cx1, cy2 - cy1
    dd = math.hypot(dx, dy)
    t = (r1 * r1 - r2 * r2 + dd * dd) / (2 * dd)
    h = math.sqrt(r1 * r1 - t * t)
    mx, my = cx1 + t * dx / dd, cy1 + t * dy / dd
    return [(mx - h * dy / dd, my + h * dx / dd), (mx + h * dy / dd, my - h * dx / dd)]


def vector_multistart(path, points, starts=200, seed=1):
    """Newton from random points of the box on the .cuik system itself: how many distinct
    solutions it reaches and whether they are all among `points` (formulation check)."""
    system = cuikfile.parse_file(path)
    func, jac = numeric.system_functions(system)
    rng = random.Random(seed)
    found, converged = [], 0
    for _ in range(starts):
        x0 = [rng.uniform(*system.ranges[v]) for v in system.variables]
        x, _ = numeric.newton(func, jac, x0, tol=1e-12, max_iter=60, max_step=0.5)
        if x is None:
            continue
        converged += 1
        if all(max(abs(a - b) for a, b in zip(x, q)) > 1e-6 for q in found):
            found.append(x)
    known = [[p[v] for v in system.variables] for p in points]
    unknown = sum(1 for x in found
                  if min(max(abs(a - b) for a, b in zip(x, q)) for q in known) > 1e-8)
    return {"starts": starts, "converged": converged, "distinct": len(found),
            "not_among_reference_points": unknown}


def sixr():
    data = sixr_instance.build()
    n = len(data["points"])
    check = vector_multistart(os.path.join(EXAMPLES, "sixr", "sixr.cuik"), data["points"])
    return [("sixr", {
        "file": "sixr/sixr.cuik", "dimension": 0, "solutions": n,
        "why": ("multi-start Newton found %d distinct real solutions (%d random starts in "
                "joint space, every solution hit at least %d times); to be confirmed by the "
                "complete solver. A general 6R has at most 16 (complex) solutions."
                % (n, data["starts"], min(data["hits"]))),
        "complete": False,
        "seed": data["seed"],
        "dh": {"alpha": data["dh"]["alpha"][1:6], "a": data["dh"]["a"][1:],
               "d": data["dh"]["d"][1:]},
        "planted_theta": data["theta_planted"],
        "solutions_theta": data["solutions_theta"],
        "newton_hits": data["hits"],
        "cuik_system_multistart": check,
        "planted_point": data["planted_point"],
        "reference_points": data["points"],
    })]


def rpr3():
    data = rpr3_instance.build()
    return [("rpr3", {
        "file": "rpr3/rpr3.cuik", "dimension": 0, "solutions": len(data["points"]),
        "why": ("the 3-RPR forward kinematics has at most 6 solutions; an orientation sweep "
                "(200000 steps, sign changes of leg 3 on both leg-1/leg-2 assembly branches, "
                "Newton-refined) found %d and 3000 multi-start Newton runs found %d; their "
                "union has %d distinct real solutions, so all 6 are real."
                % (data["sweep_count"], data["multistart_count"], len(data["points"]))),
        "complete": len(data["points"]) == 6,
        "seed": data["seed"],
        "instance": data["instance"],
        "reference_points": data["points"],
    })]


def cyclohexane():
    d = rings.cyclohexane_data()
    pts = d["chairs"] + d["curve_samples"]
    return [("cyclohexane", {
        "file": "cyclohexane/cyclohexane.cuik", "dimension": 1,
        "components": 1, "isolated_solutions": 2,
        "isolated_points": [0, 1],
        "why": ("9 equations in 9 unknowns would generically give isolated points, but the "
                "ring with all bond angles tetrahedral is flexible: the boat/twist-boat family is one closed curve "
                "(traced by continuation: %d steps, length %.4f in the 9-variable space, "
                "closing on itself; all %d random Newton projections that landed on a "
                "rank-deficient point are within %.3f of it; mirrored samples too). The two "
                "chairs are isolated (Jacobian rank 9) and mirror images under z -> -z; no "
                "other isolated solution was found by 300 random Newton projections."
                % (d["curve_points"], d["curve_length"], d["random_projections"],
                   d["max_distance_random_curve_points_to_loop"])),
        "chair_closed_form": ("p4 = (1, sqrt(2), -+sqrt(2/3)), p5 = (0, sqrt(2), "
                              "-+sqrt(2/3)), p6 = (-1/3, sqrt(2)/3, -+sqrt(2/3))"),
        "curve_length": d["curve_length"],
        "z4_extent_on_curve": list(d["z_range_on_curve"]),
        "sampler": ("points 2.. are every ~1/24 of the loop traced from a Newton projection "
                    "(examples/tools/rings.py trace_curve)"),
        "reference_points": pts,
    })]


def cyclooctane():
    d = rings.cyclooctane_data()
    return [("cyclooctane", {
        "file": "cyclooctane/cyclooctane.cuik", "dimension": 2,
        "why": ("15 unknowns, 13 independent distance equations (Jacobian rank 13 at the "
                "reference points): a 2-dimensional solution set, the known cyclooctane "
                "conformation surface (with singular curves where its sheets meet)."),
        "crown_note": ("points 0 and 1 are the ideal crown (atoms on a circle of radius "
                       "sqrt(4/3), heights alternating +-h, h = sqrt(1 - (8/3)*(1 - sqrt(2)/2))/2, "
                       "rings.symmetric_ring) and its mirror image; the others are Newton "
                       "projections of random points of the box"),
        "reference_points": d["crowns"] + d["others"],
    })]


def main():
    """Recomputes every entry; with --worlds-only, only the .world entries (the others are kept
    from the existing expected.json)."""
    path = os.path.join(EXAMPLES, "expected.json")
    entries = {}
    if "--worlds-only" in sys.argv[1:]:
        with open(path) as f:
            entries = {k: v for k, v in json.load(f).items() if not v["file"].endswith(".world")}
    else:
        for fn in (welding, planar2r, fourbar, sixr, rpr3, cyclohexane, cyclooctane):
            for name, entry in fn():
                entries[name] = entry
    world_spatial.write_generated_worlds()
    for name, entry in world_examples.entries(entries):
        entries[name] = entry
    with open(path, "w") as f:
        json.dump(entries, f, indent=1)
        f.write("\n")
    print("wrote %d entries" % len(entries), file=sys.stderr)


if __name__ == "__main__":
    main()
