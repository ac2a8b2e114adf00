// A stateless worker: its threads explore leased tasks (subtrees) with the branch-and-prune step
// while the network runs beside them. Tasks are leased ahead into a local queue and results are
// delivered in batches by a sender thread, which asks for the next tasks in the same call, so the
// exploring threads never wait for a round trip (TaskPipeline). A heartbeat keeps every held
// lease alive (queued ones too) and learns which to abandon. On stop it drains: running tasks end
// at their next box and are completed with their unfinished boxes, and queued tasks are returned
// unstarted, so nothing waits for a lease to expire.
#pragma once

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <memory>
#include <string>

#include "cuik/v1/work.grpc.pb.h"
#include "solve/branch_step.h"
#include "worker/atlas_expansions.h"
#include "worker/problem_cache.h"
#include "worker/task_pipeline.h"

namespace cuik {

/// How a worker runs.
struct WorkerOptions {
  std::string worker_id;          ///< name in the coordinator's logs and metrics
  int threads = 1;                ///< tasks run at once
  std::string token;              ///< bearer token ("" when the coordinator is open)
  double heartbeat_seconds = 1;   ///< heartbeat period
  uint32_t lease_wait_ms = 1000;  ///< long-poll time of LeaseTasks
  int prefetch = -1;              ///< tasks leased beyond one per thread (-1: adaptive)
  int max_prefetch = 64;          ///< cap of the adaptive prefetch
  uint32_t max_batch = 64;        ///< most results per CompleteTasks call
  double batch_linger_ms = 5;     ///< longest wait of a result for others to share its call
};

/// Counters of one worker.
struct WorkerCounters {
  std::atomic<uint64_t> tasks{0};           ///< tasks completed and accepted
  std::atomic<uint64_t> returned{0};        ///< tasks given back unstarted (drain) and accepted
  std::atomic<uint64_t> rejected{0};        ///< completions the coordinator dropped
  std::atomic<uint64_t> boxes{0};           ///< boxes processed
  std::atomic<uint64_t> rpc_errors{0};      ///< failed RPCs (retried)
  std::atomic<uint64_t> complete_calls{0};  ///< CompleteTasks calls that succeeded
  std::atomic<uint64_t> lease_calls{0};     ///< LeaseTasks calls that succeeded
  std::atomic<uint64_t> explore_us{0};      ///< microseconds spent exploring, over all threads
};

/// The worker. Run() blocks until stop is set (and the drain is over).
class Worker {
 public:
  /// channel: to the coordinator (TCP or in-process).
  Worker(std::shared_ptr<grpc::Channel> channel, WorkerOptions options);
  /// Runs the threads, the sender, the leaser and the heartbeat until *stop becomes true and
  /// every lease is delivered, returned or given up.
  void Run(const std::atomic<bool>& stop);
  /// Counters so far.
  const WorkerCounters& counters() const { return counters_; }

 private:
  // Per-thread steps (each holds a GLPK problem) by problem hash, with the problem they use.
  using StepCache = std::map<std::string, std::pair<std::shared_ptr<const CachedProblem>,
                                                    std::unique_ptr<BranchAndPruneStep>>>;

  void ExploreLoop(TaskPipeline& pipeline, const std::atomic<bool>& stop);
  void SendLoop(TaskPipeline& pipeline);
  void LeaseLoop(TaskPipeline& pipeline, const std::atomic<bool>& stop);
  // A flag a thread waits on without polling (the heartbeat's end).
  class Latch {
   public:
    // Sets it and wakes the waiters.
    void Set() {
      {
        std::lock_guard lock(mutex_);
        set_ = true;
      }
      cv_.notify_all();
    }
    // Waits up to period; true when it is set.
    bool WaitFor(std::chrono::duration<double> period) {
      std::unique_lock lock(mutex_);
      return cv_.wait_for(lock, period, [&] { return set_; });
    }

   private:
    std::mutex mutex_;
    std::condition_variable cv_;
    bool set_ = false;
  };
  void HeartbeatLoop(TaskPipeline& pipeline, Latch& done);
  // Explores one task; nullopt when it was abandoned or could not run.
  std::optional<v1::TaskResult> Explore(const StartedTask& started, const std::atomic<bool>& stop, StepCache& steps,
                                        ManifoldCache& manifolds);
  // Sends batch (retrying), leasing up to want tasks in the same call; the coordinator's linger request
  // goes to *linger_seconds (0 when it asked none or the call failed). The results are moved into
  // the request (a copy of every solution box per call otherwise); batch is left empty.
  std::vector<v1::Task> Deliver(std::vector<v1::TaskResult>& batch, uint32_t want, double* linger_seconds);
  void Authorize(grpc::ClientContext& ctx) const;
  void Backoff(int attempt, const std::atomic<bool>& stop) const;

  std::unique_ptr<v1::WorkService::Stub> stub_;
  WorkerOptions options_;
  ProblemCache cache_;
  WorkerCounters counters_;
};

}  // namespace cuik
