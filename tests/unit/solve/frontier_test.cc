#include "solve/frontier.h"

#include <gtest/gtest.h>

namespace cuik {
namespace {

SearchNode Node(const std::string& path) { return SearchNode{Box{{0.0, 1.0}}, path}; }

std::vector<std::string> Drain(Frontier& f) {
  std::vector<std::string> order;
  while (!f.empty()) order.push_back(f.Pop().node.path);
  return order;
}

TEST(FrontierTest, DepthFirstTakesDeepestThenLowestPath) {
  Frontier f(SearchOrder::kDepthFirst, {});
  for (const char* p : {"1", "01", "00", "011", "10"}) f.Push(Node(p));
  EXPECT_EQ(Drain(f), (std::vector<std::string>{"011", "00", "01", "10", "1"}));
}

TEST(FrontierTest, BreadthFirstTakesShallowestThenLowestPath) {
  Frontier f(SearchOrder::kBreadthFirst, {});
  for (const char* p : {"011", "1", "01", "00", "10"}) f.Push(Node(p));
  EXPECT_EQ(Drain(f), (std::vector<std::string>{"1", "00", "01", "10", "011"}));
}

TEST(FrontierTest, MinimizeTakesSmallestCriterion) {
  Frontier f(SearchOrder::kMinimize, [](const Box& b) { return -b[0].lo; });
  f.Push(SearchNode{Box{{0.0, 1.0}}, "a"});
  f.Push(SearchNode{Box{{2.0, 3.0}}, "b"});
  f.Push(SearchNode{Box{{1.0, 2.0}}, "c"});
  EXPECT_EQ(Drain(f), (std::vector<std::string>{"b", "c", "a"}));
}

TEST(FrontierTest, PendingFractionTracksVolume) {
  Frontier f(SearchOrder::kDepthFirst, {});
  f.Push(Node("0"));
  f.Push(Node("10"));
  EXPECT_DOUBLE_EQ(f.pending_fraction(), 0.75);
  f.Pop();
  EXPECT_DOUBLE_EQ(f.pending_fraction(), 0.5);
}

}  // namespace
}  // namespace cuik
