// A job's pending boxes as the coordinator leases them: in [SEARCH] order for a worker that keeps
// going, and, in a depth-first search, from the other end for a worker that holds nothing. The
// first box in depth-first order is the deepest, usually a small subtree; the last is the
// shallowest, the largest subtree pending, which keeps an idle worker busy longest and so makes it
// come back starving least often (the rule of work stealing: the owner takes the newest, the thief
// the oldest). The order of leasing changes which worker explores which subtree, never which
// boxes are explored, so the solution set is the same either way.
#pragma once

#include <functional>
#include <iterator>
#include <set>
#include <utility>

#include "solve/frontier.h"
#include "solve/search_node.h"

namespace cuik {

/// The pending boxes of one job, poppable from both ends. Not thread-safe.
class LeaseFrontier {
 public:
  /// order and criterion as for Frontier.
  LeaseFrontier(SearchOrder order, std::function<double(const Box&)> criterion)
      : order_(order), criterion_(std::move(criterion)), entries_(Before{FrontierLater{order}}) {}

  /// Adds a box.
  void Push(SearchNode node) {
    pending_fraction_ += node.volume_share();
    const double key = FrontierKey(order_, criterion_, node.box);
    entries_.insert(FrontierEntry{std::move(node), key});
  }
  /// Removes and returns the first box in search order, or with steal in a depth-first search
  /// the last one. Precondition: !empty().
  SearchNode Pop(bool steal = false) {
    auto it = steal && order_ == SearchOrder::kDepthFirst ? std::prev(entries_.end()) : entries_.begin();
    SearchNode node = std::move(entries_.extract(it).value().node);
    pending_fraction_ = entries_.empty() ? 0 : pending_fraction_ - node.volume_share();
    return node;
  }
  /// Drops every box.
  void Clear() {
    entries_.clear();
    pending_fraction_ = 0;
  }
  /// True when nothing is pending.
  bool empty() const { return entries_.empty(); }
  /// Number of pending boxes.
  size_t size() const { return entries_.size(); }
  /// Sum of 2^-depth over pending boxes: the share of the initial volume they cover.
  double pending_fraction() const { return pending_fraction_; }

 private:
  // First in search order first.
  struct Before {
    FrontierLater later;
    bool operator()(const FrontierEntry& a, const FrontierEntry& b) const { return later(b, a); }
  };

  SearchOrder order_;
  std::function<double(const Box&)> criterion_;
  std::multiset<FrontierEntry, Before> entries_;
  double pending_fraction_ = 0;
};

}  // namespace cuik
