// A stateless worker: its threads lease tasks from the coordinator, explore each task's subtree
// with the branch-and-prune step, and complete it. A heartbeat keeps its leases alive and learns
// which to abandon. On stop it drains: running tasks end at their next box and are completed with
// their unfinished boxes, so nothing waits for a lease to expire.
#pragma once

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "cuik/v1/work.grpc.pb.h"
#include "solve/branch_step.h"
#include "worker/problem_cache.h"

namespace cuik {

/// How a worker runs.
struct WorkerOptions {
  std::string worker_id;          ///< name in the coordinator's logs and metrics
  int threads = 1;                ///< tasks run at once
  std::string token;              ///< bearer token ("" when the coordinator is open)
  double heartbeat_seconds = 1;   ///< heartbeat period
  uint32_t lease_wait_ms = 1000;  ///< long-poll time of LeaseTasks
};

/// Counters of one worker.
struct WorkerCounters {
  std::atomic<uint64_t> tasks{0};      ///< tasks completed and accepted
  std::atomic<uint64_t> rejected{0};   ///< completions the coordinator dropped
  std::atomic<uint64_t> boxes{0};      ///< boxes processed
  std::atomic<uint64_t> rpc_errors{0}; ///< failed RPCs (retried)
};

/// The worker. Run() blocks until stop is set (and the drain is over).
class Worker {
 public:
  /// channel: to the coordinator (TCP or in-process).
  Worker(std::shared_ptr<grpc::Channel> channel, WorkerOptions options);
  /// Runs the threads and the heartbeat until *stop becomes true.
  void Run(const std::atomic<bool>& stop);
  /// Counters so far.
  const WorkerCounters& counters() const { return counters_; }

 private:
  // Per-thread steps (each holds a GLPK problem) by problem hash, with the problem they use.
  using StepCache = std::map<std::string, std::pair<std::shared_ptr<const CachedProblem>,
                                                    std::unique_ptr<BranchAndPruneStep>>>;
  struct ActiveLease {
    std::shared_ptr<std::atomic<bool>> abandon;
  };

  void TaskLoop(const std::atomic<bool>& stop);
  void HeartbeatLoop(const std::atomic<bool>& stop);
  // Runs the task and completes it; returns the tasks leased along with the completion.
  std::vector<v1::Task> RunTask(const v1::Task& task, const std::atomic<bool>& stop, StepCache& steps);
  bool CompleteWithRetry(const v1::TaskResult& result, const std::atomic<bool>& stop, std::vector<v1::Task>* next);
  void Authorize(grpc::ClientContext& ctx) const;
  void Backoff(int attempt, const std::atomic<bool>& stop) const;

  std::unique_ptr<v1::WorkService::Stub> stub_;
  WorkerOptions options_;
  ProblemCache cache_;
  WorkerCounters counters_;
  std::mutex leases_mutex_;
  std::map<uint64_t, ActiveLease> active_;
  std::atomic<bool> draining_{false};
};

}  // namespace cuik
