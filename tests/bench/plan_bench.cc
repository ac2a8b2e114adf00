// Planning benchmark: every planner of the registry on every example of the list below, over a
// number of seeds (20 by default): success rate, median and worst planning time, median path
// length before and after SHORTCUT smoothing, median charts and nodes, median and worst CPU time
// of the planning thread (ms; unlike wall time, not inflated by a loaded machine). Each example is loaded as
// `cuik plan` loads it (its .param, collisions checked) with the query of its samples file.
//
//   cuik_plan_bench [--seeds N] [--planner NAME] [--example NAME] [--set KEY=VALUE ...]
//                   [--max-vertex-dim K] [--no-smooth]
//
// --max-vertex-dim 99 keeps every chart polytope by its vertices (the behaviour before the
// sampled representation of chart_polytope.h), for comparisons.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "atlas/atlas_builder.h"
#include "client/atlas_problem.h"
#include "client/plan_query.h"
#include "plan/planner_registry.h"
#include "plan/smoothing.h"

namespace {

// A planning example: a problem under examples/ and its query (two samples).
struct Example {
  std::string name;   // printed
  std::string file;   // problem, under examples/
  std::string query;  // samples file, under examples/
};

// Add examples here.
const std::vector<Example> kExamples{
    {"welding_plan", "welding_plan/welding_plan.world", "welding_plan/welding_plan.joints"},
    {"planar_loop5", "planar_loop5/planar_loop5.world", "planar_loop5/planar_loop5.joints"},
    {"planar_loop10", "planar_loop10/planar_loop10.world", "planar_loop10/planar_loop10.joints"},
    {"planar_loop20", "planar_loop20/planar_loop20.world", "planar_loop20/planar_loop20.joints"},
    {"arm_pair_bar", "arm_pair_bar/arm_pair_bar.world", "arm_pair_bar/arm_pair_bar.joints"},
};

// N_DOF, or the dimension of the Jacobian's kernel at the query's start.
int Dimension(const cuik::AtlasProblem& p, const std::string& query) {
  if (p.options.chart.k > 0) return p.options.chart.k;
  const std::vector<double> y = p.prepared.map.ToSimplified(p.StartFromFile(query));
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
  return cuik::atlas::ManifoldDimensionAt(*p.equations, x, p.options.chart.epsilon);
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// CPU time of this thread, in ms: on the shared, loaded machine wall times include the time the
// run waited for a core; this column does not.
double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double Worst(const std::vector<double>& v) { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Planning benchmark"};
  int seeds = 20;
  std::string only_planner, only_example;
  std::vector<std::string> overrides;
  int max_vertex_dim = -1;
  bool no_smooth = false;
  app.add_option("--seeds", seeds, "Seeds per planner and example");
  app.add_option("--planner", only_planner, "Run only this planner");
  app.add_option("--example", only_example, "Run only this example");
  app.add_option("--max-vertex-dim", max_vertex_dim, "Largest k whose polytopes keep vertices");
  app.add_flag("--no-smooth", no_smooth, "Skip the smoothing of the paths (smoothed column 0)");
  app.add_option("--set", overrides, "Parameter override for every example")->allow_extra_args(false);
  CLI11_PARSE(app, argc, argv);
  const std::string root = std::string(CUIK_SOURCE_DIR) + "/examples/";
  std::printf("%-14s %-13s %7s %10s %10s %9s %9s %7s %7s %9s %9s\n", "example", "planner", "solved", "median ms",
              "worst ms", "length", "smoothed", "charts", "nodes", "cpu med", "cpu worst");
  for (const Example& e : kExamples) {
    if (!only_example.empty() && e.name != only_example) continue;
    cuik::ProblemRequest request;
    request.problem = root + e.file;
    request.overrides = overrides;
    const auto p = cuik::LoadAtlasProblem(request);
    cuik::plan::ConstrainedSpace space = cuik::PlanningSpace(*p, Dimension(*p, root + e.query));
    if (max_vertex_dim >= 0) space.chart.max_vertex_dim = max_vertex_dim;
    const cuik::plan::PlanQuery query = cuik::ReadPlanQuery(*p, space, root + e.query);
    const cuik::plan::PlannerOptions options = cuik::PlanningOptions(*p);
    for (const std::string& name : cuik::plan::PlannerNames()) {
      if (!only_planner.empty() && name != only_planner) continue;
      const auto planner = cuik::plan::MakePlanner(name);
      if (name == "atlastrrt" && !options.cost) {
        std::printf("%-14s %-13s (no cost: the example has no [SEARCH] MIN and no 'avoid limits')\n", e.name.c_str(),
                    name.c_str());
        continue;
      }
      std::vector<double> ms, cpu, length, smoothed, charts, nodes;
      for (int seed = 1; seed <= seeds; ++seed) {
        const double cpu0 = ThreadCpuMs();
        const cuik::plan::PlanResult r =
            planner->Plan(space, query, cuik::PlanningLimits(p->loaded.ready.params, seed), options);
        cpu.push_back(ThreadCpuMs() - cpu0);
        ms.push_back(1e3 * r.stats.seconds);
        charts.push_back(r.stats.charts);
        nodes.push_back(r.stats.nodes);
        if (!r.solved) continue;
        length.push_back(cuik::plan::PathLength(r.path));
        if (no_smooth) {
          smoothed.push_back(0);
          continue;
        }
        cuik::plan::SmoothingOptions so;
        smoothed.push_back(cuik::plan::PathLength(cuik::plan::SmoothPath(space, r.path, so)));
      }
      std::printf("%-14s %-13s %3zu/%-3d %10.2f %10.2f %9.3f %9.3f %7.0f %7.0f %9.2f %9.2f\n", e.name.c_str(),
                  name.c_str(), length.size(), seeds, Median(ms), Worst(ms), Median(length), Median(smoothed),
                  Median(charts), Median(nodes), Median(cpu), Worst(cpu));
      std::fflush(stdout);
    }
  }
  return 0;
}
