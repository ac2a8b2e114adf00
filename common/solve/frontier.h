// The pending boxes of a search in `[SEARCH]` order: depth first (deepest, then lowest path),
// breadth first (shallowest, then lowest path), or minimisation (smallest criterion at the box
// centre, then lowest path). The same order, applied to solutions, is the canonical output order,
// so a search gives identical output for any number of threads or workers.
#pragma once

#include <functional>
#include <vector>

#include "solve/search_node.h"
#include "system/system.h"

namespace cuik {

/// A node with its precomputed priority key.
struct FrontierEntry {
  SearchNode node;   ///< the box
  double key = 0;    ///< criterion value (kMinimize only)
};

/// Strict weak order: true when a comes after b in the search order.
struct FrontierLater {
  SearchOrder order;  ///< the job's [SEARCH] mode
  bool operator()(const FrontierEntry& a, const FrontierEntry& b) const;
};

/// The key of box in order: the criterion at the box under kMinimize (when there is one), 0 else.
double FrontierKey(SearchOrder order, const std::function<double(const Box&)>& criterion, const Box& box);

/// Priority queue of pending boxes. Not thread-safe.
class Frontier {
 public:
  /// criterion gives the MIN key of a box (unused for depth/breadth first).
  Frontier(SearchOrder order, std::function<double(const Box&)> criterion);
  /// Adds a box.
  void Push(SearchNode node);
  /// Removes and returns the first box in search order. Precondition: !empty().
  FrontierEntry Pop();
  /// True when nothing is pending.
  bool empty() const { return heap_.empty(); }
  /// Number of pending boxes.
  size_t size() const { return heap_.size(); }
  /// Sum of 2^-depth over pending boxes: the share of the initial volume they cover.
  double pending_fraction() const { return pending_fraction_; }
  /// The key the criterion gives to box (0 outside kMinimize).
  double KeyOf(const Box& box) const;
  /// The search order.
  SearchOrder order() const { return order_; }

 private:
  SearchOrder order_;
  std::function<double(const Box&)> criterion_;
  // A binary heap (std::push_heap / pop_heap) rather than std::priority_queue, whose top() is
  // const: popping would copy every box instead of moving it.
  std::vector<FrontierEntry> heap_;
  double pending_fraction_ = 0;
};

}  // namespace cuik
