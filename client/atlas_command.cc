// `cuik atlas problem`: the atlas of the solution-set component through a start configuration,
// by higher-dimensional continuation (common/atlas). The start is read from problem.joints (a
// world), problem.links, or --start; the atlas is written to problem.atlas
// (docs/atlas-format.md) over the variables of the simplified (not dummified) system.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iostream>
#include <memory>

#include "atlas/atlas_builder.h"
#include "atlas/atlas_format.h"
#include "client/atlas_problem.h"
#include "client/commands.h"
#include "client/connection.h"
#include "client/job_client.h"
#include "client/progress_line.h"
#include "client/world_geometry.h"
#include "client/singular_margin.h"
#include "io/file_text.h"
#include "proto/convert.h"

namespace cuik {
namespace {

struct AtlasCommandOptions {
  ProblemRequest request;
  std::string start;        ///< start sample file (default: problem.joints / problem.links)
  std::string output;       ///< atlas file (default: problem.atlas)
  uint64_t seed = 1;        ///< choice among external vertices
  int batch = 1;            ///< expansions per round
  bool no_collisions = false;  ///< worlds: ignore the [COLLISIONS] section
  ServerOptions server;     ///< a coordinator to run the atlas on ("" = here)
  int priority = 0;         ///< the job's priority on the coordinator
  SingularMarginOptions singular;  ///< --inputs: flag charts near the forward-singularity locus
};

// The atlas text, with the near-singular line when --inputs was given (then also printed).
std::string FlaggedText(const AtlasCommandOptions& o, const AtlasProblem& p, const atlas::Atlas& a,
                        const singular::ForwardSingularityMeasure* measure) {
  if (!measure) return atlas::AtlasText(a, p.VariableNames());
  const atlas::NearSingularFlags flags = NearSingularCharts(a, *measure, o.singular.margin, o.singular.inputs);
  std::cout << fmt::format("near-singular charts: {} of {} (centre sigma_min < {:g} for inputs {})\n",
                           flags.charts.size(), a.size(), flags.margin, fmt::join(flags.inputs, ","));
  return atlas::AtlasText(a, p.VariableNames(), &flags);
}

// Runs the atlas as a job of the coordinator: the same continuation, with each round's
// expansions done by its workers. Returns the atlas text and fills *stats from the final counters.
std::string RemoteAtlas(const AtlasCommandOptions& o, const AtlasProblem& p, const Eigen::VectorXd& start,
                        const atlas::AtlasOptions& options, v1::JobStatistics* stats) {
  ProblemTexts texts = p.loaded.texts;
  texts.overrides.push_back("DUMMIFY=0");  // the atlas's coordinates: simplified, not dummified
  v1::AtlasSpec spec;
  spec.mutable_start()->Add(start.data(), start.data() + start.size());
  spec.set_batch(static_cast<uint32_t>(options.batch));
  spec.set_dimension(static_cast<uint32_t>(options.chart.k));
  JobClient client(Connect(o.server), o.server.token);
  // The result is fetched after the watch: it rides out a restart as the watch does.
  client.set_read_retry_seconds(JobClient::kReconnectSeconds);
  v1::SubmitJobRequest req;
  req.set_kind(v1::JOB_KIND_ATLAS);
  *req.mutable_problem() = ToProto(texts, o.seed);
  if (auto geometry = ShippedGeometry(p)) *req.mutable_problem()->mutable_world() = std::move(*geometry);
  req.set_priority(o.priority);
  *req.mutable_atlas() = spec;
  const v1::JobInfo job = client.Submit(req);
  std::cerr << "atlas job " << job.job_id() << " submitted to " << o.server.server << "\n";
  const bool show = StderrIsTerminal();
  const WatchedJob watched = client.Watch(job.job_id(), [&](const v1::JobStatistics& st) {
    if (show) std::cerr << fmt::format("\r  charts {}  open {}  rounds {}  {:.1f} s   ", st.charts(), st.open_charts(),
                                       st.rounds(), st.wall_seconds()) << std::flush;
  }, nullptr);
  if (show) std::cerr << "\n";
  if (watched.final_info.state() != v1::JOB_STATE_SUCCEEDED)
    throw std::runtime_error("atlas job " + job.job_id() + " did not succeed: " + watched.final_info.message());
  const v1::JobInfo done = client.Get(job.job_id(), false, /*include_result=*/true);
  *stats = done.statistics();
  return done.atlas_text();
}

int RunAtlas(const AtlasCommandOptions& o) {
  const std::unique_ptr<AtlasProblem> p = LoadAtlasProblem(o.request, !o.no_collisions);
  const Params& params = p->loaded.ready.params;
  const std::string start_file = o.start.empty() ? p->DefaultStartFile() : o.start;
  double start_residual = 0;
  const Eigen::VectorXd start = p->SimplifiedStart(p->StartFromFile(start_file), start_file, &start_residual);
  atlas::AtlasOptions options = p->options;
  options.seed = o.seed;
  options.batch = o.batch;
  const int k = atlas::ManifoldDimensionAt(*p->equations, start, params.epsilon);
  if (options.chart.k <= 0) options.chart.k = k;
  const std::string out = o.output.empty() ? p->loaded.base + ".atlas" : o.output;
  // Built before the atlas, so that bad inputs fail at once.
  const auto measure = o.singular.inputs.empty() ? nullptr : MakeForwardMeasure(*p, o.singular.inputs);
  if (!o.server.server.empty()) {
    v1::JobStatistics st;
    std::string text = RemoteAtlas(o, *p, start, options, &st);
    if (measure) text = FlaggedText(o, *p, atlas::ParseAtlasText(text, out).atlas, measure.get());
    WriteTextFileAtomically(out, text);
    std::cout << fmt::format("atlas of {}: dimension {} in {} variables, on {}\n"
                             "charts: {}  open: {}  frontier: {}  singular: {}\nexpansions: {} in {} rounds\n"
                             "time: {:.4f} s ({:.0f} charts/s) -> {}\n",
                             o.request.problem, options.chart.k, p->equations->ambient_dim(), o.server.server,
                             st.charts(), st.open_charts(), st.frontier_charts(), st.singular_charts(),
                             st.expansions(), st.rounds(), st.wall_seconds(),
                             st.charts() / std::max(st.wall_seconds(), 1e-9), out);
    return 0;
  }
  const atlas::AtlasBuild build = [&] {
    try {
      return atlas::BuildAtlas(*p->equations, start, options);
    } catch (const std::invalid_argument& e) {
      throw InputError({start_file, 0, 0}, e.what());
    }
  }();
  const atlas::Atlas& a = build.atlas;
  const atlas::AtlasStatistics& s = build.stats;
  std::cout << fmt::format(
      "atlas of {}: dimension {} in {} variables (start residual {:.3g}{}){}\n"
      "charts: {}  open: {}  frontier: {}  singular: {}\n"
      "expansions: {} (left the domain: {}, failed: {}, dropped in a round: {}), projections: {}, bifurcations: {}, "
      "branch charts: {}\n"
      "time: {:.4f} s ({:.0f} charts/s) -> {}\n",
      o.request.problem, options.chart.k, p->equations->ambient_dim(), start_residual,
      start_residual > params.epsilon ? ", projected with Newton" : "",
      p->collisions ? ", collisions checked" : "", a.size(), a.CountOpen(), a.CountFrontier(),
      a.CountSingular(), s.expansions, s.out_of_domain, s.failed, s.duplicates, s.projections, s.bifurcations,
      s.branch_charts, s.seconds, a.size() / std::max(s.seconds, 1e-9), out);
  WriteTextFileAtomically(out, FlaggedText(o, *p, a, measure.get()));
  if (k != options.chart.k)
    std::cerr << fmt::format("warning: N_DOF = {} but the Jacobian at the start has a {}-dimensional "
                             "kernel\n", options.chart.k, k);
  if (a.CountOpen() > 0)
    std::cerr << fmt::format("warning: MAX_CHARTS ({}) reached with {} open charts\n", options.max_charts,
                             a.CountOpen());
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
  cmd->add_option("--batch", o->batch,
                  "Charts expanded per round (1: the sequential algorithm); the service runs a "
                  "round's expansions in parallel, and gives the same atlas for the same batch")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--no-collisions", o->no_collisions, "Worlds: ignore the [COLLISIONS] section");
  AddServerOptions(*cmd, o->server, /*required=*/false);
  cmd->add_option("--priority", o->priority, "With --server: the job's priority (higher first)");
  AddSingularMarginOptions(*cmd, o->singular,
                           "with them, charts whose centre is within --singular-margin of the locus are "
                           "flagged near-singular in NAME.atlas and counted",
                           /*with_avoid=*/false);
  cmd->callback([o, exit_code] { *exit_code = RunAtlas(*o); });
}

}  // namespace cuik
