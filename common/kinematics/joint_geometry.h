// The geometry of one joint: where it attaches on each link, the frames its motion is measured
// in, and the rigid motion its degrees of freedom produce. Shared by the equation generators
// (scalar and JOINTS) and by forward kinematics, so that all of them agree on what a joint value
// means.
//
// Conventions (documented for `.joints` files; they are Cuik's own):
// * frame_a is a frame fixed on link A with its origin at the joint's anchor on A and its x axis
//   along the joint axis (revolute, prismatic, universal first axis); its y axis is the reference
//   vector when one is given (projected perpendicular to x), otherwise a fixed perpendicular.
//   frame_b is the same on link B.
// * The pose of B relative to A is  T_AB(q) = frame_a * Motion(q) * frame_b^-1, where Motion is
//   revolute Rx(q0); prismatic Tx(q0); spherical Rz(q0)*Ry(q1)*Rx(q2); universal
//   Rx(q0)*Rz(pi/2)*Rx(q1); free Txyz(q0,q1,q2)*Rz(q3)*Ry(q4)*Rx(q5); fix the joint's transform.
// * So a revolute's angle is 0 when the reference vectors coincide and grows counter-clockwise
//   about A's axis.
// * in_patch: q = (u, v, angle). B's patch point s(u,v) = p0 + u*(p1-p0) + v*(p2-p0) +
//   u*v*(p0-p1-p2+p3) lies on A's point P, the patch normal n(u,v) = ds/du x ds/dv points along
//   A's normal P->N, and the angle turns B about that normal: T_AB = frame_a * Rx(angle) *
//   PatchFrame(u,v)^-1, where PatchFrame has x = n(u,v)/|n| and y along ds/du.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "world/world.h"

namespace cuik::kinematics {

/// Where and how a joint attaches to its two links, derived once from a world::Joint.
struct JointGeometry {
  world::JointKind kind = world::JointKind::kFix;  ///< type
  Eigen::Vector3d anchor_a = Eigen::Vector3d::Zero();  ///< attachment point on A (A frame)
  Eigen::Vector3d anchor_b = Eigen::Vector3d::Zero();  ///< attachment point on B (B frame)
  Eigen::Vector3d axis_a = Eigen::Vector3d::UnitX();   ///< unit axis on A (A frame)
  Eigen::Vector3d axis_b = Eigen::Vector3d::UnitX();   ///< unit axis on B (B frame)
  Eigen::Isometry3d frame_a = Eigen::Isometry3d::Identity();  ///< joint frame on A
  Eigen::Isometry3d frame_b = Eigen::Isometry3d::Identity();  ///< joint frame on B
  std::array<Eigen::Vector3d, 4> patch = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                          Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
      ///< in_patch on B: p0, p1 - p0, p2 - p0, p0 - p1 - p2 + p3 (s = [0] + u[1] + v[2] + uv[3])
  bool a_length_scaled = false;  ///< anchor_a is (l, 0, 0) with l the length of a kDeformX link A
  bool b_length_scaled = false;  ///< anchor_b is (l, 0, 0) with l the length of a kDeformX link B
};

/// Builds the geometry of joint (in world). Throws std::invalid_argument on degenerate input
/// (zero-length axes), which the reader reports with a location before it gets here.
JointGeometry MakeJointGeometry(const world::World& world, const world::Joint& joint);

/// A unit vector perpendicular to the unit vector x: `preferred` projected on the plane normal to
/// x when it is not (nearly) parallel to x, otherwise a fixed choice.
Eigen::Vector3d PerpendicularTo(const Eigen::Vector3d& x, const Eigen::Vector3d& preferred);

/// The point s(u,v) of an in_patch joint's patch (B frame).
Eigen::Vector3d PatchPoint(const JointGeometry& geometry, double u, double v);
/// The (unnormalised) normal ds/du x ds/dv of the patch at (u,v) (B frame).
Eigen::Vector3d PatchNormal(const JointGeometry& geometry, double u, double v);

/// The motion of a joint's degrees of freedom (values q, size Dof()), see the file comment.
Eigen::Isometry3d JointMotion(const world::Joint& joint, const double* q);

/// The joint frames with the far ends of variable-length links placed at their current lengths
/// length_a and length_b (ignored for other links).
std::pair<Eigen::Isometry3d, Eigen::Isometry3d> PlacedFrames(const JointGeometry& geometry,
                                                             double length_a, double length_b);

/// Pose of link B relative to link A for joint values q; length_a and length_b are the current
/// lengths of A and B when they are kDeformX links (ignored otherwise).
Eigen::Isometry3d RelativePose(const world::Joint& joint, const JointGeometry& geometry,
                               const double* q, double length_a, double length_b);

/// The joint values that produce the relative pose a_to_b (inverse of RelativePose; angles in
/// (-pi, pi]). Writes Dof() values to q.
void JointValuesFromPose(const world::Joint& joint, const JointGeometry& geometry,
                         const Eigen::Isometry3d& a_to_b, double length_a, double length_b,
                         double* q);

}  // namespace cuik::kinematics
