#include "plan/planner_trees.h"

#include <algorithm>

namespace cuik::plan {

int PlannerTrees::Add(const Eigen::VectorXd& x, int parent, int tree, int chart, double cost) {
  const int id = size();
  nodes_.nodes.push_back({x, parent, tree, chart, cost});
  index_[tree].Add(x);
  ids_[tree].push_back(id);
  return id;
}

int PlannerTrees::Nearest(int tree, const Eigen::Ref<const Eigen::VectorXd>& q) const {
  const int i = index_[tree].Nearest(q);
  return i < 0 ? -1 : ids_[tree][i];
}

std::vector<int> PlannerTrees::WithinRadius(int tree, const Eigen::Ref<const Eigen::VectorXd>& q,
                                            double r) const {
  std::vector<int> out;
  for (int i : index_[tree].WithinRadius(q, r)) out.push_back(ids_[tree][i]);
  return out;  // index entries of a tree are in node order, so ids increase
}

std::vector<int> PlannerTrees::FromRoot(int id) const {
  std::vector<int> chain;
  for (int n = id; n >= 0; n = nodes_.nodes[n].parent) {
    chain.push_back(n);
    if (chain.size() > nodes_.nodes.size()) break;  // a cycle would be a bug; do not hang
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

}  // namespace cuik::plan
