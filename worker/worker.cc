#include "worker/worker.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <thread>
#include <vector>

#include "proto/convert.h"
#include "proto/solution_run.h"
#include "solve/subtree.h"
#include "worker/plan_attempts.h"

namespace cuik {
namespace {

using Clock = std::chrono::steady_clock;

constexpr size_t kStepsPerThread = 4;

bool Retryable(const grpc::Status& s) {
  return s.error_code() == grpc::StatusCode::UNAVAILABLE || s.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED ||
         s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED || s.error_code() == grpc::StatusCode::INTERNAL;
}

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

Worker::Worker(std::shared_ptr<grpc::Channel> channel, WorkerOptions options)
    : stub_(v1::WorkService::NewStub(channel)),
      options_(std::move(options)),
      cache_([this](const std::string& hash) {
        for (int attempt = 0;; ++attempt) {
          grpc::ClientContext ctx;
          Authorize(ctx);
          ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
          v1::GetProblemRequest req;
          req.set_problem_hash(hash);
          v1::GetProblemResponse resp;
          const grpc::Status s = stub_->GetProblem(&ctx, req, &resp);
          if (s.ok()) return resp.problem();
          if (!Retryable(s) || attempt >= 5) throw std::runtime_error("GetProblem: " + s.error_message());
          std::this_thread::sleep_for(std::chrono::milliseconds(100 << attempt));
        }
      },
      [this](const std::string& sha256) {
        for (int attempt = 0;; ++attempt) {
          grpc::ClientContext ctx;
          Authorize(ctx);
          ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
          v1::GetWorldFileRequest req;
          req.set_sha256(sha256);
          v1::GetWorldFileResponse resp;
          const grpc::Status s = stub_->GetWorldFile(&ctx, req, &resp);
          if (s.ok()) return std::move(*resp.mutable_content());
          if (!Retryable(s) || attempt >= 5) throw std::runtime_error("GetWorldFile: " + s.error_message());
          std::this_thread::sleep_for(std::chrono::milliseconds(100 << attempt));
        }
      }) {}

void Worker::Authorize(grpc::ClientContext& ctx) const {
  if (!options_.token.empty()) ctx.AddMetadata("authorization", "Bearer " + options_.token);
}

void Worker::Backoff(int attempt, const std::atomic<bool>& stop) const {
  const int ms = std::min(5000, 100 << std::min(attempt, 6));
  for (int waited = 0; waited < ms && !stop.load(); waited += 50)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

void Worker::Run(const std::atomic<bool>& stop) {
  PipelineOptions p;
  p.threads = std::max(1, options_.threads);
  p.prefetch = options_.prefetch;
  p.max_prefetch = options_.max_prefetch;
  p.max_batch = options_.max_batch;
  p.linger_seconds = options_.batch_linger_ms / 1000;
  TaskPipeline pipeline(p);
  Latch delivered_all;
  std::vector<std::thread> explorers;
  for (int i = 0; i < p.threads; ++i) explorers.emplace_back([&] { ExploreLoop(pipeline, stop); });
  std::thread sender([&] {
    SendLoop(pipeline);
    delivered_all.Set();
  });
  std::thread leaser([&] { LeaseLoop(pipeline, stop); });
  std::thread heartbeat([&] { HeartbeatLoop(pipeline, delivered_all); });
  // stop is set from signal handlers, so it is polled; each wake-up costs tens of microseconds on
  // a virtual machine, and a drain may begin this much later.
  while (!stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  pipeline.Stop();
  for (auto& t : explorers) t.join();
  leaser.join();
  sender.join();
  heartbeat.join();
}

void Worker::ExploreLoop(TaskPipeline& pipeline, const std::atomic<bool>& stop) {
  StepCache steps;
  ManifoldCache manifolds;
  while (std::optional<StartedTask> started = pipeline.Next()) {
    const auto t0 = Clock::now();
    std::optional<v1::TaskResult> result = Explore(*started, stop, steps, manifolds);
    counters_.explore_us += static_cast<uint64_t>(1e6 * Since(t0));
    // Stopped mid-task: drain now, before this result goes out asking for more work and before
    // the next queued task is started only to stop at its first box.
    if (stop.load()) pipeline.Stop();
    pipeline.Finished(started->task.lease_id(), std::move(result), Since(t0));
  }
}

std::optional<v1::TaskResult> Worker::Explore(const StartedTask& started, const std::atomic<bool>& stop,
                                              StepCache& steps, ManifoldCache& manifolds) {
  const v1::Task& task = started.task;
  v1::TaskResult result;
  result.set_lease_id(task.lease_id());
  result.set_job_id(task.job_id());
  try {
    if (task.has_attempt()) {  // a planning job's task
      RunPlanAttempt(task, *cache_.Get(task.problem_hash()), manifolds, &result);
      if (started.abandon->load()) throw std::runtime_error("lease abandoned");
      return result;
    }
    if (task.expansions_size() > 0) {  // an atlas job's task
      RunExpansions(task, *cache_.Get(task.problem_hash()), manifolds, &result);
      if (started.abandon->load()) throw std::runtime_error("lease abandoned");
      return result;
    }
    auto it = steps.find(task.problem_hash());
    if (it == steps.end()) {
      if (steps.size() >= kStepsPerThread) steps.erase(steps.begin());
      std::shared_ptr<const CachedProblem> problem = cache_.Get(task.problem_hash());
      auto step = std::make_unique<BranchAndPruneStep>(problem->ready.prepared.system, problem->ready.params, problem->seed);
      it = steps.emplace(task.problem_hash(), std::make_pair(problem, std::move(step))).first;
    }
    SearchNode root;
    if (!FromProto(task.root(), &root)) throw std::runtime_error("malformed task root");
    // A drain (stop) ends the task early but still completes it; an abandoned lease is dropped.
    SubtreeBudget budget;
    budget.max_boxes = task.budget_boxes();
    budget.max_seconds = task.budget_ms() / 1000.0;
    budget.stop_flags = {&stop, started.abandon.get()};
    SubtreeResult r = ExploreSubtree(*it->second.second, std::move(root), budget);
    if (started.abandon->load()) throw std::runtime_error("lease abandoned");
    if (task.packed_solutions()) {
      // One byte string the coordinator keeps as it is, instead of four messages per solution.
      std::string* packed = result.mutable_packed_solutions();
      for (const SolutionBox& s : r.solutions) SolutionRun::AppendTo(s, packed);
      result.set_packed_count(static_cast<uint32_t>(r.solutions.size()));
    } else {
      result.mutable_solutions()->Reserve(static_cast<int>(r.solutions.size()));
      for (const SolutionBox& s : r.solutions) FillSolution(s, 0, result.add_solutions());
    }
    for (const SearchNode& n : r.unfinished) *result.add_unfinished() = ToProto(n);
    *result.mutable_counters() = ToProto(r.counters);
    counters_.boxes += r.counters.boxes_processed;
    spdlog::debug("worker {}: task {} (depth {}): {} boxes, {} unfinished, {} solutions in {:.1f} ms",
                  options_.worker_id, task.lease_id(), task.root().path().size(), r.counters.boxes_processed,
                  r.unfinished.size(), r.solutions.size(), 1e3 * r.counters.wall_seconds);
  } catch (const std::exception& e) {
    spdlog::warn("worker {}: task {} of job {} not completed: {}", options_.worker_id, task.lease_id(), task.job_id(),
                 e.what());
    return std::nullopt;  // the lease expires and the box goes back to the frontier
  }
  return result;
}

void Worker::SendLoop(TaskPipeline& pipeline) {
  std::vector<v1::TaskResult> batch;
  while (pipeline.TakeResults(&batch)) {
    const auto t0 = Clock::now();
    const uint32_t want = pipeline.Reserve();  // 0 while draining: take no new work
    double linger_s = 0;
    std::vector<v1::Task> tasks = Deliver(batch, want, &linger_s);
    pipeline.Delivered(Since(t0), linger_s);
    pipeline.Received(want, std::move(tasks));
  }
}

std::vector<v1::Task> Worker::Deliver(std::vector<v1::TaskResult>& batch, uint32_t want, double* linger_seconds) {
  v1::CompleteTasksRequest req;
  req.set_worker_id(options_.worker_id);
  req.mutable_results()->Reserve(static_cast<int>(batch.size()));
  for (v1::TaskResult& r : batch) *req.add_results() = std::move(r);
  batch.clear();
  req.set_lease_tasks(want);
  req.set_threads(static_cast<uint32_t>(std::max(1, options_.threads)));
  for (int attempt = 0; attempt < 20; ++attempt) {
    grpc::ClientContext ctx;
    Authorize(ctx);
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    v1::CompleteTasksResponse resp;
    const grpc::Status s = stub_->CompleteTasks(&ctx, req, &resp);
    if (s.ok()) {
      ++counters_.complete_calls;
      for (int i = 0; i < req.results_size(); ++i) {
        const bool ok = i < resp.accepted_size() && resp.accepted(i);
        const bool empty = req.results(i).counters().boxes_processed() == 0;
        ++(!ok ? counters_.rejected : empty ? counters_.returned : counters_.tasks);
      }
      *linger_seconds = resp.linger_ms() / 1000.0;
      return {resp.tasks().begin(), resp.tasks().end()};
    }
    ++counters_.rpc_errors;
    if (!Retryable(s)) {
      spdlog::warn("worker {}: CompleteTasks refused: {}", options_.worker_id, s.error_message());
      return {};
    }
    if (attempt == 0) spdlog::warn("worker {}: CompleteTasks failed: {}; retrying", options_.worker_id, s.error_message());
    // Keep retrying while draining: the results are worth delivering.
    std::atomic<bool> never{false};
    Backoff(attempt, never);
  }
  return {};  // given up: the leases expire at the coordinator
}

void Worker::LeaseLoop(TaskPipeline& pipeline, const std::atomic<bool>& stop) {
  int failures = 0;
  while (pipeline.WaitToLease()) {
    const uint32_t want = pipeline.Reserve();
    if (want == 0) continue;
    grpc::ClientContext ctx;
    Authorize(ctx);
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::milliseconds(options_.lease_wait_ms + 10000));
    v1::LeaseTasksRequest req;
    req.set_worker_id(options_.worker_id);
    req.set_max_tasks(want);
    req.set_wait_ms(options_.lease_wait_ms);
    req.set_threads(static_cast<uint32_t>(std::max(1, options_.threads)));
    v1::LeaseTasksResponse resp;
    const grpc::Status s = stub_->LeaseTasks(&ctx, req, &resp);
    pipeline.Received(want, {resp.tasks().begin(), resp.tasks().end()});
    if (!s.ok()) {
      ++counters_.rpc_errors;
      if (failures == 0) spdlog::warn("worker {}: LeaseTasks failed: {}; retrying", options_.worker_id, s.error_message());
      Backoff(failures++, stop);
      continue;
    }
    ++counters_.lease_calls;
    if (failures > 0) spdlog::info("worker {}: reconnected", options_.worker_id);
    failures = 0;
  }
}

void Worker::HeartbeatLoop(TaskPipeline& pipeline, Latch& done) {
  // Runs through the drain too: results still being delivered hold their leases.
  const auto period = std::chrono::duration<double>(options_.heartbeat_seconds);
  while (!done.WaitFor(period)) {
    v1::HeartbeatRequest req;
    req.set_worker_id(options_.worker_id);
    req.set_threads(options_.threads);
    req.set_busy_threads(static_cast<uint32_t>(pipeline.busy()));
    for (uint64_t id : pipeline.Held()) req.add_lease_ids(id);
    if (req.lease_ids_size() == 0) continue;
    grpc::ClientContext ctx;
    Authorize(ctx);
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    v1::HeartbeatResponse resp;
    if (!stub_->Heartbeat(&ctx, req, &resp).ok()) continue;
    pipeline.Revoke({resp.cancelled_lease_ids().begin(), resp.cancelled_lease_ids().end()});
  }
}

}  // namespace cuik
