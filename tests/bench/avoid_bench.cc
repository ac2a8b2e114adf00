// Planning with and without the forward-singularity margin (`cuik plan --avoid-singularities`) on
// examples/fivebar_avoid (hips actuated): per mode, success rate, median and worst planning time,
// median validity checks and the median of the smallest sigma_min along the path.
//
//   cuik_avoid_bench [--seeds N] [--planner NAME] [--margin S]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "client/atlas_problem.h"
#include "client/plan_query.h"
#include "client/singular_margin.h"
#include "plan/planner_registry.h"

namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Planning with and without the forward-singularity margin"};
  int seeds = 10;
  std::string planner = "atlasrrt";
  double margin = cuik::kDefaultSingularMargin;
  app.add_option("--seeds", seeds, "Seeds per mode");
  app.add_option("--planner", planner, "Planner name");
  app.add_option("--margin", margin, "sigma_min margin");
  CLI11_PARSE(app, argc, argv);
  const std::string base = std::string(CUIK_SOURCE_DIR) + "/examples/fivebar_avoid/fivebar_avoid";
  cuik::ProblemRequest request;
  request.problem = base + ".world";
  const auto p = cuik::LoadAtlasProblem(request);
  const cuik::plan::ConstrainedSpace plain = cuik::PlanningSpace(*p, 2);
  const cuik::plan::PlanQuery query = cuik::ReadPlanQuery(*p, plain, base + ".joints");
  const auto measure = cuik::MakeForwardMeasure(*p, {"thigh1.rz", "thigh2.rz"});
  cuik::plan::ConstrainedSpace avoiding = plain;
  avoiding.valid = cuik::WithSingularMargin(avoiding.valid, measure, margin);
  std::printf("fivebar_avoid, %s, %d seeds, margin %g\n", planner.c_str(), seeds, margin);
  std::printf("%-10s %7s %10s %10s %10s %12s\n", "mode", "solved", "median s", "worst s", "checks", "sigma_min");
  for (int mode = 0; mode < 2; ++mode) {
    std::vector<double> times, checks, sigmas;
    int solved = 0;
    for (int s = 1; s <= seeds; ++s) {
      cuik::plan::PlannerLimits limits = cuik::PlanningLimits(p->loaded.ready.params, static_cast<uint64_t>(s));
      const auto r = cuik::plan::MakePlanner(planner)->Plan(mode ? avoiding : plain, query, limits,
                                                            cuik::PlanningOptions(*p));
      times.push_back(r.stats.seconds);
      checks.push_back(static_cast<double>(r.stats.collision_checks));
      if (!r.solved) continue;
      ++solved;
      double smallest = 1e300;
      for (const Eigen::VectorXd& x : r.path.points) smallest = std::min(smallest, measure->SmallestSingularValue(x));
      sigmas.push_back(smallest);
    }
    std::printf("%-10s %4d/%-2d %10.4f %10.4f %10.0f %12.4g\n", mode ? "avoid" : "plain", solved, seeds,
                Median(times), *std::max_element(times.begin(), times.end()), Median(checks), Median(sigmas));
  }
  return 0;
}
