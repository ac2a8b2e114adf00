#include "client/atlas_problem.h"

#include <fmt/format.h>

#include <filesystem>

#include "atlas/bifurcation.h"
#include "io/file_text.h"
#include "kinematics/samples.h"
#include "kinematics/scalar_formulation.h"

namespace cuik {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The point of a JOINTS system whose first variables are the `.joints` values q; the variables
// an [EQUATIONS] file adds after them start at their range centres.
std::vector<double> JointsPoint(const System& s, const std::vector<double>& q) {
  std::vector<double> x(s.variables.size(), 0.0);
  for (size_t v = 0; v < x.size(); ++v)
    x[v] = v < q.size() ? q[v] : (s.variables[v].range.IsBounded() ? s.variables[v].range.Mid() : 0.0);
  return x;
}

std::vector<int> SystemVariables(const System& s) {
  std::vector<int> ids;
  for (size_t v = 0; v < s.variables.size(); ++v)
    if (s.variables[v].kind == VariableKind::kSystem) ids.push_back(static_cast<int>(v));
  return ids;
}

}  // namespace

std::vector<std::string> AtlasProblem::VariableNames() const {
  std::vector<std::string> names;
  for (const Variable& v : prepared.system.variables) names.push_back(v.name);
  return names;
}

Eigen::VectorXd AtlasProblem::SimplifiedStart(const std::vector<double>& original,
                                              const std::string& where, double* residual) const {
  const std::vector<double> s = prepared.map.ToSimplified(original);
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(s.data(), static_cast<Eigen::Index>(s.size()));
  Eigen::VectorXd f(equations->rows());
  equations->Residuals(x, f);
  if (residual) *residual = f.norm();
  atlas::ChartWorkspace ws;
  if (!atlas::ProjectToManifold(*equations, x, options.chart, ws))
    throw InputError({where, 0, 0}, fmt::format("the start configuration is not on the solution set "
                                                "(residual {:.3g}) and Newton does not bring it there",
                                                f.norm()));
  return x;
}

std::vector<double> AtlasProblem::PointOfJoints(const std::vector<double>& q) const {
  const WorldProblem& w = *loaded.world;
  const kinematics::Mechanism& m = *w.mechanism;
  if (joints_world()) return JointsPoint(loaded.ready.original, q);
  return kinematics::ScalarPoint(*w.generated.scalar, m, m.PosesFromJoints(q), m.LinkLengths(q), q);
}

std::vector<double> AtlasProblem::StartFromFile(const std::string& file) const {
  if (joints_world() && EndsWith(file, ".links"))
    throw InputError({file, 0, 0}, "REPRESENTATION = JOINTS: the start is a .joints file (joint "
                                   "values); `cuik convert` turns a .links file into one");
  if (joints_world()) {
    const auto samples = kinematics::ReadSamples(file, loaded.world->mechanism->dofs().size);
    if (samples.empty()) throw InputError({file, 0, 0}, "holds no sample");
    return PointOfJoints(samples[0]);
  }
  if (loaded.world) {
    const WorldProblem& w = *loaded.world;
    const kinematics::ScalarFormulation& f = *w.generated.scalar;
    const kinematics::Mechanism& m = *w.mechanism;
    if (!EndsWith(file, ".links")) {
      const auto samples = kinematics::ReadSamples(file, m.dofs().size);
      if (samples.empty()) throw InputError({file, 0, 0}, "holds no sample");
      return PointOfJoints(samples[0]);
    }
    const std::vector<int> ids = SystemVariables(f.system);
    const auto samples = kinematics::ReadSamples(file, static_cast<int>(ids.size()));
    if (samples.empty()) throw InputError({file, 0, 0}, "holds no sample");
    std::vector<double> x(f.system.variables.size(), 0.0);
    for (size_t i = 0; i < ids.size(); ++i) x[ids[i]] = samples[0][i];
    std::vector<double> lengths;
    const kinematics::Poses poses = kinematics::PosesFromScalarPoint(f, m, x, &lengths);
    return kinematics::ScalarPoint(f, m, poses, lengths, m.JointsFromPoses(poses, lengths));
  }
  const System& s = loaded.ready.original;
  const std::vector<int> ids = SystemVariables(s);
  const size_t n = s.variables.size();
  const auto values = kinematics::ParseSamples(ReadTextFile(file, 64ULL << 20), file, 1);
  std::vector<double> x(n);
  for (size_t v = 0; v < n; ++v) x[v] = s.variables[v].range.IsBounded() ? s.variables[v].range.Mid() : 0.0;
  if (!ids.empty() && values.size() % ids.size() == 0 && !values.empty()) {
    for (size_t i = 0; i < ids.size(); ++i) x[ids[i]] = values[i][0];
  } else if (values.size() % n == 0 && !values.empty()) {
    for (size_t v = 0; v < n; ++v) x[v] = values[v][0];
  } else {
    throw InputError({file, 0, 0}, fmt::format("holds {} values: expected {} (the system variables) or "
                                               "{} (all variables) per sample",
                                               values.size(), ids.size(), n));
  }
  return x;
}

std::string AtlasProblem::DefaultStartFile() const {
  const std::string& base = loaded.base;
  if (loaded.world && std::filesystem::exists(base + ".joints")) return base + ".joints";
  if (std::filesystem::exists(base + ".links")) return base + ".links";
  throw InputError({base + (loaded.world ? ".joints" : ".links"), 0, 0},
                   "no start configuration: write one here (or give --start FILE)");
}

std::unique_ptr<AtlasProblem> LoadAtlasProblem(const ProblemRequest& request, bool with_collisions) {
  auto p = std::make_unique<AtlasProblem>();
  ProblemRequest joints_kept = request;
  joints_kept.keep_joints = true;
  p->loaded = LoadProblem(joints_kept, /*prepare=*/false);
  Params params = p->loaded.ready.params;
  params.dummify = 0;
  p->prepared = Prepare(p->loaded.ready.original, params);
  if (p->prepared.inconsistent)
    throw InputError({p->loaded.cuik_path(), 0, 0}, "no solution: " + p->prepared.inconsistency);
  p->equations = std::make_unique<atlas::ManifoldEquations>(p->prepared.system);
  p->options = atlas::AtlasOptionsFromParams(params);
  const WorldProblem* w = p->loaded.world.get();
  if (w && w->generated.system.variables.size() != p->loaded.ready.original.variables.size())
    throw InputError({p->loaded.cuik_path(), 0, 0}, "the world's generated system does not match the problem");
  if (w && with_collisions && !w->world.collisions.empty()) {
    p->collisions = std::make_unique<collide::CollisionModel>(w->world);
    if (p->collisions->active_pair_count() == 0) p->collisions.reset();
  }
  if (p->collisions) {
    const VariableMap* map = &p->prepared.map;
    const collide::CollisionModel* model = p->collisions.get();
    p->options.valid = [w, map, model](const Eigen::VectorXd& x) {
      std::vector<double> point = map->ToOriginal(std::vector<double>(x.data(), x.data() + x.size()));
      if (!w->generated.scalar) {  // JOINTS: the first variables are the joint values
        point.resize(static_cast<size_t>(w->mechanism->dofs().size));
        return model->Check(w->mechanism->PosesFromJoints(point)).collision_free;
      }
      std::vector<double> lengths;
      return model
          ->Check(kinematics::PosesFromScalarPoint(*w->generated.scalar, *w->mechanism, point, &lengths))
          .collision_free;
    };
  }
  return p;
}

}  // namespace cuik
