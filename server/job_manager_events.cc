// JobManager's read side: the event feed watchers follow (durable results only) and the
// counters behind `cuik jobs --stats` and the metrics.
#include <algorithm>

#include "proto/convert.h"
#include "proto/solution_run.h"
#include "server/job_manager.h"
#include "server/managed_job.h"

namespace cuik {

namespace {
// How long a batched feed waits after the first new solution for others to join its message.
constexpr auto kCoalesceWindow = std::chrono::milliseconds(20);
}  // namespace

void JobManager::NextEvents(const std::string& id, WatchCursor& cursor, double timeout_s,
                            std::vector<v1::JobEvent>* out) {
  constexpr size_t kMaxSolutionsPerCall = 2000;
  // Events are appended: counts and tests below are of this call's events only, so a caller that
  // keeps one vector across calls (as tests do) still gets every solution and the final event.
  const size_t first = out->size();
  auto added = [&] { return out->size() - first; };
  std::unique_lock lock(mutex_);
  const auto period =
      std::chrono::duration_cast<LeaseClock::duration>(std::chrono::duration<double>(timeout_s));
  auto now_due = [&] { return LeaseClock::now() - cursor.last_progress >= period; };
  auto collect = [&]() {
    Job& job = FindJob(id);
    if (!cursor.accepted_sent) {
      *out->emplace_back().mutable_accepted() = InfoOf(job, false);
      cursor.accepted_sent = true;
    }
    // Not `search ? search->solutions() : SolutionLog{}`: that conditional is a prvalue, a copy
    // of every solution on each wake-up (quadratic in solutions, under the lock).
    static const SolutionLog kNone;
    const SolutionLog& sols = job.search ? job.search->solutions() : kNone;
    const uint64_t durable = log_.durable_ticket();
    const size_t visible = VisibleSolutions(job, durable);
    if (cursor.batch_solutions) {
      // Joins the batch collected just before (coalescing), if it is the last event.
      v1::SolutionBatch* batch =
          added() > 0 && out->back().has_solutions() ? out->back().mutable_solutions() : nullptr;
      auto held = [&]() -> size_t {
        return cursor.packed_solutions ? batch->packed_count() : static_cast<size_t>(batch->solutions_size());
      };
      while (cursor.next_solution < visible && (!batch || held() < kMaxSolutionsPerCall)) {
        if (!batch) {
          batch = out->emplace_back().mutable_solutions();
          if (cursor.packed_solutions) batch->set_first_sequence(cursor.next_solution);
        }
        if (cursor.packed_solutions) {
          // The stored bytes as they are, as many as the batch takes in one copy.
          const size_t to = std::min<size_t>(visible, cursor.next_solution + kMaxSolutionsPerCall - held());
          sols.CopyEncoded(cursor.next_solution, to, batch->mutable_packed());
          batch->set_packed_count(batch->packed_count() + static_cast<uint32_t>(to - cursor.next_solution));
          cursor.next_solution = to;
        } else {
          FillSolution(sols.at(cursor.next_solution), cursor.next_solution, batch->add_solutions());
          ++cursor.next_solution;
        }
      }
    } else {
      while (cursor.next_solution < visible && added() < kMaxSolutionsPerCall) {
        FillSolution(sols.at(cursor.next_solution), cursor.next_solution, out->emplace_back().mutable_solution());
        ++cursor.next_solution;
      }
    }
    if (job.Done() && job.done_ticket <= durable && cursor.next_solution >= visible &&
        !cursor.finished_sent) {
      *out->emplace_back().mutable_finished() = InfoOf(job, false);
      cursor.finished_sent = true;
    } else if (added() > 0 && now_due()) {
      // A job that keeps finding solutions still owes its watchers periodic progress.
      *out->emplace_back().mutable_progress() = InfoOf(job, false).statistics();
      cursor.last_progress = LeaseClock::now();
    }
  };
  const auto deadline = LeaseClock::now() + std::chrono::duration_cast<LeaseClock::duration>(
                                                std::chrono::duration<double>(timeout_s));
  collect();
  while (added() == 0 && !shutting_down_) {
    if (changed_.wait_until(lock, deadline) == std::cv_status::timeout) {
      *out->emplace_back().mutable_progress() = InfoOf(FindJob(id), false).statistics();
      cursor.last_progress = LeaseClock::now();
      return;
    }
    collect();
  }
  if (cursor.batch_solutions && !cursor.finished_sent && added() > 0 &&
      out->back().has_solutions() && !shutting_down_) {
    // Without waking on each commit (not changed_): more solutions join. finished_ ends the
    // window early once the job is over, so its final event does not sit out the rest of it.
    const auto until = LeaseClock::now() + kCoalesceWindow;
    finished_.wait_until(lock, until, [&] { return shutting_down_ || FindJob(id).Done(); });
    collect();
  }
}

size_t JobManager::VisibleSolutions(Job& job, uint64_t durable_ticket) {
  while (!job.solution_tickets.empty() && job.solution_tickets.front().first <= durable_ticket) {
    job.durable_solutions = job.solution_tickets.front().second;
    job.solution_tickets.pop_front();
  }
  return job.durable_solutions;
}

std::vector<v1::WorkerInfo> JobManager::Workers() {
  std::lock_guard lock(mutex_);
  std::vector<v1::WorkerInfo> out;
  const auto now = LeaseClock::now();
  for (const auto& [id, w] : workers_) {
    v1::WorkerInfo& info = out.emplace_back();
    info.set_worker_id(id);
    info.set_tasks_leased(w.tasks_leased);
    info.set_tasks_completed(w.tasks_completed);
    info.set_tasks_rejected(w.tasks_rejected);
    info.set_leases_expired(w.leases_expired);
    info.set_boxes_processed(w.boxes);
    const double alive = std::chrono::duration<double>(w.last_seen - w.first_seen).count();
    info.set_boxes_per_second(alive > 0 ? w.boxes / alive : 0.0);
    info.set_seconds_since_seen(std::chrono::duration<double>(now - w.last_seen).count());
    info.set_threads(w.threads);
    info.set_busy_threads(w.busy_threads);
  }
  return out;
}

ManagerCounters JobManager::counters() {
  std::lock_guard lock(mutex_);
  ManagerCounters c = counters_;
  const CommitCounters log = log_.counters();
  c.store_commits = log.transactions;
  c.store_writes = log.writes;
  return c;
}

}  // namespace cuik
