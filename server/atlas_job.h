// One atlas job's state as the coordinator holds it: the atlas and its continuation
// (common/atlas/atlas_continuation.h), the round of expansions in flight cut into tasks, the
// tasks leased to workers with their deadlines, and the results received so far. A round is
// applied only when all its results are in, in the round's order, so the atlas does not depend on
// the number of workers or on timing. Pure bookkeeping like JobSearch: no threads, no network, no
// storage (JobManager adds those; it stores each applied round, and a restart replays them).
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atlas/atlas_continuation.h"
#include "atlas/manifold.h"
#include "cuik/v1/work.pb.h"
#include "problem/problem_texts.h"
#include "server/job_search.h"

namespace cuik {

/// A task of an atlas job out with a worker: some expansions of the current round.
struct AtlasLease {
  uint64_t id = 0;                  ///< lease id
  std::vector<uint32_t> indices;    ///< positions in the round
  LeaseClock::time_point deadline;  ///< back to the pending tasks after this
  std::string worker;               ///< who holds it
};

/// The atlas of one job. Not thread-safe: JobManager serialises access.
class AtlasJob {
 public:
  /// Starts the atlas at start (prepared-system coordinates) with the problem's parameters.
  /// batch: expansions per round (0: 16); dimension: k (0: N_DOF or the kernel's dimension at
  /// start). valid: the world's collision test (empty: none), applied to the start, to branch
  /// charts and to workers' new charts as the local atlas applies it. Throws
  /// std::invalid_argument when no chart can be built at start. Keeps a reference to ready,
  /// which must outlive it.
  AtlasJob(const ReadyProblem& ready, const std::vector<double>& start, uint32_t batch, uint32_t dimension,
           uint64_t seed, atlas::PointFilter valid = {});

  /// Leases the next task (starting a round when none is in flight); nullopt when there is none.
  std::optional<AtlasLease> LeaseNext(uint64_t lease_id, const std::string& worker, LeaseClock::time_point deadline);
  /// Fills the wire task of a lease (expansions and k).
  void DescribeTask(const AtlasLease& lease, v1::Task* task) const;
  /// Result of Complete.
  enum class Completion { kDropped, kMalformed, kAccepted, kRoundApplied };
  /// Applies a task result. kDropped: not an active lease (late or duplicate); kMalformed: the
  /// outcomes do not match the lease or are not valid charts (the lease stays, and expires);
  /// kRoundApplied: it completed the round, which is now in the atlas (see last_round()). No
  /// outcomes at all: the worker returns the task unstarted (drain); it is leased again.
  Completion Complete(uint64_t lease_id, const google::protobuf::RepeatedPtrField<v1::ExpansionOutcome>& outcomes);
  /// The outcomes of the round applied last, in round order (what the store keeps).
  const std::vector<v1::ExpansionOutcome>& last_round() const { return last_round_; }
  /// Re-applies a stored round (restart): it must be the next round of the continuation.
  /// Throws std::runtime_error when it does not fit.
  void ReplayRound(const std::vector<v1::ExpansionOutcome>& outcomes);
  /// Extends an active lease; false if it is not active.
  bool Extend(uint64_t lease_id, LeaseClock::time_point deadline);
  /// Returns expired leases' expansions to the pending tasks; the expired lease ids.
  std::vector<uint64_t> ExpireLeases(LeaseClock::time_point now);
  /// Drops every lease and the round in flight (cancellation); the dropped lease ids.
  std::vector<uint64_t> Clear();

  /// True when the atlas is complete (or cleared) and nothing is in flight.
  bool Finished() const;
  /// True when a task can be leased now.
  bool HasWork() const;
  /// Tasks out with workers.
  size_t leased() const { return leases_.size(); }
  /// The atlas so far.
  const atlas::Atlas& atlas() const { return continuation_->atlas(); }
  /// Counters of the continuation.
  const atlas::AtlasStatistics& stats() const { return continuation_->stats(); }
  /// Rounds applied.
  uint64_t rounds() const { return rounds_; }
  /// Leases that expired, completions dropped.
  uint64_t leases_expired() const { return leases_expired_; }
  uint64_t duplicate_completions() const { return duplicate_completions_; }
  /// Names of the coordinates (the prepared system's variables).
  std::vector<std::string> VariableNames() const;

 private:
  static constexpr uint32_t kExpansionsPerTask = 4;
  void StartRound();
  bool ValidChart(const atlas::ChartFrame& frame) const;
  void ApplyRound();

  const ReadyProblem& ready_;
  std::unique_ptr<atlas::ManifoldEquations> equations_;
  atlas::AtlasOptions options_;
  uint32_t batch_;
  std::unique_ptr<atlas::AtlasContinuation> continuation_;
  std::vector<atlas::ExpansionRequest> round_;
  std::vector<std::optional<v1::ExpansionOutcome>> results_;
  std::deque<std::vector<uint32_t>> pending_;  // tasks of the round not leased
  LeaseTable<AtlasLease> leases_;
  std::vector<v1::ExpansionOutcome> last_round_;
  uint64_t rounds_ = 0;
  uint64_t leases_expired_ = 0;
  uint64_t duplicate_completions_ = 0;
  bool cleared_ = false;
};

}  // namespace cuik
