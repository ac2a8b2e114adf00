// Shared by the chart-graph planner tests and tests/bench/plan_graph_bench.cc: a problem loaded
// for planning (its ConstrainedSpace and the samples of its .joints file, in simplified
// coordinates) and the path check every planner's output must pass.
#pragma once

#include <Eigen/Dense>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "atlas/atlas_builder.h"
#include "client/atlas_problem.h"
#include "kinematics/samples.h"
#include "plan/constrained_space.h"
#include "plan/path.h"

namespace cuik::plan::testing {

/// A problem ready for the planners. Not movable (space points into problem).
struct GraphProblem {
  std::unique_ptr<AtlasProblem> problem;  ///< equations, collision model, parameters
  ConstrainedSpace space;                ///< from the parameters (k from the first sample if unset)
  std::vector<Eigen::VectorXd> samples;  ///< the .joints samples, on the manifold
};

/// Loads path (a .cuik or .world) and, for worlds with a NAME.joints file, its samples.
inline std::unique_ptr<GraphProblem> LoadGraphProblem(const std::string& path) {
  auto g = std::make_unique<GraphProblem>();
  g->problem = LoadAtlasProblem(ProblemRequest{path, "", {}});
  const AtlasProblem& p = *g->problem;
  const Params& params = p.loaded.ready.params;
  g->space.equations = p.equations.get();
  g->space.chart = p.options.chart;
  g->space.delta = params.delta;
  g->space.sampling_radius = params.sr;
  g->space.valid = p.options.valid;
  const std::string joints = p.loaded.base + ".joints";
  if (p.loaded.world && std::ifstream(joints).good()) {
    for (const auto& q : kinematics::ReadSamples(joints, p.loaded.world->mechanism->dofs().size))
      g->samples.push_back(p.SimplifiedStart(p.PointOfJoints(q), joints));
  }
  if (g->space.chart.k <= 0 && !g->samples.empty())
    g->space.chart.k = atlas::ManifoldDimensionAt(*p.equations, g->samples[0], params.epsilon);
  return g;
}

/// Why path is not a valid answer to (start, goal) in space, or "" when it is: every point
/// within EPSILON of the manifold and valid, consecutive points at most max_step apart, first
/// the start and last the goal.
inline std::string PathProblem(const ConstrainedSpace& space, const Path& path,
                               const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                               double max_step) {
  if (path.points.size() < 2) return "fewer than two points";
  if ((path.points.front() - start).norm() > 1e-12) return "does not begin at the start";
  if ((path.points.back() - goal).norm() > 1e-12) return "does not end at the goal";
  Eigen::VectorXd f(space.equations->rows());
  for (size_t i = 0; i < path.points.size(); ++i) {
    const Eigen::VectorXd& x = path.points[i];
    space.equations->Residuals(x, f);
    if (!(f.norm() <= space.chart.epsilon))
      return "point " + std::to_string(i) + " has residual " + std::to_string(f.norm());
    if (!space.IsValid(x)) return "point " + std::to_string(i) + " is not valid";
    if (i > 0 && (x - path.points[i - 1]).norm() > max_step)
      return "step " + std::to_string(i) + " is " +
             std::to_string((x - path.points[i - 1]).norm()) + " long";
  }
  return "";
}

}  // namespace cuik::plan::testing
