// Atlas construction times on the examples: for each example and seed, the atlas of the
// component through the first reference configuration of examples/expected.json (with the
// example's .param; collisions of worlds checked). Prints per example the charts, frontier and
// singular charts, the median and worst time over the seeds and the charts per second.
//
//   cuik_atlas_bench [--seeds N] [--only NAME] [--set KEY=VALUE ...]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "client/atlas_problem.h"

namespace {

struct Example {
  std::string name;      // printed
  std::string file;      // under examples/
  std::string expected;  // key in expected.json
};

std::vector<double> StartPoint(const cuik::AtlasProblem& p, const nlohmann::json& entry) {
  if (entry.contains("reference_joints"))
    return p.PointOfJoints(entry["reference_joints"][0].get<std::vector<double>>());
  const cuik::System& s = p.loaded.ready.original;
  std::vector<double> x(s.variables.size(), 0.0);
  const auto& ref = entry["reference_points"][0];
  for (size_t v = 0; v < s.variables.size(); ++v) x[v] = ref.at(s.variables[v].name).get<double>();
  return x;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double Worst(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Atlas construction benchmark"};
  int seeds = 20;
  std::string only;
  std::vector<std::string> overrides;
  bool verbose = false;
  app.add_flag("--verbose", verbose, "Print every seed's charts and time");
  app.add_option("--seeds", seeds, "Seeds per example");
  app.add_option("--only", only, "Run only this example");
  app.add_option("--set", overrides, "Parameter override for every example")->allow_extra_args(false);
  CLI11_PARSE(app, argc, argv);
  const std::string root = std::string(CUIK_SOURCE_DIR) + "/examples/";
  std::ifstream in(root + "expected.json");
  const nlohmann::json expected = nlohmann::json::parse(in);
  const std::vector<Example> examples{
      {"welding2D.cuik", "welding2D/welding2D.cuik", "welding2D"},
      {"welding2D.world", "welding2D/welding2D.world", "welding2D_world"},
      {"fivebar.world", "fivebar/fivebar.world", "fivebar"},
      {"cyclooctane.cuik", "cyclooctane/cyclooctane.cuik", "cyclooctane"},
      {"cyclooctane.world", "cyclooctane/cyclooctane.world", "cyclooctane_world"},
  };
  std::printf("%-18s %4s %4s %7s %8s %8s %8s %6s %10s %10s %10s %10s\n", "example", "m", "k", "charts",
              "frontier", "singular", "bifurc", "seeds", "median_s", "worst_s", "cpu_med_s", "charts/s");
  for (const Example& e : examples) {
    if (!only.empty() && only != e.name) continue;
    cuik::ProblemRequest request;
    request.problem = root + e.file;
    request.overrides = overrides;
    const auto p = cuik::LoadAtlasProblem(request);
    const Eigen::VectorXd start = p->SimplifiedStart(StartPoint(*p, expected.at(e.expected)), e.name);
    cuik::atlas::AtlasOptions options = p->options;
    if (options.chart.k <= 0)
      options.chart.k = cuik::atlas::ManifoldDimensionAt(*p->equations, start, options.chart.epsilon);
    std::vector<double> times;
    std::vector<double> cpu;
    double charts = 0, frontier = 0, singular = 0, bifurcations = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      options.seed = static_cast<uint64_t>(seed);
      const cuik::atlas::AtlasBuild b = cuik::atlas::BuildAtlas(*p->equations, start, options);
      times.push_back(b.stats.seconds);
      cpu.push_back(b.stats.cpu_seconds);
      charts += b.atlas.size();
      frontier += b.atlas.CountFrontier();
      singular += b.atlas.CountSingular();
      bifurcations += b.stats.bifurcations;
      if (verbose)
        std::printf("  %s seed %d: %d charts, %d frontier, %d singular, %.4f s (cpu %.4f s)\n", e.name.c_str(),
                    seed, b.atlas.size(), b.atlas.CountFrontier(), b.atlas.CountSingular(), b.stats.seconds,
                    b.stats.cpu_seconds);
    }
    double total = 0;
    for (double t : times) total += t;
    std::printf("%-18s %4d %4d %7.1f %8.1f %8.1f %8.1f %6d %10.4f %10.4f %10.4f %10.0f\n", e.name.c_str(),
                p->equations->ambient_dim(), options.chart.k, charts / seeds, frontier / seeds,
                singular / seeds, bifurcations / seeds, seeds, Median(times), Worst(times), Median(cpu),
                charts / total);
  }
  return 0;
}
