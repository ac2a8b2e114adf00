#include "proto/plan_convert.h"

#include <cmath>

namespace cuik {

v1::PlanTree ToProto(const plan::SearchTree& tree) {
  v1::PlanTree msg;
  for (const plan::TreeNode& n : tree.nodes) {
    msg.mutable_points()->Add(n.x.data(), n.x.data() + n.x.size());
    msg.add_parent(n.parent);
    msg.add_tree(n.tree);
    msg.add_chart(n.chart);
    msg.add_cost(n.cost);
  }
  return msg;
}

bool FromProto(const v1::PlanTree& msg, int m, plan::SearchTree* tree) {
  const int n = msg.parent_size();
  if (m <= 0 || msg.points_size() != static_cast<int64_t>(n) * m || msg.tree_size() != n || msg.chart_size() != n ||
      msg.cost_size() != n)
    return false;
  tree->nodes.assign(static_cast<size_t>(n), {});
  for (int i = 0; i < n; ++i) {
    plan::TreeNode& node = tree->nodes[static_cast<size_t>(i)];
    node.x = Eigen::Map<const Eigen::VectorXd>(msg.points().data() + static_cast<int64_t>(i) * m, m);
    node.parent = msg.parent(i);
    node.tree = msg.tree(i);
    node.chart = msg.chart(i);
    node.cost = msg.cost(i);
    if (!node.x.allFinite() || node.parent < -1 || node.parent >= n || node.parent == i || node.chart < -1 ||
        node.tree < 0 || !std::isfinite(node.cost))
      return false;
  }
  return true;
}

}  // namespace cuik
