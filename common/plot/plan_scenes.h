// The 3-D scenes of planner outputs (docs/plan-format.md): a tree (`.rrt`) as one segment per
// node to its parent, a path (`_path.sol`) as one polyline (a tube in meshes).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "plan/search_tree.h"
#include "plot/scene.h"

namespace cuik::plot {

/// The edges of tree projected on coordinates v (0-based); one part per tree (start, goal).
Scene TreeScene(const plan::SearchTree& tree, const std::vector<std::string>& names,
                const std::array<int, 3>& v);
/// The path through points projected on coordinates v (0-based), one part named "path".
Scene PathScene(const std::vector<std::vector<double>>& points,
                const std::vector<std::string>& names, const std::array<int, 3>& v);

}  // namespace cuik::plot
