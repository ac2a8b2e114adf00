"""Rigid motions and the joint conventions of Cuik's `.joints` files, in plain python3.

An independent re-implementation (written from the documented conventions of
common/kinematics/joint_geometry.h, not from its code) used to compute reference
configurations of the `.world` examples:

* frame_a is a frame on link A with origin at the joint's anchor on A and x axis along the
  joint axis; its y axis is the reference vector (made perpendicular to x) when one is given,
  otherwise the coordinate axis least aligned with x made perpendicular (first one on ties);
  z = x cross y. frame_b is the same on link B.
* The pose of B relative to A is frame_a * Motion(q) * frame_b^-1 with Motion: revolute
  Rx(q0); prismatic Tx(q0); spherical Rz(q0) Ry(q1) Rx(q2); fix: the joint's transform.
* On a variable-length bar (sph_prs_sph leg) a point (x, y, z) of the bar frame is at
  (x * l, y, z): the far-end anchor (1, 0, 0) is at (l, 0, 0).

Transforms are 4x4 row-major lists of lists.
"""

import math


# ---- vectors --------------------------------------------------------------------------------
def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def scale(s, a):
    return [s * x for x in a]


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return [x / n for x in a]


def wrap(t):
    """The angle t in (-pi, pi]."""
    w = math.atan2(math.sin(t), math.cos(t))
    return math.pi if w == -math.pi else w


# ---- homogeneous transforms -------------------------------------------------------------------
def identity():
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def mul(*ts):
    out = ts[0]
    for t in ts[1:]:
        out = [[sum(out[i][k] * t[k][j] for k in range(4)) for j in range(4)] for i in range(4)]
    return out


def inv(t):
    r = [[t[j][i] for j in range(3)] for i in range(3)]  # transpose of the rotation
    p = [t[i][3] for i in range(3)]
    q = [-sum(r[i][k] * p[k] for k in range(3)) for i in range(3)]
    return [r[0] + [q[0]], r[1] + [q[1]], r[2] + [q[2]], [0.0, 0.0, 0.0, 1.0]]


def from_rotation(r, p=(0.0, 0.0, 0.0)):
    """Transform with rotation r (3x3, rows) and translation p."""
    return [list(r[0]) + [p[0]], list(r[1]) + [p[1]], list(r[2]) + [p[2]], [0.0, 0.0, 0.0, 1.0]]


def from_columns(x, y, z, p):
    return from_rotation([[x[i], y[i], z[i]] for i in range(3)], p)


def trans(x, y, z):
    t = identity()
    t[0][3], t[1][3], t[2][3] = x, y, z
    return t


def rot(axis, a):
    c, s = math.cos(a), math.sin(a)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    t = identity()
    t[i][i], t[i][j], t[j][i], t[j][j] = c, -s, s, c
    return t


def rx(a):
    return rot(0, a)


def ry(a):
    return rot(1, a)


def rz(a):
    return rot(2, a)


def apply(t, p):
    return [sum(t[i][k] * p[k] for k in range(3)) + t[i][3] for i in range(3)]


def rotate(t, v):
    return [sum(t[i][k] * v[k] for k in range(3)) for i in range(3)]


def translation(t):
    return [t[0][3], t[1][3], t[2][3]]


def column(t, j):
    return [t[0][j], t[1][j], t[2][j]]


def zyx_angles(t):
    """(z, y, x) with rotation(t) = Rz(z) Ry(y) Rx(x)."""
    y = math.atan2(-t[2][0], math.hypot(t[0][0], t[1][0]))
    return [math.atan2(t[1][0], t[0][0]), y, math.atan2(t[2][1], t[2][2])]


def distance(a, b):
    """Largest entry difference of two transforms."""
    return max(abs(a[i][j] - b[i][j]) for i in range(3) for j in range(4))


# ---- joints ---------------------------------------------------------------------------------
def perpendicular(x, preferred=None):
    """Unit vector perpendicular to the unit x (see the module comment)."""
    if preferred is not None:
        y = sub(preferred, scale(dot(preferred, x), x))
        if norm(y) > 1e-9 * max(1.0, norm(preferred)):
            return unit(y)
    k = min(range(3), key=lambda i: (abs(x[i]), i))
    e = [1.0 if i == k else 0.0 for i in range(3)]
    return unit(sub(e, scale(dot(e, x), x)))


def joint_frame(anchor, axis, reference=None):
    x = unit(axis)
    y = perpendicular(x, reference)
    return from_columns(x, y, cross(x, y), anchor)


class Joint:
    """One joint between links a and b (indices), with its frames on both links.

    kind: 'revolute', 'prismatic', 'spherical' or 'fix'. For revolute/prismatic, pa/qa (pb/qb)
    are the two axis points on A (B) and ra/rb the reference vectors (or None). For spherical,
    pa/pb are the centres (no limits here, so the frames are translations). For fix,
    transform is B's frame in A's frame. scaled_a/scaled_b: the anchor is the far end of a
    variable-length bar (given as (1,0,0), placed at (l,0,0)).
    """

    def __init__(self, kind, a, b, pa=None, qa=None, pb=None, qb=None, ra=None, rb=None,
                 transform=None, scaled_a=False, scaled_b=False):
        self.kind, self.a, self.b = kind, a, b
        self.scaled_a, self.scaled_b = scaled_a, scaled_b
        self.transform = transform
        if kind in ("revolute", "prismatic"):
            self.frame_a = joint_frame(pa, sub(qa, pa), ra)
            self.frame_b = joint_frame(pb, sub(qb, pb), rb)
        elif kind == "spherical":
            self.frame_a, self.frame_b = trans(*pa), trans(*pb)
        else:
            self.frame_a, self.frame_b = identity(), identity()

    def dof(self):
        return {"revolute": 1, "prismatic": 1, "spherical": 3, "fix": 0}[self.kind]

    def frames(self, la, lb):
        fa, fb = [list(r) for r in self.frame_a], [list(r) for r in self.frame_b]
        if self.scaled_a:
            fa[0][3] = la
        if self.scaled_b:
            fb[0][3] = lb
        return fa, fb

    def motion(self, q):
        if self.kind == "revolute":
            return rx(q[0])
        if self.kind == "prismatic":
            return trans(q[0], 0.0, 0.0)
        if self.kind == "spherical":
            return mul(rz(q[0]), ry(q[1]), rx(q[2]))
        return identity()

    def relative(self, q, la=0.0, lb=0.0):
        """Pose of B in A's frame for joint values q."""
        if self.kind == "fix":
            return self.transform
        fa, fb = self.frames(la, lb)
        return mul(fa, self.motion(q), inv(fb))

    def values(self, a_to_b, la=0.0, lb=0.0):
        """(joint values, residual) of the relative pose a_to_b: residual measures how far the
        motion is from one this joint allows (0 when the joint is assembled)."""
        if self.kind == "fix":
            return [], distance(a_to_b, self.transform)
        fa, fb = self.frames(la, lb)
        m = mul(inv(fa), a_to_b, fb)
        if self.kind == "revolute":
            q = [math.atan2(m[2][1], m[1][1])]
        elif self.kind == "prismatic":
            q = [m[0][3]]
        else:
            q = zyx_angles(m)
        return q, distance(m, self.motion(q))


class Mechanism:
    """Links (names; lengths of variable-length bars) and joints in declaration order."""

    def __init__(self, links, joints, deform=None):
        self.links = links
        self.joints = joints
        self.deform = list(deform or [])  # indices of variable-length bars, in link order
        self.tree = self._tree()

    def _tree(self):
        """Breadth-first spanning tree from link 0 (joints scanned in declaration order)."""
        parent = {0: None}
        order = [0]
        for link in order:
            for j, jt in enumerate(self.joints):
                for here, there, forward in ((jt.a, jt.b, True), (jt.b, jt.a, False)):
                    if here == link and there not in parent:
                        parent[there] = (j, forward, link)
                        order.append(there)
        if len(order) != len(self.links):
            raise ValueError("mechanism not connected")
        return parent, order

    def dof_count(self):
        return len(self.deform) + sum(j.dof() for j in self.joints)

    def joints_from_poses(self, poses, lengths=None):
        """(.joints values, largest joint residual) of a configuration given by link poses."""
        lengths = lengths or [0.0] * len(self.links)
        q = [lengths[i] for i in self.deform]
        worst = 0.0
        for jt in self.joints:
            rel = mul(inv(poses[jt.a]), poses[jt.b])
            v, res = jt.values(rel, lengths[jt.a], lengths[jt.b])
            q += v
            worst = max(worst, res)
        return q, worst

    def poses_from_joints(self, q):
        """Link poses along the spanning tree (loop-closing joints unused) and lengths."""
        lengths = [0.0] * len(self.links)
        for k, i in enumerate(self.deform):
            lengths[i] = q[k]
        offsets, at = [], len(self.deform)
        for jt in self.joints:
            offsets.append(at)
            at += jt.dof()
        parent, order = self.tree
        poses = [None] * len(self.links)
        poses[0] = identity()
        for link in order[1:]:
            j, forward, up = parent[link]
            jt = self.joints[j]
            rel = jt.relative(q[offsets[j]:offsets[j] + jt.dof()], lengths[jt.a], lengths[jt.b])
            poses[link] = mul(poses[up], rel if forward else inv(rel))
        return poses, lengths


def revolute_z(a, b, pa, pb, ra=(1.0, 0.0, 0.0), rb=(1.0, 0.0, 0.0)):
    """Revolute about +Z on both links at pa (on a) and pb (on b), references +X by default."""
    return Joint("revolute", a, b, pa=list(pa), qa=add(pa, [0, 0, 1]), pb=list(pb),
                 qb=add(pb, [0, 0, 1]), ra=list(ra), rb=list(rb))


def planar_pose(x, y, angle):
    return mul(trans(x, y, 0.0), rz(angle))
