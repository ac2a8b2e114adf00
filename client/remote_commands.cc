// The commands that talk to a remote coordinator: submit, watch, jobs, cancel, result.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "client/commands.h"
#include "client/connection.h"
#include "client/job_client.h"
#include "client/problem_loader.h"
#include "client/plan_query.h"
#include "client/progress_line.h"
#include "client/remote_tree.h"
#include "client/solve_output.h"
#include "io/file_text.h"
#include "plan/path_format.h"
#include "proto/convert.h"

namespace cuik {
namespace {

const char* StateName(v1::JobState s) {
  switch (s) {
    case v1::JOB_STATE_QUEUED: return "queued";
    case v1::JOB_STATE_RUNNING: return "running";
    case v1::JOB_STATE_SUCCEEDED: return "succeeded";
    case v1::JOB_STATE_CANCELLED: return "cancelled";
    case v1::JOB_STATE_FAILED: return "failed";
    default: return "unknown";
  }
}

struct RemoteOptions {
  ServerOptions server;
  ProblemRequest request;
  std::string job_id;
  uint64_t seed = 1;
  int priority = 0;
  bool all = false;
  bool stats = false;
  bool quiet = false;
  std::string output;
};

int RunSubmit(const RemoteOptions& o) {
  LoadedProblem p = LoadProblem(o.request);  // reject bad input here, with its location
  JobClient client(Connect(o.server), o.server.token);
  const v1::JobInfo job = client.Submit(p.texts, o.seed, o.priority);
  std::cout << job.job_id() << "\n";
  return 0;
}

// Rebuilds the problem from the coordinator's copy of its texts.
LoadedProblem ProblemOfJob(JobClient& client, const std::string& job_id, v1::JobInfo* info) {
  *info = client.Get(job_id, /*include_problem=*/true);
  LoadedProblem p;
  p.texts = TextsFromProto(info->problem());
  p.base = StripExtension(std::filesystem::path(p.texts.cuik_file).filename().string(), ".cuik");
  p.ready = ReadyFromTexts(p.texts);
  return p;
}

// An atlas job's end: its counters, and with write its atlas as BASE.atlas (or -o).
int FinishAtlasJob(JobClient& client, const RemoteOptions& o, const std::string& base, const WatchedJob& watched,
                   bool write) {
  const v1::JobInfo& fin = watched.final_info;
  const v1::JobStatistics& st = fin.statistics();
  std::cerr << fmt::format("job {} {}: {} charts ({} open, {} frontier, {} singular), {} expansions in {} rounds{}\n",
                           o.job_id, StateName(fin.state()), st.charts(), st.open_charts(), st.frontier_charts(),
                           st.singular_charts(), st.expansions(), st.rounds(),
                           fin.message().empty() ? "" : " (" + fin.message() + ")");
  if (write) {
    const std::string out = o.output.empty() ? base + ".atlas" : o.output;
    WriteTextFileAtomically(out, client.Get(o.job_id, false, /*include_result=*/true).atlas_text());
    std::cerr << "-> " << out << "\n";
  }
  return fin.state() == v1::JOB_STATE_SUCCEEDED ? 0 : 1;
}

// BASE.rrt and, for the atlas planners, BASE.atlas of an attempt, as `cuik plan` writes them.
void WriteTreeAndAtlas(const std::string& base, const v1::PlanOutcome& attempt, const std::vector<std::string>& names) {
  WriteRemoteTree(base + ".rrt", attempt, names);
  if (!attempt.atlas_text().empty()) WriteTextFileAtomically(base + ".atlas", attempt.atlas_text());
  std::cerr << "-> seed " << attempt.seed() << "'s " << base << ".rrt"
            << (attempt.atlas_text().empty() ? "" : ", " + base + ".atlas") << "\n";
}

// A planning job's end: its counters, and with write the chosen attempt's path as BASE_path.sol
// (with BASE.rrt and, for the atlas planners, BASE.atlas).
int FinishPlanJob(JobClient& client, const RemoteOptions& o, const LoadedProblem& p, const WatchedJob& watched,
                  bool write) {
  const v1::JobInfo& fin = watched.final_info;
  const v1::JobStatistics& st = fin.statistics();
  std::cerr << fmt::format("job {} {}: {} of {} attempts found a path{}\n", o.job_id, StateName(fin.state()),
                           st.attempts_solved(), st.attempts_done(),
                           fin.message().empty() ? "" : " (" + fin.message() + ")");
  if (fin.state() != v1::JOB_STATE_SUCCEEDED && fin.state() != v1::JOB_STATE_FAILED) return 1;
  const v1::PlanOutcome best = client.Get(o.job_id, false, /*include_result=*/true).plan_result();
  std::vector<std::string> names;
  for (const Variable& v : p.ready.prepared.system.variables) names.push_back(v.name);
  if (!best.solved()) {  // no path: the first seed's trees and atlas, when the job has them
    if (write && best.has_tree()) WriteTreeAndAtlas(p.base, best, names);
    return 1;
  }
  const int m = static_cast<int>(p.ready.prepared.system.variables.size());
  std::vector<std::vector<double>> rows;
  for (int i = 0; i + m <= best.path_size(); i += m)
    rows.push_back(PathRowOf(p.ready.prepared, p.ready.original,
                             Eigen::Map<const Eigen::VectorXd>(best.path().data() + i, m)));
  std::cerr << fmt::format("seed {}: {} points, length {:.6g}, {} nodes, {} charts, {:.4f} s\n", best.seed(),
                           rows.size(), best.length(), best.nodes(), best.charts(), best.seconds());
  if (write) {
    const std::string out = o.output.empty() ? p.base + "_path.sol" : o.output;
    WriteTextFileAtomically(out, plan::PathFileText(rows));
    std::cerr << "-> " << out << ", ";
    WriteTreeAndAtlas(p.base, best, names);
  }
  return 0;
}

int WatchAndMaybeWrite(const RemoteOptions& o, bool write) {
  JobClient client(Connect(o.server), o.server.token);
  v1::JobInfo info;
  LoadedProblem p = ProblemOfJob(client, o.job_id, &info);
  ProgressLine progress(!o.quiet && StderrIsTerminal());
  WatchedJob watched =
      client.Watch(o.job_id, [&](const v1::JobStatistics& st) { progress.Update(ProgressOf(st)); }, nullptr);
  progress.Finish();
  if (info.kind() == v1::JOB_KIND_ATLAS) return FinishAtlasJob(client, o, p.base, watched, write);
  if (info.kind() == v1::JOB_KIND_PLAN) return FinishPlanJob(client, o, p, watched, write);
  const SolveResult result = ResultOfJob(p.ready, std::move(watched));
  const v1::JobInfo& fin = watched.final_info;
  std::cerr << fmt::format("job {} {}: {} solution boxes, {} boxes processed{}\n", o.job_id, StateName(fin.state()),
                           result.solutions.size(), fin.statistics().boxes_processed(),
                           fin.message().empty() ? "" : " (" + fin.message() + ")");
  if (write) {
    const std::string out = o.output.empty() ? p.base + ".sol" : o.output;
    WriteSolOutput(p, result, info.problem().seed(), out, false);
    std::cerr << "-> " << out << "\n";
  }
  return fin.state() == v1::JOB_STATE_SUCCEEDED ? 0 : 1;
}

int RunJobs(const RemoteOptions& o) {
  JobClient client(Connect(o.server), o.server.token);
  std::cout << fmt::format("{:<15} {:<6} {:<10} {:>9} {:>12} {:>10} {:>9} {:>8}  {}\n", "JOB", "KIND", "STATE",
                           "RESULTS", "BOXES", "PENDING", "BOXES/S", "WALL S", "FILE");
  const v1::ListJobsResponse list = client.List(o.all);
  for (const v1::JobInfo& j : list.jobs()) {
    const v1::JobStatistics& st = j.statistics();
    const double rate = st.wall_seconds() > 0 ? st.boxes_processed() / st.wall_seconds() : 0;
    // RESULTS: solution boxes of a solve job, charts of an atlas job, paths found by a planning job.
    const bool atlas = j.kind() == v1::JOB_KIND_ATLAS;
    std::cout << fmt::format("{:<15} {:<6} {:<10} {:>9} {:>12} {:>10} {:>9.0f} {:>8.1f}  {}\n", j.job_id(),
                             atlas ? "atlas" : j.kind() == v1::JOB_KIND_PLAN ? "plan" : "solve", StateName(j.state()),
                           atlas ? st.charts() : j.kind() == v1::JOB_KIND_PLAN ? st.attempts_solved() : st.solutions(),
                             st.boxes_processed(), st.pending_boxes() + st.leased_boxes(), rate, st.wall_seconds(),
                             j.file_name());
    if (o.stats)
      std::cout << fmt::format("    leased {}  expired leases {}  duplicate completions {}  LPs {}  remaining {:.3g}%\n",
                               st.leased_boxes(), st.leases_expired(), st.duplicate_completions(), st.lps_solved(),
                               100 * st.remaining_fraction());
  }
  if (o.stats) {
    std::cout << fmt::format("\n{:<24} {:>7} {:>9} {:>9} {:>8} {:>12} {:>9} {:>8} {:>9}\n", "WORKER", "THREADS", "LEASED",
                             "DONE", "EXPIRED", "BOXES", "BOXES/S", "REJECTED", "SEEN S AGO");
    for (const v1::WorkerInfo& w : list.workers())
      std::cout << fmt::format("{:<24} {:>3}/{:<3} {:>9} {:>9} {:>8} {:>12} {:>9.0f} {:>8} {:>9.1f}\n", w.worker_id(),
                               w.busy_threads(), w.threads(), w.tasks_leased(), w.tasks_completed(), w.leases_expired(),
                               w.boxes_processed(), w.boxes_per_second(), w.tasks_rejected(), w.seconds_since_seen());
  }
  return 0;
}

int RunDelete(const RemoteOptions& o) {
  JobClient client(Connect(o.server), o.server.token);
  client.Delete(o.job_id);
  std::cerr << "job " << o.job_id << " deleted\n";
  return 0;
}

int RunCancel(const RemoteOptions& o) {
  JobClient client(Connect(o.server), o.server.token);
  const v1::JobInfo j = client.Cancel(o.job_id);
  std::cerr << "job " << j.job_id() << " " << StateName(j.state()) << "\n";
  return 0;
}

}  // namespace

void RegisterRemoteCommands(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<RemoteOptions>();
  CLI::App* submit = app.add_subcommand("submit", "Submit a solve job to a coordinator; prints the job id");
  AddProblemOptions(*submit, o->request);
  AddServerOptions(*submit, o->server, true);
  submit->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  submit->add_option("--priority", o->priority, "Higher runs first");
  submit->callback([o, exit_code] { *exit_code = RunSubmit(*o); });

  CLI::App* watch = app.add_subcommand("watch", "Follow a job's progress until it ends (re-attaches after drops)");
  watch->add_option("job", o->job_id, "Job id")->required();
  AddServerOptions(*watch, o->server, true);
  watch->add_flag("-q,--quiet", o->quiet, "No progress line");
  watch->callback([o, exit_code] { *exit_code = WatchAndMaybeWrite(*o, false); });

  CLI::App* result = app.add_subcommand("result", "Wait for a job and write its .sol");
  result->add_option("job", o->job_id, "Job id")->required();
  AddServerOptions(*result, o->server, true);
  result->add_option("-o,--output", o->output, "Output path (default: NAME.sol in this folder)");
  result->add_flag("-q,--quiet", o->quiet, "No progress line");
  result->callback([o, exit_code] { *exit_code = WatchAndMaybeWrite(*o, true); });

  CLI::App* jobs = app.add_subcommand("jobs", "List the coordinator's jobs");
  AddServerOptions(*jobs, o->server, true);
  jobs->add_flag("-a,--all", o->all, "Include finished jobs");
  jobs->add_flag("--stats", o->stats, "Leases, expiries, duplicates, LPs per job");
  jobs->callback([o, exit_code] { *exit_code = RunJobs(*o); });

  CLI::App* cancel = app.add_subcommand("cancel", "Cancel a job");
  cancel->add_option("job", o->job_id, "Job id")->required();
  AddServerOptions(*cancel, o->server, true);
  cancel->callback([o, exit_code] { *exit_code = RunCancel(*o); });

  CLI::App* del = app.add_subcommand("delete", "Remove a finished job and its results from the coordinator");
  del->add_option("job", o->job_id, "Job id")->required();
  AddServerOptions(*del, o->server, true);
  del->callback([o, exit_code] { *exit_code = RunDelete(*o); });
}

}  // namespace cuik
