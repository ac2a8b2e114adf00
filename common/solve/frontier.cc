#include "solve/frontier.h"

#include <cmath>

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
    : order_(order), criterion_(std::move(criterion)), heap_(FrontierLater{order}) {}

double Frontier::KeyOf(const Box& box) const {
  return (order_ == SearchOrder::kMinimize && criterion_) ? criterion_(box) : 0.0;
}

void Frontier::Push(SearchNode node) {
  pending_fraction_ += std::ldexp(1.0, -node.depth());
  FrontierEntry entry{std::move(node), 0.0};
  entry.key = KeyOf(entry.node.box);
  heap_.push(std::move(entry));
}

FrontierEntry Frontier::Pop() {
  FrontierEntry top = heap_.top();
  heap_.pop();
  pending_fraction_ -= std::ldexp(1.0, -top.node.depth());
  if (heap_.empty()) pending_fraction_ = 0;
  return top;
}

}  // namespace cuik
