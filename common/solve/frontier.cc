#include "solve/frontier.h"

#include <algorithm>

namespace cuik {

bool FrontierLater::operator()(const FrontierEntry& a, const FrontierEntry& b) const {
  switch (order) {
    case SearchOrder::kDepthFirst:
      if (a.node.depth() != b.node.depth()) return a.node.depth() < b.node.depth();
      break;
    case SearchOrder::kBreadthFirst:
      if (a.node.depth() != b.node.depth()) return a.node.depth() > b.node.depth();
      break;
    case SearchOrder::kMinimize:
      if (a.key != b.key) return a.key > b.key;
      break;
  }
  return a.node.path > b.node.path;
}

Frontier::Frontier(SearchOrder order, std::function<double(const Box&)> criterion)
    : order_(order), criterion_(std::move(criterion)) {}

double FrontierKey(SearchOrder order, const std::function<double(const Box&)>& criterion, const Box& box) {
  return (order == SearchOrder::kMinimize && criterion) ? criterion(box) : 0.0;
}

double Frontier::KeyOf(const Box& box) const { return FrontierKey(order_, criterion_, box); }

void Frontier::Push(SearchNode node) {
  pending_fraction_ += node.volume_share();
  FrontierEntry entry{std::move(node), 0.0};
  entry.key = KeyOf(entry.node.box);
  heap_.push_back(std::move(entry));
  std::push_heap(heap_.begin(), heap_.end(), FrontierLater{order_});
}

FrontierEntry Frontier::Pop() {
  std::pop_heap(heap_.begin(), heap_.end(), FrontierLater{order_});
  FrontierEntry top = std::move(heap_.back());
  heap_.pop_back();
  pending_fraction_ -= top.node.volume_share();
  if (heap_.empty()) pending_fraction_ = 0;
  return top;
}

}  // namespace cuik
