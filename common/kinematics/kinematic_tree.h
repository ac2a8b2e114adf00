// The kinematic graph of a world (links as nodes, joints as edges) cut into a spanning tree from
// the ground and the loops the remaining joints close (FORMATS.md §2.5).
#pragma once

#include <vector>

#include "world/world.h"

namespace cuik::kinematics {

/// One step along a branch: a joint traversed from its A side to its B side (forward) or back.
struct TreeStep {
  int joint = -1;        ///< index into World::joints
  bool forward = true;   ///< true when the parent is the joint's link_a
};

/// Breadth-first spanning tree of the kinematic graph rooted at the ground (link 0).
struct KinematicTree {
  std::vector<TreeStep> parent;     ///< per link: the tree joint to its parent (joint -1 for root)
  std::vector<int> parent_link;     ///< per link: the parent link (-1 for the root)
  std::vector<int> order;           ///< links in breadth-first order (root first)
  std::vector<int> loop_joints;     ///< joints not in the tree: each closes one loop
  std::vector<bool> in_loop;        ///< per link: lies on some loop
  std::vector<int> children;        ///< per link: number of tree children

  /// The steps from the root down to link (root-to-link order).
  std::vector<TreeStep> Branch(int link) const;
  /// Steps from the lowest common ancestor of a and b down to each of them.
  void BranchesFromCommonAncestor(int a, int b, std::vector<TreeStep>* to_a,
                                  std::vector<TreeStep>* to_b) const;
};

/// Builds the tree. Every link but connection links (cables and the like, which only follow the
/// links they join) must be reachable; the reader adds free joints for the others.
KinematicTree BuildKinematicTree(const world::World& world);

}  // namespace cuik::kinematics
