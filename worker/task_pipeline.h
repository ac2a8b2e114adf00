// What one worker process holds between the network and its exploring threads: tasks leased but
// not started (the prefetch queue), tasks running, and results not yet acknowledged (the outbox).
// The threads take tasks from the queue and drop results into the outbox, so they never wait for
// a round trip; a sender thread ships the outbox in batches and asks, in the same call, for as
// many tasks as keep the queue at its target; a leaser thread long-polls only when no completion
// is under way to ask for them. While every thread has a task queued, results linger a little
// so that short tasks share a call (fewer round trips and store commits at the coordinator).
// Pure bookkeeping (no network); thread-safe.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "cuik/v1/work.pb.h"

namespace cuik {

/// How much a worker leases ahead and batches.
struct PipelineOptions {
  int threads = 1;                ///< exploring threads
  int prefetch = -1;              ///< tasks held beyond one per thread; -1: adaptive (see Target())
  int max_prefetch = 64;          ///< cap of the adaptive prefetch
  size_t max_batch = 64;          ///< most results per CompleteTasks call
  double linger_seconds = 0.005;  ///< longest wait of a result for others to share its call
};

/// A task handed to an exploring thread.
struct StartedTask {
  v1::Task task;                               ///< what to explore
  std::shared_ptr<std::atomic<bool>> abandon;  ///< set when the coordinator revokes the lease
};

/// The worker's local queue and outbox. Every lease it was given is held until its result is
/// delivered, it is revoked, or it is given up (then it expires at the coordinator).
class TaskPipeline {
 public:
  explicit TaskPipeline(PipelineOptions options);

  /// Reserves the tasks to ask for now: the target minus queued, running and already
  /// reserved ones, at most max (0 while stopping). Every reservation ends with Received().
  uint32_t Reserve(uint32_t max = 256);
  /// Tasks granted for a reservation of `reserved` (possibly fewer, or none after a failed call).
  /// While stopping they are returned at once: they go to the outbox unstarted.
  void Received(uint32_t reserved, std::vector<v1::Task> tasks);
  /// Blocks until the leaser should ask for tasks: some are missing and no completion (which asks
  /// for them itself) is waiting or under way. False once stopping.
  bool WaitToLease();

  /// Blocks for the next task to explore; nullopt once stopping.
  std::optional<StartedTask> Next();
  /// A started task ended after `seconds`: its result, or nullopt when abandoned or failed (the
  /// lease is dropped; the coordinator expires it unless it revoked it already).
  void Finished(uint64_t lease_id, std::optional<v1::TaskResult> result, double seconds);

  /// Blocks until results wait (takes up to max_batch of them) or the drain is complete (false).
  /// Results linger up to linger_seconds for more to join them, unless the batch is full, a
  /// thread may soon lack a task (fewer queued than threads), the coordinator had fewer tasks than
  /// asked for at the last call (others may be waiting for these boxes), or the drain began.
  bool TakeResults(std::vector<v1::TaskResult>* batch);
  /// The batch taken last was delivered (or given up) after rtt_seconds; its leases are released.
  /// coordinator_linger_seconds: the linger the coordinator asked for in its reply (0: none);
  /// results then wait up to the longer of it and linger_seconds.
  void Delivered(double rtt_seconds, double coordinator_linger_seconds = 0);
  /// The linger in force: linger_seconds or the coordinator's longer one.
  double linger_seconds();

  /// Every lease held: queued, running, waiting in the outbox or being delivered.
  std::vector<uint64_t> Held();
  /// Tasks running now.
  int busy();
  /// Revoked leases: running tasks are told to abandon, queued and unsent ones are dropped.
  void Revoke(const std::vector<uint64_t>& lease_ids);

  /// Starts the drain: no more tasks are started or asked for; queued ones are returned.
  void Stop();
  /// True once stopped and every lease is delivered or given up.
  bool drained();
  /// Tasks held at the target: one per thread plus the prefetch (adaptive: enough to cover two
  /// round trips and the linger at the measured task rate, at least one).
  int Target();

 private:
  int TargetLocked() const;
  double LingerLocked() const;
  int DeficitLocked() const;
  bool DrainedLocked() const;
  bool MayLingerLocked() const;
  void ReturnLocked(const v1::Task& task);

  const PipelineOptions options_;
  std::mutex mutex_;
  std::condition_variable tasks_cv_;    // queue_ gained a task, or stopping
  std::condition_variable results_cv_;  // outbox_ gained a result, or the drain progressed
  std::condition_variable lease_cv_;    // the deficit may have grown
  std::deque<v1::Task> queue_;
  std::map<uint64_t, std::shared_ptr<std::atomic<bool>>> running_;
  std::vector<v1::TaskResult> outbox_;
  std::vector<uint64_t> in_flight_;  // leases of the batch being delivered
  bool delivering_ = false;
  bool starved_ = true;  // the last call granted fewer tasks than asked for (or none was made)
  std::chrono::steady_clock::time_point oldest_result_;  // when the outbox became non-empty
  int reserved_ = 0;
  bool stopping_ = false;
  double task_seconds_ = 0;  // moving averages (0: nothing measured yet)
  double rtt_seconds_ = 0;
  double coordinator_linger_ = 0;  // seconds, from the last reply
};

}  // namespace cuik
