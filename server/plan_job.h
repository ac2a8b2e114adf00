// One planning job's state as the coordinator holds it: the attempts (one seed each) not yet
// leased, those out with workers, and every attempt's outcome. The job's result is the path of the
// lowest seed that succeeded, once every attempt has an outcome, so it does not depend on the
// number of workers or on timing (each attempt is a deterministic function of its seed). Pure
// bookkeeping like JobSearch; JobManager stores each outcome as a job record.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "atlas/chart_expansion.h"
#include "atlas/manifold.h"
#include "cuik/v1/jobs.pb.h"
#include "cuik/v1/work.pb.h"
#include "problem/problem_texts.h"
#include "server/job_search.h"

namespace cuik {

/// The attempts of one planning job. Not thread-safe: JobManager serialises access.
class PlanJob {
 public:
  /// Checks the spec against the prepared problem (planner known, start and goal of the right
  /// size and on the manifold, collision free under valid and, with avoid_singularities, at
  /// least the margin from the forward-singularity locus); throws std::invalid_argument.
  /// valid: the world's collision test (empty: none), applied to every point of a returned path
  /// together with the margin. Scalar and matrix (JOINTS) systems alike.
  /// Keeps no reference to ready.
  PlanJob(const ReadyProblem& ready, const v1::PlanSpec& spec, uint64_t seed, atlas::PointFilter valid = {});

  /// Leases the next attempt; nullopt when none is left to lease.
  std::optional<uint64_t> LeaseNext(uint64_t lease_id, LeaseClock::time_point deadline);
  /// Fills the wire task of a lease.
  void DescribeTask(uint64_t lease_id, v1::Task* task) const;
  /// Result of Complete.
  enum class Completion { kDropped, kMalformed, kAccepted };
  /// Records an attempt's outcome. kDropped: not an active lease; kMalformed: the seed does not
  /// match, a solved path is off the manifold, collides, breaks the singularity margin or does
  /// not join start and goal, or its tree or atlas text is malformed (the lease stays and expires). No outcome at all (an unset `plan`): returned unstarted by a draining
  /// worker, leased again.
  Completion Complete(uint64_t lease_id, const v1::TaskResult& result);
  /// Re-records a stored outcome (restart).
  void Restore(const v1::PlanOutcome& outcome);
  /// Extends an active lease; false if it is not active.
  bool Extend(uint64_t lease_id, LeaseClock::time_point deadline);
  /// Returns expired leases' attempts to the queue; the expired lease ids.
  std::vector<uint64_t> ExpireLeases(LeaseClock::time_point now);
  /// Drops every lease and attempt (cancellation); the dropped lease ids.
  std::vector<uint64_t> Clear();

  /// True when every attempt has an outcome (or the job was cleared).
  bool Finished() const;
  /// True when an attempt can be leased now.
  bool HasWork() const { return !cleared_ && !queue_.empty(); }
  /// Attempts out with workers.
  size_t leased() const { return leases_.size(); }
  /// Attempts with an outcome, and of those the solved ones.
  size_t done() const { return outcomes_.size(); }
  size_t solved() const;
  /// The outcome recorded for seed (null: none), as kept: only the result attempt's (see
  /// Result) has its tree and atlas text.
  const v1::PlanOutcome* Outcome(uint64_t seed) const;
  /// The job's result: the outcome of the lowest solved seed; when no attempt solved the query,
  /// once the job is finished, the first seed's unsolved outcome with its tree and atlas (what
  /// the local command writes for that seed). nullopt before then, or if that outcome is missing
  /// (the job was cancelled first).
  std::optional<v1::PlanOutcome> Result() const;
  /// Leases that expired, completions dropped.
  uint64_t leases_expired() const { return leases_expired_; }
  uint64_t duplicate_completions() const { return duplicate_completions_; }

 private:
  struct Out {
    uint64_t seed = 0;
    LeaseClock::time_point deadline;
  };
  bool ValidPath(const v1::PlanOutcome& outcome) const;
  void Record(const v1::PlanOutcome& outcome);
  uint64_t ResultSeed() const;  // the lowest solved seed, else first_seed_
  void AddSingularMargin(const System& system);

  std::unique_ptr<atlas::ManifoldEquations> equations_;
  double epsilon_ = 1e-6;
  atlas::PointFilter valid_;
  v1::PlanSpec spec_;
  uint32_t dimension_ = 0;
  uint64_t first_seed_ = 0;     // the spec's seed: the attempts are first_seed_, first_seed_ + 1, ...
  std::deque<uint64_t> queue_;  // seeds not leased, lowest first
  LeaseTable<Out> leases_;
  std::map<uint64_t, v1::PlanOutcome> outcomes_;  // by seed
  uint64_t leases_expired_ = 0;
  uint64_t duplicate_completions_ = 0;
  bool cleared_ = false;
};

}  // namespace cuik
