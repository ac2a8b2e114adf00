// The map between points of a scalar (LINKS/FLINKS) system and configurations of its mechanism.
#include <cmath>

#include "kinematics/scalar_formulation.h"

namespace cuik::kinematics {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using world::JointKind;

namespace {

void Set(std::vector<double>& x, const std::array<int, 3>& ids, const Vector3d& v) {
  for (int c = 0; c < 3; ++c)
    if (ids[c] >= 0) x[ids[c]] = v[c];
}

Vector3d Get(const std::vector<double>& x, const std::array<int, 3>& ids) {
  return {x[ids[0]], x[ids[1]], x[ids[2]]};
}

void SetFrame(const LinkVariables& lv, const Matrix3d& r, std::vector<double>& x) {
  for (int f = 0; f < 3; ++f)
    if (lv.frame[f][0] >= 0) Set(x, lv.frame[f], r.col(f));
  if (lv.wp[0] < 0) return;
  // LINKS: w_c = u_a v_b and wp_c = u_b v_a, so that w - wp = u x v.
  for (int c = 0; c < 3; ++c) {
    const int a = (c + 1) % 3, b = (c + 2) % 3;
    x[lv.frame[2][c]] = r(a, 0) * r(b, 1);
    x[lv.wp[c]] = r(b, 0) * r(a, 1);
  }
}

void SetLimitVariables(const world::Joint& joint, const JointGeometry& g, const JointVariables& jv,
                       const Poses& poses, std::vector<double>& x) {
  if (jv.cosine[0] < 0) return;
  const Matrix3d& ra = poses[joint.link_a].linear();
  const Matrix3d& rb = poses[joint.link_b].linear();
  Vector3d w1, w2;
  if (joint.kind == JointKind::kSpherical) {
    w1 = ra * g.axis_a, w2 = rb * g.axis_b;
  } else if (joint.kind == JointKind::kUniversal) {
    const double c0 = jv.centre[0], c1 = jv.centre[1];
    w1 = ra * g.frame_a.linear() * Vector3d(0, std::cos(c0), std::sin(c0));
    w2 = rb * g.frame_b.linear() * Vector3d(0, -std::cos(c1), std::sin(c1));
  } else {
    const double c = jv.centre[0];
    w1 = ra * g.frame_a.linear() * Vector3d(0, std::cos(c), std::sin(c));
    w2 = rb * g.frame_b.linear().col(1);
  }
  Set(x, jv.w1, w1);
  Set(x, jv.w2, w2);
  if (joint.kind == JointKind::kUniversal) {
    x[jv.cosine[0]] = w1.dot(rb * g.axis_b);
    x[jv.cosine[1]] = w2.dot(ra * g.axis_a);
  } else {
    x[jv.cosine[0]] = w1.dot(w2);
  }
}

// A rotation whose first column is the bar direction u (the spin about u is not represented).
Matrix3d BarFrame(const Vector3d& u) {
  const Vector3d unit = u.normalized();
  const Vector3d y = PerpendicularTo(unit, Vector3d::Zero());
  Matrix3d r;
  r.col(0) = unit, r.col(1) = y, r.col(2) = unit.cross(y);
  return r;
}

Matrix3d FrameFromPoint(const LinkVariables& lv, const std::vector<double>& x) {
  if (lv.frame[1][0] < 0) return BarFrame(Get(x, lv.frame[0]));
  Matrix3d r;
  r.col(0) = Get(x, lv.frame[0]);
  r.col(1) = Get(x, lv.frame[1]);
  r.col(2) = lv.wp[0] >= 0 ? Vector3d(r.col(0).cross(r.col(1))) : Get(x, lv.frame[2]);
  return r;
}

}  // namespace

std::vector<double> ScalarPoint(const ScalarFormulation& f, const Mechanism& m, const Poses& poses,
                                const std::vector<double>& lengths, const std::vector<double>& q) {
  const world::World& w = m.world();
  std::vector<double> x(f.system.variables.size(), 0.0);
  for (size_t l = 1; l < w.links.size(); ++l) {
    const LinkVariables& lv = f.links[l];
    if (lv.frame[0][0] < 0) continue;  // connection links have no variables
    SetFrame(lv, poses[l].linear(), x);
    if (lv.length >= 0) x[lv.length] = lengths[l];
    if (lv.origin[0] >= 0) Set(x, lv.origin, poses[l].translation());
  }
  for (size_t j = 0; j < w.joints.size(); ++j) {
    const world::Joint& joint = w.joints[j];
    const JointVariables& jv = f.joints[j];
    const JointGeometry& g = m.geometry(static_cast<int>(j));
    if (jv.displacement >= 0) x[jv.displacement] = q[m.dofs().joint_offset[j]];
    if (jv.translation[0] >= 0)
      Set(x, jv.translation, poses[joint.link_b].translation() - poses[joint.link_a].translation());
    if (jv.patch[0] >= 0) {
      const double* uva = &q[m.dofs().joint_offset[j]];
      x[jv.patch[0]] = uva[0], x[jv.patch[1]] = uva[1], x[jv.patch[2]] = uva[0] * uva[1];
      x[jv.patch[3]] = PatchNormal(g, uva[0], uva[1]).norm();
    }
    if (jv.uni_u[0] >= 0) {
      Set(x, jv.uni_u, poses[joint.link_a].linear() * g.axis_a);
      Set(x, jv.uni_v, poses[joint.link_b].linear() * g.axis_b);
    }
    SetLimitVariables(joint, g, jv, poses, x);
  }
  return x;
}

Poses PosesFromScalarPoint(const ScalarFormulation& f, const Mechanism& m,
                           const std::vector<double>& x, std::vector<double>* lengths) {
  const world::World& w = m.world();
  Poses poses(w.links.size(), Isometry3d::Identity());
  lengths->assign(w.links.size(), 0.0);
  for (size_t l = 0; l < w.links.size(); ++l) {
    (*lengths)[l] = f.links[l].length >= 0 ? x[f.links[l].length] : w.links[l].length;
    if (l > 0 && f.links[l].frame[0][0] >= 0) poses[l].linear() = FrameFromPoint(f.links[l], x);
  }
  // Origins follow the tree: X_A(anchor_a) + delta = X_B(anchor_b).
  for (int l : m.tree().order) {
    const TreeStep step = m.tree().parent[l];
    if (step.joint < 0) continue;
    const world::Joint& joint = w.joints[step.joint];
    const JointGeometry& g = m.geometry(step.joint);
    const JointVariables& jv = f.joints[step.joint];
    Vector3d anchor_b = g.b_length_scaled ? Vector3d((*lengths)[joint.link_b], 0, 0) : g.anchor_b;
    if (jv.patch[0] >= 0) anchor_b = PatchPoint(g, x[jv.patch[0]], x[jv.patch[1]]);
    Vector3d delta = Vector3d::Zero();
    if (jv.displacement >= 0) delta = x[jv.displacement] * (poses[joint.link_a].linear() * g.axis_a);
    if (joint.kind == JointKind::kFree)
      delta = Get(x, joint.link_a == 0 ? f.links[joint.link_b].origin : jv.translation);
    const Vector3d anchor_a =
        g.a_length_scaled ? Vector3d((*lengths)[joint.link_a], 0, 0) : g.anchor_a;
    const Vector3d a_world = poses[joint.link_a].linear() * anchor_a;
    const Vector3d b_world = poses[joint.link_b].linear() * anchor_b;
    if (step.forward)
      poses[l].translation() = poses[joint.link_a].translation() + a_world + delta - b_world;
    else
      poses[l].translation() = poses[joint.link_b].translation() + b_world - delta - a_world;
  }
  PlaceConnectionLinks(w, poses);
  return poses;
}

}  // namespace cuik::kinematics
