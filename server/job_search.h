// One job's branch-and-prune state as the coordinator holds it: the frontier of pending boxes in
// [SEARCH] order, the boxes leased to workers with their deadlines, the committed solutions and
// the counters. Pure bookkeeping: no threads, no network, no storage (JobManager adds those).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "proto/solution_run.h"
#include "server/lease_frontier.h"
#include "server/lease_table.h"
#include "server/solution_log.h"
#include "solve/solve_result.h"

namespace cuik {

/// A box out with a worker.
struct Lease {
  uint64_t id = 0;                 ///< unique within the coordinator
  SearchNode node;                 ///< the task's root
  LeaseClock::time_point deadline; ///< back to the frontier after this
  std::string worker;              ///< who holds it
};

/// What a worker reports for one lease.
struct TaskOutcome {
  SolutionRun solutions;               ///< found in the subtree, encoded
  std::vector<SearchNode> unfinished;  ///< left when the budget ran out
  SolveStatistics counters;            ///< work done in the subtree
};

/// The search tree of one job. Not thread-safe: JobManager serialises access.
class JobSearch {
 public:
  /// order and criterion as for Frontier; n_solutions as the N_SOLUTIONS parameter (0 = all).
  JobSearch(SearchOrder order, std::function<double(const Box&)> criterion, int n_solutions);

  /// Adds a pending box (the root at submission, or boxes restored from the store).
  void AddPending(SearchNode node);
  /// Re-adds committed solutions restored from the store (after those restored before).
  void RestoreSolutions(const SolutionRun& solutions) { solutions_.Append(solutions); }
  /// Restores the counters saved in the store.
  void RestoreStatistics(const SolveStatistics& statistics) { statistics_ = statistics; }
  /// Restores the lease counters saved in the store.
  void RestoreLeaseCounters(uint64_t expired, uint64_t duplicates) {
    leases_expired_ = expired;
    duplicate_completions_ = duplicates;
  }
  /// Leases the first pending box in search order to worker until deadline (with steal, for a
  /// worker that holds nothing, the last in a depth-first search: see LeaseFrontier); nullopt if
  /// none.
  std::optional<Lease> LeaseNext(uint64_t lease_id, const std::string& worker, LeaseClock::time_point deadline,
                                 bool steal = false);
  /// Applies a completion. False (and no change) when lease_id is not an active lease: a late or
  /// duplicate completion.
  bool Complete(uint64_t lease_id, TaskOutcome outcome);
  /// Extends an active lease; false if it is not active.
  bool Extend(uint64_t lease_id, LeaseClock::time_point deadline);
  /// Returns every lease past its deadline to the frontier; the expired lease ids.
  std::vector<uint64_t> ExpireLeases(LeaseClock::time_point now);
  /// Drops every lease and pending box (cancellation); the dropped lease ids.
  std::vector<uint64_t> Clear();

  /// True when nothing is pending or leased, or N_SOLUTIONS solutions are committed.
  bool Finished() const;
  /// Pending boxes.
  size_t pending() const { return frontier_.size(); }
  /// Boxes out with workers.
  size_t leased() const { return leases_.size(); }
  /// Solutions in commit order.
  const SolutionLog& solutions() const { return solutions_; }
  /// Counters summed over accepted completions (plus expiries and duplicates).
  const SolveStatistics& statistics() const { return statistics_; }
  /// Share of the initial volume still pending or leased.
  double remaining_fraction() const;
  /// Leases that expired and duplicate completions dropped.
  uint64_t leases_expired() const { return leases_expired_; }
  uint64_t duplicate_completions() const { return duplicate_completions_; }
  /// The active lease with that id, or nullptr.
  const Lease* FindLease(uint64_t lease_id) const;

 private:
  void Accumulate(const SolveStatistics& c);

  LeaseFrontier frontier_;
  int n_solutions_;
  LeaseTable<Lease> leases_;
  double leased_fraction_ = 0;
  SolutionLog solutions_;
  SolveStatistics statistics_;
  uint64_t leases_expired_ = 0;
  uint64_t duplicate_completions_ = 0;
};

}  // namespace cuik
