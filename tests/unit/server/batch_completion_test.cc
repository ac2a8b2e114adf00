// Completions in batches, as batching workers send them: inside one CompleteTasks call a
// duplicate or late result is dropped on its own while the rest is applied, a call partly for a
// cancelled job applies (and stores) only the other job's results, a completion leases the next
// tasks in the same call, and concurrent calls share store transactions (group commit) while
// every acknowledged result survives a restart.
#include <gtest/gtest.h>

#include <thread>

#include "manager_test_support.h"
#include "server/job_manager.h"

namespace cuik {
namespace {

using namespace cuik::test;  // NOLINT: the shared helpers

class BatchCompletionTest : public ManagerFixture {};

// Leases the root with a small budget and completes it, so that the job has pending boxes.
void SplitRoot(JobManager& m, HandWorker& worker, uint32_t boxes = 8) {
  std::vector<v1::Task> root = m.Lease("w", 1, 0);
  ASSERT_EQ(root.size(), 1u);
  root[0].set_budget_boxes(boxes);
  ASSERT_EQ(worker.Complete({worker.Explore(root[0])}), 1);
}

std::vector<bool> CompleteBatch(JobManager& m, const std::vector<v1::TaskResult>& results) {
  const google::protobuf::RepeatedPtrField<v1::TaskResult> batch(results.begin(), results.end());
  return m.Complete("w", batch);
}

TEST_F(BatchCompletionTest, DuplicateAndLateResultsInsideABatchAreDroppedAlone) {
  const ProblemTexts texts = ExampleTexts("fourbar/fourbar");
  JobManager m(options_);  // leases of 0.3 s
  const std::string id = m.Submit(Request(texts), "alice").job_id();
  HandWorker worker(m);
  SplitRoot(m, worker);
  const std::vector<v1::Task> first = m.Lease("w", 1, 0);
  ASSERT_EQ(first.size(), 1u);
  const v1::TaskResult late = worker.Explore(first[0]);
  std::this_thread::sleep_for(std::chrono::milliseconds(900));  // its lease expires
  ASSERT_EQ(m.Get(id, false).statistics().leases_expired(), 1u);

  const std::vector<v1::Task> tasks = m.Lease("w", 3, 0);  // the expired box among them again
  ASSERT_EQ(tasks.size(), 3u);
  std::vector<v1::TaskResult> results;
  for (const v1::Task& t : tasks) results.push_back(worker.Explore(t));
  const uint64_t boxes_before = m.Get(id, false).statistics().boxes_processed();
  // late, fresh 0, fresh 1, fresh 0 again (a retried delivery), fresh 2
  const std::vector<bool> accepted =
      CompleteBatch(m, {late, results[0], results[1], results[0], results[2]});
  EXPECT_EQ(accepted, (std::vector<bool>{false, true, true, false, true}));
  const v1::JobInfo info = m.Get(id, false);
  uint64_t fresh_boxes = 0;
  for (const v1::TaskResult& r : results) fresh_boxes += r.counters().boxes_processed();
  EXPECT_EQ(info.statistics().boxes_processed(), boxes_before + fresh_boxes)
      << "each box counted once";
  EXPECT_EQ(info.statistics().duplicate_completions(), 2u);
  EXPECT_EQ(info.statistics().leased_boxes(), 0u);

  worker.Finish(id);
  ExpectLocalResult(m, id, "fourbar/fourbar");
}

TEST_F(BatchCompletionTest, BatchPartlyForACancelledJobAppliesTheOtherJobOnly) {
  options_.lease_seconds = 30;
  const ProblemTexts texts = ExampleTexts("fourbar/fourbar");
  std::string cancelled, kept;
  uint64_t kept_boxes = 0;
  {
    JobManager m(options_);
    cancelled = m.Submit(Request(texts, 1), "alice").job_id();
    kept = m.Submit(Request(texts, 2), "alice").job_id();
    HandWorker worker(m);
    const std::vector<v1::Task> tasks = m.Lease("w", 2, 0);  // both roots
    ASSERT_EQ(tasks.size(), 2u);
    std::vector<v1::TaskResult> results;
    for (const v1::Task& t : tasks) results.push_back(worker.Explore(t));
    m.Cancel(cancelled, "alice", false);
    const bool kept_first = tasks[0].job_id() == kept;
    const std::vector<bool> accepted = CompleteBatch(m, results);
    EXPECT_EQ(accepted, (std::vector<bool>{kept_first, !kept_first}));
    const v1::JobInfo c = m.Get(cancelled, false);
    EXPECT_EQ(c.state(), v1::JOB_STATE_CANCELLED);
    EXPECT_EQ(c.statistics().boxes_processed(), 0u);
    EXPECT_EQ(c.statistics().solutions(), 0u);
    const v1::JobInfo k = m.Get(kept, false);
    EXPECT_EQ(k.state(), v1::JOB_STATE_RUNNING);
    kept_boxes = k.statistics().boxes_processed();
    EXPECT_GT(kept_boxes, 0u);
    EXPECT_GT(k.statistics().pending_boxes(), 0u);
  }
  // The store agrees: nothing of the cancelled job came back, the other job resumes.
  JobManager restarted(options_);
  const v1::JobInfo c = restarted.Get(cancelled, false);
  EXPECT_EQ(c.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(c.statistics().pending_boxes(), 0u);
  EXPECT_EQ(c.statistics().solutions(), 0u);
  EXPECT_EQ(restarted.Get(kept, false).statistics().boxes_processed(), kept_boxes);
  HandWorker worker(restarted);
  worker.Finish(kept);
  ExpectLocalResult(restarted, kept, "fourbar/fourbar", 2);
}

TEST_F(BatchCompletionTest, CompletionLeasesTheNextTasksInTheSameCall) {
  options_.lease_seconds = 30;
  JobManager m(options_);
  const std::string id = m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice").job_id();
  HandWorker worker(m);
  const std::vector<v1::Task> root = m.Lease("w", 1, 0);
  ASSERT_EQ(root.size(), 1u);
  const v1::TaskResult result = worker.Explore(root[0]);
  const size_t added = result.unfinished_size();
  ASSERT_GE(added, 2u) << "the root's task should leave boxes behind";
  google::protobuf::RepeatedPtrField<v1::TaskResult> batch;
  *batch.Add() = result;
  std::vector<v1::Task> next;
  EXPECT_EQ(m.Complete("w", batch, 3, &next), std::vector<bool>{true});
  EXPECT_EQ(next.size(), std::min<size_t>(3, added))
      << "the boxes the completion added are leased at once";
  const v1::JobInfo info = m.Get(id, false);
  EXPECT_EQ(info.statistics().leased_boxes(), next.size());
  EXPECT_EQ(info.statistics().pending_boxes(), added - next.size());
  // A completion whose results are all dropped still leases.
  std::vector<v1::Task> more;
  EXPECT_EQ(m.Complete("w", batch, 1, &more), std::vector<bool>{false});
  EXPECT_EQ(more.size(), added > next.size() ? 1u : 0u);
}

// Many workers completing at once: every acknowledged result is in the store (a restart gives the
// same counts), and the writes shared transactions.
TEST_F(BatchCompletionTest, ConcurrentCompletionsAreDurableAndShareTransactions) {
  options_.lease_seconds = 30;
  options_.task_boxes = 2;  // many small tasks
  const ProblemTexts texts = ExampleTexts("fourbar/fourbar");
  std::string id;
  v1::JobInfo before;
  ManagerCounters counters;
  {
    JobManager m(options_);
    id = m.Submit(Request(texts), "alice").job_id();
    std::vector<std::thread> workers;
    std::atomic<int> calls{0};
    for (int w = 0; w < 6; ++w)
      workers.emplace_back([&] {
        HandWorker hand(m);
        for (int round = 0; round < 40 && m.Get(id, false).state() < v1::JOB_STATE_SUCCEEDED;
             ++round)
          if (hand.Round(1) > 0) ++calls;
      });
    for (auto& t : workers) t.join();
    before = m.Get(id, false);
    counters = m.counters();
    ASSERT_GT(calls.load(), 20);
    EXPECT_EQ(counters.tasks_completed, static_cast<uint64_t>(calls.load()));
    EXPECT_GE(counters.store_writes, static_cast<uint64_t>(calls.load()));
    EXPECT_LE(counters.store_commits, counters.store_writes);
  }
  JobManager restarted(options_);
  const v1::JobInfo after = restarted.Get(id, false);
  EXPECT_EQ(after.statistics().boxes_processed(), before.statistics().boxes_processed());
  EXPECT_EQ(after.statistics().solutions(), before.statistics().solutions());
  EXPECT_EQ(after.statistics().pending_boxes(),
            before.statistics().pending_boxes() + before.statistics().leased_boxes());
  HandWorker worker(restarted);
  worker.Finish(id);
  ExpectLocalResult(restarted, id, "fourbar/fourbar");
}

}  // namespace
}  // namespace cuik
