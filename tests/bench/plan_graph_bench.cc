// Planning figures of the chart-graph planners (astar, gbf) and the ambient baselines (ccrrt,
// cbirrt): for each example and planner, N seeds with a time limit per run; prints the success
// rate, the median and worst time (unsolved runs count with their time, i.e. the limit) and the
// median path length of the solved runs. welding2D uses the .cuik without obstacle and the
// query of tests/unit/plan_graph; the others read start and goal from NAME.joints.
//
//   cuik_plan_graph_bench [--seeds N] [--time S] [--only EXAMPLE] [--planner NAME]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../unit/plan_graph/plan_graph_support.h"
#include "plan/planner_registry.h"

namespace {

using cuik::plan::testing::GraphProblem;

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// The welding query of the tests: x = -1, phi = pi/2 to x = 1.2, phi = 1.1, elbow up.
Eigen::VectorXd WeldingPoint(const GraphProblem& g, double x, double phi) {
  const double wx = x - 1.3 * std::cos(phi), wy = 2.05 - 1.3 * std::sin(phi);
  const double d = std::hypot(wx, wy), h = std::sqrt(1 - d * d / 4);
  const double ex = wx / 2 - h * wy / d, ey = wy / 2 + h * wx / d;
  return g.problem->SimplifiedStart({ex, ey, wx - ex, wy - ey, std::cos(phi), std::sin(phi), x},
                                    "welding");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Chart-graph and ambient planner benchmark"};
  int seeds = 20;
  double seconds = 10;
  std::string only, planner_only;
  app.add_option("--seeds", seeds, "Seeds per example and planner");
  app.add_option("--time", seconds, "Time limit per run (s)");
  app.add_option("--only", only, "Run only this example");
  app.add_option("--planner", planner_only, "Run only this planner");
  CLI11_PARSE(app, argc, argv);
  const std::string root = std::string(CUIK_SOURCE_DIR) + "/examples/";
  const std::vector<std::string> examples{"welding2D", "planar_loop5", "planar_loop10",
                                          "planar_loop20", "arm_pair_bar"};
  std::printf("%-14s %-7s %4s %8s %10s %10s %8s %8s\n", "example", "planner", "k", "solved",
              "median_s", "worst_s", "length", "nodes");
  for (const std::string& name : examples) {
    if (!only.empty() && name != only) continue;
    const bool welding = name == "welding2D";
    const auto g = cuik::plan::testing::LoadGraphProblem(root + name + "/" + name +
                                                         (welding ? ".cuik" : ".world"));
    cuik::plan::PlanQuery q;
    if (welding) {
      q = {WeldingPoint(*g, -1.0, M_PI / 2), WeldingPoint(*g, 1.2, 1.1)};
      g->space.chart.k =
          cuik::atlas::ManifoldDimensionAt(*g->space.equations, q.start, g->space.chart.epsilon);
    } else {
      q = {g->samples.at(0), g->samples.at(1)};
    }
    for (const std::string planner : {"astar", "gbf", "ccrrt", "cbirrt"}) {
      if (!planner_only.empty() && planner != planner_only) continue;
      std::vector<double> times, lengths, nodes;
      int solved = 0;
      for (int s = 1; s <= seeds; ++s) {
        cuik::plan::PlannerLimits limits;
        limits.max_seconds = seconds;
        limits.seed = static_cast<uint64_t>(s);
        const cuik::plan::PlanResult r = cuik::plan::MakePlanner(planner)->Plan(
            g->space, q, limits, cuik::plan::PlannerOptions{});
        times.push_back(r.stats.seconds);
        nodes.push_back(r.stats.nodes);
        if (r.solved) {
          ++solved;
          lengths.push_back(cuik::plan::PathLength(r.path));
        }
      }
      std::printf("%-14s %-7s %4d %5d/%-2d %10.4f %10.4f %8.3f %8.0f\n", name.c_str(),
                  planner.c_str(), g->space.chart.k, solved, seeds, Median(times),
                  *std::max_element(times.begin(), times.end()), Median(lengths), Median(nodes));
      std::fflush(stdout);
    }
  }
  return 0;
}
