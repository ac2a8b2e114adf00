"""Reference configurations of the spatial `.world` examples: cyclooctane_world (a ring of 8
atoms with rotatable bonds), stewart (a 6-6 Stewart-Gough platform at fixed leg lengths) and
sixr (the 6R arm of examples/sixr with its end effector fixed to the ground). Also writes the
generated world files (stewart/stewart.world, sixr/sixr.world). Mechanisms are described
with kin.py's joint conventions, in the order of their world files.
"""

import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kin  # noqa: E402
import numeric  # noqa: E402
import sixr_instance  # noqa: E402

EXAMPLES = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
Z = [0.0, 0.0, 0.0]


def fmt(v):
    return repr(float(v))


def numeric_jacobian(func, x, h=1e-7):
    f0 = func(x)
    cols = []
    for i in range(len(x)):
        xp, xm = list(x), list(x)
        xp[i] += h
        xm[i] -= h
        fp, fm = func(xp), func(xm)
        cols.append([(a - b) / (2 * h) for a, b in zip(fp, fm)])
    return [[cols[j][r] for j in range(len(x))] for r in range(len(f0))]


# ---- cyclooctane: 8 atoms, unit bonds, tetrahedral bond angles ----------------------------------
CA = math.acos(-1.0 / 3.0)  # bond angle
C, S = math.cos(CA), math.sin(CA)


def cyclooctane_mechanism():
    """Atom i's frame: origin at the atom, +X along the bond to atom i+1, the bond to atom i-1
    along (cos CA, sin CA, 0). Joint i (atom i -> atom i+1) turns about that bond; its
    references point to atom i-1 on A and to atom i+2 on B (perpendicular to the bond), so its
    value is the dihedral angle (i-1, i, i+1, i+2), 0 when cis."""
    joints = []
    for i in range(8):
        joints.append(kin.Joint("revolute", i, (i + 1) % 8, pa=Z, qa=[1, 0, 0], ra=[0, 1, 0],
                                pb=[C, S, 0], qb=Z, rb=[S, -C, 0]))
    return kin.Mechanism(["C%d" % (i + 1) for i in range(8)], joints)


def ring_closure(mech, q):
    """Entries of (product of the 8 joint transforms around the ring) - identity."""
    t = kin.identity()
    for jt, v in zip(mech.joints, q):
        t = kin.mul(t, jt.relative([v]))
    return [t[i][j] - (1.0 if i == j else 0.0) for i in range(3) for j in range(4)]


def ring_closure6(mech, q):
    """Six independent closure residuals near the identity: the translation and the skew part
    of the ring product (a full-rank Jacobian keeps the minimum-norm Newton step stable; the
    12-entry ring_closure is checked afterwards, which rules out rotations by pi)."""
    f = ring_closure(mech, q)
    r = [[f[4 * i + j] + (1.0 if i == j else 0.0) for j in range(3)] for i in range(3)]
    return [f[3], f[7], f[11], r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]]


def crown_torsion(mech):
    """tau with q_i = (-1)^i tau closing the ring (ternary search of the closure residual,
    which vanishes only at the crown on this line)."""
    f = lambda t: max(abs(v) for v in ring_closure(  # noqa: E731
        mech, [t if i % 2 == 0 else -t for i in range(8)]))
    lo, hi = 1.6, 1.8
    for _ in range(200):
        a, b = lo + (hi - lo) / 3, hi - (hi - lo) / 3
        lo, hi = (lo, b) if f(a) < f(b) else (a, hi)
    return (lo + hi) / 2


def cyclooctane_configurations(count=12, seed=8, step=0.35, every=3):
    """The crown (torsions alternating +-tau), its mirror image, and points of a random walk
    on the closure set from the crown (random torsion steps, each Newton-projected back with
    minimum-norm Gauss-Newton), one kept every `every` steps."""
    mech = cyclooctane_mechanism()
    func = lambda q: ring_closure6(mech, q)  # noqa: E731
    jac = lambda q: numeric_jacobian(func, q)  # noqa: E731
    tau = crown_torsion(mech)
    crown = [tau if i % 2 == 0 else -tau for i in range(8)]
    configs = [numeric.newton(func, jac, crown, tol=1e-14)[0],
               numeric.newton(func, jac, [-v for v in crown], tol=1e-14)[0]]
    rng = random.Random(seed)
    q, walked = configs[0], 0
    while len(configs) < count:
        trial = [v + rng.gauss(0, step) for v in q]
        got, _ = numeric.newton(func, jac, trial, tol=1e-14, max_iter=40, max_step=0.3)
        if got is None or max(abs(v) for v in ring_closure(mech, got)) > 1e-13:
            continue
        q = [kin.wrap(v) for v in got]
        walked += 1
        if walked % every == 0:
            configs.append(q)
    out = []
    for q in configs:
        poses, _ = mech.poses_from_joints(q)
        qq, res = mech.joints_from_poses(poses)
        if res > 1e-12:
            raise ValueError("ring does not close (%.3g)" % res)
        out.append(qq)
    return mech, out, tau


def frames_from_atoms(atoms):
    """Link poses of a ring given its atoms (bond lengths and angles must be exact): atom i's
    frame has +X towards atom i+1 and atom i-1 at (cos CA, sin CA, 0); expressed in the frame
    of atom 1 (the ground)."""
    n = len(atoms)
    frames = []
    for i in range(n):
        p, nxt, prv = atoms[i], atoms[(i + 1) % n], atoms[i - 1]
        x = kin.unit(kin.sub(nxt, p))
        y = kin.unit(kin.sub(kin.sub(prv, p), kin.scale(C, x)))
        frames.append(kin.from_columns(x, y, kin.cross(x, y), p))
    ground = kin.inv(frames[0])
    return [kin.mul(ground, f) for f in frames]


def cuik_reference_configurations(mech, points):
    """Joint values of the reference points of examples/cyclooctane (atoms p4..p8 in the frame
    p1 = 0, p2 = (1,0,0), p3 = (4/3, 2 sqrt(2)/3, 0))."""
    out = []
    for pt in points:
        atoms = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [4.0 / 3.0, 2 * math.sqrt(2) / 3, 0.0]]
        atoms += [[pt["%s%d" % (c, k)] for c in "xyz"] for k in range(4, 9)]
        q, res = mech.joints_from_poses(frames_from_atoms(atoms))
        if res > 1e-9:
            raise ValueError("cyclooctane reference point is not a ring (%.3g)" % res)
        out.append(q)
    return out


def cyclooctane_atoms(mech, q):
    poses, _ = mech.poses_from_joints(q)
    return [kin.translation(p) for p in poses]


def cuik_frame_point(atoms):
    """Variables x4..z8 of examples/cyclooctane (p1 = 0, p2 on +X, p3 in XY with y > 0)."""
    e1 = kin.unit(kin.sub(atoms[1], atoms[0]))
    v = kin.sub(atoms[2], atoms[0])
    e2 = kin.unit(kin.sub(v, kin.scale(kin.dot(v, e1), e1)))
    e3 = kin.cross(e1, e2)
    pt = {}
    for k in range(3, 8):
        d = kin.sub(atoms[k], atoms[0])
        for name, e in zip("xyz", (e1, e2, e3)):
            pt["%s%d" % (name, k + 1)] = kin.dot(d, e)
    return pt


# ---- Stewart-Gough platform ----------------------------------------------------------------------
def stewart_geometry():
    """Semi-regular hexagons (pairs of anchors 2*15 deg apart on radius 1, platform pairs on
    radius 0.55 turned by 60 deg) moved by fixed pseudo-random offsets so that the
    architecture is general; a planted pose gives the leg lengths (rounded to 4 decimals)."""
    rng = random.Random(66)
    base, plat = [], []
    for k in range(3):
        for sgn in (-1, 1):
            ab = math.radians(120 * k + sgn * 15)
            ap = math.radians(120 * k + 60 - sgn * 45)
            base.append([round(math.cos(ab) + rng.uniform(-0.08, 0.08), 3),
                         round(math.sin(ab) + rng.uniform(-0.08, 0.08), 3), 0.0])
            plat.append([round(0.55 * math.cos(ap) + rng.uniform(-0.05, 0.05), 3),
                         round(0.55 * math.sin(ap) + rng.uniform(-0.05, 0.05), 3), 0.0])
    # reorder the platform so leg i joins base anchor i to the nearest platform pair member
    plat = [plat[(i + 1) % 6] for i in range(6)]
    planted_p = [0.08, -0.05, 0.9]
    planted_r = kin.mul(kin.rz(0.2), kin.ry(0.1), kin.rx(-0.15))
    rho = []
    for a, b in zip(base, plat):
        c = kin.add(planted_p, kin.rotate(planted_r, b))
        rho.append(round(kin.norm(kin.sub(c, a)), 4))
    return base, plat, rho, planted_p, planted_r


def stewart_residual(base, plat, rho, p, r):
    out = []
    for a, b, l in zip(base, plat, rho):
        d = kin.sub(kin.add(p, kin.rotate(r, b)), a)
        out.append(kin.dot(d, d) - l * l)
    return out


def exp_so3(w):
    th = kin.norm(w)
    if th < 1e-14:
        return kin.identity()
    k = kin.scale(1 / th, w)
    c, s = math.cos(th), math.sin(th)
    kx = [[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]]
    r = [[(1.0 if i == j else 0.0) + s * kx[i][j] + (1 - c) * sum(kx[i][m] * kx[m][j]
          for m in range(3)) for j in range(3)] for i in range(3)]
    return kin.from_rotation(r)


def stewart_newton(base, plat, rho, p, r, iters=60):
    """Newton on (p, R) with R updated as R exp(w); returns (p, r) or None."""
    for _ in range(iters):
        f = stewart_residual(base, plat, rho, p, r)
        if max(abs(v) for v in f) < 1e-14:
            return p, r
        rows = []
        for a, b in zip(base, plat):
            d = kin.sub(kin.add(p, kin.rotate(r, b)), a)
            rtd = [sum(r[k][i] * d[k] for k in range(3)) for i in range(3)]  # R^T d
            rows.append([2 * v for v in d] + [2 * v for v in kin.cross(b, rtd)])
        dx = numeric.solve(rows, [-v for v in f])
        if dx is None:
            return None
        n = kin.norm(dx)
        if n > 0.5:
            dx = [v * 0.5 / n for v in dx]
        p = kin.add(p, dx[:3])
        r = kin.mul(r, exp_so3(dx[3:]))
        if kin.norm(p) > 1e3:
            return None
    f = stewart_residual(base, plat, rho, p, r)
    return (p, r) if max(abs(v) for v in f) < 1e-12 else None


def random_rotation(rng):
    q = [rng.gauss(0, 1) for _ in range(4)]
    n = math.sqrt(sum(v * v for v in q))
    w, x, y, z = [v / n for v in q]
    return kin.from_rotation([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                              [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                              [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def stewart_solutions(starts=8000, seed=7):
    """Distinct real forward-kinematics poses by multi-start Newton, with hit counts."""
    base, plat, rho, _, _ = stewart_geometry()
    rng = random.Random(seed)
    sols, hits = [], []
    for _ in range(starts):
        p0 = [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)]
        got = stewart_newton(base, plat, rho, p0, random_rotation(rng))
        if got is None:
            continue
        t = kin.from_rotation([row[:3] for row in got[1][:3]], got[0])
        for k, s in enumerate(sols):
            if kin.distance(s, t) < 1e-7:
                hits[k] += 1
                break
        else:
            sols.append(t)
            hits.append(1)
    order = sorted(range(len(sols)), key=lambda k: (sols[k][2][3], sols[k][0][3]))
    return [sols[k] for k in order], [hits[k] for k in order], starts


def stewart_mechanism():
    """Links: base (0), platform (1), leg1..leg6 (2..7, created by the sph_prs_sph joints);
    joints: per leg, base-leg spherical at a_i / leg origin, leg-platform spherical at the
    leg's far end / b_i."""
    base, plat, _, _, _ = stewart_geometry()
    joints = []
    for i in range(6):
        joints.append(kin.Joint("spherical", 0, 2 + i, pa=base[i], pb=Z))
        joints.append(kin.Joint("spherical", 2 + i, 1, pa=[1.0, 0, 0], pb=plat[i], scaled_a=True))
    names = ["base", "platform"] + ["leg%d" % (i + 1) for i in range(6)]
    return kin.Mechanism(names, joints, deform=list(range(2, 8)))


def stewart_configuration(mech, pose):
    """Joint values of a platform pose: each leg points from a_i to the platform anchor, with
    no spin about its own axis (Rz(alpha) Ry(beta))."""
    base, plat, _, _, _ = stewart_geometry()
    poses = [kin.identity(), pose] + [None] * 6
    lengths = [0.0] * 8
    for i in range(6):
        c = kin.apply(pose, plat[i])
        d = kin.sub(c, base[i])
        lengths[2 + i] = kin.norm(d)
        n = kin.unit(d)
        leg = kin.mul(kin.rz(math.atan2(n[1], n[0])), kin.ry(-math.asin(n[2])))
        leg[0][3], leg[1][3], leg[2][3] = base[i]
        poses[2 + i] = leg
    q, res = mech.joints_from_poses(poses, lengths)
    if res > 1e-11:
        raise ValueError("Stewart configuration does not assemble (%.3g)" % res)
    return q


def stewart_world_text():
    base, plat, rho, p, r = stewart_geometry()
    lines = ["% A 6-6 Stewart-Gough platform: base anchors a_i (z = 0), platform anchors b_i",
             "% (platform frame, z = 0), legs of fixed lengths rho_i (sph_prs_sph with the",
             "% range [rho_i, rho_i]). Forward kinematics: the platform poses with",
             "% |p + R b_i - a_i| = rho_i, isolated solutions (see examples/README.md).",
             "% Generated by examples/tools/world_spatial.py; do not edit.",
             "%% The leg lengths come from the planted pose p = (%s), R = Rz(0.2) Ry(0.1) "
             "Rx(-0.15)," % ", ".join("%g" % v for v in p),
             "% rounded to 4 decimals.",
             "%",
             "% Joint values (.joints): the 6 leg lengths, then per leg the Rz Ry Rx angles of",
             "% the base-leg spherical joint and of the leg-platform one.",
             "", "[CONSTANTS]"]
    for i in range(6):
        lines.append(" a%dx := %s  a%dy := %s" % (i + 1, fmt(base[i][0]), i + 1, fmt(base[i][1])))
    for i in range(6):
        lines.append(" b%dx := %s  b%dy := %s" % (i + 1, fmt(plat[i][0]), i + 1, fmt(plat[i][1])))
    for i in range(6):
        lines.append(" rho%d := %s" % (i + 1, fmt(rho[i])))
    lines += [" rs := 0.04  % anchor spheres", " rl := 0.02  % legs", "", "[LINKS]",
              " base : color (0.5,0.45,0.4)"]
    for i in range(6):
        lines.append("        sphere rs (a%dx,a%dy,0)" % (i + 1, i + 1))
    for i in range(6):
        j = (i + 1) % 6
        lines.append("        cylinder rl (a%dx,a%dy,0) (a%dx,a%dy,0) decoration"
                     % (i + 1, i + 1, j + 1, j + 1))
    lines.append(" platform : color (0.3,0.6,0.8)")
    for i in range(6):
        lines.append("        sphere rs (b%dx,b%dy,0)" % (i + 1, i + 1))
    cx, cy = sum(b[0] for b in plat) / 6, sum(b[1] for b in plat) / 6
    for i in range(6):
        lines.append("        cylinder rl (b%dx,b%dy,0) (%s,%s,0)" % (i + 1, i + 1, fmt(cx), fmt(cy)))
    lines += ["", "[JOINTS]"]
    for i in range(6):
        k = i + 1
        lines.append(" sph_prs_sph leg%d : base (a%dx,a%dy,0) platform (b%dx,b%dy,0)"
                     % (k, k, k, k, k))
        lines.append("     range [rho%d,rho%d] radius rl color (0.85,0.85,0.5)" % (k, k))
    return "\n".join(lines) + "\n"


# ---- 6R inverse kinematics -------------------------------------------------------------------
SIXR_SEED = 3


def sixr_dh():
    dh, theta = sixr_instance.random_instance(random.Random(SIXR_SEED))
    return dh, theta


def dh_step(dh, i, th):
    """Frame i in frame i-1 (modified DH): Rx(alpha_(i-1)) Tx(a_(i-1)) Rz(theta_i) Tz(d_i)."""
    return kin.mul(kin.rx(dh["alpha"][i - 1]), kin.trans(dh["a"][i - 1], 0, 0), kin.rz(th),
                   kin.trans(0, 0, dh["d"][i]))


def sixr_poses(dh, theta):
    poses = [kin.identity()]
    for i in range(1, 7):
        poses.append(kin.mul(poses[-1], dh_step(dh, i, theta[i - 1])))
    return poses


def sixr_target():
    dh, theta = sixr_dh()
    return sixr_poses(dh, theta)[6]


def sixr_axis_point(dh, i):
    """Joint i's axis (point, second point) in frame i-1."""
    al, a, d = dh["alpha"][i - 1], dh["a"][i - 1], dh["d"][i]
    z = [0.0, -math.sin(al), math.cos(al)]
    p = kin.add([a, 0.0, 0.0], kin.scale(d, z))
    return p, kin.add(p, z)


def sixr_mechanism():
    dh, _ = sixr_dh()
    joints = []
    for i in range(1, 7):
        p, q = sixr_axis_point(dh, i)
        joints.append(kin.Joint("revolute", i - 1, i, pa=p, qa=q, ra=[1, 0, 0], pb=Z,
                                qb=[0, 0, 1], rb=[1, 0, 0]))
    joints.append(kin.Joint("fix", 0, 6, transform=sixr_target()))
    return kin.Mechanism(["ground"] + ["link%d" % i for i in range(1, 7)], joints)


def sixr_configurations(solutions_theta):
    """Joint values (theta_1..theta_6) of the IK solutions, Newton-polished on the world model
    (fix-joint residual) and checked."""
    dh, _ = sixr_dh()
    mech = sixr_mechanism()
    target = sixr_target()
    def func(t):
        pose = sixr_poses(dh, t)[6]
        return [pose[r][c] - target[r][c] for r in range(3) for c in range(4)]

    out = []
    for th in solutions_theta:
        t, _ = numeric.newton(func, lambda t: numeric_jacobian(func, t), th, tol=1e-14)
        if t is None:
            raise ValueError("6R solution does not polish")
        q, res = mech.joints_from_poses(sixr_poses(dh, t))
        if res > 1e-12:
            raise ValueError("6R configuration does not assemble (%.3g)" % res)
        out.append(q)
    return mech, out


def sixr_world_text():
    dh, theta = sixr_dh()
    target = sixr_target()
    al, a, d = dh["alpha"], dh["a"], dh["d"]
    lines = ["%% Inverse kinematics of the general 6R arm of examples/sixr (seed %d of" % SIXR_SEED,
             "% sixr_instance.py) as a mechanism: links in modified (Craig) Denavit-Hartenberg",
             "% frames, joint i turning link i about z_i; the end effector (link6) is fixed to the",
             "% ground at the target pose (the forward kinematics of the planted angles), which",
             "% closes one loop: isolated solutions, the 8 real ones of sixr.cuik.",
             "% Generated by examples/tools/world_spatial.py; do not edit.",
             "%",
             "% Joint values (.joints): theta_1 .. theta_6, the DH joint angles (angle from",
             "% x_(i-1) to x_i about z_i; the reference vectors are the x axes).",
             "", "[CONSTANTS]"]
    for i in range(1, 6):
        lines.append(" al%d := %s" % (i, fmt(al[i])))
    for i in range(1, 7):
        lines.append(" a%d := %s" % (i, fmt(a[i])))
    for i in range(1, 7):
        lines.append(" d%d := %s" % (i, fmt(d[i])))
    lines += [" r := 0.03", "", "[LINKS]", " ground : color (0.4,0.4,0.4)",
              "          cylinder 0.08 (0,0,-0.2) (0,0,0)",
              "          cylinder r (0,0,0) (0,0,d1)"]
    colours = ["(0.8,0.3,0.1)", "(0.9,0.6,0.1)", "(0.3,0.6,0.2)", "(0.2,0.5,0.8)",
               "(0.5,0.3,0.7)", "(0.8,0.2,0.4)"]
    for i in range(1, 7):
        sep = "-" if i == 6 else ":"
        lines.append(" link%d %s color %s" % (i, sep, colours[i - 1]))
        lines.append("        cylinder r (0,0,-0.1) (0,0,0.1)")
        lines.append("        cylinder r (0,0,0) (a%d,0,0)" % i)
        if i < 6:
            n = i + 1
            lines.append("        cylinder r (a%d,0,0) (a%d,-d%d*sin(al%d),d%d*cos(al%d))"
                         % (i, i, n, i, n, i))
        else:
            lines.append("        sphere 0.05 (a6,0,0) red decoration  % the tool point")
    lines += ["", "[JOINTS]",
              " revolute: ground (0,0,d1) (0,0,d1+1) link1 (0,0,0) (0,0,1)",
              "           reference +(1,0,0) +(1,0,0)"]
    for i in range(2, 7):
        p = i - 1
        lines.append(" revolute: link%d (a%d,-d%d*sin(al%d),d%d*cos(al%d))" % (p, p, i, p, i, p))
        lines.append("           +(0,-sin(al%d),cos(al%d)) link%d (0,0,0) (0,0,1)" % (p, p, i))
        lines.append("           reference +(1,0,0) +(1,0,0)")
    m = target
    rows = "; ".join(",".join(fmt(m[r][c]) for c in range(4)) for r in range(3))
    lines += [" % the target pose of frame 6 (x_6, y_6, z_6 columns and origin O_6)",
              " fix: ground link6 Tr(%s)" % rows]
    return "\n".join(lines) + "\n"


def write_generated_worlds():
    for path, text in (("stewart/stewart.world", stewart_world_text()),
                       ("sixr/sixr.world", sixr_world_text())):
        full = os.path.join(EXAMPLES, path)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        with open(full, "w") as f:
            f.write(text)
