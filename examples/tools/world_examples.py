"""Expected results of the `.world` examples (entries `*_world` and the world-only folders of
examples/expected.json) and their independent checks.

entries() computes every entry (reference `.joints` configurations from closed forms or
Newton, see world_planar.py and world_spatial.py); check_world_entry() re-verifies one entry
read back from expected.json: every reference configuration assembles every joint (loop
closures included), the local dimension of the configuration set in joint space (rank of the
loop-closure Jacobian), distinctness for complete 0-dimensional entries, and the map to the
`.cuik` counterpart, whose equations the configuration must satisfy (via cuikfile.py).
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cuikfile  # noqa: E402
import kin  # noqa: E402
import numeric  # noqa: E402
import world_planar as wp  # noqa: E402
import world_spatial as ws  # noqa: E402

EXAMPLES = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TOL = 1e-9


# ---- maps to the .cuik counterparts ------------------------------------------------------------
def planar_angle(pose):
    return math.atan2(pose[1][0], pose[0][0])


def unit_vector(prefix, angle):
    return {prefix + "_x": math.cos(angle), prefix + "_y": math.sin(angle)}


def welding_cuik_point(mech, q):
    poses, _ = mech.poses_from_joints(q)
    pt = {}
    for k in (1, 2, 3):
        pt.update(unit_vector("u%d" % k, planar_angle(poses[k])))
    if len(poses) > 4:  # the slider's origin is the contact point
        pt["x"] = poses[4][0][3]
    return pt


def fourbar_cuik_point(mech, q):
    poses, _ = mech.poses_from_joints(q)
    pt = unit_vector("u", planar_angle(poses[1]))
    pt.update(unit_vector("v", planar_angle(poses[2])))
    pt.update(unit_vector("w", planar_angle(poses[3])))
    return pt


def rpr3_cuik_point(mech, q):
    pose = mech.poses_from_joints(q)[0][7]
    return {"x": pose[0][3], "y": pose[1][3], "c": pose[0][0], "s": pose[1][0]}


def cyclooctane_cuik_point(mech, q):
    return ws.cuik_frame_point(ws.cyclooctane_atoms(mech, q))


def sixr_cuik_point(mech, q):
    dh, _ = ws.sixr_dh()
    return sixr_point(dh, q)


def sixr_point(dh, theta):
    poses = ws.sixr_poses(dh, theta)
    pt = {}
    for i in range(1, 6):
        for k, c in enumerate("xyz"):
            if i >= 2:
                pt["z%d_%s" % (i, c)] = poses[i][k][2]
            pt["x%d_%s" % (i, c)] = poses[i][k][0]
    return pt


# name -> (mechanism builder, .cuik counterpart file, point map, joint-space extra dimension)
MECHANISMS = {
    "welding0D_world": (lambda: wp.welding_mechanism(0), "welding0D/welding0D.cuik",
                        welding_cuik_point, 0),
    "welding1D_world": (lambda: wp.welding_mechanism(1), "welding1D/welding1D.cuik",
                        welding_cuik_point, 0),
    "welding2D_world": (lambda: wp.welding_mechanism(2), "welding2D/welding2D.cuik",
                        welding_cuik_point, 0),
    "fourbar_world": (wp.fourbar_mechanism, "fourbar/fourbar.cuik", fourbar_cuik_point, 0),
    "fivebar": (wp.fivebar_mechanism, None, None, 0),
    "rrr3": (wp.rrr_mechanism, "rpr3/rpr3.cuik", rpr3_cuik_point, 0),
    # + the spin and the length of every leg (lengths are fixed by their ranges, not equations)
    "stewart": (ws.stewart_mechanism, None, None, 12),
    "cyclooctane_world": (ws.cyclooctane_mechanism, "cyclooctane/cyclooctane.cuik",
                          cyclooctane_cuik_point, 0),
    "sixr_world": (ws.sixr_mechanism, "sixr/sixr.cuik", sixr_cuik_point, 0),
}


# ---- the entries -----------------------------------------------------------------------------
def welding_entries():
    _, c0 = wp.welding_configurations(0)
    _, c1 = wp.welding_configurations(1)
    _, c2 = wp.welding_configurations(2)
    dofs = ["q1 ground->link1", "q2 link1->link2", "q3 link2->link3"]
    return [
        ("welding0D_world", {
            "file": "welding0D/welding0D.world", "cuik_counterpart": "welding0D",
            "dimension": 0, "solutions": 2, "complete": True,
            "why": ("the fix joint puts the tool (link3) at the contact frame, so its angle is "
                    "theta = pi/2 and the wrist (link3's origin) is W = P - l3*(0,1) = "
                    "(0.25, 0.75); links 1-2 reach W with |W| = 0.7906 strictly inside "
                    "(|l1-l2|, l1+l2) = (0, 2) in exactly 2 ways (elbow up/down): the 2 "
                    "solutions of welding0D.cuik."),
            "dofs": dofs, "reference_joints": c0}),
        ("welding1D_world", {
            "file": "welding1D/welding1D.world", "cuik_counterpart": "welding1D",
            "dimension": 1, "components": 1,
            "why": ("the slider's origin is the contact (x, 2.05), the tool is fixed to it at "
                    "theta = pi/2: the configurations are those of welding1D.cuik, one smooth "
                    "closed curve with |x| <= sqrt(4 - 0.75^2) = 1.8540 inside the range "
                    "[-2, 2]."),
            "dofs": dofs + ["x ground->slider (prismatic)"],
            "sampler": "x = -1.8, -1.5, ..., 1.8 with both elbows, and the two stretched arms",
            "reference_joints": c1}),
        ("welding2D_world", {
            "file": "welding2D/welding2D.world", "cuik_counterpart": "welding2D",
            "dimension": 2, "components": 1,
            "why": ("slider at the contact (x, 2.05), tool turning about the contact with angle "
                    "phi: the configurations of welding2D.cuik, a smooth surface homeomorphic to "
                    "a sphere with x-extent about [-2.586, 2.586] inside [-3, 3]."),
            "dofs": dofs + ["x ground->slider (prismatic)", "phi slider->link3"],
            "sampler": ("contact x in (-2, -1, 0, 0.7, 1.5, 2.3), phi in (0.3, 0.9, 1.6, 2.4), "
                        "both elbows, where reachable"),
            "reference_joints": c2,
            "collision_samples": wp.welding_collision_samples(),
            "collision_why": ("only link1 and link2 (with the base, elbow and wrist housings of "
                              "radius 0.08) are checked against the beam (y >= 2.05); the "
                              "samples lie on the solution surface with the wrist centre at "
                              "(0, 0.75), (0.4, 1.5) and (0.1, 1.96) (clear by 1.22, 0.47 and "
                              "0.01: clear_distances) and at (0.1, 1.971) and (0.1, 1.99) (the "
                              "wrist housing enters the beam by 0.001 and 0.02).")}),
    ]


def fourbar_entry():
    _, configs, modes = wp.fourbar_configurations()
    return [("fourbar_world", {
        "file": "fourbar/fourbar.world", "cuik_counterpart": "fourbar",
        "dimension": 1, "components": 2,
        "why": ("the four-bar of fourbar.cuik (a = 1, b = 3.2, c = 2.4, d = 3, Grashof "
                "crank-rocker): every crank angle has two assemblies that never merge, so the "
                "configurations form two disjoint smooth closed curves."),
        "dofs": ["crank ground->crank", "coupler crank->coupler", "rocker coupler->rocker",
                 "ground rocker->ground"],
        "sampler": "24 crank angles x 2 assembly modes",
        "reference_joints": configs, "assembly_mode_of_points": modes})]


def fivebar_entry():
    _, configs = wp.fivebar_configurations()
    return [("fivebar", {
        "file": "fivebar/fivebar.world", "dimension": 2,
        "why": ("4 moving links and 5 revolute joints in one loop: 2 degrees of freedom; the "
                "knees are never more than 2h + 2lt = 2.4 < 2ls = 3.2 apart, so every pair of "
                "hip angles has two feet, and no signed sum of the bar lengths (0.4, 1, 1, 1.6, "
                "1.6) vanishes, so no configuration is singular: a smooth surface."),
        "dofs": ["hip1 ground->thigh1", "hip2 ground->thigh2", "knee1 thigh1->shin1",
                 "knee2 thigh2->shin2", "foot shin1->shin2"],
        "sampler": "hip angles on a 6 x 6 grid (hip2 shifted by 0.1), both feet",
        "reference_joints": configs})]


def rrr3_entry():
    _, configs, sols, hits, starts = wp.rrr_configurations()
    return [("rrr3", {
        "file": "rrr3/rrr3.world", "cuik_counterpart": "rpr3",
        "dimension": 0, "solutions": 6, "complete": True,
        "why": ("with the actuators locked the elbows are the base anchors A_i of rpr3 and the "
                "distal links keep the platform anchors at the rpr3 leg lengths: the 3-RPR "
                "forward kinematics (at most 6 solutions). Multi-start Newton on (x, y, phi) "
                "(%d starts) finds 6 distinct real poses, each hit >= %d times, the 6 "
                "solutions of rpr3 (whose sweep and multi-start also found exactly 6)."
                % (starts, min(hits))),
        "dofs": ["elbow1 prox1->dist1", "platform1 dist1->platform", "elbow2 prox2->dist2",
                 "platform2 dist2->platform", "elbow3 prox3->dist3", "platform3 dist3->platform"],
        "platform_poses": sols, "newton_hits": hits, "reference_joints": configs})]


def stewart_entry():
    mech = ws.stewart_mechanism()
    sols, hits, starts = ws.stewart_solutions()
    configs = [ws.stewart_configuration(mech, s) for s in sols]
    base, plat, rho, p, r = ws.stewart_geometry()
    return [("stewart", {
        "file": "stewart/stewart.world", "dimension": 0, "solutions": len(sols),
        "complete": True,
        "why": ("6 legs of fixed lengths between a planar base and a planar platform: the "
                "forward kinematics of a general 6-6 Stewart-Gough platform (at most 40 "
                "complex solutions, in mirror pairs z -> -z since both anchor sets are "
                "planar). Newton from %d random poses (position in [-2,2]^3, uniformly random "
                "rotation) finds %d distinct real poses (2 mirror pairs), each hit >= %d "
                "times, the planted one among them; the complete branch-and-prune solver "
                "('cuik solve stewart.world', FLINKS, SIGMA = 1e-3) also returns exactly 4 "
                "boxes, all verified, near these poses." % (starts, len(sols), min(hits))),
        "joint_space_note": ("in joint space every leg can also spin about its own axis, 6 "
                             "dimensions the scalar formulation does not have (the reference "
                             "configurations take spin 0 at the base joints); the leg lengths "
                             "are fixed by their ranges [rho_i, rho_i], not by equations"),
        "geometry": {"base": base, "platform": plat, "rho": rho, "planted_position": p},
        "platform_positions": [kin.translation(s) for s in sols], "newton_hits": hits,
        "reference_joints": configs})]


def cyclooctane_entry(cuik_points):
    mech, configs, tau = ws.cyclooctane_configurations()
    configs += ws.cuik_reference_configurations(mech, cuik_points)
    return [("cyclooctane_world", {
        "file": "cyclooctane/cyclooctane.world", "cuik_counterpart": "cyclooctane",
        "dimension": 2,
        "why": ("8 torsions and 6 closure constraints: the 2-dimensional conformation space of "
                "cyclooctane.cuik (unit bonds, tetrahedral angles)."),
        "dofs": ["torsion C%d-C%d" % (k, k % 8 + 1) for k in range(1, 9)],
        "crown_torsion": tau,
        "sampler": ("the crown (torsions alternating +-%.6f) and its mirror, 10 points of a "
                    "random walk on the closure set from the crown (each step Newton-projected; "
                    "these keep the crown family's symmetry q_i = q_i+4), and the 8 other "
                    "reference points of cyclooctane.cuik turned into torsions" % tau),
        "reference_joints": configs})]


def sixr_entry(solutions_theta):
    _, configs = ws.sixr_configurations(solutions_theta)
    return [("sixr_world", {
        "file": "sixr/sixr.world", "cuik_counterpart": "sixr",
        "dimension": 0, "solutions": 8, "complete": True,
        "why": ("the arm of sixr.cuik with link6 fixed at the target pose: its IK solutions are "
                "the 8 real ones of sixr (multi-start in joint space and on the .cuik system), "
                "here Newton-polished on the world's model; the .joints values are the DH joint "
                "angles theta_1..theta_6."),
        "dofs": ["theta%d link%d->link%d" % (i, i - 1, i) if i > 1 else "theta1 ground->link1"
                 for i in range(1, 7)],
        "reference_joints": configs})]


def entries(expected_cuik):
    """All world entries; expected_cuik gives the .cuik entries they build on."""
    out = []
    out += welding_entries()
    out += fourbar_entry()
    out += fivebar_entry()
    out += rrr3_entry()
    out += stewart_entry()
    out += cyclooctane_entry(expected_cuik["cyclooctane"]["reference_points"][2:])
    out += sixr_entry(expected_cuik["sixr"]["solutions_theta"])
    return out


# ---- checks ----------------------------------------------------------------------------------
def loop_closure(mech, q):
    """Residuals of the joints the spanning tree leaves out (they close the loops)."""
    poses, lengths = mech.poses_from_joints(q)
    parent, _ = mech.tree
    tree_joints = {v[0] for v in parent.values() if v is not None}
    out, at = [], len(mech.deform)
    for j, jt in enumerate(mech.joints):
        n = jt.dof()
        if j not in tree_joints:
            rel = kin.mul(kin.inv(poses[jt.a]), poses[jt.b])
            want = jt.relative(q[at:at + n], lengths[jt.a], lengths[jt.b])
            out += [rel[r][c] - want[r][c] for r in range(3) for c in range(4)]
        at += n
    return out


def check_world_entry(name, entry, errors):
    """Appends problems to errors; returns (number of configurations, dimension found)."""
    build, cuik_file, to_point, extra = MECHANISMS[name]
    mech = build()
    path = os.path.join(EXAMPLES, entry["file"])
    if not os.path.exists(path):
        errors.append("%s: missing %s" % (name, entry["file"]))
    if not os.path.exists(os.path.splitext(path)[0] + ".param"):
        errors.append("%s: missing .param beside %s" % (name, entry["file"]))
    system = cuikfile.parse_file(os.path.join(EXAMPLES, cuik_file)) if cuik_file else None
    configs = entry["reference_joints"]
    want_rank = mech.dof_count() - entry["dimension"] - extra
    ranks = set()
    for k, q in enumerate(configs):
        label = "%s configuration %d" % (name, k)
        if len(q) != mech.dof_count():
            errors.append("%s: %d values, expected %d" % (label, len(q), mech.dof_count()))
            continue
        poses, lengths = mech.poses_from_joints(q)
        back, res = mech.joints_from_poses(poses, lengths)
        if res > TOL:
            errors.append("%s: a joint is not assembled (residual %.3g)" % (label, res))
        if max(abs(kin.wrap(a - b)) for a, b in zip(back, q)) > TOL:
            errors.append("%s: joint values are not those of the configuration" % label)
        f = lambda v: loop_closure(mech, v)  # noqa: E731
        rank, _ = numeric.numerical_rank(ws.numeric_jacobian(f, q, h=1e-6))
        ranks.add(rank)
        if rank != want_rank:
            errors.append("%s: closure Jacobian rank %d, expected %d" % (label, rank, want_rank))
        if system is not None:
            pt = to_point(mech, q)
            for e in system.equations:
                if e.cmp == "=" and abs(e.residual(pt)) > TOL:
                    errors.append("%s: %s equation at line %d has residual %.3g"
                                  % (label, cuik_file, e.line, e.residual(pt)))
                    break
    if entry["dimension"] == 0 and entry.get("complete"):
        if len(configs) != entry["solutions"]:
            errors.append("%s: %d configurations for %d solutions"
                          % (name, len(configs), entry["solutions"]))
        for i in range(len(configs)):
            for j in range(i):
                if max(abs(kin.wrap(a - b)) for a, b in zip(configs[i], configs[j])) < 1e-6:
                    errors.append("%s: configurations %d and %d coincide" % (name, i, j))
    return len(configs), ranks
