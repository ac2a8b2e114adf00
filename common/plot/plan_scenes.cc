#include "plot/plan_scenes.h"

#include "plot/variable_choice.h"

namespace cuik::plot {

Scene TreeScene(const plan::SearchTree& tree, const std::vector<std::string>& names,
                const std::array<int, 3>& v) {
  Scene s;
  for (int a = 0; a < 3; ++a) s.axes[a] = VariableLabel(names, v[a]);
  const int parts[2] = {s.AddPart("start tree", kStartTree), s.AddPart("goal tree", kGoalTree)};
  const auto project = [&](const Eigen::VectorXd& x) {
    return Eigen::Vector3d(x[v[0]], x[v[1]], x[v[2]]);
  };
  for (const plan::TreeNode& node : tree.nodes) {
    if (node.parent < 0) continue;
    s.polylines.push_back(
        {{project(tree.nodes[node.parent].x), project(node.x)}, parts[node.tree == 1 ? 1 : 0]});
  }
  return s;
}

Scene PathScene(const std::vector<std::vector<double>>& points,
                const std::vector<std::string>& names, const std::array<int, 3>& v) {
  Scene s;
  for (int a = 0; a < 3; ++a) s.axes[a] = VariableLabel(names, v[a]);
  const int part = s.AddPart("path", kPathColour);
  Scene::Polyline line{{}, part};
  for (const std::vector<double>& p : points) line.points.emplace_back(p[v[0]], p[v[1]], p[v[2]]);
  if (!line.points.empty()) s.polylines.push_back(std::move(line));
  return s;
}

}  // namespace cuik::plot
