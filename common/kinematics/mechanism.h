// A world's links and joints seen as a mechanism: its spanning tree, the geometry of every
// joint and the layout of its degrees of freedom; forward kinematics (joint values -> the pose
// of every link) and back (poses -> joint values).
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "kinematics/joint_geometry.h"
#include "kinematics/kinematic_tree.h"
#include "world/world.h"

namespace cuik::kinematics {

/// Where each degree of freedom lives in a `.joints` vector (FORMATS.md §4.2): the lengths of
/// variable-length links first, in link order, then every joint's values in declaration order
/// (coupled revolutes have none: they reuse their master's).
struct DofLayout {
  std::vector<int> link_offset;   ///< per link: index of its length, or -1
  std::vector<int> joint_offset;  ///< per joint: index of its first value, or -1
  int size = 0;                   ///< total number of values
};

/// Link poses in the world frame, indexed like World::links.
using Poses = std::vector<Eigen::Isometry3d>;

/// The kinematic view of a world. Borrows the world, which must outlive it. Immutable after
/// construction, so one instance may be shared by threads.
class Mechanism {
 public:
  /// Analyses world (tree, joint geometry, DOF layout). Throws InputError at a joint with
  /// degenerate geometry and std::invalid_argument when the world is not connected.
  explicit Mechanism(const world::World& world);
  /// Refused: the mechanism keeps a reference to its world, which a temporary would leave dangling.
  explicit Mechanism(world::World&& world) = delete;

  /// The world described.
  const world::World& world() const { return world_; }
  /// The spanning tree and loops.
  const KinematicTree& tree() const { return tree_; }
  /// Geometry of joint j.
  const JointGeometry& geometry(int j) const { return geometry_[j]; }
  /// The `.joints` layout.
  const DofLayout& dofs() const { return dofs_; }

  /// Forward kinematics along the tree from `.joints` values (size dofs().size). Loop-closing
  /// joints are not used: the poses close the loops only when the values satisfy them.
  Poses PosesFromJoints(const std::vector<double>& q) const;
  /// Current length of every link (its nominal length, or q's value for variable-length ones).
  std::vector<double> LinkLengths(const std::vector<double>& q) const;
  /// `.joints` values of the configuration with these poses and link lengths (inverse of
  /// PosesFromJoints on the tree joints, and the measured values of loop-closing joints).
  std::vector<double> JointsFromPoses(const Poses& poses, const std::vector<double>& lengths) const;

 private:
  const world::World& world_;
  KinematicTree tree_;
  std::vector<JointGeometry> geometry_;
  DofLayout dofs_;
};

/// Places every connection link (cables, c_legs: no joints) on the segment between its two
/// points on the links it joins, with its x axis along it; other poses are not changed.
void PlaceConnectionLinks(const world::World& world, Poses& poses);

/// Computes the `.joints` layout of a world.
DofLayout MakeDofLayout(const world::World& world);

}  // namespace cuik::kinematics
