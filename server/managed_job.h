// The coordinator's record of one job, shared by the files that implement JobManager. Guarded
// by JobManager's mutex.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <utility>

#include "server/job_manager.h"

namespace cuik {

struct JobManager::Job {
  std::string id;                                      ///< job id
  v1::JobKind kind = v1::JOB_KIND_SOLVE;               ///< what it runs
  v1::JobState state = v1::JOB_STATE_QUEUED;           ///< its state in memory
  std::string owner;                                   ///< token subject of the submitter
  int priority = 0;                                    ///< scheduling priority
  double submitted = 0;                                ///< unix time
  std::string message;                                 ///< failure reason or note
  v1::Problem problem;                                 ///< the texts, as submitted
  std::string hash;                                    ///< ProblemHash(problem)
  std::unique_ptr<ReadyProblem> ready;                 ///< parsed and prepared (null: failed)
  std::unique_ptr<JobSearch> search;                   ///< frontier, leases, solutions
  LeaseClock::time_point started = LeaseClock::now();  ///< when this incarnation began
  double wall_offset = 0;                              ///< wall seconds from before a restart
  /// Watchers see durable results only: (ticket of a completion write that added solutions,
  /// solutions after it), in ticket order, for writes not yet seen durable.
  std::deque<std::pair<uint64_t, size_t>> solution_tickets;
  size_t durable_solutions = 0;  ///< solutions known durable
  uint64_t done_ticket = 0;      ///< the write that made the state final (0: restored or not final)

  /// Succeeded, failed or cancelled.
  bool Done() const { return state >= v1::JOB_STATE_SUCCEEDED; }
  /// Wall seconds of the job, over restarts.
  double Wall() const {
    return wall_offset + std::chrono::duration<double>(LeaseClock::now() - started).count();
  }
};

}  // namespace cuik
