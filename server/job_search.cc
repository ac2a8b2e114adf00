#include "server/job_search.h"

#include <cmath>

#include "server/lease_table.h"

namespace cuik {

JobSearch::JobSearch(SearchOrder order, std::function<double(const Box&)> criterion, int n_solutions)
    : frontier_(order, std::move(criterion)), n_solutions_(n_solutions) {}

void JobSearch::AddPending(SearchNode node) { frontier_.Push(std::move(node)); }

std::optional<Lease> JobSearch::LeaseNext(uint64_t lease_id, const std::string& worker,
                                          LeaseClock::time_point deadline, bool steal) {
  if (frontier_.empty() || Finished()) return std::nullopt;
  Lease lease{lease_id, frontier_.Pop(steal), deadline, worker};
  leased_fraction_ += lease.node.volume_share();
  leases_.Add(lease_id, lease);
  return lease;
}

bool JobSearch::Complete(uint64_t lease_id, TaskOutcome outcome) {
  auto it = leases_.find(lease_id);
  if (it == leases_.end()) {
    ++duplicate_completions_;
    return false;
  }
  leased_fraction_ -= it->second.node.volume_share();
  leases_.erase(it);
  if (leases_.empty()) leased_fraction_ = 0;
  for (SearchNode& n : outcome.unfinished) frontier_.Push(std::move(n));
  solutions_.Append(std::move(outcome.solutions));
  Accumulate(outcome.counters);
  return true;
}

bool JobSearch::Extend(uint64_t lease_id, LeaseClock::time_point deadline) {
  return leases_.Extend(lease_id, deadline);
}

std::vector<uint64_t> JobSearch::ExpireLeases(LeaseClock::time_point now) {
  std::vector<uint64_t> expired = leases_.Expire(now, [this](Lease& lease) {
    leased_fraction_ -= lease.node.volume_share();
    frontier_.Push(std::move(lease.node));
  });
  leases_expired_ += expired.size();
  if (leases_.empty()) leased_fraction_ = 0;
  return expired;
}

std::vector<uint64_t> JobSearch::Clear() {
  std::vector<uint64_t> dropped = leases_.Clear();
  leased_fraction_ = 0;
  frontier_.Clear();
  return dropped;
}

bool JobSearch::Finished() const {
  if (n_solutions_ > 0 && solutions_.size() >= static_cast<size_t>(n_solutions_)) return true;
  return frontier_.empty() && leases_.empty();
}

double JobSearch::remaining_fraction() const { return frontier_.pending_fraction() + leased_fraction_; }

const Lease* JobSearch::FindLease(uint64_t lease_id) const {
  auto it = leases_.find(lease_id);
  return it == leases_.end() ? nullptr : &it->second;
}

void JobSearch::Accumulate(const SolveStatistics& c) {
  SolveStatistics& s = statistics_;
  s.boxes_processed += c.boxes_processed;
  s.empty_boxes += c.empty_boxes;
  s.bisections += c.bisections;
  s.solutions += c.solutions;
  s.verified += c.verified;
  s.lp_error_boxes += c.lp_error_boxes;
  s.reductions += c.reductions;
  s.lps_solved += c.lps_solved;
  s.simplex_pivots += c.simplex_pivots;
  s.lp_failures += c.lp_failures;
  s.max_depth = std::max(s.max_depth, c.max_depth);
  s.cpu_seconds += c.wall_seconds;
}

}  // namespace cuik
