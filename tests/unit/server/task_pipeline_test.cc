// The worker's local queue and outbox without a network: how many tasks it asks for, that
// results pile up into one batch while a delivery is under way or while they linger (and that
// they do not linger when a thread may soon lack work), that the leaser stays quiet
// while a completion will ask for tasks anyway, that a drain returns every queued task unstarted
// and waits for every result, and that revoked leases are neither run nor delivered.
#include "worker/task_pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <future>
#include <thread>

namespace cuik {
namespace {

using std::chrono::milliseconds;

v1::Task MakeTask(uint64_t lease, const std::string& path = "0") {
  v1::Task t;
  t.set_lease_id(lease);
  t.set_job_id("j");
  t.mutable_root()->set_path(path);
  t.mutable_root()->add_bounds(0);
  t.mutable_root()->add_bounds(1);
  return t;
}

v1::TaskResult MakeResult(uint64_t lease) {
  v1::TaskResult r;
  r.set_lease_id(lease);
  r.set_job_id("j");
  r.mutable_counters()->set_boxes_processed(3);
  return r;
}

std::vector<v1::Task> Tasks(uint64_t first, uint64_t n) {
  std::vector<v1::Task> out;
  for (uint64_t i = 0; i < n; ++i) out.push_back(MakeTask(first + i));
  return out;
}

std::vector<uint64_t> Sorted(std::vector<uint64_t> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// Runs a started task to its end with a result.
void RunOne(TaskPipeline& p) {
  std::optional<StartedTask> s = p.Next();
  ASSERT_TRUE(s);
  p.Finished(s->task.lease_id(), MakeResult(s->task.lease_id()), 0.01);
}

TEST(TaskPipeline, ReservesUpToTheTargetCountingQueuedRunningAndReservedTasks) {
  TaskPipeline p({.threads = 2, .prefetch = 2});
  EXPECT_EQ(p.Target(), 4);
  EXPECT_EQ(p.Reserve(), 4u);
  EXPECT_EQ(p.Reserve(), 0u) << "a reservation in flight counts as held";
  p.Received(4, Tasks(1, 3));  // one fewer than asked for
  EXPECT_EQ(p.Reserve(), 1u);
  p.Received(1, {});
  std::optional<StartedTask> running = p.Next();
  ASSERT_TRUE(running);
  EXPECT_EQ(p.Reserve(), 1u) << "a running task counts as held; two queued plus one running";
  p.Received(1, {});
  EXPECT_EQ(p.Reserve(2), 1u);
  p.Received(1, {});
  p.Finished(running->task.lease_id(), MakeResult(running->task.lease_id()), 0.01);
  EXPECT_EQ(p.Reserve(1), 1u) << "the cap of one call";
  p.Received(1, {});
}

TEST(TaskPipeline, ResultsPileUpIntoOneBatchWhileADeliveryIsUnderWay) {
  TaskPipeline p({.threads = 1, .prefetch = 8, .max_batch = 3});
  p.Received(p.Reserve(), Tasks(1, 9));
  RunOne(p);
  std::vector<v1::TaskResult> batch;
  ASSERT_TRUE(p.TakeResults(&batch));
  ASSERT_EQ(batch.size(), 1u);
  // Four more tasks end during the round trip: the next batches take them, max_batch at a time.
  for (int i = 0; i < 4; ++i) RunOne(p);
  p.Delivered(0.001);
  ASSERT_TRUE(p.TakeResults(&batch));
  EXPECT_EQ(batch.size(), 3u);
  EXPECT_EQ(batch[0].lease_id(), 2u);
  p.Delivered(0.001);
  ASSERT_TRUE(p.TakeResults(&batch));
  ASSERT_EQ(batch.size(), 1u);
  EXPECT_EQ(batch[0].lease_id(), 5u);
  p.Delivered(0.001);
}

TEST(TaskPipeline, LeaserWaitsWhileACompletionWillAskForTasks) {
  TaskPipeline p({.threads = 1, .prefetch = 1});
  p.Received(p.Reserve(), Tasks(1, 2));
  RunOne(p);  // one queued, none running, one result waiting: the completion will ask
  std::future<bool> leaser = std::async(std::launch::async, [&] { return p.WaitToLease(); });
  EXPECT_EQ(leaser.wait_for(milliseconds(100)), std::future_status::timeout);
  std::vector<v1::TaskResult> batch;
  ASSERT_TRUE(p.TakeResults(&batch));
  EXPECT_EQ(leaser.wait_for(milliseconds(100)), std::future_status::timeout)
      << "a delivery is under way";
  const uint32_t want = p.Reserve();
  EXPECT_EQ(want, 1u);
  p.Delivered(0.001);
  p.Received(want, {});  // the coordinator had nothing: now the leaser must ask
  ASSERT_EQ(leaser.wait_for(milliseconds(2000)), std::future_status::ready);
  EXPECT_TRUE(leaser.get());
}

TEST(TaskPipeline, StopReturnsQueuedTasksUnstartedAndDrainsEveryResult) {
  TaskPipeline p({.threads = 1, .prefetch = 3});
  p.Received(p.Reserve(), Tasks(1, 4));
  std::optional<StartedTask> running = p.Next();
  ASSERT_TRUE(running);
  const uint32_t late = p.Reserve();  // none: four held
  EXPECT_EQ(late, 0u);
  p.Stop();
  EXPECT_FALSE(p.Next()) << "nothing starts once stopping";
  EXPECT_EQ(p.Reserve(), 0u);
  EXPECT_FALSE(p.WaitToLease());
  // Tasks granted by a call that was under way at the stop are returned too.
  p.Received(0, {MakeTask(9, "01")});
  std::vector<v1::TaskResult> batch;
  ASSERT_TRUE(p.TakeResults(&batch));
  ASSERT_EQ(batch.size(), 4u);
  for (const v1::TaskResult& r : batch) {
    EXPECT_EQ(r.counters().boxes_processed(), 0u);
    ASSERT_EQ(r.unfinished_size(), 1) << "the unstarted root goes back";
    EXPECT_EQ(r.unfinished(0).path(), r.lease_id() == 9 ? "01" : "0");
  }
  EXPECT_EQ(
      Sorted({batch[0].lease_id(), batch[1].lease_id(), batch[2].lease_id(), batch[3].lease_id()}),
      (std::vector<uint64_t>{2, 3, 4, 9}));
  p.Delivered(0.001);
  EXPECT_FALSE(p.drained()) << "the running task has not ended";
  std::future<bool> sender = std::async(std::launch::async, [&] { return p.TakeResults(&batch); });
  EXPECT_EQ(sender.wait_for(milliseconds(100)), std::future_status::timeout);
  p.Finished(running->task.lease_id(), MakeResult(running->task.lease_id()), 0.01);
  ASSERT_TRUE(sender.get());
  ASSERT_EQ(batch.size(), 1u);
  EXPECT_EQ(batch[0].lease_id(), 1u);
  EXPECT_FALSE(p.drained()) << "its delivery is under way";
  p.Delivered(0.001);
  EXPECT_TRUE(p.drained());
  EXPECT_FALSE(p.TakeResults(&batch));
}

TEST(TaskPipeline, RevokedLeasesAreNeitherRunNorDelivered) {
  TaskPipeline p({.threads = 1, .prefetch = 3});
  p.Received(p.Reserve(), Tasks(1, 4));
  std::optional<StartedTask> running = p.Next();  // lease 1
  RunOne(p);                                      // lease 2, result waiting
  EXPECT_EQ(Sorted(p.Held()), (std::vector<uint64_t>{1, 2, 3, 4}));
  p.Revoke({1, 2, 3, 77});
  EXPECT_TRUE(running->abandon->load()) << "the running task must stop";
  EXPECT_EQ(Sorted(p.Held()), (std::vector<uint64_t>{1, 4}))
      << "the running one is held until it ends";
  p.Finished(1, std::nullopt, 0.01);
  std::optional<StartedTask> next = p.Next();
  ASSERT_TRUE(next);
  EXPECT_EQ(next->task.lease_id(), 4u) << "the revoked queued task was skipped";
  p.Finished(4, MakeResult(4), 0.01);
  std::vector<v1::TaskResult> batch;
  ASSERT_TRUE(p.TakeResults(&batch));
  ASSERT_EQ(batch.size(), 1u) << "the revoked result was dropped";
  EXPECT_EQ(batch[0].lease_id(), 4u);
  p.Delivered(0.001);
}

TEST(TaskPipeline, ResultsLingerForOthersWhileEveryThreadHasATaskQueued) {
  TaskPipeline p({.threads = 1, .prefetch = 4, .max_batch = 3, .linger_seconds = 0.3});
  p.Received(p.Reserve(), Tasks(1, 5));  // as many as asked for: the coordinator has work
  RunOne(p);
  std::vector<v1::TaskResult> batch;
  std::future<bool> sender = std::async(std::launch::async, [&] { return p.TakeResults(&batch); });
  EXPECT_EQ(sender.wait_for(milliseconds(100)), std::future_status::timeout)
      << "one result lingers";
  RunOne(p);
  RunOne(p);  // the batch is full
  ASSERT_EQ(sender.wait_for(milliseconds(200)), std::future_status::ready);
  ASSERT_TRUE(sender.get());
  EXPECT_EQ(batch.size(), 3u);
  p.Delivered(0.001);

  // The linger ends by itself.
  RunOne(p);  // one left queued
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(p.TakeResults(&batch));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, milliseconds(250));
  EXPECT_EQ(batch.size(), 1u);
  p.Delivered(0.001);

  // No task left queued: the result must go at once to bring the next tasks.
  RunOne(p);
  const auto t1 = std::chrono::steady_clock::now();
  ASSERT_TRUE(p.TakeResults(&batch));
  EXPECT_LT(std::chrono::steady_clock::now() - t1, milliseconds(200));
  p.Delivered(0.001);
}

TEST(TaskPipeline, NoLingerWhenTheCoordinatorRanShortOfTasks) {
  TaskPipeline p({.threads = 1, .prefetch = 4, .linger_seconds = 5});
  p.Received(p.Reserve(), Tasks(1, 3));  // asked for five: others may be waiting for boxes too
  RunOne(p);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<v1::TaskResult> batch;
  ASSERT_TRUE(p.TakeResults(&batch));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, milliseconds(1000));
  p.Delivered(0.001);
}

TEST(TaskPipeline, CoordinatorCanAskForALongerLinger) {
  TaskPipeline p({.threads = 1, .prefetch = 4, .max_batch = 8, .linger_seconds = 0.001});
  EXPECT_DOUBLE_EQ(p.linger_seconds(), 0.001);
  p.Received(p.Reserve(), Tasks(1, 5));
  RunOne(p);
  std::vector<v1::TaskResult> batch;
  ASSERT_TRUE(p.TakeResults(&batch));
  p.Delivered(0.001, 0.2);  // the reply asked for 200 ms
  EXPECT_DOUBLE_EQ(p.linger_seconds(), 0.2);
  RunOne(p);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(p.TakeResults(&batch));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, milliseconds(150)) << "the longer linger holds";
  p.Delivered(0.001, 0);  // the coordinator no longer asks: back to the worker's own
  EXPECT_DOUBLE_EQ(p.linger_seconds(), 0.001);
  p.Delivered(0.001, 60);
  EXPECT_DOUBLE_EQ(p.linger_seconds(), 0.25) << "an absurd request is capped";
}

// Measures one task of `task_seconds` and one round trip of `rtt_seconds`.
void Measure(TaskPipeline& p, double task_seconds, double rtt_seconds) {
  p.Received(p.Reserve(), Tasks(1, 1));
  std::optional<StartedTask> s = p.Next();
  ASSERT_TRUE(s);
  p.Finished(s->task.lease_id(), MakeResult(s->task.lease_id()), task_seconds);
  std::vector<v1::TaskResult> batch;
  ASSERT_TRUE(p.TakeResults(&batch));
  p.Delivered(rtt_seconds);
}

TEST(TaskPipeline, AdaptivePrefetchCoversTwoRoundTripsOfShortTasks) {
  TaskPipeline p({.threads = 2, .prefetch = -1, .max_prefetch = 40, .linger_seconds = 0.002});
  EXPECT_EQ(p.Target(), 3) << "one ahead before anything is measured";
  // 1 ms tasks, 2 ms round trips, 2 ms linger: 2 threads x (2 round trips x 2 ms + 2 ms) / 1 ms
  // = 12 tasks end while a result lingers and waits for its delivery.
  Measure(p, 0.001, 0.002);
  EXPECT_EQ(p.Target(), 2 + 1 + 12);

  TaskPipeline tiny({.threads = 2, .prefetch = -1, .max_prefetch = 40});
  Measure(tiny, 1e-6, 0.002);
  EXPECT_EQ(tiny.Target(), 2 + 40) << "capped";

  TaskPipeline slow({.threads = 2, .prefetch = -1, .max_prefetch = 40});
  Measure(slow, 0.5, 0.0002);
  EXPECT_EQ(slow.Target(), 2 + 2) << "long tasks: one ahead plus the rounding";
  TaskPipeline fixed({.threads = 2, .prefetch = 0});
  Measure(fixed, 1e-6, 0.002);
  EXPECT_EQ(fixed.Target(), 2) << "a fixed prefetch is kept";
}

}  // namespace
}  // namespace cuik
