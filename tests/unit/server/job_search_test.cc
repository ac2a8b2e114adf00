// JobSearch bookkeeping: leases come out in [SEARCH] order, completions apply once, late and
// unknown completions are counted and dropped, expired leases go back to the frontier, Extend,
// Clear, N_SOLUTIONS and the remaining volume fraction.
#include "server/job_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace cuik {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

SearchNode Node(const std::string& path, double lo = 0, double hi = 1) {
  return {Box{Interval(lo, hi)}, path};
}

SolutionBox Solution(const std::string& path) {
  SolutionBox s;
  s.box = Box{Interval(0.25, 0.5)};
  s.path = path;
  return s;
}

JobSearch DepthFirst(int n_solutions = 0) {
  return JobSearch(SearchOrder::kDepthFirst, {}, n_solutions);
}

const LeaseClock::time_point kT0 = LeaseClock::now();

TEST(JobSearch, LeasesComeOutDeepestThenLowestPath) {
  JobSearch search = DepthFirst();
  for (const char* p : {"1", "01", "10", "011", "00", "0101"}) search.AddPending(Node(p));
  std::vector<std::string> order;
  uint64_t id = 1;
  while (auto lease = search.LeaseNext(id++, "w", kT0 + seconds(10)))
    order.push_back(lease->node.path);
  EXPECT_EQ(order, (std::vector<std::string>{"0101", "011", "00", "01", "10", "1"}));
  EXPECT_EQ(search.pending(), 0u);
  EXPECT_EQ(search.leased(), 6u);
  EXPECT_FALSE(search.Finished());  // leased boxes are still outstanding
}

TEST(JobSearch, BreadthFirstLeasesShallowestFirst) {
  JobSearch search(SearchOrder::kBreadthFirst, {}, 0);
  for (const char* p : {"011", "1", "00", "01"}) search.AddPending(Node(p));
  std::vector<std::string> order;
  uint64_t id = 1;
  while (auto lease = search.LeaseNext(id++, "w", kT0 + seconds(10)))
    order.push_back(lease->node.path);
  EXPECT_EQ(order, (std::vector<std::string>{"1", "00", "01", "011"}));
}

TEST(JobSearch, CompletionAppliesOnceAndDuplicatesAreCounted) {
  JobSearch search = DepthFirst();
  search.AddPending(Node(""));
  const auto lease = search.LeaseNext(7, "w", kT0 + seconds(10));
  ASSERT_TRUE(lease.has_value());
  EXPECT_EQ(lease->id, 7u);
  EXPECT_EQ(lease->worker, "w");
  ASSERT_NE(search.FindLease(7), nullptr);

  TaskOutcome outcome;
  outcome.unfinished = {Node("0", 0, 0.5), Node("1", 0.5, 1)};
  outcome.solutions = std::vector<SolutionBox>{Solution("00")};
  outcome.counters.boxes_processed = 5;
  outcome.counters.bisections = 2;
  outcome.counters.max_depth = 3;
  EXPECT_TRUE(search.Complete(7, outcome));
  EXPECT_EQ(search.FindLease(7), nullptr);
  EXPECT_EQ(search.pending(), 2u);
  EXPECT_EQ(search.leased(), 0u);
  ASSERT_EQ(search.solutions().size(), 1u);
  EXPECT_EQ(search.solutions().at(0).path, "00");
  EXPECT_EQ(search.statistics().boxes_processed, 5u);
  EXPECT_EQ(search.statistics().max_depth, 3);

  // The same completion again: nothing changes except the duplicate counter.
  EXPECT_FALSE(search.Complete(7, outcome));
  EXPECT_EQ(search.duplicate_completions(), 1u);
  EXPECT_EQ(search.pending(), 2u);
  EXPECT_EQ(search.solutions().size(), 1u);
  EXPECT_EQ(search.statistics().boxes_processed, 5u);

  // A lease that never existed.
  EXPECT_FALSE(search.Complete(12345, outcome));
  EXPECT_EQ(search.duplicate_completions(), 2u);
  EXPECT_EQ(search.pending(), 2u);
  EXPECT_EQ(search.solutions().size(), 1u);

  // The children come back out in order, with the bounds the completion gave them.
  const auto next = search.LeaseNext(8, "w", kT0 + seconds(10));
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(next->node.path, "0");
  EXPECT_EQ(next->node.box, (Box{Interval(0, 0.5)}));
}

TEST(JobSearch, ExpiredLeaseGoesBackAndIsLeasedAgain) {
  JobSearch search = DepthFirst();
  search.AddPending(Node("0", 0, 0.5));
  search.AddPending(Node("1", 0.5, 1));
  const auto a = search.LeaseNext(1, "w1", kT0 + milliseconds(100));
  const auto b = search.LeaseNext(2, "w2", kT0 + seconds(100));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->node.path, "0");

  EXPECT_TRUE(search.ExpireLeases(kT0 + milliseconds(50)).empty());  // not yet
  EXPECT_EQ(search.ExpireLeases(kT0 + seconds(1)), std::vector<uint64_t>{1});
  EXPECT_EQ(search.leases_expired(), 1u);
  EXPECT_EQ(search.pending(), 1u);
  EXPECT_EQ(search.leased(), 1u);
  EXPECT_EQ(search.FindLease(1), nullptr);

  const auto again = search.LeaseNext(3, "w3", kT0 + seconds(100));
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->node.path, "0");
  EXPECT_EQ(again->node.box, a->node.box);

  // The late completion of the expired lease is dropped; the new lease still completes.
  EXPECT_FALSE(search.Complete(1, {}));
  EXPECT_TRUE(search.Complete(3, {}));
  EXPECT_TRUE(search.Complete(2, {}));
  EXPECT_TRUE(search.Finished());
}

TEST(JobSearch, ExtendKeepsALeaseAlive) {
  JobSearch search = DepthFirst();
  search.AddPending(Node(""));
  ASSERT_TRUE(search.LeaseNext(1, "w", kT0 + seconds(1)));
  EXPECT_TRUE(search.Extend(1, kT0 + seconds(10)));
  EXPECT_TRUE(search.ExpireLeases(kT0 + seconds(5)).empty());
  EXPECT_EQ(search.leased(), 1u);
  // Extending never shortens a deadline.
  EXPECT_TRUE(search.Extend(1, kT0 + seconds(2)));
  EXPECT_TRUE(search.ExpireLeases(kT0 + seconds(5)).empty());
  EXPECT_EQ(search.ExpireLeases(kT0 + seconds(11)).size(), 1u);
  EXPECT_FALSE(search.Extend(1, kT0 + seconds(100)));  // expired: no longer active
  EXPECT_FALSE(search.Extend(99, kT0 + seconds(100)));
}

TEST(JobSearch, ClearDropsEverything) {
  JobSearch search = DepthFirst();
  for (const char* p : {"0", "10", "11"}) search.AddPending(Node(p));
  ASSERT_TRUE(search.LeaseNext(4, "w", kT0 + seconds(10)));
  ASSERT_TRUE(search.LeaseNext(5, "w", kT0 + seconds(10)));
  std::vector<uint64_t> dropped = search.Clear();
  std::sort(dropped.begin(), dropped.end());
  EXPECT_EQ(dropped, (std::vector<uint64_t>{4, 5}));
  EXPECT_EQ(search.pending(), 0u);
  EXPECT_EQ(search.leased(), 0u);
  EXPECT_EQ(search.remaining_fraction(), 0.0);
  EXPECT_TRUE(search.Finished());
  EXPECT_FALSE(search.LeaseNext(6, "w", kT0 + seconds(10)).has_value());
  EXPECT_FALSE(search.Complete(4, {}));
}

TEST(JobSearch, FinishedWhenNSolutionsAreCommitted) {
  JobSearch search = DepthFirst(2);
  search.AddPending(Node(""));
  ASSERT_TRUE(search.LeaseNext(1, "w", kT0 + seconds(10)));
  TaskOutcome one;
  one.solutions = std::vector<SolutionBox>{Solution("00")};
  one.unfinished = {Node("01"), Node("1")};
  ASSERT_TRUE(search.Complete(1, one));
  EXPECT_FALSE(search.Finished());
  ASSERT_TRUE(search.LeaseNext(2, "w", kT0 + seconds(10)));
  TaskOutcome two;
  two.solutions = std::vector<SolutionBox>{Solution("01")};
  ASSERT_TRUE(search.Complete(2, two));
  EXPECT_EQ(search.pending(), 1u);  // box "1" is never needed
  EXPECT_TRUE(search.Finished());
  EXPECT_FALSE(search.LeaseNext(3, "w", kT0 + seconds(10)).has_value());
}

TEST(JobSearch, RemainingFractionFollowsTheTree) {
  JobSearch search = DepthFirst();
  search.AddPending(Node(""));
  EXPECT_DOUBLE_EQ(search.remaining_fraction(), 1.0);
  ASSERT_TRUE(search.LeaseNext(1, "w", kT0 + seconds(10)));
  EXPECT_DOUBLE_EQ(search.remaining_fraction(), 1.0);  // leased still counts
  TaskOutcome split;
  split.unfinished = {Node("0"), Node("10"), Node("11")};  // "1" was split within the task
  ASSERT_TRUE(search.Complete(1, split));
  EXPECT_DOUBLE_EQ(search.remaining_fraction(), 1.0);
  const auto deepest = search.LeaseNext(2, "w", kT0 + milliseconds(1));
  ASSERT_TRUE(deepest && deepest->node.path == "10");
  ASSERT_TRUE(search.Complete(2, {}));  // empty box: a quarter of the volume is done
  EXPECT_DOUBLE_EQ(search.remaining_fraction(), 0.75);
  ASSERT_TRUE(search.LeaseNext(3, "w", kT0 + milliseconds(1)));  // "11"
  search.ExpireLeases(kT0 + seconds(1));
  EXPECT_DOUBLE_EQ(search.remaining_fraction(), 0.75);  // expiry loses nothing
  for (uint64_t id = 4; auto lease = search.LeaseNext(id, "w", kT0 + seconds(10)); ++id)
    ASSERT_TRUE(search.Complete(id, {}));
  EXPECT_DOUBLE_EQ(search.remaining_fraction(), 0.0);
  EXPECT_TRUE(search.Finished());
}

TEST(JobSearch, RestoredStateIsUsed) {
  JobSearch search = DepthFirst(3);
  SolveStatistics st;
  st.boxes_processed = 40;
  search.RestoreStatistics(st);
  search.RestoreSolutions(std::vector<SolutionBox>{Solution("0")});
  search.RestoreSolutions(std::vector<SolutionBox>{Solution("10")});
  search.AddPending(Node("11"));
  EXPECT_EQ(search.solutions().size(), 2u);
  EXPECT_FALSE(search.Finished());
  ASSERT_TRUE(search.LeaseNext(1, "w", kT0 + seconds(10)));
  TaskOutcome o;
  o.solutions = std::vector<SolutionBox>{Solution("11")};
  o.counters.boxes_processed = 2;
  ASSERT_TRUE(search.Complete(1, o));
  EXPECT_EQ(search.statistics().boxes_processed, 42u);
  EXPECT_TRUE(search.Finished());
}

}  // namespace
}  // namespace cuik
