// `cuik atlas problem`: the atlas of the solution-set component through a start configuration,
// by higher-dimensional continuation (common/atlas). The start is read from problem.joints (a
// world), problem.links, or --start; the atlas is written to problem.atlas
// (docs/atlas-format.md) over the variables of the simplified (not dummified) system.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "atlas/atlas_builder.h"
#include "atlas/atlas_format.h"
#include "atlas/bifurcation.h"
#include "client/commands.h"
#include "client/problem_loader.h"
#include "collide/collision_model.h"
#include "io/file_text.h"
#include "kinematics/samples.h"
#include "kinematics/scalar_formulation.h"
#include "prepare/prepare.h"

namespace cuik {
namespace {

struct AtlasCommandOptions {
  ProblemRequest request;
  std::string start;        ///< start sample file (default: problem.joints / problem.links)
  std::string output;       ///< atlas file (default: problem.atlas)
  uint64_t seed = 1;        ///< choice among external vertices
  bool no_collisions = false;  ///< worlds: ignore the [COLLISIONS] section
};

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string DefaultStartFile(const LoadedProblem& p) {
  for (const char* ext : {".joints", ".links"}) {
    if (!p.world && std::string(ext) == ".joints") continue;
    if (std::filesystem::exists(p.base + ext)) return p.base + ext;
  }
  throw InputError({p.base + (p.world ? ".joints" : ".links"), 0, 0},
                   "no start configuration: write one here (or give --start FILE)");
}

// The first sample of a world's .joints/.links file as a point of the generated system.
std::vector<double> WorldStart(const WorldProblem& w, const std::string& file) {
  const kinematics::ScalarFormulation& f = *w.generated.scalar;
  const kinematics::Mechanism& m = *w.mechanism;
  if (EndsWith(file, ".links")) {
    std::vector<int> ids;
    for (size_t v = 0; v < f.system.variables.size(); ++v)
      if (f.system.variables[v].kind == VariableKind::kSystem) ids.push_back(static_cast<int>(v));
    const auto samples = kinematics::ReadSamples(file, static_cast<int>(ids.size()));
    if (samples.empty()) throw InputError({file, 0, 0}, "holds no sample");
    std::vector<double> x(f.system.variables.size(), 0.0);
    for (size_t i = 0; i < ids.size(); ++i) x[ids[i]] = samples[0][i];
    std::vector<double> lengths;
    const kinematics::Poses poses = kinematics::PosesFromScalarPoint(f, m, x, &lengths);
    return kinematics::ScalarPoint(f, m, poses, lengths, m.JointsFromPoses(poses, lengths));
  }
  const auto samples = kinematics::ReadSamples(file, m.dofs().size);
  if (samples.empty()) throw InputError({file, 0, 0}, "holds no sample");
  const std::vector<double>& q = samples[0];
  return kinematics::ScalarPoint(f, m, m.PosesFromJoints(q), m.LinkLengths(q), q);
}

// A `.cuik` problem's start: the values of its SYSTEM variables in declaration order (or of all
// its variables); the others start at their range centre.
std::vector<double> CuikStart(const System& s, const std::string& file) {
  std::vector<int> ids;
  for (size_t v = 0; v < s.variables.size(); ++v)
    if (s.variables[v].kind == VariableKind::kSystem) ids.push_back(static_cast<int>(v));
  const std::string text = ReadTextFile(file, 64ULL << 20);
  const int n = static_cast<int>(s.variables.size());
  auto samples = kinematics::ParseSamples(text, file, 1);
  std::vector<double> x(n);
  for (int v = 0; v < n; ++v) {
    const Interval& r = s.variables[v].range;
    x[v] = r.IsBounded() ? r.Mid() : 0.0;
  }
  if (samples.size() >= static_cast<size_t>(n) && samples.size() % n == 0 && n != static_cast<int>(ids.size())) {
    for (int v = 0; v < n; ++v) x[v] = samples[v][0];
  } else if (samples.size() >= ids.size() && samples.size() % ids.size() == 0) {
    for (size_t i = 0; i < ids.size(); ++i) x[ids[i]] = samples[i][0];
  } else {
    throw InputError({file, 0, 0}, fmt::format("holds {} values: expected {} (the system variables) "
                                               "or {} (all variables) per sample",
                                               samples.size(), ids.size(), n));
  }
  return x;
}

int RunAtlas(const AtlasCommandOptions& o) {
  LoadedProblem p = LoadProblem(o.request, /*prepare=*/false);
  const Params& params = p.ready.params;
  Params atlas_params = params;
  atlas_params.dummify = 0;  // dummies would only add ambient dimensions to trace
  const PreparedSystem prep = Prepare(p.ready.original, atlas_params);
  if (prep.inconsistent) throw InputError({p.cuik_path(), 0, 0}, "no solution: " + prep.inconsistency);
  const std::string start_file = o.start.empty() ? DefaultStartFile(p) : o.start;
  std::vector<double> original_start;
  if (p.world) {
    if (p.world->generated.system.variables.size() != p.ready.original.variables.size())
      throw InputError({start_file, 0, 0}, "the world's generated system does not match the problem");
    original_start = WorldStart(*p.world, start_file);
  } else {
    original_start = CuikStart(p.ready.original, start_file);
  }
  const std::vector<double> simplified = prep.map.ToSimplified(original_start);
  const atlas::ManifoldEquations equations(prep.system);
  atlas::AtlasOptions options = atlas::AtlasOptionsFromParams(params);
  options.seed = o.seed;
  Eigen::VectorXd start = Eigen::Map<const Eigen::VectorXd>(simplified.data(), simplified.size());
  Eigen::VectorXd f(equations.rows());
  equations.Residuals(start, f);
  const double start_residual = f.norm();
  atlas::ChartWorkspace ws;
  if (!atlas::ProjectToManifold(equations, start, options.chart, ws))
    throw InputError({start_file, 0, 0},
                     fmt::format("the start configuration is not on the solution set (residual "
                                 "{:.3g}) and Newton does not bring it there", start_residual));
  const int k = atlas::ManifoldDimensionAt(equations, start, params.epsilon);
  if (options.chart.k <= 0) options.chart.k = k;
  std::unique_ptr<collide::CollisionModel> collisions;
  if (p.world && !o.no_collisions && !p.world->world.collisions.empty()) {
    collisions = std::make_unique<collide::CollisionModel>(p.world->world);
    if (collisions->active_pair_count() == 0) collisions.reset();
  }
  if (collisions) {
    const WorldProblem* w = p.world.get();
    const VariableMap* map = &prep.map;
    const collide::CollisionModel* model = collisions.get();
    options.valid = [w, map, model](const Eigen::VectorXd& x) {
      const std::vector<double> point = map->ToOriginal(std::vector<double>(x.data(), x.data() + x.size()));
      std::vector<double> lengths;
      return model->Check(kinematics::PosesFromScalarPoint(*w->generated.scalar, *w->mechanism, point, &lengths))
          .collision_free;
    };
  }
  const atlas::AtlasBuild build = [&] {
    try {
      return atlas::BuildAtlas(equations, start, options);
    } catch (const std::invalid_argument& e) {
      throw InputError({start_file, 0, 0}, e.what());
    }
  }();
  std::vector<std::string> names;
  for (const Variable& v : prep.system.variables) names.push_back(v.name);
  const std::string out = o.output.empty() ? p.base + ".atlas" : o.output;
  WriteTextFileAtomically(out, atlas::AtlasText(build.atlas, names));
  const atlas::Atlas& a = build.atlas;
  const atlas::AtlasStatistics& s = build.stats;
  std::cout << fmt::format(
      "atlas of {}: dimension {} in {} variables (start residual {:.3g}{})\n"
      "charts: {}  open: {}  frontier: {}  singular: {}\n"
      "expansions: {} (left the domain: {}, failed: {}), projections: {}, bifurcations: {}, "
      "branch charts: {}\n"
      "time: {:.4f} s ({:.0f} charts/s) -> {}\n",
      p.cuik_path(), options.chart.k, equations.ambient_dim(), start_residual,
      start_residual > params.epsilon ? ", projected with Newton" : "", a.size(), a.CountOpen(),
      a.CountFrontier(), a.CountSingular(), s.expansions, s.out_of_domain, s.failed, s.projections,
      s.bifurcations, s.branch_charts, s.seconds, a.size() / std::max(s.seconds, 1e-9), out);
  if (k != options.chart.k)
    std::cerr << fmt::format("warning: N_DOF = {} but the Jacobian at the start has a {}-dimensional kernel\n",
                             options.chart.k, k);
  return 0;
}

}  // namespace

void RegisterAtlasCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<AtlasCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "atlas", "Atlas of the solution-set component through a start configuration (higher-dimensional "
               "continuation); writes NAME.atlas");
  AddProblemOptions(*cmd, o->request);
  cmd->add_option("--start", o->start,
                  "Start configuration: a .joints or .links file for a world; for a .cuik, the values "
                  "of its system variables (default: NAME.joints, then NAME.links)");
  cmd->add_option("-o,--output", o->output, "Atlas file (default NAME.atlas)");
  cmd->add_option("--seed", o->seed, "Seed of the choice among a chart's external vertices");
  cmd->add_flag("--no-collisions", o->no_collisions, "Worlds: ignore the [COLLISIONS] section");
  cmd->callback([o, exit_code] { *exit_code = RunAtlas(*o); });
}

}  // namespace cuik
