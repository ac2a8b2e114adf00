#include "atlas/atlas_builder.h"

#include <time.h>

#include <chrono>
#include <queue>
#include <string>
#include <unordered_map>
#include <stdexcept>
#include <utility>

#include "atlas/atlas_continuation.h"

namespace cuik::atlas {
namespace {

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

AtlasOptions AtlasOptionsFromParams(const Params& params) {
  AtlasOptions o;
  o.chart.k = params.n_dof;
  o.chart.epsilon = params.epsilon;
  o.chart.max_iterations = params.max_newton_iterations > 0 ? params.max_newton_iterations : 30;
  o.chart.radius = params.r;
  o.chart.error = params.e;
  o.chart.curvature = params.ce;
  o.detect_bifurcations = params.detect_bifurcations;
  o.max_charts = params.max_charts;
  return o;
}

int ManifoldDimensionAt(const ManifoldEquations& equations, const Eigen::VectorXd& x,
                        double epsilon) {
  Eigen::VectorXd f(equations.rows());
  Eigen::MatrixXd j(equations.rows(), equations.ambient_dim());
  equations.Evaluate(x, f, j);
  return equations.ambient_dim() - KernelOf(j, epsilon / 100).rank;
}

AtlasBuild BuildAtlas(const ManifoldEquations& equations, const Eigen::VectorXd& start,
                      const AtlasOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  const double cpu_begin = ThreadCpuSeconds();
  AtlasContinuation continuation(equations, start, options);
  ChartWorkspace ws;
  while (!continuation.Done()) {
    const std::vector<ExpansionRequest> round = continuation.NextRound(options.batch);
    continuation.ApplyRound(round, ExpandRound(equations, round, options, ws));
  }
  AtlasBuild build = continuation.Release();
  build.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  build.stats.cpu_seconds = ThreadCpuSeconds() - cpu_begin;
  return build;
}

}  // namespace cuik::atlas
