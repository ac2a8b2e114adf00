// Commands on `.world` files: `cuik equations` (the generated system as a `.cuik` file),
// `cuik fk` (link poses of samples) and `cuik check` (equation residuals and collisions of
// samples).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "client/commands.h"
#include "client/problem_loader.h"
#include "client/world_problem.h"
#include "collide/collision_model.h"
#include "io/file_text.h"
#include "kinematics/samples.h"
#include "kinematics/scalar_formulation.h"

namespace cuik {
namespace {

struct WorldCommandOptions {
  ProblemRequest request;   ///< the world and its parameters
  std::string samples;      ///< fk/check/convert: a .joints or .links file
  std::string converted;    ///< convert: the output samples file
  std::string output;       ///< equations: output path
  std::string representation;  ///< equations: links|flinks|joints (default: the parameter)
  double tolerance = 0;     ///< check: residual bound (default EPSILON)
  bool distance = false;    ///< check: also report the smallest distance between checked pairs
};

Params ParamsOf(const ProblemRequest& request, std::string* base) {
  ProblemTexts t;
  *base = StripExtension(request.problem, ".world");
  t.param_file = request.param_file;
  if (t.param_file.empty() && std::filesystem::exists(*base + ".param")) t.param_file = *base + ".param";
  if (!t.param_file.empty()) t.param_text = ReadTextFile(t.param_file, 64ULL << 20);
  t.overrides = request.overrides;
  return ParamsFromTexts(t);
}

Representation ParseRepresentation(const std::string& name, Representation fallback) {
  if (name.empty()) return fallback;
  if (name == "links") return Representation::kLinks;
  if (name == "flinks") return Representation::kFlinks;
  if (name == "joints") return Representation::kJoints;
  throw InputError({}, "--representation must be links, flinks or joints, not '" + name + "'");
}

int RunEquations(const WorldCommandOptions& o) {
  std::string base;
  const Params params = ParamsOf(o.request, &base);
  const Representation rep = ParseRepresentation(o.representation, params.representation);
  const auto problem = LoadWorldProblem(base + ".world", params, rep);
  const std::string out = o.output.empty() ? base + ".cuik" : o.output;
  const std::string text = kinematics::GeneratedCuikText(problem->generated);
  if (out == "-") {
    std::cout << text;
    return 0;
  }
  WriteTextFileAtomically(out, text);
  const System& s = problem->generated.system;
  std::cerr << fmt::format("{}.world: {} links, {} joints, {} loops -> {} variables, {} equations, "
                           "{} matrix equations in {}\n",
                           base, problem->world.links.size(), problem->world.joints.size(),
                           problem->mechanism->tree().loop_joints.size(), s.variables.size(),
                           s.equations.size(), s.matrix_equations.size(), out);
  return 0;
}

bool IsLinksFile(const std::string& path) {
  return path.size() > 6 && path.compare(path.size() - 6, 6, ".links") == 0;
}

// The system variables of the scalar formulation, in declaration order (a `.links` sample).
std::vector<int> SystemVariables(const kinematics::ScalarFormulation& f) {
  std::vector<int> ids;
  for (size_t v = 0; v < f.system.variables.size(); ++v)
    if (f.system.variables[v].kind == VariableKind::kSystem) ids.push_back(static_cast<int>(v));
  return ids;
}

// A configuration read from a sample: poses, lengths and `.joints` values.
struct Configuration {
  kinematics::Poses poses;
  std::vector<double> lengths;
  std::vector<double> joints;
};

std::vector<Configuration> ReadConfigurations(const WorldProblem& p, const std::string& path) {
  const kinematics::Mechanism& m = *p.mechanism;
  const kinematics::ScalarFormulation& f = *p.generated.scalar;
  std::vector<Configuration> out;
  if (IsLinksFile(path)) {
    const std::vector<int> ids = SystemVariables(f);
    for (const auto& sample : kinematics::ReadSamples(path, static_cast<int>(ids.size()))) {
      std::vector<double> x(f.system.variables.size(), 0.0);
      for (size_t i = 0; i < ids.size(); ++i) x[ids[i]] = sample[i];
      Configuration c;
      c.poses = kinematics::PosesFromScalarPoint(f, m, x, &c.lengths);
      c.joints = m.JointsFromPoses(c.poses, c.lengths);
      out.push_back(std::move(c));
    }
    return out;
  }
  for (auto& q : kinematics::ReadSamples(path, m.dofs().size)) {
    Configuration c;
    c.poses = m.PosesFromJoints(q);
    c.lengths = m.LinkLengths(q);
    c.joints = std::move(q);
    out.push_back(std::move(c));
  }
  return out;
}

std::shared_ptr<const WorldProblem> LoadForSamples(const WorldCommandOptions& o, Params* params) {
  std::string base;
  *params = ParamsOf(o.request, &base);
  return LoadWorldProblem(base + ".world", *params,
                          kinematics::SolvableRepresentation(params->representation));
}

int RunFk(const WorldCommandOptions& o) {
  Params params;
  const auto p = LoadForSamples(o, &params);
  const auto configurations = ReadConfigurations(*p, o.samples);
  std::cout << "# sample link x y z r11 r12 r13 r21 r22 r23 r31 r32 r33\n";
  for (size_t s = 0; s < configurations.size(); ++s)
    for (size_t l = 0; l < p->world.links.size(); ++l) {
      const Eigen::Isometry3d& pose = configurations[s].poses[l];
      std::cout << fmt::format("{} {}", s, p->world.links[l].name);
      for (int i = 0; i < 3; ++i) std::cout << fmt::format(" {:.12g}", pose.translation()[i]);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) std::cout << fmt::format(" {:.12g}", pose.linear()(r, c));
      std::cout << "\n";
    }
  return 0;
}

std::string PairName(const world::World& w, const world::CollisionPair& pair) {
  const std::string& other = pair.with_obstacle ? w.obstacles[pair.other].name : w.links[pair.other].name;
  return w.links[pair.link].name + "," + other;
}

std::string CollisionText(const world::World& w, const collide::QueryResult& r, bool distance) {
  if (!r.collision_free) return "collides (" + PairName(w, r.first_collision->pair) + ")";
  if (!distance || !r.closest) return "collision-free";
  return fmt::format("collision-free, distance {:.6g} ({})", r.min_distance,
                     PairName(w, r.closest->pair));
}

int RunCheck(const WorldCommandOptions& o) {
  Params params;
  const auto p = LoadForSamples(o, &params);
  const double tolerance = o.tolerance > 0 ? o.tolerance : params.epsilon;
  const auto configurations = ReadConfigurations(*p, o.samples);
  const collide::CollisionModel collisions(p->world);
  int failures = 0;
  for (size_t s = 0; s < configurations.size(); ++s) {
    const Configuration& c = configurations[s];
    const std::vector<double> x = kinematics::ScalarPoint(*p->generated.scalar, *p->mechanism,
                                                          c.poses, c.lengths, c.joints);
    const double residual = MaxResidual(p->generated.system, x);
    const collide::QueryResult hit =
        o.distance ? collisions.Distance(c.poses) : collisions.Check(c.poses);
    const bool ok = residual <= tolerance && hit.collision_free;
    failures += !ok;
    std::cout << fmt::format("sample {}: residual {:.3g} {}; {}\n", s, residual,
                             residual <= tolerance ? "ok" : "VIOLATES THE EQUATIONS",
                             CollisionText(p->world, hit, o.distance));
  }
  std::cerr << fmt::format("{} samples, {} failing (tolerance {:g})\n", configurations.size(),
                           failures, tolerance);
  return failures == 0 ? 0 : 1;
}

// `.links` values of a configuration: the system variables of the scalar formulation.
std::vector<double> LinksSample(const WorldProblem& p, const Configuration& c) {
  const kinematics::ScalarFormulation& f = *p.generated.scalar;
  const std::vector<double> x = kinematics::ScalarPoint(f, *p.mechanism, c.poses, c.lengths, c.joints);
  std::vector<double> sample;
  for (int v : SystemVariables(f)) sample.push_back(x[v]);
  return sample;
}

int RunConvert(const WorldCommandOptions& o) {
  Params params;
  const auto p = LoadForSamples(o, &params);
  if (IsLinksFile(o.samples) == IsLinksFile(o.converted))
    throw InputError({}, "convert turns .joints into .links or back: give one of each");
  std::vector<std::vector<double>> out;
  for (const Configuration& c : ReadConfigurations(*p, o.samples))
    out.push_back(IsLinksFile(o.converted) ? LinksSample(*p, c) : c.joints);
  kinematics::WriteSamples(o.converted, out);
  std::cerr << fmt::format("{} samples -> {}\n", out.size(), o.converted);
  return 0;
}

void AddWorldOptions(CLI::App& cmd, WorldCommandOptions& o) {
  cmd.add_option("world", o.request.problem, "World file (name or name.world)")->required();
  cmd.add_option("--param", o.request.param_file,
                 "Parameter file (default: name.param beside the world, if present)");
  cmd.add_option("--set", o.request.overrides, "Override a parameter, e.g. --set REPRESENTATION=FLINKS")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

}  // namespace

void RegisterWorldCommands(CLI::App& app, int* exit_code) {
  auto eq = std::make_shared<WorldCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "equations", "Generate the kinematic equations of a .world file; writes NAME.cuik");
  AddWorldOptions(*cmd, *eq);
  cmd->add_option("-o,--output", eq->output, "Output path (default NAME.cuik; - for stdout)");
  cmd->add_option("--representation", eq->representation,
                  "links, flinks or joints (default: the REPRESENTATION parameter, LINKS)");
  cmd->callback([eq, exit_code] { *exit_code = RunEquations(*eq); });

  auto fk = std::make_shared<WorldCommandOptions>();
  cmd = app.add_subcommand("fk", "Pose of every link for each sample of a .joints or .links file");
  AddWorldOptions(*cmd, *fk);
  cmd->add_option("samples", fk->samples, "Samples: NAME.joints (joint values) or NAME.links")->required();
  cmd->callback([fk, exit_code] { *exit_code = RunFk(*fk); });

  auto convert = std::make_shared<WorldCommandOptions>();
  cmd = app.add_subcommand("convert",
                           "Convert samples between joint values (.joints) and link variables "
                           "(.links, the system variables of the LINKS/FLINKS equations)");
  AddWorldOptions(*cmd, *convert);
  cmd->add_option("samples", convert->samples, "Input: NAME.joints or NAME.links")->required();
  cmd->add_option("output", convert->converted, "Output: a .links or .joints file")->required();
  cmd->callback([convert, exit_code] { *exit_code = RunConvert(*convert); });

  auto check = std::make_shared<WorldCommandOptions>();
  cmd = app.add_subcommand(
      "check",
      "Equation residuals and collisions ([COLLISIONS] pairs) of each sample; exit code 1 when a "
      "sample violates the equations or collides");
  AddWorldOptions(*cmd, *check);
  cmd->add_option("samples", check->samples, "Samples: NAME.joints or NAME.links")->required();
  cmd->add_option("--tolerance", check->tolerance, "Largest residual accepted (default EPSILON)");
  cmd->add_flag("--distance", check->distance,
                "Also print the smallest distance over the checked pairs of each sample");
  cmd->callback([check, exit_code] { *exit_code = RunCheck(*check); });
}

}  // namespace cuik
