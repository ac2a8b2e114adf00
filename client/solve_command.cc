// `cuik solve`: the main job. Runs branch-and-prune on all cores of this machine and writes the
// `.sol` file (and, with --json, a JSON report on stdout).
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "client/commands.h"
#include "client/json_report.h"
#include "client/problem_loader.h"
#include "client/progress_line.h"
#include "diag/diagnostic.h"
#include "io/file_text.h"
#include "io/sol_format.h"
#include "solve/local_driver.h"

namespace cuik {
namespace {

struct SolveOptions {
  ProblemRequest request;
  int threads = 0;
  uint64_t seed = 1;
  bool json = false;
  bool quiet = false;
  std::string output;
};

void RefuseMatrixEquations(const LoadedProblem& p) {
  if (!p.ready.original.HasMatrixEquations()) return;
  throw InputError(p.ready.original.matrix_equations.front().where,
                   "solve only operates on scalar systems: this file has matrix (loop) equations; "
                   "use a LINKS/FLINKS formulation (they are kept for atlas and planning)");
}

SolveResult Search(const LoadedProblem& p, const SolveOptions& o, int threads) {
  ProgressLine progress(!o.quiet && !o.json && StderrIsTerminal());
  LocalDriverOptions driver;
  driver.threads = threads;
  driver.seed = o.seed;
  driver.criterion = CriterionOf(p.ready);
  driver.on_progress = [&](const SolveProgress& s) { progress.Update(s); };
  if (p.ready.prepared.inconsistent) return {};
  SolveResult r = SolveLocally(p.ready.prepared.system, p.ready.params, driver);
  progress.Finish();
  return r;
}

int RunSolve(const SolveOptions& o) {
  LoadedProblem p = LoadProblem(o.request);
  RefuseMatrixEquations(p);
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  SolveResult result = Search(p, o, threads);
  result.statistics.threads = threads;

  SolReport report{&p.ready.original, &p.ready.prepared, &p.ready.params, &result, o.seed, p.cuik_path()};
  std::ostringstream sol;
  WriteSolFile(report, sol);
  const std::string out_path = o.output.empty() ? p.base + ".sol" : o.output;
  WriteTextFileAtomically(out_path, sol.str());

  if (o.json) {
    std::cout << JsonReport(report).dump(2) << "\n";
  } else if (!o.quiet) {
    const SolveStatistics& st = result.statistics;
    if (p.ready.prepared.inconsistent) std::cerr << "no solution: " << p.ready.prepared.inconsistency << "\n";
    std::cerr << fmt::format("{}: {} solution boxes ({} verified), {} boxes processed, {} LPs, {:.3f} s on {} threads -> {}\n",
                             p.cuik_path(), st.solutions, st.verified, st.boxes_processed, st.lps_solved,
                             st.wall_seconds, threads, out_path);
  }
  return 0;
}

}  // namespace

void RegisterSolveCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<SolveOptions>();
  CLI::App* cmd = app.add_subcommand("solve", "Isolate every solution (or cover the solution set) by branch-and-prune; writes NAME.sol");
  AddProblemOptions(*cmd, options->request);
  cmd->add_option("-j,--threads", options->threads, "Threads (default: all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", options->seed, "Random seed for split choices (same seed, same result)")
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "Print a JSON report on stdout (the .sol is still written)");
  cmd->add_flag("-q,--quiet", options->quiet, "No progress or summary on stderr");
  cmd->add_option("-o,--output", options->output, "Output .sol path (default: NAME.sol)");
  cmd->callback([options, exit_code] { *exit_code = RunSolve(*options); });
}

}  // namespace cuik
