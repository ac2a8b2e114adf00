#include "client/plan_query.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <stdexcept>

#include "atlas/bifurcation.h"
#include "io/file_text.h"
#include "kinematics/samples.h"
#include "kinematics/scalar_formulation.h"
#include "plan/objective_cost.h"
#include "plan/path_format.h"

namespace cuik {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<int> SystemVariables(const System& s) {
  std::vector<int> ids;
  for (size_t v = 0; v < s.variables.size(); ++v)
    if (s.variables[v].kind == VariableKind::kSystem) ids.push_back(static_cast<int>(v));
  return ids;
}

// Where each whitespace-separated token of text starts.
std::vector<SourceLocation> TokenLocations(const std::string& text, const std::string& file) {
  std::vector<SourceLocation> out;
  int line = 1, column = 1;
  bool in_token = false;
  for (char c : text) {
    if (c == '\n') {
      ++line, column = 1, in_token = false;
      continue;
    }
    const bool space = std::isspace(static_cast<unsigned char>(c));
    if (!space && !in_token) out.push_back({file, line, column});
    in_token = !space;
    ++column;
  }
  return out;
}

SourceLocation EndOf(const std::string& text, const std::string& file) {
  return {file, static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1, 1};
}

// Values per sample in file for p, and how to turn a sample into an original-system point.
int SampleSize(const AtlasProblem& p, const std::string& file) {
  if (p.joints_world() && EndsWith(file, ".links"))
    throw InputError({file, 0, 0}, "REPRESENTATION = JOINTS: the query is a .joints file (joint "
                                   "values); `cuik convert` turns a .links file into one");
  if (p.loaded.world && !EndsWith(file, ".links")) return p.loaded.world->mechanism->dofs().size;
  const System& s = p.loaded.world ? p.loaded.world->generated.scalar->system : p.loaded.ready.original;
  return static_cast<int>(SystemVariables(s).size());
}

std::vector<double> OriginalOfSample(const AtlasProblem& p, const std::string& file,
                                     const std::vector<double>& sample) {
  if (p.loaded.world && !EndsWith(file, ".links")) return p.PointOfJoints(sample);
  return OriginalPointOfPathRow(p, sample);
}

Eigen::VectorXd ToVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// The simplified point of an original one, moved onto the manifold when only rounding keeps it
// off; *residual gets the residual before.
std::optional<Eigen::VectorXd> OnManifold(const AtlasProblem& p, const std::vector<double>& original,
                                          double* residual) {
  Eigen::VectorXd x = ToVector(p.prepared.map.ToSimplified(original));
  Eigen::VectorXd f(p.equations->rows());
  p.equations->Residuals(x, f);
  *residual = f.norm();
  p.equations->topology().Normalise(x);  // sin and cos do not move: angles are kept in (-pi, pi]
  if (*residual <= p.options.chart.epsilon) return x;
  if (*residual > std::max(1e-4, 100 * p.options.chart.epsilon)) return std::nullopt;
  atlas::ChartWorkspace ws;
  if (!atlas::ProjectToManifold(*p.equations, x, p.options.chart, ws)) return std::nullopt;
  return x;
}

}  // namespace

plan::ConstrainedSpace PlanningSpace(const AtlasProblem& p, int k) {
  const Params& params = p.loaded.ready.params;
  plan::ConstrainedSpace space;
  space.equations = p.equations.get();
  space.chart = p.options.chart;
  if (space.chart.k <= 0) space.chart.k = k;
  space.delta = params.delta;
  space.sampling_radius = params.sr;
  space.valid = p.options.valid;
  return space;
}

plan::PlannerLimits PlanningLimits(const Params& params, uint64_t seed) {
  plan::PlannerLimits l;
  l.max_seconds = params.max_planning_time;
  l.max_nodes = params.max_nodes_rrt;
  l.max_iterations = params.max_planning_iterations;
  l.seed = seed;
  return l;
}

plan::PlannerOptions PlanningOptions(const AtlasProblem& p) {
  const Params& params = p.loaded.ready.params;
  plan::PlannerOptions o;
  o.bidirectional = params.bi_rrt;
  o.ambient_sampling = params.sampling == Sampling::kAmbient;
  o.gamma = params.gamma;
  o.beta = params.beta;
  o.coef_temp = params.coef_temp;
  o.nfail_max = params.nfail_max;
  if (plan::HasObjective(p.prepared.system)) o.cost = plan::ObjectiveCost(p.prepared.system);
  return o;
}

plan::PlanQuery ReadPlanQuery(const AtlasProblem& p, const plan::ConstrainedSpace& space,
                              const std::string& file) {
  const std::string text = ReadTextFile(file, uint64_t{256} << 20);
  const int size = SampleSize(p, file);
  const auto samples = kinematics::ParseSamples(text, file, size);
  const std::vector<SourceLocation> tokens = TokenLocations(text, file);
  if (samples.size() < 2)
    throw InputError(EndOf(text, file),
                     fmt::format("{} sample{} of {} values here: a planning query needs two "
                                 "consecutive samples (start, then goal)",
                                 samples.size(), samples.size() == 1 ? "" : "s", size));
  Eigen::VectorXd points[2];
  for (int i = 0; i < 2; ++i) {
    const char* what = i == 0 ? "start" : "goal";
    const SourceLocation& at = tokens[static_cast<size_t>(i) * size];
    double residual = 0;
    std::optional<Eigen::VectorXd> x = OnManifold(p, OriginalOfSample(p, file, samples[i]), &residual);
    if (!x)
      throw InputError(at, fmt::format("the {} configuration is not on the solution set (residual "
                                       "{:.3g}, EPSILON {:g})", what, residual, space.chart.epsilon));
    if (!space.equations->InDomain(*x, space.chart.epsilon))
      throw InputError(at, fmt::format("the {} configuration is outside the variables' ranges or "
                                       "violates an inequality", what));
    if (space.valid && !space.valid(*x))
      throw InputError(at, fmt::format("the {} configuration is in collision", what));
    points[i] = std::move(*x);
  }
  return {points[0], points[1]};
}

std::vector<double> PathRowOf(const PreparedSystem& prepared, const System& original, const Eigen::VectorXd& x) {
  const std::vector<double> point = prepared.map.ToOriginal(std::vector<double>(x.data(), x.data() + x.size()));
  std::vector<double> row;
  for (int v : SystemVariables(original)) row.push_back(point[v]);
  return row;
}

std::vector<double> PathRow(const AtlasProblem& p, const Eigen::VectorXd& x) {
  return PathRowOf(p.prepared, p.loaded.ready.original, x);
}

std::vector<int> CircularPathColumns(const AtlasProblem& p) {
  const System& s = p.loaded.ready.original;
  const std::vector<int> ids = SystemVariables(s);
  std::vector<int> out;
  for (size_t i = 0; i < ids.size(); ++i)
    if (s.variables[ids[i]].circular) out.push_back(static_cast<int>(i));
  return out;
}

std::vector<std::vector<double>> PathRows(const AtlasProblem& p, const plan::Path& path) {
  std::vector<std::vector<double>> rows;
  for (const Eigen::VectorXd& x : path.points) rows.push_back(PathRow(p, x));
  return rows;
}

std::vector<double> OriginalPointOfPathRow(const AtlasProblem& p, const std::vector<double>& row) {
  // A JOINTS world's rows are its SYSTEM variables (the joint values), as for a `.cuik`.
  if (p.loaded.world && !p.joints_world()) {
    const kinematics::ScalarFormulation& f = *p.loaded.world->generated.scalar;
    const kinematics::Mechanism& m = *p.loaded.world->mechanism;
    const std::vector<int> ids = SystemVariables(f.system);
    std::vector<double> x(f.system.variables.size(), 0.0);
    for (size_t i = 0; i < ids.size() && i < row.size(); ++i) x[ids[i]] = row[i];
    std::vector<double> lengths;
    const kinematics::Poses poses = kinematics::PosesFromScalarPoint(f, m, x, &lengths);
    return kinematics::ScalarPoint(f, m, poses, lengths, m.JointsFromPoses(poses, lengths));
  }
  const System& s = p.loaded.ready.original;
  std::vector<double> x(s.variables.size());
  for (size_t v = 0; v < s.variables.size(); ++v) x[v] = s.variables[v].range.IsBounded() ? s.variables[v].range.Mid() : 0.0;
  const std::vector<int> ids = SystemVariables(s);
  for (size_t i = 0; i < ids.size() && i < row.size(); ++i) x[ids[i]] = row[i];
  // The non-SYSTEM variables are not in the file: Newton completes them.
  Eigen::VectorXd y = ToVector(p.prepared.map.ToSimplified(x));
  atlas::ChartWorkspace ws;
  Eigen::VectorXd f(p.equations->rows());
  p.equations->Residuals(y, f);
  if (f.norm() > p.options.chart.epsilon) atlas::ProjectToManifold(*p.equations, y, p.options.chart, ws);
  return p.prepared.map.ToOriginal(std::vector<double>(y.data(), y.data() + y.size()));
}

Eigen::VectorXd PointOfPathRow(const AtlasProblem& p, const std::vector<double>& row) {
  return ToVector(p.prepared.map.ToSimplified(OriginalPointOfPathRow(p, row)));
}

plan::Path ReadPath(const AtlasProblem& p, const std::string& file) {
  const auto rows = plan::ParsePathFile(ReadTextFile(file, uint64_t{256} << 20), file);
  const size_t n = SystemVariables(p.loaded.ready.original).size();
  plan::Path path;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != n)
      throw InputError({file, 1, 1}, fmt::format("the path has {} values per step, {} has {} system "
                                                 "variables", rows[i].size(), p.loaded.base, n));
    path.points.push_back(PointOfPathRow(p, rows[i]));
  }
  return path;
}

}  // namespace cuik
