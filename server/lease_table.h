// The lease bookkeeping every kind of job shares (JobSearch, AtlasJob, PlanJob): leases kept in a
// map from lease id to a record with a `deadline`, extended by heartbeats and expired by the
// coordinator's expiry loop. Each job says what an expired lease's work goes back to.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "server/job_search.h"

namespace cuik {

/// Moves the deadline of lease lease_id in leases to deadline if later; false when it is not an
/// active lease.
template <typename LeaseMap>
bool ExtendLease(LeaseMap& leases, uint64_t lease_id, LeaseClock::time_point deadline) {
  auto it = leases.find(lease_id);
  if (it == leases.end()) return false;
  it->second.deadline = std::max(it->second.deadline, deadline);
  return true;
}

/// Removes every lease whose deadline is not after now, handing each record to give_back (which
/// returns its work to the job) first; the expired lease ids, in id order.
template <typename LeaseMap, typename GiveBack>
std::vector<uint64_t> ExpireLeases(LeaseMap& leases, LeaseClock::time_point now, GiveBack give_back) {
  std::vector<uint64_t> expired;
  for (auto it = leases.begin(); it != leases.end();) {
    if (it->second.deadline > now) {
      ++it;
      continue;
    }
    expired.push_back(it->first);
    give_back(it->second);
    it = leases.erase(it);
  }
  return expired;
}

}  // namespace cuik
