#include "kinematics/mechanism.h"

#include <stdexcept>

#include "diag/diagnostic.h"

namespace cuik::kinematics {

using Eigen::Isometry3d;

DofLayout MakeDofLayout(const world::World& world) {
  DofLayout layout;
  for (const world::Link& link : world.links)
    layout.link_offset.push_back(link.kind == world::LinkKind::kDeformX ? layout.size++ : -1);
  for (const world::Joint& joint : world.joints) {
    const int dof = joint.Dof();
    layout.joint_offset.push_back(dof > 0 ? layout.size : -1);
    layout.size += dof;
  }
  return layout;
}

Mechanism::Mechanism(const world::World& world)
    : world_(world), tree_(BuildKinematicTree(world)), dofs_(MakeDofLayout(world)) {
  for (const world::Joint& joint : world.joints) {
    try {
      geometry_.push_back(MakeJointGeometry(world, joint));
    } catch (const std::invalid_argument& e) {
      throw InputError(joint.where, e.what());
    }
  }
}

std::vector<double> Mechanism::LinkLengths(const std::vector<double>& q) const {
  std::vector<double> lengths;
  for (size_t l = 0; l < world_.links.size(); ++l) {
    const int at = dofs_.link_offset[l];
    lengths.push_back(at >= 0 ? q[at] : world_.links[l].length);
  }
  return lengths;
}

void PlaceConnectionLinks(const world::World& world, Poses& poses) {
  for (size_t l = 0; l < world.links.size(); ++l) {
    const world::Link& link = world.links[l];
    if (link.kind != world::LinkKind::kConnection) continue;
    const Eigen::Vector3d from = poses[link.connected[0]] * link.connection_points[0];
    const Eigen::Vector3d to = poses[link.connected[1]] * link.connection_points[1];
    Isometry3d pose = Isometry3d::Identity();
    if ((to - from).norm() > 1e-12)
      pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), to - from)
                          .toRotationMatrix();
    pose.translation() = from;
    poses[l] = pose;
  }
}

Poses Mechanism::PosesFromJoints(const std::vector<double>& q) const {
  const std::vector<double> lengths = LinkLengths(q);
  Poses poses(world_.links.size(), Isometry3d::Identity());
  for (int link : tree_.order) {
    const TreeStep step = tree_.parent[link];
    if (step.joint < 0) continue;
    const world::Joint& joint = world_.joints[step.joint];
    const int owner = joint.kind == world::JointKind::kCRevolute ? joint.coupled_to : step.joint;
    const int at = dofs_.joint_offset[owner];
    const double* values = at >= 0 ? &q[at] : nullptr;
    const Isometry3d a_to_b =
        RelativePose(joint, geometry_[step.joint], values, lengths[joint.link_a],
                     lengths[joint.link_b]);
    const int parent = tree_.parent_link[link];
    poses[link] = poses[parent] * (step.forward ? a_to_b : a_to_b.inverse());
  }
  PlaceConnectionLinks(world_, poses);
  return poses;
}

std::vector<double> Mechanism::JointsFromPoses(const Poses& poses,
                                               const std::vector<double>& lengths) const {
  std::vector<double> q(dofs_.size, 0.0);
  for (size_t l = 0; l < world_.links.size(); ++l)
    if (dofs_.link_offset[l] >= 0) q[dofs_.link_offset[l]] = lengths[l];
  for (size_t j = 0; j < world_.joints.size(); ++j) {
    const world::Joint& joint = world_.joints[j];
    if (dofs_.joint_offset[j] < 0) continue;
    const Isometry3d a_to_b = poses[joint.link_a].inverse() * poses[joint.link_b];
    JointValuesFromPose(joint, geometry_[j], a_to_b, lengths[joint.link_a], lengths[joint.link_b],
                        &q[dofs_.joint_offset[j]]);
  }
  return q;
}

}  // namespace cuik::kinematics
