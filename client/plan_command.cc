// `cuik plan problem --planner NAME`: a path between the two configurations of problem.joints
// (worlds) or problem.links (or --start FILE) with one of the planners of plan/planner_registry.h;
// writes problem_path.sol (the original system's SYSTEM variables, FORMATS.md §4.3), problem.rrt
// and, for the atlas planners, problem.atlas (docs/plan-format.md). The path is not smoothed
// (as the original's planners): `cuik smooth problem` writes problem_path_s.sol from it.
// `cuik path-length FILE` prints the length of a path file. Exit code 1 when no path is found.
// `--avoid-singularities --inputs …` adds a forward-singularity margin to the validity test every
// planner applies at each step (client/singular_margin.h).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <iostream>
#include <memory>

#include "atlas/atlas_builder.h"
#include "atlas/atlas_format.h"
#include "atlas/topology.h"
#include "client/atlas_problem.h"
#include "client/commands.h"
#include "client/connection.h"
#include "client/job_client.h"
#include "client/plan_query.h"
#include "client/remote_tree.h"
#include "client/world_geometry.h"
#include "client/singular_margin.h"
#include "io/file_text.h"
#include "proto/convert.h"
#include "proto/singular_convert.h"
#include "plan/path_format.h"
#include "plan/planner_registry.h"
#include "plan/smoothing.h"
#include "plan/tree_format.h"

namespace cuik {
namespace {

struct PlanCommandOptions {
  ProblemRequest request;
  std::string planner = "atlasrrt";  ///< a name of PlannerNames()
  std::string start;                 ///< samples file (default NAME.joints, then NAME.links)
  std::string path;                  ///< smooth: input path (default NAME_path.sol)
  std::string method = "shortcut";   ///< smooth: shortcut | random
  int iterations = 100;              ///< smooth: passes (shortcut) or pairs (random)
  uint64_t seed = 1;                 ///< every random choice
  bool no_collisions = false;        ///< worlds: ignore [COLLISIONS]
  ServerOptions server;              ///< plan: a coordinator to plan on ("" = here)
  int attempts = 1;                  ///< plan --server: seeds tried (seed .. seed + attempts - 1)
  int priority = 0;                  ///< plan --server: the job's priority
  SingularMarginOptions singular;    ///< plan: --avoid-singularities, --inputs, --singular-margin
};

// Adds the forward-singularity margin to space's validity test after checking start and goal
// against it (so that a query too close to the locus is reported as such, not as a collision).
void AvoidSingularities(const PlanCommandOptions& o,
                        const std::shared_ptr<const singular::ForwardSingularityMeasure>& measure,
                        const std::string& start_file, const plan::PlanQuery& query, plan::ConstrainedSpace& space) {
  if (!o.singular.avoid) return;
  const Eigen::VectorXd* ends[2] = {&query.start, &query.goal};
  for (int i = 0; i < 2; ++i) {
    const double sigma = measure->SmallestSingularValue(*ends[i]);
    if (sigma < o.singular.margin)
      throw InputError({start_file, 0, 0}, fmt::format("the {} configuration is within the singularity margin: "
                                                       "sigma_min {:.4g} < --singular-margin {:g}",
                                                       i == 0 ? "start" : "goal", sigma, o.singular.margin));
  }
  space.valid = WithSingularMargin(space.valid, measure, o.singular.margin);
}

double SmallestSigma(const singular::ForwardSingularityMeasure& measure, const plan::Path& path) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const Eigen::VectorXd& x : path.points) smallest = std::min(smallest, measure.SmallestSingularValue(x));
  return smallest;
}

// Plans as a job of the coordinator: one attempt per seed, each run by a worker with the same
// planner code; the job's result is the lowest seed that found a path. Returns its outcome.
v1::PlanOutcome RemotePlan(const PlanCommandOptions& o, const AtlasProblem& p, const plan::ConstrainedSpace& space,
                           const plan::PlanQuery& query) {
  ProblemTexts texts = p.loaded.texts;
  texts.overrides.push_back("DUMMIFY=0");  // the planner's coordinates: simplified, not dummified
  v1::PlanSpec spec;
  spec.set_planner(o.planner);
  spec.mutable_start()->Add(query.start.data(), query.start.data() + query.start.size());
  spec.mutable_goal()->Add(query.goal.data(), query.goal.data() + query.goal.size());
  spec.set_attempts(static_cast<uint32_t>(o.attempts));
  spec.set_dimension(static_cast<uint32_t>(space.chart.k));
  // Resolved here (LINK.rz needs the world), so that the workers build the same measure.
  if (o.singular.avoid)
    *spec.mutable_avoid_singularities() = ToProto(ResolveMeasureInputs(p, o.singular.inputs), o.singular.margin);
  JobClient client(Connect(o.server), o.server.token);
  // The result is fetched after the watch: it rides out a restart as the watch does.
  client.set_read_retry_seconds(JobClient::kReconnectSeconds);
  v1::SubmitJobRequest req;
  req.set_kind(v1::JOB_KIND_PLAN);
  *req.mutable_problem() = ToProto(texts, o.seed);
  if (auto geometry = ShippedGeometry(p)) *req.mutable_problem()->mutable_world() = std::move(*geometry);
  req.set_priority(o.priority);
  *req.mutable_plan() = spec;
  const v1::JobInfo job = client.Submit(req);
  std::cerr << "planning job " << job.job_id() << " submitted to " << o.server.server << "\n";
  const WatchedJob watched = client.Watch(job.job_id(), nullptr, nullptr);
  const v1::JobStatistics& st = watched.final_info.statistics();
  std::cout << fmt::format("{} of {} attempts found a path ({:.3f} s on the service)\n", st.attempts_solved(),
                           st.attempts_done(), st.wall_seconds());
  // A failed job's result, when it has one, is the first seed's unsolved attempt with its tree.
  if (watched.final_info.state() != v1::JOB_STATE_SUCCEEDED && watched.final_info.state() != v1::JOB_STATE_FAILED)
    return v1::PlanOutcome();
  return client.Get(job.job_id(), false, /*include_result=*/true).plan_result();
}

// Writes what the local command writes: NAME_path.sol, NAME.rrt and, for the atlas planners,
// NAME.atlas, byte for byte what the local run of the chosen attempt's seed writes. When no
// attempt succeeds, the chosen attempt is the first seed's and only its tree and atlas are written.
int WriteRemotePath(const PlanCommandOptions& o, const AtlasProblem& p, const v1::PlanOutcome& best,
                    const singular::ForwardSingularityMeasure* measure) {
  if (!best.solved()) {
    std::cout << "NOT SOLVED: no attempt found a path within its limits";
    if (best.has_tree()) {
      WriteRemoteTree(p.loaded.base + ".rrt", best, p.VariableNames());
      if (!best.atlas_text().empty()) WriteTextFileAtomically(p.loaded.base + ".atlas", best.atlas_text());
      std::cout << fmt::format(" -> seed {}'s tree: {}.rrt{}", best.seed(), p.loaded.base,
                               best.atlas_text().empty() ? "" : ", " + p.loaded.base + ".atlas");
    }
    std::cout << "\n";
    return 1;
  }
  const int m = p.equations->ambient_dim();
  plan::Path path;
  for (int i = 0; i + m <= best.path_size(); i += m)
    path.points.push_back(Eigen::Map<const Eigen::VectorXd>(best.path().data() + i, m));
  const std::string out = p.loaded.base + "_path.sol";
  WriteTextFileAtomically(out, plan::PathFileText(PathRows(p, path)));
  WriteRemoteTree(p.loaded.base + ".rrt", best, p.VariableNames());
  if (!best.atlas_text().empty()) WriteTextFileAtomically(p.loaded.base + ".atlas", best.atlas_text());
  std::cout << fmt::format("seed {}: solved in {:.4f} s, {} nodes, {} charts; path: {} points, length {:.6g} -> {}, {}.rrt{}\n",
                           best.seed(), best.seconds(), best.nodes(), best.charts(), path.points.size(),
                           plan::PathLength(path, p.equations->topology()), out, p.loaded.base,
                           best.atlas_text().empty() ? "" : ", " + p.loaded.base + ".atlas");
  if (measure)
    std::cout << fmt::format("smallest sigma_min along the path: {:.6g} (inputs {})\n", SmallestSigma(*measure, path),
                             fmt::join(o.singular.inputs, ","));
  return 0;
}

// The dimension N_DOF, or the kernel's at the query's start.
int ManifoldDimension(const AtlasProblem& p, const std::string& start_file) {
  if (p.options.chart.k > 0) return p.options.chart.k;
  const std::vector<double> s = p.StartFromFile(start_file);
  const std::vector<double> y = p.prepared.map.ToSimplified(s);
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
  return atlas::ManifoldDimensionAt(*p.equations, x, p.options.chart.epsilon);
}

// circular: the columns that are angles of period 2 pi (their steps go the short way round).
double RowsLength(const std::vector<std::vector<double>>& rows, const std::vector<int>& circular = {}) {
  if (rows.empty()) return 0;
  std::vector<bool> wraps(rows[0].size(), false);
  for (int c : circular) wraps.at(c) = true;
  const atlas::Topology topology(wraps);
  const auto row = [&](size_t i) {
    return Eigen::Map<const Eigen::VectorXd>(rows[i].data(), static_cast<Eigen::Index>(rows[i].size()));
  };
  double length = 0;
  for (size_t i = 1; i < rows.size(); ++i) length += topology.Distance(row(i), row(i - 1));
  return length;
}

int RunPlan(const PlanCommandOptions& o) {
  const std::unique_ptr<plan::Planner> planner = plan::MakePlanner(o.planner);
  if (!planner)
    throw InputError({}, fmt::format("no planner called '{}' (available: {})", o.planner,
                                     fmt::join(plan::PlannerNames(), ", ")));
  const std::unique_ptr<AtlasProblem> p = LoadAtlasProblem(o.request, !o.no_collisions);
  const Params& params = p->loaded.ready.params;
  const std::string start_file = o.start.empty() ? p->DefaultStartFile() : o.start;
  plan::ConstrainedSpace space = PlanningSpace(*p, ManifoldDimension(*p, start_file));
  const plan::PlanQuery query = ReadPlanQuery(*p, space, start_file);
  const plan::PlannerOptions options = PlanningOptions(*p);
  const auto measure = o.singular.inputs.empty() ? nullptr : MakeForwardMeasure(*p, o.singular.inputs);
  AvoidSingularities(o, measure, start_file, query, space);
  if (o.planner == "atlastrrt" && !options.cost)
    throw InputError({p->loaded.cuik_path(), 0, 0},
                     "atlastrrt needs a cost: this problem has no [SEARCH] MIN criterion and no "
                     "joint with 'avoid limits'");
  if (!o.server.server.empty()) return WriteRemotePath(o, *p, RemotePlan(o, *p, space, query), measure.get());
  const plan::PlanResult r = [&] {
    try {
      return planner->Plan(space, query, PlanningLimits(params, o.seed), options);
    } catch (const std::invalid_argument& e) {
      throw InputError({start_file, 0, 0}, e.what());
    }
  }();
  const std::string base = p->loaded.base;
  const std::vector<std::string> names = p->VariableNames();
  WriteTextFileAtomically(base + ".rrt", plan::TreeFileText(r.tree, names));
  if (r.atlas) WriteTextFileAtomically(base + ".atlas", atlas::AtlasText(*r.atlas, names));
  const plan::PlanStatistics& s = r.stats;
  std::cout << fmt::format("{} on {}: dimension {} in {} variables{}{}; seed {}\n", o.planner, o.request.problem,
                           space.chart.k, space.ambient_dim(), p->collisions ? ", collisions checked" : "",
                           o.singular.avoid ? fmt::format(", forward singularities avoided (sigma_min >= {:g})",
                                                          o.singular.margin)
                                            : "",
                           o.seed);
  std::cout << fmt::format("{} in {:.4f} s: {} iterations, {} nodes, {} charts, {} validity checks\n",
                           r.solved ? "solved" : "NOT SOLVED", s.seconds, s.iterations, s.nodes, s.charts,
                           s.collision_checks);
  if (!r.solved) {
    std::cout << fmt::format("no path within the limits (MAX_PLANNING_TIME {} s, MAX_NODES_RRT {}, "
                             "MAX_PLANNING_ITERATIONS {}) -> {}.rrt\n",
                             params.max_planning_time, params.max_nodes_rrt, params.max_planning_iterations, base);
    return 1;
  }
  const auto rows = PathRows(*p, r.path);
  WriteTextFileAtomically(base + "_path.sol", plan::PathFileText(rows));
  std::cout << fmt::format("path: {} points, length {:.6g} (planner coordinates), {:.6g} (file variables) "
                           "-> {}_path.sol, {}.rrt{}\n",
                           r.path.points.size(), plan::PathLength(r.path, p->equations->topology()),
                           RowsLength(rows, CircularPathColumns(*p)), base, base,
                           r.atlas ? ", " + base + ".atlas" : "");
  if (measure)
    std::cout << fmt::format("smallest sigma_min along the path: {:.6g} (inputs {})\n", SmallestSigma(*measure, r.path),
                             fmt::join(o.singular.inputs, ","));
  return 0;
}

int RunSmooth(const PlanCommandOptions& o) {
  plan::SmoothingOptions so;
  if (!plan::ParseSmoothingMethod(o.method, &so.method))
    throw InputError({}, "--method must be shortcut or random, not '" + o.method + "'");
  so.iterations = o.iterations;
  so.seed = o.seed;
  const std::unique_ptr<AtlasProblem> p = LoadAtlasProblem(o.request, !o.no_collisions);
  const std::string base = p->loaded.base;
  const std::string in = o.path.empty() ? base + "_path.sol" : o.path;
  const plan::Path path = ReadPath(*p, in);
  if (path.points.size() < 2) throw InputError({in, 1, 1}, "the path has fewer than two points");
  const int k = atlas::ManifoldDimensionAt(*p->equations, path.points.front(), p->options.chart.epsilon);
  plan::ConstrainedSpace space = PlanningSpace(*p, k);
  if (o.singular.avoid)
    space.valid = WithSingularMargin(space.valid, MakeForwardMeasure(*p, o.singular.inputs), o.singular.margin);
  for (size_t i = 0; i < path.points.size(); ++i)
    if (!space.IsValid(path.points[i]))
      throw InputError({in, 0, 0}, fmt::format("point {} of the path is not valid ({})", i,
                                               o.singular.avoid ? "domain, collision or singularity margin"
                                                                : "domain or collision"));
  plan::SmoothingStats stats;
  const plan::Path smooth = plan::SmoothPath(space, path, so, &stats);
  const std::string out = base + "_path_s.sol";
  WriteTextFileAtomically(out, plan::PathFileText(PathRows(*p, smooth)));
  std::cout << fmt::format("{} smoothing of {}: {} -> {} points, length {:.6g} -> {:.6g}; {} of {} "
                           "connections replaced a segment; {:.4f} s -> {}\n",
                           o.method, in, path.points.size(), smooth.points.size(), plan::PathLength(path, p->equations->topology()),
                           plan::PathLength(smooth, p->equations->topology()), stats.replaced, stats.attempts, stats.seconds, out);
  return 0;
}

int RunPathLength(const std::string& file, const std::vector<int>& circular) {
  const auto rows = plan::ParsePathFile(ReadTextFile(file, uint64_t{256} << 20), file);
  for (int c : circular)
    if (c < 0 || (!rows.empty() && c >= static_cast<int>(rows[0].size())))
      throw InputError({file, 1, 1}, fmt::format("--circular column {} is not a column of the file", c));
  std::cout << fmt::format("{:.9g}\n", RowsLength(rows, circular));
  return 0;
}

void AddCommonOptions(CLI::App& cmd, PlanCommandOptions& o) {
  AddProblemOptions(cmd, o.request);
  cmd.add_option("--seed", o.seed, "Seed of every random choice (same seed, same result)");
  cmd.add_flag("--no-collisions", o.no_collisions, "Worlds: ignore the [COLLISIONS] section");
}

}  // namespace

void RegisterPlanCommands(CLI::App& app, int* exit_code) {
  auto plan = std::make_shared<PlanCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Path between the two configurations of NAME.joints/NAME.links on the solution set; "
              "writes NAME_path.sol, NAME.rrt (and NAME.atlas); exit code 1 when no path is found");
  AddCommonOptions(*cmd, *plan);
  cmd->add_option("--planner", plan->planner,
                  fmt::format("Planner: {} (default atlasrrt)", fmt::join(plan::PlannerNames(), ", ")));
  cmd->add_option("--start", plan->start,
                  "Start and goal: two consecutive samples of a .joints or .links file (worlds) or "
                  "of the system variables (.cuik); default NAME.joints, then NAME.links");
  AddServerOptions(*cmd, plan->server, /*required=*/false);
  cmd->add_option("--attempts", plan->attempts,
                  "With --server: attempts with seeds SEED, SEED+1, ... run in parallel by the workers; "
                  "the path is the lowest seed's that succeeds (NAME_path.sol and NAME.rrt are written)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--priority", plan->priority, "With --server: the job's priority (higher first)");
  AddSingularMarginOptions(*cmd, plan->singular,
                           "with them the smallest value along the path is printed",
                           /*with_avoid=*/true);
  cmd->callback([plan, exit_code] { *exit_code = RunPlan(*plan); });

  auto smooth = std::make_shared<PlanCommandOptions>();
  cmd = app.add_subcommand("smooth", "Shorten a path by on-manifold shortcuts; writes NAME_path_s.sol");
  AddCommonOptions(*cmd, *smooth);
  cmd->add_option("--path", smooth->path, "Path file (default NAME_path.sol)");
  cmd->add_option("--method", smooth->method, "shortcut (systematic, default) or random (random pairs)");
  cmd->add_option("--iterations", smooth->iterations, "Passes at most (shortcut) or pairs tried (random)");
  AddSingularMarginOptions(*cmd, smooth->singular, "with --avoid-singularities shortcuts keep the margin",
                           /*with_avoid=*/true);
  cmd->callback([smooth, exit_code] { *exit_code = RunSmooth(*smooth); });

  auto length = std::make_shared<std::string>();
  auto circular = std::make_shared<std::vector<int>>();
  cmd = app.add_subcommand("path-length",
                           "Length of a path file: the sum of the Euclidean distances between "
                           "consecutive steps, in the file's variables");
  cmd->add_option("file", *length, "A _path.sol or _path_s.sol file")->required();
  cmd->add_option("--circular", *circular,
                  "Columns (0-based) that are angles of period 2 pi: their steps go the short way round")
      ->delimiter(',');
  cmd->callback([length, circular, exit_code] { *exit_code = RunPathLength(*length, *circular); });
}

}  // namespace cuik
