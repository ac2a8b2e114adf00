#!/usr/bin/env python3
"""Checks examples/expected.json against the example files.

For every entry: the .cuik file parses (no '{', no keyword used as a name, only scalar
monomial equations), a .param file with SIGMA exists beside it, and every reference point
  * assigns exactly the file's variables,
  * lies inside the declared ranges,
  * satisfies every equation (equalities to 1e-9, inequalities up to 1e-9),
  * has a Jacobian of the equalities whose numerical rank matches the claimed local
    dimension (n - dimension; n for the listed isolated points).
For complete 0-dimensional entries, the reference points are pairwise distinct and as many
as "solutions". Exits with status 1 on any failure.

Usage: python3 examples/tools/check_examples.py
"""

import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cuikfile  # noqa: E402
import numeric  # noqa: E402
import world_examples  # noqa: E402

EXAMPLES = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TOL = 1e-9


def read_param(path):
    keys = {}
    with open(path) as f:
        for line in f:
            line = re.split(r"%|#|//", line)[0].strip()
            if line:
                k, v = [t.strip() for t in line.split("=", 1)]
                keys[k.upper()] = v
    return keys


def check_point(system, pt, label, errors):
    names = set(system.variables)
    if set(pt) != names:
        errors.append("%s: variables %s missing, %s unknown"
                      % (label, sorted(names - set(pt)), sorted(set(pt) - names)))
        return False
    ok = True
    for v in system.variables:
        lo, hi = system.ranges[v]
        if not lo - 1e-12 <= pt[v] <= hi + 1e-12:
            errors.append("%s: %s = %r outside [%r, %r]" % (label, v, pt[v], lo, hi))
            ok = False
    for e in system.equations:
        r = e.residual(pt)
        bad = (abs(r) > TOL if e.cmp == "=" else
               (r > TOL if e.cmp == "<=" else r < -TOL))
        if bad:
            errors.append("%s: equation at line %d (%s) residual %.3e"
                          % (label, e.line, e.cmp, r))
            ok = False
    return ok


def check_entry(name, entry, errors):
    path = os.path.join(EXAMPLES, entry["file"])
    try:
        system = cuikfile.parse_file(path)
    except (OSError, cuikfile.CuikError) as exc:
        errors.append("%s: cannot parse %s: %s" % (name, entry["file"], exc))
        return None
    param = os.path.splitext(path)[0] + ".param"
    if not os.path.exists(param):
        errors.append("%s: missing %s" % (name, param))
    else:
        keys = read_param(param)
        if "SIGMA" not in keys:
            errors.append("%s: %s has no SIGMA" % (name, param))
        if "SMALL_SIGMA" in keys and float(keys["SMALL_SIGMA"]) > float(keys["SIGMA"]):
            errors.append("%s: SMALL_SIGMA > SIGMA" % name)
    n = len(system.variables)
    dim = entry["dimension"]
    pts = entry["reference_points"]
    if not pts:
        errors.append("%s: no reference points" % name)
    isolated = set(entry.get("isolated_points", []))
    min_sv = None
    for k, pt in enumerate(pts):
        label = "%s point %d" % (name, k)
        if not check_point(system, pt, label, errors):
            continue
        rank, sv = numeric.numerical_rank(numeric.jacobian_at(system, pt))
        want = n if (dim == 0 or k in isolated) else n - dim
        if rank != want:
            errors.append("%s: Jacobian rank %d, expected %d (singular values %s)"
                          % (label, rank, want, ["%.2e" % v for v in sv[:4]]))
        smallest = sv[len(sv) - want] if want else 0.0
        min_sv = smallest if min_sv is None else min(min_sv, smallest)
    if dim == 0 and entry.get("complete"):
        if len(pts) != entry["solutions"]:
            errors.append("%s: %d reference points for %d solutions"
                          % (name, len(pts), entry["solutions"]))
        for i in range(len(pts)):
            for j in range(i):
                if max(abs(pts[i][v] - pts[j][v]) for v in system.variables) < 1e-6:
                    errors.append("%s: points %d and %d coincide" % (name, i, j))
    if "isolated_solutions" in entry and len(isolated) != entry["isolated_solutions"]:
        errors.append("%s: isolated_points does not list %d points"
                      % (name, entry["isolated_solutions"]))
    for k, pt in enumerate(entry.get("excluded_by_inequality", [])):
        eq_ok = all(abs(e.residual(pt)) <= TOL for e in system.equations if e.cmp == "=")
        ineq_ok = all(check_point_ineq(e, pt) for e in system.equations if e.cmp != "=")
        if not eq_ok or ineq_ok:
            errors.append("%s: excluded point %d should satisfy the equalities and violate an "
                          "inequality" % (name, k))
    if "planted_point" in entry:
        check_point(system, entry["planted_point"], name + " planted point", errors)
        if not any(max(abs(entry["planted_point"][v] - p[v]) for v in system.variables) < 1e-8
                   for p in pts):
            errors.append("%s: planted point not among the reference points" % name)
    return system, len(pts), min_sv


def check_point_ineq(e, pt):
    r = e.residual(pt)
    return r <= TOL if e.cmp == "<=" else r >= -TOL


def main():
    with open(os.path.join(EXAMPLES, "expected.json")) as f:
        expected = json.load(f)
    errors = []
    for name, entry in expected.items():
        before = len(errors)
        if entry["file"].endswith(".world"):
            count, ranks = world_examples.check_world_entry(name, entry, errors)
            status = "ok" if len(errors) == before else "FAILED"
            what = ("%d solutions" % entry["solutions"] if entry["dimension"] == 0
                    else "dimension %d" % entry["dimension"])
            print("%-17s %-6s world, %s, %d reference configurations, closure ranks %s"
                  % (name, status, what, count, sorted(ranks)))
            continue
        res = check_entry(name, entry, errors)
        if res is None:
            continue
        system, npts, min_sv = res
        status = "ok" if len(errors) == before else "FAILED"
        what = ("%d solutions" % entry["solutions"] if entry["dimension"] == 0
                else "dimension %d" % entry["dimension"])
        print("%-14s %-6s %2d vars %2d eqs, %s, %d reference points, min relevant singular "
              "value %.3g" % (name, status, len(system.variables), len(system.equations),
                              what, npts, min_sv or 0.0))
    # every example folder must have an entry
    listed = {os.path.dirname(e["file"]) for e in expected.values()}
    for d in sorted(os.listdir(EXAMPLES)):
        if os.path.isdir(os.path.join(EXAMPLES, d)) and d != "tools" and d not in listed:
            errors.append("folder %s has no expected.json entry" % d)
    for e in errors:
        print("ERROR:", e)
    print("%d error(s)" % len(errors))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
