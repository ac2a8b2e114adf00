// Service benchmark: what the distributed path costs against the plain threaded driver.
//   throughput  welding2D (SIGMA=0.1), or --problem with --set: SolveLocally, the embedded
//               service, and real cuik-coordinator + cuik-worker processes on 127.0.0.1
//               (1, 2, 4 workers)
//   pairs       (only when asked) rounds of SolveLocally, embedded, 1 and 2 worker processes back
//               to back, with the ratios taken within each round (a shared machine's load drifts);
//               with --warm also 1 and 2 worker processes whose coordinator and workers have just
//               run the same work under another content hash (a long-running service)
//   overhead    coordinator cost per task with synthetic completions (each task returns two
//               child boxes until a depth limit): JobManager in process (memory and disk store),
//               gRPC over the in-process channel, and TCP loopback to a real coordinator process
//   scale       N simulated workers (threads, each with its own channel and TCP connection)
//               against one coordinator process: its CPU time per task and tasks/s as N grows
// Every process started is killed at the end, on failure, on SIGINT/SIGTERM, and (through
// PR_SET_PDEATHSIG) when this program itself dies.
//
//   cuik_service_bench [--part all|throughput|pairs|overhead|scale] [--workers 1,2,4] [--rounds 5] [--warm]
//                      [--scale-n ...] [--bin-dir BUILD] [--problem STEM] [--set KEY=VALUE ...]
#include <arpa/inet.h>
#include <fcntl.h>
#include <grpcpp/grpcpp.h>
#include <netinet/in.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "client/embedded_service.h"
#include "client/job_client.h"
#include "io/file_text.h"
#include "proto/convert.h"
#include "server/job_manager.h"
#include "server/services.h"
#include "service_bench_processes.h"
#include "service_bench_sim_worker.h"
#include "solve/local_driver.h"

namespace {

using namespace cuik::bench;  // NOLINT: the benchmark's process helpers

double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// ---- problems -----------------------------------------------------------------------------------

cuik::ProblemTexts LoadTexts(const std::string& base, const std::vector<std::string>& overrides) {
  cuik::ProblemTexts t;
  t.cuik_file = fs::path(base).filename().string() + ".cuik";
  t.cuik_text = cuik::ReadTextFile(base + ".cuik", 16 << 20);
  if (fs::exists(base + ".param")) {
    t.param_file = fs::path(base).filename().string() + ".param";
    t.param_text = cuik::ReadTextFile(base + ".param", 16 << 20);
  }
  t.overrides = overrides;
  return t;
}

/// The synthetic job's problem: a small real system, so that submission validates as usual.
cuik::v1::SubmitJobRequest SyntheticRequest() {
  cuik::v1::SubmitJobRequest req;
  req.set_kind(cuik::v1::JOB_KIND_SOLVE);
  *req.mutable_problem() =
      cuik::ToProto(LoadTexts(CUIK_SOURCE_DIR "/examples/planar2r/planar2r", {}), 1);
  return req;
}

/// A synthetic completion: no pruning; the task's box is bisected at the midpoint of variable
/// (depth mod n) and both halves come back unfinished until depth_limit, where the box is a leaf
/// (empty, or a solution when leaf_solutions).
cuik::v1::TaskResult SyntheticResult(const cuik::v1::Task& task, int depth_limit,
                                     bool leaf_solutions = false) {
  cuik::v1::TaskResult r;
  r.set_lease_id(task.lease_id());
  r.set_job_id(task.job_id());
  cuik::v1::JobStatistics* c = r.mutable_counters();
  c->set_boxes_processed(1);
  const cuik::v1::BoxNode& root = task.root();
  const int depth = static_cast<int>(root.path().size());
  c->set_max_depth(depth);
  if (depth >= depth_limit) {
    if (!leaf_solutions) {
      c->set_empty_boxes(1);
      return r;
    }
    c->set_solutions(1);
    *r.add_solutions()->mutable_box() = root;
    return r;
  }
  c->set_bisections(1);
  const int var = depth % (root.bounds_size() / 2);
  const double mid = 0.5 * (root.bounds(2 * var) + root.bounds(2 * var + 1));
  for (int half = 0; half < 2; ++half) {
    cuik::v1::BoxNode* child = r.add_unfinished();
    *child = root;
    child->set_path(root.path() + static_cast<char>('0' + half));
    child->set_bounds(2 * var + 1 - half, mid);
  }
  return r;
}

// ---- part 1: throughput -------------------------------------------------------------------------

struct RunRow {
  std::string what;
  double wall = 0;
  uint64_t boxes = 0, solutions = 0;
  double coordinator_cpu = -1;  // seconds, coordinator process only, submit to finished
  double submit_cpu = -1;       // of which in SubmitJob (parse and prepare)
  double tasks = -1;
  double calls = -1;     // CompleteTasks calls (-1: the coordinator does not count them)
  double explored = -1;  // seconds the workers' threads spent exploring (from their drain logs)
  double workers_cpu = -1;  // CPU seconds of all worker processes, submit to finished
  double client_cpu = -1;   // CPU seconds of this process (the watching client), submit to finished
  std::string note;
};

RunRow RunLocal(const cuik::ReadyProblem& ready, int threads) {
  cuik::LocalDriverOptions o;
  o.threads = threads;
  o.seed = 1;
  o.criterion = cuik::CriterionOf(ready);
  const auto t0 = Clock::now();
  const cuik::SolveResult r = cuik::SolveLocally(ready.prepared.system, ready.params, o);
  RunRow row;
  row.what = "SolveLocally, " + std::to_string(threads) + " thread(s)";
  row.wall = Since(t0);
  row.boxes = r.statistics.boxes_processed;
  row.solutions = r.solutions.size();
  return row;
}

RunRow Watched(cuik::JobClient& client, const cuik::ProblemTexts& texts, std::string what,
               const std::function<void()>& submitted = nullptr) {
  const auto t0 = Clock::now();
  const cuik::v1::JobInfo job = client.Submit(texts, 1, 0);
  if (submitted) submitted();
  const cuik::WatchedJob w = client.Watch(job.job_id(), nullptr, nullptr);
  RunRow row;
  row.what = std::move(what);
  row.wall = Since(t0);
  row.boxes = w.final_info.statistics().boxes_processed();
  row.solutions = w.solutions.size();
  if (w.final_info.state() != cuik::v1::JOB_STATE_SUCCEEDED)
    row.note = "job did not succeed: " + w.final_info.message();
  return row;
}

RunRow RunEmbedded(const cuik::ProblemTexts& texts, int threads, TaskSettings task) {
  cuik::ManagerOptions m;
  m.task_boxes = task.boxes;
  m.task_ms = task.ms;
  cuik::EmbeddedService service(threads, m);
  cuik::JobClient client(service.channel(), "");
  RunRow row = Watched(client, texts, "EmbeddedService, " + std::to_string(threads) + " thread(s)");
  row.note = "in-process channel, memory store";
  return row;
}

/// The same problem under another content hash (a comment added), so that nothing a warm-up
/// job leaves in the coordinator's or the workers' caches serves the measured job.
cuik::ProblemTexts WarmUpTexts(cuik::ProblemTexts texts) {
  texts.cuik_text += "\n% warm-up job: the same work under another content hash\n";
  return texts;
}

/// warm_up: a job run to the end first, unmeasured, on the same processes (the workers' busy
/// share is then not measured: their drain logs count both jobs).
RunRow RunProcesses(const cuik::ProblemTexts& texts, int workers, TaskSettings task,
                    const std::string& dir, const cuik::ProblemTexts* warm_up = nullptr) {
  Coordinator coordinator(dir, true, task);
  std::vector<std::unique_ptr<Child>> pool;
  for (int i = 0; i < workers; ++i)
    pool.push_back(std::make_unique<Child>(
        std::vector<std::string>{g_bin_dir + "/worker/cuik-worker", "--coordinator",
                                 coordinator.address(), "--threads", "1", "--id",
                                 "w" + std::to_string(i), "--log-level", "info"},
        dir + "/worker" + std::to_string(i) + ".log"));
  cuik::JobClient client(coordinator.Connect(), "");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the workers dial in
  if (warm_up) {
    const RunRow warm = Watched(client, *warm_up, "warm-up");
    if (!warm.note.empty()) throw std::runtime_error("warm-up: " + warm.note);
  }
  auto workers_cpu = [&pool] {
    double sum = 0;
    for (auto& w : pool) sum += ProcessCpuSeconds(w->pid());
    return sum;
  };
  const double cpu0 = coordinator.CpuSeconds(), workers0 = workers_cpu(), self0 = SelfCpuSeconds();
  double cpu_submitted = 0;
  RunRow row =
      Watched(client, texts, "processes, " + std::to_string(workers) + " worker(s) x 1 thread",
              [&] { cpu_submitted = coordinator.CpuSeconds(); });
  row.coordinator_cpu = coordinator.CpuSeconds() - cpu0;
  row.workers_cpu = workers_cpu() - workers0;
  row.client_cpu = SelfCpuSeconds() - self0;
  row.submit_cpu = cpu_submitted - cpu0;
  row.tasks = coordinator.Metric("cuik_tasks_completed_total");
  row.calls = coordinator.Metric("cuik_complete_calls_total");
  for (auto& w : pool)
    if (!w->Alive()) row.note += "a worker died; ";
  // Drained workers log how long their threads explored ("explored for X s").
  row.explored = 0;
  for (int i = 0; i < workers; ++i) {
    if (!pool[i]->Terminate(10)) row.note += "a worker did not drain; ";
    if (warm_up) {
      row.explored = -1;
      continue;
    }
    const std::string log =
        cuik::ReadTextFile(dir + "/worker" + std::to_string(i) + ".log", 1 << 20);
    const size_t at = log.rfind("explored for ");
    if (at == std::string::npos) {
      row.explored = -1;
      break;
    }
    row.explored += std::stod(log.substr(at + 13));
  }
  if (workers > static_cast<int>(std::thread::hardware_concurrency()))
    row.note +=
        "more workers than the " + std::to_string(std::thread::hardware_concurrency()) + " cores";
  return row;
}

// The problem of parts 1 and 1b: a .cuik path without its extension (its .param beside it is
// read too) and parameter overrides.
std::string g_problem = CUIK_SOURCE_DIR "/examples/welding2D/welding2D";
std::vector<std::string> g_overrides = {"SIGMA=0.1"};

std::string ProblemLabel() {
  std::string label = fs::path(g_problem).filename().string();
  for (const std::string& o : g_overrides) label += " --set " + o;
  return label;
}

void PartThroughput(const std::vector<int>& worker_counts, TaskSettings task, int repeat) {
  const cuik::ProblemTexts texts = LoadTexts(g_problem, g_overrides);
  const auto t0 = Clock::now();
  const cuik::ReadyProblem ready = cuik::ReadyFromTexts(texts);
  const double prepare_s = Since(t0);
  std::printf(
      "\n== 1. Throughput: %s, seed 1; tasks of %u boxes / %u ms; "
      "wall from submit to finished; best of %d ==\n",
      ProblemLabel().c_str(), task.boxes, task.ms, repeat);
  std::printf(
      "parse + prepare in this process: %.3f s (the coordinator and every worker do it once per "
      "job)\n",
      prepare_s);
  std::vector<std::function<RunRow()>> runs = {
      [&] { return RunLocal(ready, 1); }, [&] { return RunLocal(ready, 2); },
      [&] { return RunEmbedded(texts, 1, task); }, [&] { return RunEmbedded(texts, 2, task); }};
  for (int w : worker_counts)
    runs.push_back([&texts, w, task] {
      TempDir dir;
      return RunProcesses(texts, w, task, dir.path);
    });
  std::printf(
      "coord s: coordinator CPU from submit to finished; submit s: of which in SubmitJob (parse, "
      "prepare);\n"
      "us/task: the rest per completed task (includes storing and streaming the solutions);\n"
      "tasks/s/core: its inverse; tasks/call: completed tasks per CompleteTasks call\n");
  std::printf("%-40s %8s %8s %5s %9s %7s %8s %8s %7s %9s %12s %10s  %s\n", "run", "wall s", "boxes",
              "sols", "boxes/s", "ratio", "coord s", "submit s", "tasks", "us/task", "tasks/s/core",
              "tasks/call", "note");
  double base_rate = 0;
  for (auto& run : runs) {
    RunRow best;
    for (int r = 0; r < repeat; ++r) {
      RunRow row = run();
      if (r == 0 || row.wall < best.wall) best = row;
    }
    const double rate = best.boxes / best.wall;
    if (base_rate == 0) base_rate = rate;
    std::printf("%-40s %8.3f %8llu %5llu %9.0f %7.2f", best.what.c_str(), best.wall,
                static_cast<unsigned long long>(best.boxes),
                static_cast<unsigned long long>(best.solutions), rate, rate / base_rate);
    if (best.coordinator_cpu >= 0) {
      const double task_cpu = (best.coordinator_cpu - best.submit_cpu) / best.tasks;
      std::printf(" %8.2f %8.2f %7.0f %9.1f %12.0f", best.coordinator_cpu, best.submit_cpu,
                  best.tasks, 1e6 * task_cpu, 1 / task_cpu);
      if (best.calls > 0)
        std::printf(" %10.1f", best.tasks / best.calls);
      else
        std::printf(" %10s", "-");
    } else {
      std::printf(" %8s %8s %7s %9s %12s %10s", "-", "-", "-", "-", "-", "-");
    }
    std::printf("  %s\n", best.note.c_str());
    std::fflush(stdout);
  }
}

// ---- part 1b: paired rounds ---------------------------------------------------------------------

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Prints median [min, max] of v.
void PrintSpread(const char* what, const std::vector<double>& v) {
  std::printf("%-44s median %6.3f  [%6.3f, %6.3f]  (%zu rounds)\n", what, Median(v),
              *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()),
              v.size());
}

/// CPU of the 2-worker job's processes, submit to finished.
struct CpuAccount {
  std::vector<double> workers, coordinator, client, share;
  void Add(const RunRow& row) {
    workers.push_back(row.workers_cpu);
    coordinator.push_back(row.coordinator_cpu);
    client.push_back(row.client_cpu);
    share.push_back((row.workers_cpu + row.coordinator_cpu + row.client_cpu) / (2 * row.wall));
  }
  void Print(const char* which) const;
};

void CpuAccount::Print(const char* which) const {
  const std::string w = which;
  PrintSpread(("2 workers" + w + ": CPU s of both worker processes").c_str(), workers);
  PrintSpread(("2 workers" + w + ": CPU s of the coordinator").c_str(), coordinator);
  PrintSpread(("2 workers" + w + ": CPU s of the watching client").c_str(), client);
  PrintSpread(("2 workers" + w + ": all three / (2 cores x wall)").c_str(), share);
}

/// On a shared machine the load drifts between runs: each round runs every configuration back to
/// back, and the ratios are taken within a round. warm: also 1 and 2 worker processes that have
/// just run a warm-up job.
void PartPairs(TaskSettings task, int rounds, bool warm) {
  const cuik::ProblemTexts texts = LoadTexts(g_problem, g_overrides);
  const cuik::ProblemTexts warm_up = WarmUpTexts(texts);
  const cuik::ReadyProblem ready = cuik::ReadyFromTexts(texts);
  std::printf(
      "\n== 1b. Paired rounds: %s; tasks of %u boxes / %u ms; wall s of "
      "SolveLocally 1 thread, EmbeddedService 1 thread, 1 and 2 worker processes x 1 thread%s ==\n",
      ProblemLabel().c_str(), task.boxes, task.ms,
      warm ? ", and the same after a warm-up job on the same processes" : "");
  std::printf(
      "busy: the share of the job's wall time the worker threads spent exploring (1 - idle)\n");
  std::printf("%5s %9s %9s %9s %9s", "round", "local", "embedded", "1 worker", "2 workers");
  if (warm) std::printf(" %9s %9s", "1w warm", "2w warm");
  std::printf(" %9s %9s %8s %8s  %s\n", "1w/emb", "2w/1w", "1w busy", "2w busy", "load");
  // walls: local, embedded, 1 and 2 workers, then 1 and 2 warm workers.
  std::vector<double> one_vs_embedded, two_vs_one, embedded_vs_local, walls[6], busy[2];
  CpuAccount fresh_cpu, warm_cpu;
  for (int r = 0; r < rounds; ++r) {
    double load[3] = {0, 0, 0};
    getloadavg(load, 3);
    double w[6] = {0, 0, 0, 0, 0, 0}, b[2];
    w[0] = RunLocal(ready, 1).wall;
    w[1] = RunEmbedded(texts, 1, task).wall;
    for (int pass = 0; pass < (warm ? 2 : 1); ++pass)
      for (int k = 1; k <= 2; ++k) {
        TempDir dir;
        const RunRow row = RunProcesses(texts, k, task, dir.path, pass ? &warm_up : nullptr);
        if (!row.note.empty()) std::printf("      (%s)\n", row.note.c_str());
        w[1 + 2 * pass + k] = row.wall;
        if (pass == 0) {
          b[k - 1] = row.explored / (k * row.wall);
          busy[k - 1].push_back(b[k - 1]);
        }
        if (k == 2) (pass ? warm_cpu : fresh_cpu).Add(row);
      }
    for (int i = 0; i < (warm ? 6 : 4); ++i) walls[i].push_back(w[i]);
    one_vs_embedded.push_back(w[2] / w[1]);
    two_vs_one.push_back(w[3] / w[2]);
    embedded_vs_local.push_back(w[1] / w[0]);
    std::printf("%5d %9.3f %9.3f %9.3f %9.3f", r + 1, w[0], w[1], w[2], w[3]);
    if (warm) std::printf(" %9.3f %9.3f", w[4], w[5]);
    std::printf(" %9.3f %9.3f %8.3f %8.3f  %.2f\n", w[2] / w[1], w[3] / w[2], b[0], b[1], load[0]);
    std::fflush(stdout);
  }
  PrintSpread("wall, SolveLocally 1 thread (s)", walls[0]);
  PrintSpread("wall, EmbeddedService 1 thread (s)", walls[1]);
  PrintSpread("wall, 1 worker process (s)", walls[2]);
  PrintSpread("wall, 2 worker processes (s)", walls[3]);
  PrintSpread("1 worker / embedded (same round)", one_vs_embedded);
  PrintSpread("2 workers / 1 worker (same round)", two_vs_one);
  PrintSpread("embedded / local (same round)", embedded_vs_local);
  // The targets: 1 worker within 10% of the local solve, N workers at least 0.9 N times.
  auto ratio = [&](int num, int den) {
    std::vector<double> v;
    for (size_t r = 0; r < walls[0].size(); ++r) v.push_back(walls[num][r] / walls[den][r]);
    return v;
  };
  PrintSpread("1 worker / local (same round; target <= 1.1)", ratio(2, 0));
  PrintSpread("local / 2 workers (same round; target >= 1.8)", ratio(0, 3));
  if (warm) {
    PrintSpread("warm: 1 worker / local (target <= 1.1)", ratio(4, 0));
    PrintSpread("warm: local / 2 workers (target >= 1.8)", ratio(0, 5));
  }
  PrintSpread("1 worker: busy share of the wall time", busy[0]);
  PrintSpread("2 workers: busy share of the wall time", busy[1]);
  // Where the two cores go during the 2-worker job: the processes' CPU from submit to finished.
  fresh_cpu.Print("");
  if (warm) warm_cpu.Print(" warm");
}

// ---- part 2: overhead per task ------------------------------------------------------------------

struct DriveFigures {
  uint64_t tasks = 0;
  double wall = 0, lease_s = 0, complete_s = 0;
};

/// Runs the synthetic job to the end through lease(batch) and complete(results) callables.
template <typename LeaseFn, typename CompleteFn>
DriveFigures DriveSynthetic(int depth_limit, int batch, bool leaf_solutions, LeaseFn lease,
                            CompleteFn complete) {
  DriveFigures f;
  google::protobuf::RepeatedPtrField<cuik::v1::TaskResult> results;
  const auto t0 = Clock::now();
  while (true) {
    auto t = Clock::now();
    const std::vector<cuik::v1::Task> tasks = lease(batch);
    f.lease_s += Since(t);
    if (tasks.empty()) break;  // one driver, depth first: nothing pending means the job is over
    results.Clear();
    for (const cuik::v1::Task& task : tasks)
      *results.Add() = SyntheticResult(task, depth_limit, leaf_solutions);
    t = Clock::now();
    complete(results);
    f.complete_s += Since(t);
    f.tasks += tasks.size();
  }
  f.wall = Since(t0);
  return f;
}

void PrintOverheadRow(const std::string& what, int batch, const DriveFigures& f, double cpu,
                      const char* cpu_of) {
  const double n = static_cast<double>(f.tasks);
  std::printf("%-46s %5d %7llu %9.1f %9.1f %9.1f %9.1f %11.0f  %s\n", what.c_str(), batch,
              static_cast<unsigned long long>(f.tasks), 1e6 * f.wall / n, 1e6 * f.lease_s / n,
              1e6 * f.complete_s / n, 1e6 * cpu / n, n / cpu, cpu_of);
  std::fflush(stdout);
}

DriveFigures DriveManager(cuik::JobManager& m, int depth, int batch) {
  m.Submit(SyntheticRequest(), "bench");
  return DriveSynthetic(
      depth, batch, false, [&](int b) { return m.Lease("bench", b, 0); },
      [&](const auto& results) { m.Complete("bench", results); });
}

/// Drives the synthetic job over gRPC; with leaf_solutions, leaves are solutions and a client
/// watches the job (receiving every solution) until it finishes.
DriveFigures DriveStub(const std::shared_ptr<grpc::Channel>& channel, int depth, int batch,
                       bool leaf_solutions = false, bool batched_feed = true) {
  auto stub = cuik::v1::WorkService::NewStub(channel);
  auto jobs = cuik::v1::JobService::NewStub(channel);
  grpc::ClientContext submit_ctx;
  cuik::v1::SubmitJobResponse submitted;
  if (!jobs->SubmitJob(&submit_ctx, SyntheticRequest(), &submitted).ok())
    throw std::runtime_error("SubmitJob failed");
  std::thread watcher;
  size_t watched = 0;
  if (leaf_solutions)
    watcher = std::thread([&] {
      cuik::JobClient client(channel, "");
      client.set_batch_solutions(batched_feed);
      watched = client.Watch(submitted.job().job_id(), nullptr, nullptr).solutions.size();
    });
  DriveFigures f = DriveSynthetic(
      depth, batch, leaf_solutions,
      [&](int b) {
        grpc::ClientContext ctx;
        cuik::v1::LeaseTasksRequest req;
        req.set_worker_id("bench");
        req.set_max_tasks(b);
        cuik::v1::LeaseTasksResponse resp;
        if (!stub->LeaseTasks(&ctx, req, &resp).ok()) throw std::runtime_error("LeaseTasks failed");
        return std::vector<cuik::v1::Task>(resp.tasks().begin(), resp.tasks().end());
      },
      [&](const auto& results) {
        grpc::ClientContext ctx;
        cuik::v1::CompleteTasksRequest req;
        req.set_worker_id("bench");
        *req.mutable_results() = results;
        cuik::v1::CompleteTasksResponse resp;
        if (!stub->CompleteTasks(&ctx, req, &resp).ok())
          throw std::runtime_error("CompleteTasks failed");
      });
  if (watcher.joinable()) watcher.join();
  if (leaf_solutions && watched != (size_t{1} << depth))
    throw std::runtime_error("the watcher missed solutions");
  return f;
}

/// The gRPC floor: calls of an RPC that does no work (Heartbeat with no leases); wall seconds.
double TimeEmptyRpcs(cuik::v1::WorkService::Stub& stub, int calls) {
  const auto t0 = Clock::now();
  for (int i = 0; i < calls; ++i) {
    grpc::ClientContext ctx;
    cuik::v1::HeartbeatRequest req;
    req.set_worker_id("bench");
    cuik::v1::HeartbeatResponse resp;
    if (!stub.Heartbeat(&ctx, req, &resp).ok()) throw std::runtime_error("Heartbeat failed");
  }
  return Since(t0);
}

void PrintFloorRow(const std::string& what, int calls, double wall, double cpu,
                   const char* cpu_of) {
  std::printf("%-46s %5s %7d %9.1f %9s %9s %9.1f %11.0f  %s (per call, not per task)\n",
              what.c_str(), "-", calls, 1e6 * wall / calls, "-", "-", 1e6 * cpu / calls,
              calls / cpu, cpu_of);
  std::fflush(stdout);
}

void PartOverhead(int depth, const std::vector<int>& batches, int finished_jobs) {
  std::printf(
      "\n== 2. Overhead per task: synthetic job (planar2r boxes, 2 children per task down to depth "
      "%d, "
      "%d tasks), one driver thread ==\n",
      depth, (2 << depth) - 1);
  std::printf("%-46s %5s %7s %9s %9s %9s %9s %11s  %s\n", "path", "batch", "tasks", "wall us",
              "lease us", "compl us", "cpu us", "tasks/s/core", "cpu measured on");
  for (const bool durable : {false, true}) {
    for (int batch : batches) {
      TempDir dir;
      cuik::ManagerOptions o;
      if (durable) o.data_dir = dir.path + "/data";
      cuik::JobManager m(o);
      const double cpu0 = SelfCpuSeconds();
      const DriveFigures f = DriveManager(m, depth, batch);
      PrintOverheadRow(
          std::string("JobManager in process, ") + (durable ? "disk store" : "memory store"), batch,
          f, SelfCpuSeconds() - cpu0, "this process (manager + expiry thread)");
    }
  }
  if (finished_jobs > 0) {  // every lease scans every job, finished ones included
    cuik::JobManager m({});
    for (int i = 0; i < finished_jobs; ++i) DriveManager(m, 0, 1);
    const double cpu0 = SelfCpuSeconds();
    const DriveFigures f = DriveManager(m, depth, 1);
    PrintOverheadRow("JobManager, memory, " + std::to_string(finished_jobs) + " finished jobs kept",
                     1, f, SelfCpuSeconds() - cpu0, "this process");
  }
  {
    cuik::Authenticator auth;
    cuik::JobManager m({});
    cuik::JobServiceImpl jobs(m, auth);
    cuik::WorkServiceImpl work(m, auth);
    grpc::ServerBuilder builder;
    builder.RegisterService(&jobs);
    builder.RegisterService(&work);
    auto server = builder.BuildAndStart();
    auto channel = server->InProcessChannel(grpc::ChannelArguments());
    auto work_stub = cuik::v1::WorkService::NewStub(channel);
    const int calls = 4000;
    double cpu0 = SelfCpuSeconds();
    const double wall = TimeEmptyRpcs(*work_stub, calls);
    PrintFloorRow("gRPC in-process channel, empty Heartbeat", calls, wall, SelfCpuSeconds() - cpu0,
                  "this process (client + server)");
    for (int batch : batches) {
      cpu0 = SelfCpuSeconds();
      const DriveFigures f = DriveStub(channel, depth, batch);
      PrintOverheadRow("gRPC in-process channel, memory store", batch, f, SelfCpuSeconds() - cpu0,
                       "this process (client + server)");
    }
    server->Shutdown(std::chrono::system_clock::now());
  }
  {
    TempDir dir;
    Coordinator coordinator(dir.path, false, {});
    auto stub = cuik::v1::WorkService::NewStub(coordinator.Connect());
    const int calls = 4000;
    const double cpu0 = coordinator.CpuSeconds();
    const double wall = TimeEmptyRpcs(*stub, calls);
    PrintFloorRow("gRPC TCP loopback, coordinator, empty Heartbeat", calls, wall,
                  coordinator.CpuSeconds() - cpu0, "coordinator process");
  }
  for (const bool durable : {false, true}) {
    for (int batch : batches) {
      TempDir dir;
      Coordinator coordinator(dir.path, durable, {});
      auto channel = coordinator.Connect();
      const double cpu0 = coordinator.CpuSeconds();
      const DriveFigures f = DriveStub(channel, depth, batch);
      PrintOverheadRow(
          std::string("gRPC TCP loopback, coordinator, ") + (durable ? "disk" : "memory"), batch, f,
          coordinator.CpuSeconds() - cpu0, "coordinator process");
    }
  }
  // Solutions cost: stored, then streamed to a watching client, one event each or in batches.
  for (const bool batched_feed : {false, true}) {
    for (int batch : batches) {
      TempDir dir;
      Coordinator coordinator(dir.path, true, {});
      const double cpu0 = coordinator.CpuSeconds();
      const DriveFigures f = DriveStub(coordinator.Connect(), depth, batch, true, batched_feed);
      PrintOverheadRow(std::string("TCP, disk, leaf solutions, watcher: ") +
                           (batched_feed ? "batched" : "singles"),
                       batch, f, coordinator.CpuSeconds() - cpu0, "coordinator process");
    }
  }
}

// ---- part 3: scale ------------------------------------------------------------------------------

struct ScaleFigures {
  double tasks_per_s = 0, coord_cpu_us = 0, coord_util = 0, bench_util = 0, empty_leases_per_s = 0;
  double writes_per_commit = -1;  // store writes per transaction (-1: not exported)
  double tasks_per_call = 0;      // completed tasks per CompleteTasks call
  uint32_t linger_ms = 0;         // the coordinator's last linger request
};

/// How the simulated workers of part 3 call the coordinator.
enum class SimMode {
  kOneTask,    ///< lease 1 task, "work", complete it: one round trip per task
  kPipelined,  ///< the real worker's pipeline: prefetch, batches, the coordinator's linger
};

/// Starts n simple simulated workers (kOneTask): each a thread that leases 1 task, "works"
/// task_ms (a sleep: the compute happens elsewhere) and completes it, until stop.
std::vector<std::thread> StartOneTaskWorkers(
    const std::vector<std::shared_ptr<grpc::Channel>>& channels, double task_ms, int depth,
    const std::atomic<bool>& stop, cuik::bench::SimCounters& counters) {
  std::vector<std::thread> threads;
  for (size_t i = 0; i < channels.size(); ++i)
    threads.emplace_back([&, i, channel = channels[i]] {
      auto stub = cuik::v1::WorkService::NewStub(channel);
      const std::string id = "sim" + std::to_string(i);
      while (!stop.load()) {
        grpc::ClientContext lctx;
        cuik::v1::LeaseTasksRequest lreq;
        lreq.set_worker_id(id);
        lreq.set_max_tasks(1);
        lreq.set_wait_ms(100);
        cuik::v1::LeaseTasksResponse lresp;
        if (!stub->LeaseTasks(&lctx, lreq, &lresp).ok()) return;
        if (lresp.tasks_size() == 0) {
          ++counters.empty;
          continue;
        }
        if (task_ms > 0)
          std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(task_ms));
        grpc::ClientContext cctx;
        cuik::v1::CompleteTasksRequest creq;
        creq.set_worker_id(id);
        *creq.add_results() = SyntheticResult(lresp.tasks(0), depth);
        cuik::v1::CompleteTasksResponse cresp;
        if (!stub->CompleteTasks(&cctx, creq, &cresp).ok()) return;
        ++counters.calls;
        ++counters.completed;
      }
    });
  return threads;
}

/// n simulated workers, each with its own channel, against one coordinator; measured over
/// window_s after warmup_s.
ScaleFigures RunScale(SimMode mode, int n, double task_ms, int depth, bool durable,
                      double complete_rate, double warmup_s, double window_s) {
  TempDir dir;
  Coordinator coordinator(dir.path, durable, {},
                          {"--max-complete-rate", std::to_string(complete_rate)});
  std::vector<std::shared_ptr<grpc::Channel>> channels;
  for (int i = 0; i < n; ++i) channels.push_back(coordinator.Connect(i + 1));
  {
    auto jobs = cuik::v1::JobService::NewStub(channels[0]);
    grpc::ClientContext ctx;
    cuik::v1::SubmitJobResponse resp;
    if (!jobs->SubmitJob(&ctx, SyntheticRequest(), &resp).ok())
      throw std::runtime_error("SubmitJob failed");
  }
  std::atomic<bool> stop{false};
  cuik::bench::SimCounters counters;
  std::vector<std::thread> threads;
  std::vector<std::unique_ptr<cuik::bench::PipelinedSimWorker>> sims;
  if (mode == SimMode::kOneTask) {
    threads = StartOneTaskWorkers(channels, task_ms, depth, stop, counters);
  } else {
    for (int i = 0; i < n; ++i)
      sims.push_back(std::make_unique<cuik::bench::PipelinedSimWorker>(
          channels[i], "sim" + std::to_string(i), task_ms,
          [depth](const cuik::v1::Task& t) { return SyntheticResult(t, depth); }, counters));
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(warmup_s));
  const uint64_t done0 = counters.completed, empty0 = counters.empty, calls0 = counters.calls;
  const double cpu0 = coordinator.CpuSeconds(), self0 = SelfCpuSeconds();
  const double writes0 = coordinator.Metric("cuik_store_writes_total");
  const double commits0 = coordinator.Metric("cuik_store_commits_total");
  const auto t0 = Clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(window_s));
  const double wall = Since(t0);
  const double writes = coordinator.Metric("cuik_store_writes_total") - writes0;
  const double commits = coordinator.Metric("cuik_store_commits_total") - commits0;
  const double done = static_cast<double>(counters.completed - done0);
  const double cpu = coordinator.CpuSeconds() - cpu0;
  ScaleFigures f;
  f.tasks_per_s = done / wall;
  f.coord_cpu_us = 1e6 * cpu / done;
  f.coord_util = cpu / wall;
  f.bench_util = (SelfCpuSeconds() - self0) / wall;
  f.empty_leases_per_s = static_cast<double>(counters.empty - empty0) / wall;
  f.writes_per_commit = writes0 >= 0 && commits > 0 ? writes / commits : -1;
  f.tasks_per_call = done / std::max(1.0, static_cast<double>(counters.calls - calls0));
  f.linger_ms = counters.linger_ms;
  stop = true;
  for (auto& t : threads) t.join();
  sims.clear();  // drains each
  return f;
}

void PartScale(SimMode mode, const std::vector<int>& ns, const std::vector<double>& task_ms,
               const std::vector<double>& rates, int depth, bool durable, double window_s) {
  std::printf(
      "\n== 3. Scale: N simulated workers = threads of this process, each with its own channel and "
      "TCP connection, %s, against one cuik-coordinator (%s store); synthetic job (2 children per "
      "task down to depth %d, no pruning); %.1f s window after 0.5 s warm-up; %u cores shared by "
      "all; rate: the coordinator's --max-complete-rate ==\n",
      mode == SimMode::kOneTask ? "1 task per lease and call"
                                : "the worker's pipeline (batches, prefetch, linger requests)",
      durable ? "disk" : "memory", depth, window_s, std::thread::hardware_concurrency());
  std::printf("%6s %6s %9s %10s %12s %12s %12s %12s %12s %12s %10s %10s %13s\n", "rate", "N", "task ms",
              "tasks/s", "coord cpu us", "tasks/s/core", "coord cores", "bench cores",
              "ideal tasks/s", "empty/s", "tasks/call", "linger ms", "writes/commit");
  for (double rate : rates)
    for (double ms : task_ms)
      for (int n : ns) {
        const ScaleFigures f = RunScale(mode, n, ms, depth, durable, rate, 0.5, window_s);
        std::printf("%6.0f %6d %9.1f %10.0f %12.1f %12.0f %12.2f %12.2f %12s %12.1f %10.1f %10u %13.2f\n",
                    rate, n, ms, f.tasks_per_s, f.coord_cpu_us, 1e6 / f.coord_cpu_us, f.coord_util,
                    f.bench_util,
                    ms > 0 ? std::to_string(static_cast<int>(n * 1000 / ms)).c_str() : "-",
                    f.empty_leases_per_s, f.tasks_per_call, f.linger_ms, f.writes_per_commit);
        std::fflush(stdout);
      }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Benchmark of the Cuik service: throughput, per-task overhead, coordinator scaling"};
  std::string part = "all";
  std::vector<int> workers = {1, 2, 4}, batches = {1, 16}, scale_n = {1, 4, 16, 64};
  std::vector<double> scale_task_ms = {0, 5};
  TaskSettings task;
  int repeat = 2, depth = 14, scale_depth = 30, finished_jobs = 1000;
  double window = 2;
  std::vector<std::string> scale_stores = {"disk", "memory"};
  std::vector<std::string> scale_modes = {"pipelined", "one-task"};
  std::vector<double> scale_rates = {0, 500};
  app.add_option("--part", part, "all, throughput, pairs, overhead or scale")
      ->check(CLI::IsMember({"all", "throughput", "pairs", "overhead", "scale"}))
      ->capture_default_str();
  app.add_option("--workers", workers, "Worker process counts for part 1")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--task-boxes", task.boxes, "Part 1: boxes per task")->capture_default_str();
  app.add_option("--task-ms", task.ms, "Part 1: milliseconds per task")->capture_default_str();
  app.add_option("--repeat", repeat, "Part 1: runs per row (the fastest is shown)")
      ->capture_default_str();
  int rounds = 5;
  app.add_option("--problem", g_problem,
                 "Parts 1 and 1b: a .cuik file's path without .cuik (a .world needs `cuik "
                 "equations` first; its .param is read when present)")
      ->capture_default_str();
  app.add_option("--set", g_overrides, "Parts 1 and 1b: KEY=VALUE parameter overrides (replace the default)")
      ->capture_default_str();
  app.add_option("--rounds", rounds, "Part pairs: rounds of local, embedded, 1 and 2 workers")
      ->capture_default_str();
  bool warm = false;
  app.add_flag("--warm", warm,
               "Part pairs: also 1 and 2 workers whose processes have just run a warm-up job");
  app.add_option("--depth", depth, "Part 2: depth limit of the synthetic tree (2^(d+1)-1 tasks)")
      ->capture_default_str();
  app.add_option("--batches", batches, "Part 2: tasks per Lease/Complete call")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--finished-jobs", finished_jobs,
                 "Part 2: finished jobs kept for the job-scan row (0: skip)")
      ->capture_default_str();
  app.add_option("--scale-n", scale_n, "Part 3: simulated worker counts")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--scale-task-ms", scale_task_ms, "Part 3: simulated compute per task (sleep)")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--scale-depth", scale_depth, "Part 3: depth limit of the synthetic tree")
      ->capture_default_str();
  app.add_option("--window", window, "Part 3: measuring window in seconds")->capture_default_str();
  app.add_option("--scale-stores", scale_stores, "Part 3: coordinator job stores (disk, memory)")
      ->delimiter(',')
      ->check(CLI::IsMember({"disk", "memory"}))
      ->capture_default_str();
  app.add_option("--scale-modes", scale_modes,
                 "Part 3: simulated workers: pipelined (the real worker's batching) or one-task")
      ->delimiter(',')
      ->check(CLI::IsMember({"pipelined", "one-task"}))
      ->capture_default_str();
  app.add_option("--scale-rates", scale_rates,
                 "Part 3: the coordinator's --max-complete-rate (0: no linger requests)")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--bin-dir", g_bin_dir,
                 "Tree with server/cuik-coordinator and worker/cuik-worker (compare builds)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::warn);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGSEGV, SIGABRT}) signal(sig, OnFatalSignal);

  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  std::printf("cuik_service_bench: %u cores, load average %.2f at start\n",
              std::thread::hardware_concurrency(), load[0]);
  int status = 0;
  try {
    if (part == "all" || part == "throughput") PartThroughput(workers, task, repeat);
    if (part == "pairs") PartPairs(task, rounds, warm);
    if (part == "all" || part == "overhead") PartOverhead(depth, batches, finished_jobs);
    if (part == "all" || part == "scale")
      for (const std::string& mode : scale_modes)
        for (const std::string& store : scale_stores)
          PartScale(mode == "pipelined" ? SimMode::kPipelined : SimMode::kOneTask, scale_n,
                    scale_task_ms, scale_rates, scale_depth, store == "disk", window);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cuik_service_bench: %s\n", e.what());
    status = 1;
  }
  KillAllChildren();
  return status;
}
