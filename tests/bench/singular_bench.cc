// Singular-set benchmark: time and box counts, one thread, through the embedded service (as
// `cuik workspace` / `cuik singularities` run them). Cases: the translational-workspace boundary
// of the planar 3R arm's tip (examples/arm3r_ws) and of the planar parallel platform of the
// original's documented run (examples/planar_parallel_ws), and the singularity sets of planar
// parallel robots (examples/fivebar_sing, examples/rrr3_sing). The original CUIK suite documents about
// 200 s for a planar 3R workspace boundary (~4,800 boxes) and 350 s for a planar parallel robot
// (~3,500 boxes).
#include <fmt/format.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "client/singular_solve.h"
#include "client/world_problem.h"
#include "interval/interval.h"
#include "singular/singular_problem.h"

namespace cuik {
namespace {

double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Case {
  std::string name;
  std::string world;  // under examples/
  std::string link;   // workspace cases
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  std::vector<std::string> inputs, outputs;  // singularity cases
};

// --range NAME=LO:HI: narrows one variable of the singularity system (e.g. the strip of
// planar_parallel_ws_test: end_effector_r_x=1:1.2), for quick before/after comparisons.
struct RangeOverride {
  std::string name;
  Interval range;
};

void Run(const Case& c, double sigma, bool both_kinds, const std::vector<RangeOverride>& ranges) {
  const std::string path = std::string(CUIK_SOURCE_DIR) + "/examples/" + c.world;
  ProblemRequest request;
  request.problem = path;
  if (sigma > 0) request.overrides = {fmt::format("SIGMA={}", sigma)};
  std::string base;
  const ProblemTexts texts = WorldParamTexts(request, &base);
  const Params params = ParamsFromTexts(texts);
  auto world = LoadWorldProblem(path, params, Representation::kFlinks);
  std::vector<std::pair<std::string, singular::SingularProblem>> problems;
  const auto start = std::chrono::steady_clock::now();
  const double cpu0 = CpuSeconds();
  if (!c.link.empty()) {
    problems.emplace_back("workspace", singular::WorkspaceProblem(*world->mechanism, params, c.link, c.point));
  } else {
    problems.emplace_back("forward", singular::SingularityProblem(*world->mechanism, params, c.inputs, c.outputs,
                                                                  singular::SingularityKind::kForward));
    if (both_kinds)
      problems.emplace_back("inverse", singular::SingularityProblem(*world->mechanism, params, c.inputs,
                                                                    c.outputs, singular::SingularityKind::kInverse));
  }
  for (auto& [kind, problem] : problems) {
    for (const RangeOverride& r : ranges) {
      const int v = problem.extension.system.FindVariable(r.name);
      if (v < 0) throw std::runtime_error("--range: no variable " + r.name);
      problem.extension.system.variables[v].range = r.range;
    }
  }
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  size_t total_boxes = 0;
  for (const auto& [kind, problem] : problems) {
    SingularSolveOptions options;
    options.threads = 1;
    const auto t0 = std::chrono::steady_clock::now();
    const SingularRun run = SolveSingular(problem, texts, "bench.cuik", kind, options);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    total_boxes += run.projected.size();
    std::cout << fmt::format(
        "{:<12} {:<9} SIGMA={:<6} {:>6} boxes {:>7} processed {:>8} LPs {:>9} pivots {:>8.2f} s wall\n",
        c.name, kind, params.sigma, run.projected.size(), run.result.statistics.boxes_processed,
        run.result.statistics.lps_solved, run.result.statistics.simplex_pivots, wall);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << fmt::format("{:<12} total     {:>6} boxes, {:.2f} s wall ({:.2f} s equations + sampling), "
                           "{:.2f} s CPU\n",
                           c.name, total_boxes, wall, setup, CpuSeconds() - cpu0);
}

}  // namespace
}  // namespace cuik

int main(int argc, char** argv) {
  CLI::App app{"Singular-set benchmark (one thread, embedded service)"};
  std::vector<std::string> cases = {"arm3r", "fivebar"};
  double sigma = 0;
  bool forward_only = false;
  app.add_option("cases", cases, "arm3r, fivebar, planar_parallel, rrr3")->capture_default_str();
  app.add_option("--sigma", sigma, "SIGMA override (default: per case, chosen for the original's box counts)");
  app.add_flag("--forward-only", forward_only, "Singularity cases: only the forward set");
  std::vector<std::string> range_texts;
  app.add_option("--range", range_texts, "NAME=LO:HI, narrow a variable of the singular system");
  CLI11_PARSE(app, argc, argv);
  std::vector<cuik::RangeOverride> ranges;
  for (const std::string& t : range_texts) {
    const auto eq = t.find('='), colon = t.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || colon == std::string::npos) {
      std::cerr << "--range expects NAME=LO:HI, got '" << t << "'\n";
      return 2;
    }
    ranges.push_back({t.substr(0, eq), cuik::Interval(std::stod(t.substr(eq + 1, colon - eq - 1)),
                                                      std::stod(t.substr(colon + 1)))});
  }
  for (const std::string& name : cases) {
    cuik::Case c;
    c.name = name;
    double s = sigma;
    if (name == "arm3r") {
      c.world = "arm3r_ws/arm3r_ws.world", c.link = "link3", c.point = Eigen::Vector3d(1.3, 0, 0);
      if (s == 0) s = 0.015;
    } else if (name == "fivebar") {
      c.world = "fivebar_sing/fivebar_sing.world", c.inputs = {"thigh1.rz", "thigh2.rz"};
      c.outputs = {"shin1@1.6:0:0.x", "shin1@1.6:0:0.y"};
      if (s == 0) s = 0.1;
    } else if (name == "planar_parallel") {
      c.world = "planar_parallel_ws/planar_parallel_ws.world", c.link = "end_effector";
      if (s == 0) s = 0.1;  // the original's SIGMA for this robot
    } else if (name == "rrr3") {
      c.world = "rrr3_sing/rrr3_sing.world", c.inputs = {"prox1.rz", "prox2.rz", "prox3.rz"};
      c.outputs = {"platform.x", "platform.y", "platform.rz"};
    } else {
      std::cerr << "unknown case '" << name << "'\n";
      return 2;
    }
    cuik::Run(c, s, !forward_only, ranges);
  }
  return 0;
}
