// The coordinator's record of one job, shared by the files that implement JobManager. Guarded
// by JobManager's mutex.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "server/atlas_job.h"
#include "server/job_manager.h"
#include "server/plan_job.h"
#include "worldgeo/world_collision_test.h"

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
  /// Atlas and planning jobs of a world with collisions: its files (SHA-256 -> bytes, served to
  /// workers) and its collision test on ready's prepared points (null: none).
  std::map<std::string, std::string> world_files;
  std::unique_ptr<worldgeo::WorldCollisionTest> collisions;
  std::unique_ptr<JobSearch> search;                   ///< solve jobs: frontier, leases, solutions
  std::unique_ptr<AtlasJob> atlas;                     ///< atlas jobs: the atlas and its round
  v1::AtlasSpec atlas_spec;                            ///< atlas jobs: what was asked
  std::string atlas_text;                  ///< restored finished atlas jobs: the stored atlas
  std::unique_ptr<PlanJob> plan;           ///< planning jobs: the attempts and their outcomes
  v1::PlanSpec plan_spec;                  ///< planning jobs: what was asked
  v1::JobStatistics stored_statistics;     ///< restored jobs: the counters in the store
  LeaseClock::time_point started = LeaseClock::now();  ///< when this incarnation began
  double wall_offset = 0;                              ///< wall seconds from before a restart
  /// Watchers see durable results only: (ticket of a completion write that added solutions,
  /// solutions after it), in ticket order, for writes not yet seen durable.
  std::deque<std::pair<uint64_t, size_t>> solution_tickets;
  size_t durable_solutions = 0;  ///< solutions known durable
  uint64_t done_ticket = 0;      ///< the write that made the state final (0: restored or not final)

  /// The collision test as a filter of prepared points (empty: none). Borrows this job.
  atlas::PointFilter CollisionFilter() const {
    return collisions ? collisions->Filter(ready->prepared.map) : atlas::PointFilter{};
  }
  /// Leases out with workers.
  size_t leased() const {
    return search ? search->leased() : atlas ? atlas->leased() : plan ? plan->leased() : 0;
  }
  /// True when a task can be leased now.
  bool HasWork() const {
    return search ? search->pending() > 0 : atlas ? atlas->HasWork() : plan && plan->HasWork();
  }
  /// True when the work is complete.
  bool WorkFinished() const {
    return search ? search->Finished() : atlas ? atlas->Finished() : plan && plan->Finished();
  }
  /// Drops every lease and pending piece of work; the dropped lease ids.
  std::vector<uint64_t> ClearWork() {
    return search ? search->Clear() : atlas ? atlas->Clear() : plan ? plan->Clear() : std::vector<uint64_t>{};
  }
  /// Extends one of its leases; false if it is not active.
  bool ExtendLease(uint64_t lease_id, LeaseClock::time_point deadline) {
    return search ? search->Extend(lease_id, deadline)
           : atlas ? atlas->Extend(lease_id, deadline)
                   : plan && plan->Extend(lease_id, deadline);
  }
  /// Returns expired leases to the pending work; their ids.
  std::vector<uint64_t> ExpireLeases(LeaseClock::time_point now) {
    return search ? search->ExpireLeases(now)
           : atlas ? atlas->ExpireLeases(now)
                   : plan ? plan->ExpireLeases(now) : std::vector<uint64_t>{};
  }
  /// Succeeded, failed or cancelled.
  bool Done() const { return state >= v1::JOB_STATE_SUCCEEDED; }
  /// Wall seconds of the job, over restarts.
  double Wall() const {
    return wall_offset + std::chrono::duration<double>(LeaseClock::now() - started).count();
  }
};

}  // namespace cuik
