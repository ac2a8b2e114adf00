#include "kinematics/joint_geometry.h"

#include <cmath>
#include <stdexcept>

namespace cuik::kinematics {

using Eigen::AngleAxisd;
using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using world::JointKind;

namespace {

Vector3d UnitAxis(const Vector3d& from, const Vector3d& to) {
  const Vector3d d = to - from;
  if (d.norm() < 1e-12) throw std::invalid_argument("joint axis of zero length");
  return d.normalized();
}

// A frame with origin o, x axis x (unit) and y axis the part of y_hint perpendicular to x.
Isometry3d FrameOf(const Vector3d& o, const Vector3d& x, const Vector3d& y_hint) {
  const Vector3d y = PerpendicularTo(x, y_hint);
  Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = x.cross(y);
  Isometry3d f = Isometry3d::Identity();
  f.linear() = r;
  f.translation() = o;
  return f;
}

bool IsFarEndOfDeformLink(const world::World& world, int link, const Vector3d& anchor) {
  return world.links[link].kind == world::LinkKind::kDeformX && std::abs(anchor.x()) > 0.0;
}

void SetAxialGeometry(const world::Joint& j, JointGeometry& g) {
  g.anchor_a = j.points[0];
  g.anchor_b = j.points[2];
  g.axis_a = UnitAxis(j.points[0], j.points[1]);
  g.axis_b = UnitAxis(j.points[2], j.points[3]);
  const Vector3d ref_a = j.has_reference ? j.reference[0] : Vector3d::Zero();
  const Vector3d ref_b = j.has_reference ? j.reference[1] : Vector3d::Zero();
  g.frame_a = FrameOf(g.anchor_a, g.axis_a, ref_a);
  g.frame_b = FrameOf(g.anchor_b, g.axis_b, ref_b);
}

void SetSphericalGeometry(const world::Joint& j, JointGeometry& g) {
  g.anchor_a = j.points[0];
  g.anchor_b = j.points[1];
  g.frame_a = Isometry3d::Identity();
  g.frame_b = Isometry3d::Identity();
  if (j.has_reference && j.reference[0].norm() > 1e-12 && j.reference[1].norm() > 1e-12) {
    // The cone limit is measured between the reference vectors: put both on the x axes.
    g.axis_a = j.reference[0].normalized();
    g.axis_b = j.reference[1].normalized();
    g.frame_a = FrameOf(g.anchor_a, g.axis_a, Vector3d::Zero());
    g.frame_b = FrameOf(g.anchor_b, g.axis_b, Vector3d::Zero());
  } else {
    g.frame_a.translation() = g.anchor_a;
    g.frame_b.translation() = g.anchor_b;
  }
}

Matrix3d Rx(double a) { return AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(); }
Matrix3d Ry(double a) { return AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(); }
Matrix3d Rz(double a) { return AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix(); }

// Angles (z, y, x) with r = Rz(z) * Ry(y) * Rx(x).
Vector3d ZyxAngles(const Matrix3d& r) {
  const double y = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  const double z = std::atan2(r(1, 0), r(0, 0));
  const double x = std::atan2(r(2, 1), r(2, 2));
  return {z, y, x};
}

}  // namespace

Vector3d PerpendicularTo(const Vector3d& x, const Vector3d& preferred) {
  Vector3d y = preferred - preferred.dot(x) * x;
  if (y.norm() > 1e-9 * std::max(1.0, preferred.norm())) return y.normalized();
  // The coordinate axis least aligned with x gives a well-conditioned perpendicular.
  Eigen::Index k;
  x.cwiseAbs().minCoeff(&k);
  const Vector3d e = Vector3d::Unit(k);
  return (e - e.dot(x) * x).normalized();
}

JointGeometry MakeJointGeometry(const world::World& world, const world::Joint& joint) {
  JointGeometry g;
  g.kind = joint.kind;
  switch (joint.kind) {
    case JointKind::kRevolute:
    case JointKind::kCRevolute:
    case JointKind::kPrismatic:
    case JointKind::kUniversal:
      SetAxialGeometry(joint, g);
      break;
    case JointKind::kSpherical:
      SetSphericalGeometry(joint, g);
      break;
    case JointKind::kInPatch: {
      const auto& p = joint.points;
      g.anchor_a = p[0];
      g.axis_a = UnitAxis(p[0], p[1]);
      g.frame_a = FrameOf(g.anchor_a, g.axis_a, Vector3d::Zero());
      g.anchor_b = p[2];
      g.patch = {p[2], p[3] - p[2], p[4] - p[2], p[2] - p[3] - p[4] + p[5]};
      if (PatchNormal(g, 0.5, 0.5).norm() < 1e-12)
        throw std::invalid_argument("the in_patch patch is degenerate (no normal)");
      break;
    }
    case JointKind::kFix:
      g.anchor_a = joint.transform.translation();
      g.frame_a = joint.transform;
      break;
    case JointKind::kFree:
      break;
  }
  g.a_length_scaled = IsFarEndOfDeformLink(world, joint.link_a, g.anchor_a);
  g.b_length_scaled = IsFarEndOfDeformLink(world, joint.link_b, g.anchor_b);
  return g;
}

Vector3d PatchPoint(const JointGeometry& g, double u, double v) {
  return g.patch[0] + u * g.patch[1] + v * g.patch[2] + u * v * g.patch[3];
}

Vector3d PatchNormal(const JointGeometry& g, double u, double v) {
  return (g.patch[1] + v * g.patch[3]).cross(g.patch[2] + u * g.patch[3]);
}

namespace {

Isometry3d PatchFrame(const JointGeometry& g, double u, double v) {
  return FrameOf(PatchPoint(g, u, v), PatchNormal(g, u, v).normalized(), g.patch[1] + v * g.patch[3]);
}

// The (u, v) whose patch point is nearest p (Gauss-Newton from the patch centre).
Eigen::Vector2d PatchCoordinates(const JointGeometry& g, const Vector3d& p) {
  Eigen::Vector2d uv(0.5, 0.5);
  for (int it = 0; it < 50; ++it) {
    Eigen::Matrix<double, 3, 2> j;
    j.col(0) = g.patch[1] + uv[1] * g.patch[3];
    j.col(1) = g.patch[2] + uv[0] * g.patch[3];
    const Vector3d r = PatchPoint(g, uv[0], uv[1]) - p;
    const Eigen::Vector2d step = (j.transpose() * j).ldlt().solve(j.transpose() * r);
    uv -= step;
    if (step.norm() < 1e-15) break;
  }
  return uv;
}

}  // namespace

Isometry3d JointMotion(const world::Joint& joint, const double* q) {
  Isometry3d m = Isometry3d::Identity();
  switch (joint.kind) {
    case JointKind::kRevolute:
    case JointKind::kCRevolute:
      m.linear() = Rx(q[0]);
      break;
    case JointKind::kPrismatic:
      m.translation() = Vector3d(q[0], 0, 0);
      break;
    case JointKind::kSpherical:
      m.linear() = Rz(q[0]) * Ry(q[1]) * Rx(q[2]);
      break;
    case JointKind::kUniversal:
      m.linear() = Rx(q[0]) * Rz(M_PI / 2) * Rx(q[1]);
      break;
    case JointKind::kFree:
      m.translation() = Vector3d(q[0], q[1], q[2]);
      m.linear() = Rz(q[3]) * Ry(q[4]) * Rx(q[5]);
      break;
    case JointKind::kFix:
    case JointKind::kInPatch:
      break;
  }
  return m;
}

std::pair<Isometry3d, Isometry3d> PlacedFrames(const JointGeometry& g, double length_a,
                                               double length_b) {
  std::pair<Isometry3d, Isometry3d> frames{g.frame_a, g.frame_b};
  if (g.a_length_scaled) frames.first.translation() = Vector3d(length_a, 0, 0);
  if (g.b_length_scaled) frames.second.translation() = Vector3d(length_b, 0, 0);
  return frames;
}

Isometry3d RelativePose(const world::Joint& joint, const JointGeometry& g, const double* q,
                        double length_a, double length_b) {
  if (joint.kind == JointKind::kFix) return joint.transform;
  if (joint.kind == JointKind::kInPatch) {
    Isometry3d turn = Isometry3d::Identity();
    turn.linear() = Rx(q[2]);
    return g.frame_a * turn * PatchFrame(g, q[0], q[1]).inverse();
  }
  const auto [frame_a, frame_b] = PlacedFrames(g, length_a, length_b);
  return frame_a * JointMotion(joint, q) * frame_b.inverse();
}

void JointValuesFromPose(const world::Joint& joint, const JointGeometry& g,
                         const Isometry3d& a_to_b, double length_a, double length_b, double* q) {
  if (joint.kind == JointKind::kInPatch) {
    const Eigen::Vector2d uv = PatchCoordinates(g, a_to_b.inverse() * g.anchor_a);
    const Matrix3d turn =
        (g.frame_a.inverse() * a_to_b * PatchFrame(g, uv[0], uv[1])).linear();
    q[0] = uv[0], q[1] = uv[1], q[2] = std::atan2(turn(2, 1), turn(1, 1));
    return;
  }
  const auto [frame_a, frame_b] = PlacedFrames(g, length_a, length_b);
  const Isometry3d m = frame_a.inverse() * a_to_b * frame_b;
  const Matrix3d& r = m.linear();
  switch (joint.kind) {
    case JointKind::kRevolute:
    case JointKind::kCRevolute:
      q[0] = std::atan2(r(2, 1), r(1, 1));
      break;
    case JointKind::kPrismatic:
      q[0] = m.translation().x();
      break;
    case JointKind::kSpherical: {
      const Vector3d zyx = ZyxAngles(r);
      q[0] = zyx[0], q[1] = zyx[1], q[2] = zyx[2];
      break;
    }
    case JointKind::kUniversal: {
      // r * e_x = Rx(q0) * e_y = (0, cos q0, sin q0); then Rx(q1) = Rz(-pi/2) Rx(-q0) r.
      q[0] = std::atan2(r(2, 0), r(1, 0));
      const Matrix3d rest = Rz(-M_PI / 2) * Rx(-q[0]) * r;
      q[1] = std::atan2(rest(2, 1), rest(1, 1));
      break;
    }
    case JointKind::kFree: {
      const Vector3d zyx = ZyxAngles(r);
      q[0] = m.translation().x(), q[1] = m.translation().y(), q[2] = m.translation().z();
      q[3] = zyx[0], q[4] = zyx[1], q[5] = zyx[2];
      break;
    }
    case JointKind::kFix:
    case JointKind::kInPatch:
      break;
  }
}

}  // namespace cuik::kinematics
