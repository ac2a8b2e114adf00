// How the coordinator shares a short frontier among workers: a task leased while other threads
// wait for boxes gets a smaller budget (it comes back split soon); a worker that already has a
// task does not prefetch the last boxes away from a worker that has none; a worker that starved
// gets the largest pending subtree (the shallowest box of a depth-first search). None of it may
// change the solution set: a pool of two hand-driven workers finds exactly the local solutions.
#include <gtest/gtest.h>

#include <set>

#include "manager_test_support.h"
#include "server/lease_frontier.h"

namespace cuik {
namespace {

using namespace cuik::test;  // NOLINT: the shared helpers

class LeasePolicyTest : public ManagerFixture {
 protected:
  // Submits the example while worker b waits with nothing (it asked before the job existed).
  std::string SubmitWhileBWaits(JobManager& m, const std::string& example) {
    EXPECT_TRUE(m.Lease("b", 1, 0, 1).empty());
    return m.Submit(Request(ExampleTexts(example)), "alice").job_id();
  }
};

bool CompleteAs(JobManager& m, const std::string& worker, const v1::TaskResult& r,
                uint32_t lease_tasks = 0, std::vector<v1::Task>* leased = nullptr) {
  google::protobuf::RepeatedPtrField<v1::TaskResult> batch;
  *batch.Add() = r;
  return m.Complete(worker, batch, lease_tasks, leased, 1)[0];
}

TEST_F(LeasePolicyTest, FirstTaskIsSmallWhileAnotherWorkerWaits) {
  options_.task_boxes = 512;
  JobManager m(options_);
  SubmitWhileBWaits(m, "fourbar/fourbar");
  const std::vector<v1::Task> first = m.Lease("a", 1, 0, 1);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_LT(first[0].budget_boxes(), 512u) << "b waits with nothing: the root must come back soon";
  EXPECT_GE(first[0].budget_boxes(), 1u);
  EXPECT_LT(first[0].budget_ms(), options_.task_ms) << "a box may take long: the time budget too";
  EXPECT_GE(first[0].budget_ms(), 1u);
}

// With two workers each holding a task (nobody waits), a task leased while the frontier holds
// fewer than two boxes per thread of the pool is short too: near the end of a job, a long one
// would leave the other worker idle until it returns.
TEST_F(LeasePolicyTest, TasksAreShortWhileTheFrontierCannotFeedThePool) {
  options_.task_boxes = 512;
  options_.lease_seconds = 30;
  JobManager m(options_);
  HandWorker hand(m);
  const std::string id = SubmitWhileBWaits(m, "welding2D/welding2D");
  std::map<std::string, std::vector<v1::Task>> held;
  int short_checked = 0, full_checked = 0;
  for (int turn = 0; m.Get(id, false).state() < v1::JOB_STATE_SUCCEEDED; ++turn) {
    ASSERT_LT(turn, 20000);
    const std::string w = turn % 2 ? "b" : "a";
    const std::string other = turn % 2 ? "a" : "b";
    std::vector<v1::Task>& mine = held[w];
    if (!mine.empty()) {
      EXPECT_TRUE(CompleteAs(m, w, hand.Explore(mine.front())));
      mine.clear();
    }
    mine = m.Lease(w, 1, 0, 1);
    if (mine.empty() || held[other].empty()) continue;  // only leases while the other one holds a task
    const uint64_t pending = m.Get(id, false).statistics().pending_boxes();
    if (pending < 4) {
      EXPECT_LT(mine[0].budget_boxes(), 512u) << "pending " << pending;
      EXPECT_LT(mine[0].budget_ms(), options_.task_ms) << "pending " << pending;
      ++short_checked;
    } else {
      EXPECT_EQ(mine[0].budget_boxes(), 512u) << "pending " << pending;
      ++full_checked;
    }
  }
  EXPECT_GT(short_checked, 0);
  EXPECT_GT(full_checked, 0);
  const ReadyProblem ready = ReadyFromTexts(ExampleTexts("welding2D/welding2D"));
  ExpectSameBoxes(FeedSolutions(m, id), LocalSolutions("welding2D/welding2D"), ready);
}

TEST_F(LeasePolicyTest, SoleWorkerKeepsTheFullBudget) {
  options_.task_boxes = 512;
  JobManager m(options_);
  m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice");
  const std::vector<v1::Task> first = m.Lease("a", 2, 0, 1);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].budget_boxes(), 512u);
}

TEST_F(LeasePolicyTest, StarvedWorkerGetsTheShallowestBoxAndOthersLeaveItOne) {
  options_.task_boxes = 512;
  options_.lease_seconds = 30;
  JobManager m(options_);
  HandWorker hand(m);
  SubmitWhileBWaits(m, "welding2D/welding2D");
  // a explores until its task leaves several boxes of different depths.
  std::vector<v1::Task> tasks = m.Lease("a", 1, 0, 1);
  v1::TaskResult r;
  for (int round = 0;; ++round) {
    ASSERT_LT(round, 200) << "no task left boxes of several depths";
    ASSERT_EQ(tasks.size(), 1u);
    r = hand.Explore(tasks[0]);
    std::set<size_t> depths;
    for (const v1::BoxNode& b : r.unfinished()) depths.insert(b.path().size());
    if (depths.size() >= 2) break;
    tasks.clear();
    ASSERT_TRUE(CompleteAs(m, "a", r, 1, &tasks));
  }
  size_t shallowest = r.unfinished(0).path().size();
  for (const v1::BoxNode& b : r.unfinished()) shallowest = std::min(shallowest, b.path().size());
  // b has nothing: while a holds its next task, b is owed the largest subtree.
  std::vector<v1::Task> refill;
  ASSERT_TRUE(CompleteAs(m, "a", r, 1, &refill));
  ASSERT_EQ(refill.size(), 1u);
  const std::vector<v1::Task> stolen = m.Lease("b", 1, 0, 1);
  ASSERT_EQ(stolen.size(), 1u);
  EXPECT_EQ(stolen[0].root().path().size(), shallowest);
  EXPECT_LE(stolen[0].root().path().size(), refill[0].root().path().size());
}

TEST_F(LeasePolicyTest, PrefetchLeavesTheLastBoxToAWorkerWithNone) {
  options_.lease_seconds = 30;
  JobManager m(options_);
  HandWorker hand(m);
  SubmitWhileBWaits(m, "welding2D/welding2D");
  // a takes the root and then asks for as many as it likes: while b has none, a keeps at most
  // all but one of the pending boxes beyond its own thread's task.
  std::vector<v1::Task> tasks = m.Lease("a", 8, 0, 1);
  ASSERT_EQ(tasks.size(), 1u) << "one box: a's thread takes it, no prefetch";
  const v1::TaskResult r = hand.Explore(tasks[0]);
  ASSERT_GT(r.unfinished_size(), 1) << "the first task should have left boxes";
  std::vector<v1::Task> more;
  ASSERT_TRUE(CompleteAs(m, "a", r, 64, &more));
  EXPECT_EQ(static_cast<int>(more.size()), r.unfinished_size() - 1);
  EXPECT_EQ(m.Lease("b", 1, 0, 1).size(), 1u);
}

TEST_F(LeasePolicyTest, TwoWorkersTakingTurnsFindTheLocalSolutions) {
  options_.lease_seconds = 30;
  JobManager m(options_);
  HandWorker hand(m);
  const std::string id = m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice").job_id();
  // a and b alternate, each completing with a refill request, so that both ends of the frontier
  // are popped (steals and refills) and budgets shrink and grow.
  std::map<std::string, std::vector<v1::Task>> held;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(40);
  for (int turn = 0; m.Get(id, false).state() < v1::JOB_STATE_SUCCEEDED; ++turn) {
    ASSERT_LT(std::chrono::steady_clock::now(), give_up);
    const std::string w = turn % 2 ? "b" : "a";
    std::vector<v1::Task>& mine = held[w];
    if (mine.empty()) {
      mine = m.Lease(w, 2, 0, 1);
      continue;
    }
    const v1::Task t = mine.front();
    mine.erase(mine.begin());
    std::vector<v1::Task> more;
    EXPECT_TRUE(CompleteAs(m, w, hand.Explore(t), 2 - static_cast<uint32_t>(mine.size()), &more));
    mine.insert(mine.end(), more.begin(), more.end());
  }
  const ReadyProblem ready = ReadyFromTexts(ExampleTexts("fourbar/fourbar"));
  ExpectSameBoxes(FeedSolutions(m, id), LocalSolutions("fourbar/fourbar"), ready);
}

TEST(LeaseFrontier, StealPopsTheShallowestAndEveryBoxComesOutOnce) {
  LeaseFrontier f(SearchOrder::kDepthFirst, nullptr);
  for (const char* path : {"0", "10", "110", "1110", "1111", "01"}) f.Push({Box{Interval(0, 1)}, path});
  EXPECT_DOUBLE_EQ(f.pending_fraction(), 0.5 + 0.25 + 0.125 + 0.0625 * 2 + 0.25);
  EXPECT_EQ(f.Pop(true).path, "0");      // shallowest (the last in depth-first order)
  EXPECT_EQ(f.Pop(false).path, "1110");  // deepest, lowest path: the search order's first
  EXPECT_EQ(f.Pop(true).path, "10");     // of the two at depth 2 the later one in path order
  std::set<std::string> rest;
  while (!f.empty()) rest.insert(f.Pop(rest.size() % 2).path);
  EXPECT_EQ(rest, (std::set<std::string>{"01", "110", "1111"}));
  EXPECT_EQ(f.pending_fraction(), 0);
}

TEST(LeaseFrontier, StealIsTheSearchOrderOutsideDepthFirst) {
  LeaseFrontier f(SearchOrder::kBreadthFirst, nullptr);
  for (const char* path : {"0", "10", "110"}) f.Push({Box{Interval(0, 1)}, path});
  EXPECT_EQ(f.Pop(true).path, "0");
  EXPECT_EQ(f.Pop(true).path, "10");
}

}  // namespace
}  // namespace cuik
