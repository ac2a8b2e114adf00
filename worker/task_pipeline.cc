#include "worker/task_pipeline.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace cuik {
namespace {

// Weight of the newest sample in the moving averages of task time and round trip.
constexpr double kAverageWeight = 0.2;

void Average(double* mean, double sample) {
  *mean = *mean <= 0 ? sample : (1 - kAverageWeight) * *mean + kAverageWeight * sample;
}

}  // namespace

TaskPipeline::TaskPipeline(PipelineOptions options) : options_(options) {}

int TaskPipeline::TargetLocked() const {
  const int threads = std::max(1, options_.threads);
  if (options_.prefetch >= 0) return threads + options_.prefetch;
  if (task_seconds_ <= 0 || rtt_seconds_ <= 0) return threads + 1;
  // A result lingers, then waits for the delivery under way before its own goes out: two round
  // trips and the linger, during which every thread keeps finishing tasks at the measured rate.
  const double finished_per_delivery =
      threads * (2 * rtt_seconds_ + LingerLocked()) / task_seconds_;
  const double extra =
      std::min<double>(options_.max_prefetch, 1 + std::ceil(finished_per_delivery));
  return threads + std::max(1, static_cast<int>(extra));
}

double TaskPipeline::LingerLocked() const {
  return std::max(options_.linger_seconds, coordinator_linger_);
}

double TaskPipeline::linger_seconds() {
  std::lock_guard lock(mutex_);
  return LingerLocked();
}

int TaskPipeline::Target() {
  std::lock_guard lock(mutex_);
  return TargetLocked();
}

int TaskPipeline::DeficitLocked() const {
  return TargetLocked() - static_cast<int>(queue_.size() + running_.size()) - reserved_;
}

bool TaskPipeline::DrainedLocked() const {
  return stopping_ && queue_.empty() && running_.empty() && outbox_.empty() && !delivering_ &&
         reserved_ == 0;
}

bool TaskPipeline::drained() {
  std::lock_guard lock(mutex_);
  return DrainedLocked();
}

uint32_t TaskPipeline::Reserve(uint32_t max) {
  std::lock_guard lock(mutex_);
  if (stopping_) return 0;
  const uint32_t n = std::min<uint32_t>(max, static_cast<uint32_t>(std::max(0, DeficitLocked())));
  reserved_ += static_cast<int>(n);
  return n;
}

void TaskPipeline::ReturnLocked(const v1::Task& task) {
  // The unstarted root comes back as the only unfinished box of an empty task: the coordinator
  // puts it back on the frontier at once instead of waiting for the lease to expire.
  v1::TaskResult& r = outbox_.emplace_back();
  r.set_lease_id(task.lease_id());
  r.set_job_id(task.job_id());
  *r.add_unfinished() = task.root();
  r.mutable_counters();
}

void TaskPipeline::Received(uint32_t reserved, std::vector<v1::Task> tasks) {
  {
    std::lock_guard lock(mutex_);
    reserved_ -= static_cast<int>(reserved);
    if (reserved > 0) starved_ = tasks.size() < reserved;
    for (v1::Task& t : tasks) {
      if (stopping_)
        ReturnLocked(t);
      else
        queue_.push_back(std::move(t));
    }
  }
  tasks_cv_.notify_all();
  results_cv_.notify_all();
  lease_cv_.notify_all();
}

bool TaskPipeline::WaitToLease() {
  std::unique_lock lock(mutex_);
  lease_cv_.wait(
      lock, [&] { return stopping_ || (DeficitLocked() > 0 && outbox_.empty() && !delivering_); });
  return !stopping_;
}

std::optional<StartedTask> TaskPipeline::Next() {
  std::unique_lock lock(mutex_);
  tasks_cv_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
  if (stopping_) return std::nullopt;
  StartedTask started{std::move(queue_.front()), std::make_shared<std::atomic<bool>>(false)};
  queue_.pop_front();
  running_[started.task.lease_id()] = started.abandon;
  // A lingering batch must go once a thread may lack a task (wake-ups are costly: only then).
  const bool low = queue_.size() < static_cast<size_t>(std::max(1, options_.threads));
  lock.unlock();
  if (low) results_cv_.notify_all();
  return started;
}

void TaskPipeline::Finished(uint64_t lease_id, std::optional<v1::TaskResult> result,
                            double seconds) {
  bool wake_sender = true;
  {
    std::lock_guard lock(mutex_);
    running_.erase(lease_id);
    if (result) {
      if (result->counters().boxes_processed() > 0) Average(&task_seconds_, seconds);
      if (outbox_.empty()) oldest_result_ = std::chrono::steady_clock::now();
      outbox_.push_back(std::move(*result));
      // A lingering sender needs waking only when its batch is complete, or for the first result.
      wake_sender = outbox_.size() == 1 || outbox_.size() >= options_.max_batch || stopping_;
    }
  }
  if (wake_sender) results_cv_.notify_all();
  // A result in the outbox will ask for tasks itself; only a task that ended without one may
  // leave a deficit for the leaser.
  if (!result) lease_cv_.notify_all();
}

bool TaskPipeline::MayLingerLocked() const {
  return !stopping_ && !starved_ && outbox_.size() < options_.max_batch &&
         queue_.size() >= static_cast<size_t>(std::max(1, options_.threads));
}

bool TaskPipeline::TakeResults(std::vector<v1::TaskResult>* batch) {
  std::unique_lock lock(mutex_);
  const auto linger = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(LingerLocked()));
  do {
    results_cv_.wait(lock, [&] { return !outbox_.empty() || DrainedLocked(); });
    if (outbox_.empty()) return false;
    results_cv_.wait_until(lock, oldest_result_ + linger,
                           [&] { return !MayLingerLocked() || outbox_.empty(); });
  } while (outbox_.empty());  // revoked meanwhile
  const size_t n = std::min(outbox_.size(), std::max<size_t>(options_.max_batch, 1));
  batch->assign(std::make_move_iterator(outbox_.begin()),
                std::make_move_iterator(outbox_.begin() + n));
  outbox_.erase(outbox_.begin(), outbox_.begin() + n);
  in_flight_.clear();
  for (const v1::TaskResult& r : *batch) in_flight_.push_back(r.lease_id());
  delivering_ = true;
  return true;
}

void TaskPipeline::Delivered(double rtt_seconds, double coordinator_linger_seconds) {
  {
    std::lock_guard lock(mutex_);
    coordinator_linger_ = std::clamp(coordinator_linger_seconds, 0.0, 0.25);
    in_flight_.clear();
    delivering_ = false;
    Average(&rtt_seconds_, rtt_seconds);
  }
  results_cv_.notify_all();
  lease_cv_.notify_all();
}

std::vector<uint64_t> TaskPipeline::Held() {
  std::lock_guard lock(mutex_);
  std::vector<uint64_t> ids(in_flight_);
  for (const v1::Task& t : queue_) ids.push_back(t.lease_id());
  for (const auto& [id, flag] : running_) ids.push_back(id);
  for (const v1::TaskResult& r : outbox_) ids.push_back(r.lease_id());
  return ids;
}

int TaskPipeline::busy() {
  std::lock_guard lock(mutex_);
  return static_cast<int>(running_.size());
}

void TaskPipeline::Revoke(const std::vector<uint64_t>& lease_ids) {
  {
    std::lock_guard lock(mutex_);
    const std::set<uint64_t> revoked(lease_ids.begin(), lease_ids.end());
    for (const auto& [id, flag] : running_)
      if (revoked.count(id)) flag->store(true);
    std::erase_if(queue_, [&](const v1::Task& t) { return revoked.count(t.lease_id()) > 0; });
    std::erase_if(outbox_,
                  [&](const v1::TaskResult& r) { return revoked.count(r.lease_id()) > 0; });
  }
  results_cv_.notify_all();
  lease_cv_.notify_all();
}

void TaskPipeline::Stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
    for (const v1::Task& t : queue_) ReturnLocked(t);
    queue_.clear();
  }
  tasks_cv_.notify_all();
  results_cv_.notify_all();
  lease_cv_.notify_all();
}

}  // namespace cuik
