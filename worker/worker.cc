#include "worker/worker.h"

#include <spdlog/spdlog.h>

#include <thread>
#include <vector>

#include "proto/convert.h"
#include "solve/subtree.h"

namespace cuik {
namespace {

constexpr size_t kStepsPerThread = 4;

bool Retryable(const grpc::Status& s) {
  return s.error_code() == grpc::StatusCode::UNAVAILABLE || s.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED ||
         s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED || s.error_code() == grpc::StatusCode::INTERNAL;
}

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
  std::vector<std::thread> threads;
  for (int i = 0; i < std::max(1, options_.threads); ++i) threads.emplace_back([&] { TaskLoop(stop); });
  std::thread heartbeat([&] { HeartbeatLoop(stop); });
  for (auto& t : threads) t.join();
  heartbeat.join();
}

void Worker::TaskLoop(const std::atomic<bool>& stop) {
  StepCache steps;
  int failures = 0;
  while (!stop.load()) {
    grpc::ClientContext ctx;
    Authorize(ctx);
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::milliseconds(options_.lease_wait_ms + 10000));
    v1::LeaseTasksRequest req;
    req.set_worker_id(options_.worker_id);
    req.set_max_tasks(1);
    req.set_wait_ms(options_.lease_wait_ms);
    v1::LeaseTasksResponse resp;
    const grpc::Status s = stub_->LeaseTasks(&ctx, req, &resp);
    if (!s.ok()) {
      ++counters_.rpc_errors;
      if (failures == 0) spdlog::warn("worker {}: LeaseTasks failed: {}; retrying", options_.worker_id, s.error_message());
      Backoff(failures++, stop);
      continue;
    }
    if (failures > 0) spdlog::info("worker {}: reconnected", options_.worker_id);
    failures = 0;
    // While tasks keep coming back with completions, no separate LeaseTasks call is needed.
    std::vector<v1::Task> tasks(resp.tasks().begin(), resp.tasks().end());
    while (!tasks.empty()) {
      std::vector<v1::Task> next;
      for (const v1::Task& task : tasks) {
        std::vector<v1::Task> more = RunTask(task, stop, steps);
        next.insert(next.end(), more.begin(), more.end());
      }
      tasks = std::move(next);
    }
  }
}

std::vector<v1::Task> Worker::RunTask(const v1::Task& task, const std::atomic<bool>& stop, StepCache& steps) {
  auto abandon = std::make_shared<std::atomic<bool>>(false);
  {
    std::lock_guard lock(leases_mutex_);
    active_[task.lease_id()] = {abandon};
  }
  v1::TaskResult result;
  result.set_lease_id(task.lease_id());
  result.set_job_id(task.job_id());
  try {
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
    budget.stop_flags = {&stop, abandon.get()};
    SubtreeResult r = ExploreSubtree(*it->second.second, std::move(root), budget);
    if (abandon->load()) throw std::runtime_error("lease abandoned");
    for (const SolutionBox& s : r.solutions) *result.add_solutions() = ToProto(s, 0);
    for (const SearchNode& n : r.unfinished) *result.add_unfinished() = ToProto(n);
    *result.mutable_counters() = ToProto(r.counters);
    counters_.boxes += r.counters.boxes_processed;
  } catch (const std::exception& e) {
    spdlog::warn("worker {}: task {} of job {} not completed: {}", options_.worker_id, task.lease_id(), task.job_id(), e.what());
    std::lock_guard lock(leases_mutex_);
    active_.erase(task.lease_id());
    return {};  // the lease expires and the box goes back to the frontier
  }
  std::vector<v1::Task> next;
  CompleteWithRetry(result, stop, &next);
  std::lock_guard lock(leases_mutex_);
  active_.erase(task.lease_id());
  return next;
}

bool Worker::CompleteWithRetry(const v1::TaskResult& result, const std::atomic<bool>& stop,
                               std::vector<v1::Task>* next) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    grpc::ClientContext ctx;
    Authorize(ctx);
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    v1::CompleteTasksRequest req;
    req.set_worker_id(options_.worker_id);
    *req.add_results() = result;
    req.set_lease_tasks(stop.load() ? 0 : 1);  // draining: take no new work
    v1::CompleteTasksResponse resp;
    const grpc::Status s = stub_->CompleteTasks(&ctx, req, &resp);
    if (s.ok()) {
      next->assign(resp.tasks().begin(), resp.tasks().end());
      const bool ok = resp.accepted_size() == 1 && resp.accepted(0);
      ++(ok ? counters_.tasks : counters_.rejected);
      return ok;
    }
    ++counters_.rpc_errors;
    if (!Retryable(s)) {
      spdlog::warn("worker {}: CompleteTasks refused: {}", options_.worker_id, s.error_message());
      return false;
    }
    // Keep retrying while draining: the result is worth delivering.
    std::atomic<bool> never{false};
    Backoff(attempt, never);
  }
  return false;
}

void Worker::HeartbeatLoop(const std::atomic<bool>& stop) {
  while (!stop.load()) {
    for (int waited = 0; waited < options_.heartbeat_seconds * 1000 && !stop.load(); waited += 50)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    v1::HeartbeatRequest req;
    req.set_worker_id(options_.worker_id);
    req.set_threads(options_.threads);
    {
      std::lock_guard lock(leases_mutex_);
      for (const auto& [id, lease] : active_) req.add_lease_ids(id);
      req.set_busy_threads(static_cast<uint32_t>(active_.size()));
    }
    if (req.lease_ids_size() == 0) continue;
    grpc::ClientContext ctx;
    Authorize(ctx);
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    v1::HeartbeatResponse resp;
    if (!stub_->Heartbeat(&ctx, req, &resp).ok()) continue;
    std::lock_guard lock(leases_mutex_);
    for (uint64_t id : resp.cancelled_lease_ids()) {
      auto it = active_.find(id);
      if (it != active_.end()) it->second.abandon->store(true);
    }
  }
}

}  // namespace cuik
