// The lease bookkeeping every kind of job shares (JobSearch, AtlasJob, PlanJob): the active
// leases by id, each record with a `deadline` that heartbeats extend, and the expiry the
// coordinator runs every 200 ms. Each job says what an expired lease's work goes back to.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <queue>
#include <utility>
#include <vector>

namespace cuik {

/// Steady-clock time used for lease deadlines.
using LeaseClock = std::chrono::steady_clock;

/// The active leases of one job, keyed by lease id, with expiry in time proportional to the
/// leases that expire (not to all that are held: a pool of many workers prefetching holds
/// thousands, and scanning them all every 200 ms was a tenth of the coordinator's CPU).
/// Record is any struct with a `LeaseClock::time_point deadline`. Owns its records.
template <typename Record>
class LeaseTable {
 public:
  using Map = std::map<uint64_t, Record>;
  using iterator = typename Map::iterator;
  using const_iterator = typename Map::const_iterator;

  /// Adds (or replaces) lease id.
  void Add(uint64_t id, Record record) {
    Push(record.deadline, id);
    leases_.insert_or_assign(id, std::move(record));
  }
  /// Moves lease id's deadline to deadline if later; false when it is not an active lease.
  bool Extend(uint64_t id, LeaseClock::time_point deadline) {
    auto it = leases_.find(id);
    if (it == leases_.end()) return false;
    if (deadline > it->second.deadline) {
      it->second.deadline = deadline;
      Push(deadline, id);
    }
    return true;
  }
  /// Removes every lease whose deadline is not after now, handing each record to give_back
  /// (which returns its work to the job) in lease-id order; the expired ids, in that order.
  template <typename GiveBack>
  std::vector<uint64_t> Expire(LeaseClock::time_point now, GiveBack give_back) {
    std::vector<uint64_t> expired;
    while (!deadlines_.empty() && deadlines_.top().first <= now) {
      const uint64_t id = deadlines_.top().second;
      deadlines_.pop();
      auto it = leases_.find(id);
      // Entries of completed leases and superseded deadlines are skipped here, lazily.
      if (it != leases_.end() && it->second.deadline <= now) expired.push_back(id);
    }
    std::sort(expired.begin(), expired.end());
    expired.erase(std::unique(expired.begin(), expired.end()), expired.end());
    for (uint64_t id : expired) {
      auto it = leases_.find(id);
      give_back(it->second);
      leases_.erase(it);
    }
    return expired;
  }
  /// Drops every lease; their ids in id order.
  std::vector<uint64_t> Clear() {
    std::vector<uint64_t> ids;
    for (const auto& entry : leases_) ids.push_back(entry.first);
    leases_.clear();
    deadlines_ = {};
    return ids;
  }

  /// The lease with this id, or end().
  iterator find(uint64_t id) { return leases_.find(id); }
  /// The lease with this id, or end().
  const_iterator find(uint64_t id) const { return leases_.find(id); }
  /// The record of lease id, which must be active.
  const Record& at(uint64_t id) const { return leases_.at(id); }
  /// Removes the lease at it (its deadline entry goes lazily).
  void erase(iterator it) {
    leases_.erase(it);
    if (deadlines_.size() > 4 * leases_.size() + 1024) Rebuild();
  }
  /// Past-the-end iterator.
  iterator end() { return leases_.end(); }
  /// Past-the-end iterator.
  const_iterator end() const { return leases_.end(); }
  /// True when no lease is active.
  bool empty() const { return leases_.empty(); }
  /// Number of active leases.
  size_t size() const { return leases_.size(); }

 private:
  using Entry = std::pair<LeaseClock::time_point, uint64_t>;

  void Push(LeaseClock::time_point deadline, uint64_t id) { deadlines_.emplace(deadline, id); }
  // Completed leases leave their entries behind until their deadline passes; with long leases
  // and fast completions that would grow without bound, so the heap is rebuilt from the live
  // leases once it is mostly stale (amortised O(1) per erase).
  void Rebuild() {
    std::vector<Entry> live;
    live.reserve(leases_.size());
    for (const auto& [id, record] : leases_) live.emplace_back(record.deadline, id);
    deadlines_ = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>(std::greater<>(), std::move(live));
  }

  Map leases_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> deadlines_;  // earliest first
};

}  // namespace cuik
