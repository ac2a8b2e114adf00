#include "kinematics/kinematic_tree.h"

#include <algorithm>
#include <deque>
#include <stdexcept>

namespace cuik::kinematics {

namespace {

int Depth(const KinematicTree& tree, int link) {
  int d = 0;
  for (int l = link; tree.parent_link[l] >= 0; l = tree.parent_link[l]) ++d;
  return d;
}

void MarkLoop(const world::World& world, int joint, KinematicTree& tree) {
  std::vector<TreeStep> to_a, to_b;
  const world::Joint& j = world.joints[joint];
  tree.BranchesFromCommonAncestor(j.link_a, j.link_b, &to_a, &to_b);
  tree.in_loop[j.link_a] = tree.in_loop[j.link_b] = true;
  for (const auto* steps : {&to_a, &to_b})
    for (const TreeStep& s : *steps) {
      const world::Joint& sj = world.joints[s.joint];
      tree.in_loop[sj.link_a] = tree.in_loop[sj.link_b] = true;
    }
}

}  // namespace

std::vector<TreeStep> KinematicTree::Branch(int link) const {
  std::vector<TreeStep> steps;
  for (int l = link; parent_link[l] >= 0; l = parent_link[l]) steps.push_back(parent[l]);
  std::reverse(steps.begin(), steps.end());
  return steps;
}

void KinematicTree::BranchesFromCommonAncestor(int a, int b, std::vector<TreeStep>* to_a,
                                               std::vector<TreeStep>* to_b) const {
  to_a->clear();
  to_b->clear();
  int da = Depth(*this, a), db = Depth(*this, b);
  while (da > db) to_a->push_back(parent[a]), a = parent_link[a], --da;
  while (db > da) to_b->push_back(parent[b]), b = parent_link[b], --db;
  while (a != b) {
    to_a->push_back(parent[a]), a = parent_link[a];
    to_b->push_back(parent[b]), b = parent_link[b];
  }
  std::reverse(to_a->begin(), to_a->end());
  std::reverse(to_b->begin(), to_b->end());
}

KinematicTree BuildKinematicTree(const world::World& world) {
  const int n = static_cast<int>(world.links.size());
  KinematicTree tree;
  tree.parent.assign(n, TreeStep{});
  tree.parent_link.assign(n, -1);
  tree.in_loop.assign(n, false);
  tree.children.assign(n, 0);
  std::vector<std::vector<int>> incident(n);
  for (size_t j = 0; j < world.joints.size(); ++j) {
    incident[world.joints[j].link_a].push_back(static_cast<int>(j));
    incident[world.joints[j].link_b].push_back(static_cast<int>(j));
  }
  std::vector<bool> seen(n, false), tree_joint(world.joints.size(), false);
  std::deque<int> queue{0};
  seen[0] = true;
  while (!queue.empty()) {
    const int l = queue.front();
    queue.pop_front();
    tree.order.push_back(l);
    for (int j : incident[l]) {
      const world::Joint& joint = world.joints[j];
      const int other = joint.link_a == l ? joint.link_b : joint.link_a;
      if (seen[other]) continue;
      seen[other] = true;
      tree_joint[j] = true;
      tree.parent[other] = TreeStep{j, joint.link_a == l};
      tree.parent_link[other] = l;
      ++tree.children[l];
      queue.push_back(other);
    }
  }
  for (int l = 0; l < n; ++l)
    if (!seen[l] && world.links[l].kind != world::LinkKind::kConnection)
      throw std::invalid_argument("link '" + world.links[l].name + "' is not connected");
  for (size_t j = 0; j < world.joints.size(); ++j)
    if (!tree_joint[j]) tree.loop_joints.push_back(static_cast<int>(j));
  for (int j : tree.loop_joints) MarkLoop(world, j, tree);
  return tree;
}

}  // namespace cuik::kinematics
