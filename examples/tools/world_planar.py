"""Reference configurations of the planar `.world` examples: welding0D/1D/2D, fourbar,
fivebar and rrr3 (see examples/README.md). Each mechanism is described here again, link by
link and joint by joint in the order of its world file, with kin.py's joint conventions; a
configuration is built from closed forms as link poses and turned into `.joints` values,
checking that every joint (loop-closing ones included) is assembled.
"""

import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kin  # noqa: E402
import numeric  # noqa: E402

Z = [0.0, 0.0, 0.0]


def circle_intersections(c1, r1, c2, r2):
    """Both intersections of two circles (left of c1->c2 first), or [] if they miss."""
    dx, dy = c2[0] - c1[0], c2[1] - c1[1]
    d = math.hypot(dx, dy)
    if d == 0.0 or d > r1 + r2 or d < abs(r1 - r2):
        return []
    t = (d * d + r1 * r1 - r2 * r2) / (2 * d)
    h = math.sqrt(max(r1 * r1 - t * t, 0.0))
    ex, ey = dx / d, dy / d
    return [(c1[0] + t * ex - s * h * ey, c1[1] + t * ey + s * h * ex) for s in (1, -1)]


def angle_to(p, q):
    return math.atan2(q[1] - p[1], q[0] - p[0])


def joints_of(mech, poses, lengths=None, tol=1e-12):
    q, res = mech.joints_from_poses(poses, lengths)
    if res > tol:
        raise ValueError("configuration does not assemble (joint residual %.3g)" % res)
    back, _ = mech.poses_from_joints(q)
    err = max(kin.distance(a, b) for a, b in zip(back, poses))
    if err > tol:
        raise ValueError("tree forward kinematics differs by %.3g" % err)
    return q


# ---- welding robot -----------------------------------------------------------------------------
L1, L2, L3, PX, PY = 1.0, 1.0, 1.3, 0.25, 2.05
RH = 0.08  # joint housing radius (welding worlds)


def welding_mechanism(variant):
    g, a1, a2, a3, slider = 0, 1, 2, 3, 4
    joints = [kin.revolute_z(g, a1, Z, Z), kin.revolute_z(a1, a2, [L1, 0, 0], Z),
              kin.revolute_z(a2, a3, [L2, 0, 0], Z)]
    names = ["ground", "link1", "link2", "link3"]
    if variant == 0:
        t = kin.mul(kin.trans(PX, PY, 0), kin.rz(math.pi / 2), kin.trans(-L3, 0, 0))
        joints.append(kin.Joint("fix", g, a3, transform=t))
        return kin.Mechanism(names, joints)
    names.append("slider")
    joints.append(kin.Joint("prismatic", g, slider, pa=[0, PY, 0], qa=[1, PY, 0], pb=Z,
                            qb=[1, 0, 0]))
    if variant == 1:
        t = kin.mul(kin.rz(math.pi / 2), kin.trans(-L3, 0, 0))
        joints.append(kin.Joint("fix", slider, a3, transform=t))
    else:
        joints.append(kin.revolute_z(slider, a3, Z, [L3, 0, 0]))
    return kin.Mechanism(names, joints)


def welding_poses(x, phi, elbow):
    """Poses with the tool tip at (x, PY) and tool angle phi, or None out of reach."""
    w = (x - L3 * math.cos(phi), PY - L3 * math.sin(phi))
    knees = circle_intersections((0.0, 0.0), L1, w, L2)
    if not knees:
        return None
    e = knees[0 if elbow > 0 else 1]
    return [kin.identity(), kin.planar_pose(0, 0, angle_to((0, 0), e)),
            kin.planar_pose(e[0], e[1], angle_to(e, w)), kin.planar_pose(w[0], w[1], phi),
            kin.planar_pose(x, PY, 0.0)]


def welding_configurations(variant):
    mech = welding_mechanism(variant)
    configs = []
    if variant == 0:
        for elbow in (1, -1):
            configs.append(joints_of(mech, welding_poses(PX, math.pi / 2, elbow)[:4]))
        return mech, configs
    if variant == 1:
        xmax = math.sqrt((L1 + L2) ** 2 - (PY - L3) ** 2)
        for x in [-1.8 + 0.3 * k for k in range(13)] + [-xmax, xmax]:
            for elbow in ((1, -1) if abs(x) < xmax else (1,)):
                configs.append(joints_of(mech, welding_poses(x, math.pi / 2, elbow)))
        return mech, configs
    for x in (-2.0, -1.0, 0.0, 0.7, 1.5, 2.3):
        for phi in (0.3, 0.9, 1.6, 2.4):
            for elbow in (1, -1):
                poses = welding_poses(x, phi, elbow)
                if poses is not None:
                    configs.append(joints_of(mech, poses))
    return mech, configs


def wrist_height_configuration(wx, wy, elbow=1):
    """A welding2D configuration whose wrist (the housing centre) is at (wx, wy)."""
    phi = math.asin((PY - wy) / L3)
    x = wx + L3 * math.cos(phi)
    return joints_of(welding_mechanism(2), welding_poses(x, phi, elbow))


RL = 0.04  # link radius (welding worlds)


def beam_gap(q):
    """Distance from link1 and link2 (cylinders of radius RL, housings of radius RH at the base,
    elbow and wrist) to the beam's lower side y = PY, for arms below it (negative: overlap)."""
    poses, _ = welding_mechanism(2).poses_from_joints(q)
    top = max(max(poses[1][1][3], poses[2][1][3]) + RH,  # base/elbow housings
              poses[2][1][3] + math.sin(planar_angle(poses[2])) * L2 + RH)  # wrist housing
    return PY - top


def planar_angle(pose):
    return math.atan2(pose[1][0], pose[0][0])


def welding_collision_samples():
    """Configurations on the welding2D set that clear, graze or hit the beam: the wrist
    housing (radius RH) reaches y = wy + RH against the beam's lower side PY. The clear ones
    come with their distance to the beam."""
    out = {"clear": [], "colliding": [], "clear_distances": []}
    for wx, wy in ((0.0, 0.75), (0.4, 1.5), (0.1, PY - RH - 0.01)):
        q = wrist_height_configuration(wx, wy)
        out["clear"].append(q)
        out["clear_distances"].append(beam_gap(q))
    for wx, wy in ((0.1, PY - RH + 0.001), (0.1, PY - RH + 0.02)):
        q = wrist_height_configuration(wx, wy)
        if beam_gap(q) >= 0:
            raise ValueError("a colliding sample does not reach the beam")
        out["colliding"].append(q)
    return out


# ---- four-bar --------------------------------------------------------------------------------
FA, FB, FC, FD = 1.0, 3.2, 2.4, 3.0


def fourbar_mechanism():
    g, crank, coupler, rocker = 0, 1, 2, 3
    return kin.Mechanism(["ground", "crank", "coupler", "rocker"], [
        kin.revolute_z(g, crank, Z, Z), kin.revolute_z(crank, coupler, [FA, 0, 0], Z),
        kin.revolute_z(coupler, rocker, [FB, 0, 0], [FC, 0, 0]),
        kin.revolute_z(rocker, g, Z, [FD, 0, 0])])


def fourbar_configurations():
    """24 crank angles x 2 assembly modes; mode +1 has Q left of P->D."""
    mech = fourbar_mechanism()
    configs, modes = [], []
    d = (FD, 0.0)
    for k in range(24):
        th = -math.pi + (k + 0.5) * 2 * math.pi / 24
        p = (FA * math.cos(th), FA * math.sin(th))
        for mode, q in zip((1, -1), circle_intersections(p, FB, d, FC)):
            poses = [kin.identity(), kin.planar_pose(0, 0, th),
                     kin.planar_pose(p[0], p[1], angle_to(p, q)),
                     kin.planar_pose(d[0], d[1], angle_to(d, q))]
            configs.append(joints_of(mech, poses))
            modes.append(mode)
    return mech, configs, modes


# ---- five-bar leg ------------------------------------------------------------------------------
VH, VT, VS = 0.2, 1.0, 1.6  # hip half-distance, thigh and shin lengths


def fivebar_mechanism():
    g, t1, t2, s1, s2 = 0, 1, 2, 3, 4
    return kin.Mechanism(["ground", "thigh1", "thigh2", "shin1", "shin2"], [
        kin.revolute_z(g, t1, [-VH, 0, 0], Z), kin.revolute_z(g, t2, [VH, 0, 0], Z),
        kin.revolute_z(t1, s1, [VT, 0, 0], Z), kin.revolute_z(t2, s2, [VT, 0, 0], Z),
        kin.revolute_z(s1, s2, [VS, 0, 0], [VS, 0, 0])])


def fivebar_poses(th1, th2, mode):
    h1, h2 = (-VH, 0.0), (VH, 0.0)
    k1 = (h1[0] + VT * math.cos(th1), h1[1] + VT * math.sin(th1))
    k2 = (h2[0] + VT * math.cos(th2), h2[1] + VT * math.sin(th2))
    feet = circle_intersections(k1, VS, k2, VS)
    if not feet:
        return None
    f = feet[0 if mode > 0 else 1]
    return [kin.identity(), kin.planar_pose(h1[0], h1[1], th1), kin.planar_pose(h2[0], h2[1], th2),
            kin.planar_pose(k1[0], k1[1], angle_to(k1, f)),
            kin.planar_pose(k2[0], k2[1], angle_to(k2, f))]


def fivebar_configurations():
    """Hip angles on a 6 x 6 grid, both knee modes (mode +1: foot right of knee1->knee2)."""
    mech = fivebar_mechanism()
    configs = []
    grid = [-math.pi + (k + 0.5) * 2 * math.pi / 6 for k in range(6)]
    for th1 in grid:
        for th2 in grid:
            for mode in (1, -1):
                poses = fivebar_poses(th1, th2 + 0.1, mode)
                if poses is not None:
                    configs.append(joints_of(mech, poses))
    return mech, configs


# ---- 3-RRR with locked actuators -----------------------------------------------------------
# The elbows sit where the 3-RPR example (examples/rpr3) has its base anchors, the distal
# links have its leg lengths and the platform its anchors: the forward kinematics is the same.
RA = [(0.0, 0.0), (3.71, 0.0), (2.27, 3.48)]
RB = [(0.0, 0.0), (3.42, 0.0), (2.13, 1.26)]
RHO = [4.1879, 3.529, 1.5759]
RPROX = 1.5  # proximal link length
RACT = [math.pi / 4, 3 * math.pi / 4, -math.pi / 2]  # locked actuator angles


def rrr_pivot(i):
    return (RA[i][0] - RPROX * math.cos(RACT[i]), RA[i][1] - RPROX * math.sin(RACT[i]))


def rrr_mechanism():
    """Links: ground, prox1..3 (1..3), dist1..3 (4..6), platform (7); per leg: fix, elbow,
    platform revolute."""
    names = ["ground", "prox1", "prox2", "prox3", "dist1", "dist2", "dist3", "platform"]
    joints = []
    for i in range(3):
        o = rrr_pivot(i)
        joints.append(kin.Joint("fix", 0, 1 + i, transform=kin.planar_pose(o[0], o[1], RACT[i])))
        joints.append(kin.revolute_z(1 + i, 4 + i, [RPROX, 0, 0], Z))
        joints.append(kin.revolute_z(4 + i, 7, [RHO[i], 0, 0], [RB[i][0], RB[i][1], 0]))
    return kin.Mechanism(names, joints)


def rrr_residual(v):
    x, y, phi = v
    c, s = math.cos(phi), math.sin(phi)
    out = []
    for (ax, ay), (bx, by), r in zip(RA, RB, RHO):
        px, py = x + c * bx - s * by - ax, y + s * bx + c * by - ay
        out.append(px * px + py * py - r * r)
    return out


def rrr_jacobian(v):
    x, y, phi = v
    c, s = math.cos(phi), math.sin(phi)
    rows = []
    for (ax, ay), (bx, by), _ in zip(RA, RB, RHO):
        px, py = x + c * bx - s * by - ax, y + s * bx + c * by - ay
        dpx, dpy = -s * bx - c * by, c * bx - s * by
        rows.append([2 * px, 2 * py, 2 * (px * dpx + py * dpy)])
    return rows


def rrr_platform_poses(starts=3000, seed=5):
    """Distinct real forward-kinematics solutions (x, y, phi) by multi-start Newton."""
    rng = random.Random(seed)
    sols, hits = [], []
    for _ in range(starts):
        v0 = [rng.uniform(-2, 5), rng.uniform(-1, 5), rng.uniform(-math.pi, math.pi)]
        v, _ = numeric.newton(rrr_residual, rrr_jacobian, v0, tol=1e-14, max_iter=60,
                              max_step=0.5)
        if v is None:
            continue
        v[2] = kin.wrap(v[2])
        for k, s in enumerate(sols):
            if max(abs(v[0] - s[0]), abs(v[1] - s[1]), abs(kin.wrap(v[2] - s[2]))) < 1e-8:
                hits[k] += 1
                break
        else:
            sols.append(v)
            hits.append(1)
    order = sorted(range(len(sols)), key=lambda k: sols[k])
    return [sols[k] for k in order], [hits[k] for k in order], starts


def rrr_configurations():
    mech = rrr_mechanism()
    sols, hits, starts = rrr_platform_poses()
    configs = []
    for x, y, phi in sols:
        poses = [kin.identity()]
        for i in range(3):
            o = rrr_pivot(i)
            poses.append(kin.planar_pose(o[0], o[1], RACT[i]))
        plat = kin.planar_pose(x, y, phi)
        for i in range(3):
            c = kin.apply(plat, [RB[i][0], RB[i][1], 0.0])
            poses.append(kin.planar_pose(RA[i][0], RA[i][1], angle_to(RA[i], c)))
        poses.append(plat)
        configs.append(joints_of(mech, poses, tol=1e-10))
    return mech, configs, sols, hits, starts
