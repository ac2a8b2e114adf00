// `cuik solve`: the main job. By default it starts the coordinator and a worker inside this
// process (all cores); with --server it submits to a remote coordinator and streams the result
// back. Either way it writes the `.sol` file (and, with --json, a JSON report on stdout).
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <thread>

#include "client/commands.h"
#include "client/connection.h"
#include "client/embedded_service.h"
#include "client/job_client.h"
#include "client/problem_loader.h"
#include "client/progress_line.h"
#include "client/solve_output.h"
#include "diag/diagnostic.h"
#include "io/file_text.h"
#include "solve/local_driver.h"

namespace cuik {
namespace {

struct SolveOptions {
  ProblemRequest request;
  ServerOptions server;
  int threads = 0;
  uint64_t seed = 1;
  int priority = 0;
  bool json = false;
  bool quiet = false;
  bool threads_only = false;
  std::string output;
};

void RefuseMatrixEquations(const LoadedProblem& p) {
  if (!p.ready.original.HasMatrixEquations()) return;
  throw InputError(p.ready.original.matrix_equations.front().where,
                   "solve only operates on scalar systems: this file has matrix (loop) equations; "
                   "use a LINKS/FLINKS formulation (they are kept for atlas and planning)");
}

// The plain threaded driver, without the service (for comparisons and debugging).
SolveResult SolveWithThreads(const LoadedProblem& p, const SolveOptions& o, int threads, ProgressLine& progress) {
  LocalDriverOptions driver;
  driver.threads = threads;
  driver.seed = o.seed;
  driver.criterion = CriterionOf(p.ready);
  driver.on_progress = [&](const SolveProgress& s) { progress.Update(s); };
  return SolveLocally(p.ready.prepared.system, p.ready.params, driver);
}

SolveResult SolveAsJob(const LoadedProblem& p, const SolveOptions& o, int threads, ProgressLine& progress) {
  std::unique_ptr<EmbeddedService> embedded;
  std::shared_ptr<grpc::Channel> channel;
  if (o.server.server.empty()) {
    embedded = std::make_unique<EmbeddedService>(threads);
    channel = embedded->channel();
  } else {
    channel = Connect(o.server);
  }
  JobClient client(channel, o.server.token);
  const v1::JobInfo job = client.Submit(p.texts, o.seed, o.priority);
  if (!o.server.server.empty() && !o.quiet) std::cerr << "job " << job.job_id() << " submitted to " << o.server.server << "\n";
  WatchedJob watched = client.Watch(job.job_id(), [&](const v1::JobStatistics& st) { progress.Update(ProgressOf(st)); },
                                          nullptr);
  return ResultOfJob(p.ready, std::move(watched));
}

int RunSolve(const SolveOptions& o) {
  LoadedProblem p = LoadProblem(o.request);
  RefuseMatrixEquations(p);
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ProgressLine progress(!o.quiet && !o.json && StderrIsTerminal());
  SolveResult result;
  if (!p.ready.prepared.inconsistent)
    result = o.threads_only ? SolveWithThreads(p, o, threads, progress) : SolveAsJob(p, o, threads, progress);
  progress.Finish();
  if (o.server.server.empty()) result.statistics.threads = threads;
  const std::string out_path = o.output.empty() ? p.base + ".sol" : o.output;
  WriteSolOutput(p, result, o.seed, out_path, o.json);
  WriteJointsOutput(p, result, StripExtension(out_path, ".sol") + ".joints");
  if (!o.quiet && !o.json) PrintSummary(p, result, out_path);
  if (p.world && !o.quiet && !o.json)
    std::cerr << "joint values of the solutions -> " << StripExtension(out_path, ".sol") << ".joints\n";
  return 0;
}

}  // namespace

void RegisterSolveCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<SolveOptions>();
  CLI::App* cmd = app.add_subcommand(
      "solve", "Isolate every solution (or cover the solution set) by branch-and-prune; writes NAME.sol "
      "(and NAME.joints when NAME is a .world)");
  AddProblemOptions(*cmd, options->request);
  AddServerOptions(*cmd, options->server, /*required=*/false);
  cmd->add_option("-j,--threads", options->threads, "Threads of the embedded worker (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", options->seed, "Random seed for split choices (same seed, same result)")
      ->capture_default_str();
  cmd->add_option("--priority", options->priority, "Job priority on a shared coordinator (higher first)");
  cmd->add_flag("--json", options->json, "Print a JSON report on stdout (the .sol is still written)");
  cmd->add_flag("-q,--quiet", options->quiet, "No progress or summary on stderr");
  cmd->add_flag("--threads-only", options->threads_only,
                "Run the plain threaded search in this process, without the embedded service");
  cmd->add_option("-o,--output", options->output, "Output .sol path (default: NAME.sol)");
  cmd->callback([options, exit_code] { *exit_code = RunSolve(*options); });
}

}  // namespace cuik
