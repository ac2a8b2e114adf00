// The worker against a real in-process coordinator: a stopped worker drains (its running tasks
// are completed with their unfinished boxes and its prefetched tasks are returned unstarted, so
// nothing waits for a lease to expire) and another worker finishes the job with the local boxes;
// a cancelled job's leases, running or queued, are abandoned at the next heartbeat instead of
// being worked on; queued leases are kept alive; tiny tasks through the batching pipeline give
// the local boxes.
#include "worker/worker.h"

#include <gtest/gtest.h>

#include <thread>

#include "client/problem_loader.h"
#include "manager_test_support.h"
#include "proto/convert.h"
#include "server/services.h"
#include "solve/local_driver.h"

namespace cuik {
namespace {

using std::chrono::milliseconds;

ProblemTexts Fourbar(const std::string& sigma) {
  std::string base;
  return ReadProblemTexts(
      {std::string(CUIK_SOURCE_DIR) + "/examples/fourbar/fourbar.cuik", "", {"SIGMA=" + sigma}},
      &base);
}

// An in-memory coordinator on an in-process channel.
class Coordinator {
 public:
  explicit Coordinator(ManagerOptions options)
      : manager_(options), jobs_(manager_, auth_), work_(manager_, auth_) {
    grpc::ServerBuilder builder;
    builder.RegisterService(&jobs_);
    builder.RegisterService(&work_);
    server_ = builder.BuildAndStart();
    channel_ = server_->InProcessChannel(grpc::ChannelArguments());
  }
  ~Coordinator() {
    manager_.Shutdown();
    server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1));
  }
  JobManager& manager() { return manager_; }
  std::shared_ptr<grpc::Channel> channel() { return channel_; }

 private:
  Authenticator auth_;
  JobManager manager_;
  JobServiceImpl jobs_;
  WorkServiceImpl work_;
  std::unique_ptr<grpc::Server> server_;
  std::shared_ptr<grpc::Channel> channel_;
};

// A worker running on its own thread until Stop().
class RunningWorker {
 public:
  RunningWorker(std::shared_ptr<grpc::Channel> channel, WorkerOptions options)
      : worker_(std::move(channel), std::move(options)), thread_([this] { worker_.Run(stop_); }) {}
  ~RunningWorker() { Stop(); }
  /// Stops and waits for the drain; the seconds it took.
  double Stop() {
    const auto start = std::chrono::steady_clock::now();
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  const WorkerCounters& counters() const { return worker_.counters(); }

 private:
  Worker worker_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

WorkerOptions Options(const std::string& id, int threads) {
  WorkerOptions o;
  o.worker_id = id;
  o.threads = threads;
  o.heartbeat_seconds = 0.05;
  o.lease_wait_ms = 50;
  return o;
}

// Waits until pred holds (or fails after 20 s).
template <typename Pred>
void WaitFor(Pred pred, const char* what) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!pred()) {
    ASSERT_LT(std::chrono::steady_clock::now(), give_up) << "timed out waiting for " << what;
    std::this_thread::sleep_for(milliseconds(5));
  }
}

std::vector<SolutionBox> FeedSolutions(JobManager& m, const std::string& id) {
  WatchCursor cursor;
  std::vector<v1::JobEvent> events;
  for (int calls = 0; !cursor.finished_sent; ++calls) {
    if (calls > 100000) {
      ADD_FAILURE() << "the event feed never sent the final event";
      break;
    }
    m.NextEvents(id, cursor, 0.05, &events);  // appended to one vector, as a watcher may
  }
  std::vector<SolutionBox> out;
  for (const v1::JobEvent& e : events) {
    if (!e.has_solution()) continue;
    SolutionBox s;
    EXPECT_TRUE(FromProto(e.solution(), &s));
    out.push_back(std::move(s));
  }
  return out;
}

TEST(Worker, StopDrainsRunningTasksAndAnotherWorkerFinishes) {
  ManagerOptions options;
  options.lease_seconds = 30;  // an undrained lease would hold the job up for the whole test
  options.task_boxes = 32;
  options.task_ms = 20;
  Coordinator c(options);
  const ProblemTexts texts = Fourbar("0.02");
  const std::string id = c.manager()
                             .Submit(
                                 [&] {
                                   v1::SubmitJobRequest r;
                                   *r.mutable_problem() = ToProto(texts, 4);
                                   return r;
                                 }(),
                                 "alice")
                             .job_id();

  auto first = std::make_unique<RunningWorker>(c.channel(), Options("first", 2));
  WaitFor([&] { return c.manager().Get(id, false).statistics().boxes_processed() > 100; },
          "progress");
  const double drain_seconds = first->Stop();
  EXPECT_LT(drain_seconds, 5.0);
  const v1::JobInfo after = c.manager().Get(id, false);
  ASSERT_EQ(after.state(), v1::JOB_STATE_RUNNING)
      << "the job finished before the worker was stopped";
  EXPECT_EQ(after.statistics().leased_boxes(), 0u) << "a running task was not completed on stop";
  EXPECT_GT(after.statistics().pending_boxes(), 0u);
  EXPECT_EQ(first->counters().rejected.load(), 0u);

  RunningWorker second(c.channel(), Options("second", 2));
  WaitFor([&] { return c.manager().Get(id, false).state() == v1::JOB_STATE_SUCCEEDED; },
          "the job to finish");
  second.Stop();
  const v1::JobInfo done = c.manager().Get(id, false);
  EXPECT_EQ(done.statistics().leases_expired(), 0u);

  const ReadyProblem ready = ReadyFromTexts(texts);
  LocalDriverOptions local_options;
  local_options.seed = 4;
  const SolveResult local = SolveLocally(ready.prepared.system, ready.params, local_options);
  std::vector<SolutionBox> got = FeedSolutions(c.manager(), id);
  SortCanonically(got, ready.prepared.system.search, {});
  ASSERT_EQ(got.size(), local.solutions.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].path, local.solutions[i].path) << i;
    EXPECT_EQ(got[i].box, local.solutions[i].box) << i;
  }
  EXPECT_EQ(done.statistics().boxes_processed(), local.statistics.boxes_processed);
  EXPECT_EQ(first->counters().boxes.load() + second.counters().boxes.load(),
            local.statistics.boxes_processed);
}

TEST(Worker, CancelledLeasesAreAbandonedAtTheNextHeartbeat) {
  ManagerOptions options;
  options.lease_seconds = 30;
  options.task_boxes = 1000000;
  options.task_ms = 20000;  // a task would run for 20 s unless abandoned
  Coordinator c(options);
  v1::SubmitJobRequest r;
  *r.mutable_problem() = ToProto(Fourbar("0.002"), 1);
  const std::string id = c.manager().Submit(r, "alice").job_id();
  RunningWorker worker(c.channel(), Options("w", 1));
  WaitFor([&] { return c.manager().Get(id, false).statistics().leased_boxes() == 1; }, "a lease");
  c.manager().Cancel(id, "alice", false);
  // The heartbeat tells the worker to abandon the task: it must not complete it (a completion
  // would be rejected), not even when the stop below drains the worker.
  std::this_thread::sleep_for(milliseconds(500));
  EXPECT_LT(worker.Stop(), 1.0);
  EXPECT_EQ(worker.counters().tasks.load(), 0u);
  EXPECT_EQ(worker.counters().rejected.load(), 0u)
      << "the cancelled task was completed instead of abandoned";
  EXPECT_EQ(c.manager().counters().duplicates, 0u);
}

std::string Submit(JobManager& m, const ProblemTexts& texts, uint64_t seed) {
  v1::SubmitJobRequest r;
  *r.mutable_problem() = ToProto(texts, seed);
  return m.Submit(r, "alice").job_id();
}

// Splits the tree `levels` times (one-box tasks, level by level): the job then has up to
// 2^levels pending boxes, each a big subtree, so that tasks leased from it run for long.
void SplitLevels(JobManager& m, int levels) {
  test::HandWorker hand(m);
  for (int level = 0; level < levels; ++level) {
    std::vector<v1::Task> tasks = m.Lease("hand", 256, 0);
    ASSERT_FALSE(tasks.empty());
    std::vector<v1::TaskResult> results;
    for (v1::Task& t : tasks) {
      t.set_budget_boxes(1);
      results.push_back(hand.Explore(t));
    }
    ASSERT_EQ(hand.Complete(results), static_cast<int>(results.size()));
  }
}

void ExpectLocalBoxes(JobManager& m, const std::string& id, const ProblemTexts& texts,
                      uint64_t seed) {
  const ReadyProblem ready = ReadyFromTexts(texts);
  LocalDriverOptions local_options;
  local_options.seed = seed;
  const SolveResult local = SolveLocally(ready.prepared.system, ready.params, local_options);
  std::vector<SolutionBox> got = FeedSolutions(m, id);
  SortCanonically(got, ready.prepared.system.search, {});
  ASSERT_EQ(got.size(), local.solutions.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].path, local.solutions[i].path) << i;
    EXPECT_EQ(got[i].box, local.solutions[i].box) << i;
  }
  EXPECT_EQ(m.Get(id, false).statistics().boxes_processed(), local.statistics.boxes_processed);
}

TEST(Worker, DrainReturnsEveryPrefetchedTaskUnstarted) {
  ManagerOptions options;
  options.lease_seconds = 30;  // a lease not returned would hold the job up for the whole test
  options.task_boxes = 1000000;
  options.task_ms = 20000;  // the running task runs until the drain stops it
  Coordinator c(options);
  const ProblemTexts texts = Fourbar("0.004");
  const std::string id = Submit(c.manager(), texts, 4);
  SplitLevels(c.manager(), 3);
  ASSERT_GE(c.manager().Get(id, false).statistics().pending_boxes(), 5u);

  WorkerOptions o = Options("prefetching", 1);
  o.prefetch = 4;
  auto first = std::make_unique<RunningWorker>(c.channel(), o);
  WaitFor([&] { return c.manager().Get(id, false).statistics().leased_boxes() == 5; },
          "one running and four queued");
  std::this_thread::sleep_for(milliseconds(100));
  EXPECT_LT(first->Stop(), 5.0);
  const v1::JobInfo after = c.manager().Get(id, false);
  ASSERT_EQ(after.state(), v1::JOB_STATE_RUNNING);
  EXPECT_EQ(after.statistics().leased_boxes(), 0u) << "a prefetched lease was not returned";
  // Four queued at the target (SIGMA 0.004: the job takes several times the 100 ms wait). A
  // subtree of this job takes only tens of milliseconds, so in the
  // 100 ms before the stop the running one may end and queued ones start: at least one is still
  // queued (prefetch refills the queue after each start), and none of them may be lost.
  EXPECT_GE(first->counters().returned.load(), 1u);
  EXPECT_LE(first->counters().returned.load(), 4u);
  EXPECT_GE(first->counters().tasks.load(), 1u) << "the running task, stopped at its next box";
  EXPECT_EQ(first->counters().rejected.load(), 0u);

  RunningWorker second(c.channel(), Options("second", 2));
  WaitFor([&] { return c.manager().Get(id, false).state() == v1::JOB_STATE_SUCCEEDED; },
          "the job to finish");
  second.Stop();
  EXPECT_EQ(c.manager().Get(id, false).statistics().leases_expired(), 0u);
  ExpectLocalBoxes(c.manager(), id, texts, 4);
}

// 2027 solutions: more than one NextEvents call carries (2000). The feed used to count the events
// already in its output vector against that limit, so a caller keeping one vector stalled.
TEST(Worker, AFeedLongerThanOneCallEndsWithEverySolution) {
  Coordinator c(ManagerOptions{});
  const ProblemTexts texts = Fourbar("0.008");
  const std::string id = Submit(c.manager(), texts, 4);
  RunningWorker worker(c.channel(), Options("w", 2));
  WaitFor([&] { return c.manager().Get(id, false).state() == v1::JOB_STATE_SUCCEEDED; },
          "the job to finish");
  worker.Stop();
  ASSERT_GT(c.manager().Get(id, false).statistics().solutions(), 2000u);
  ExpectLocalBoxes(c.manager(), id, texts, 4);
}

TEST(Worker, QueuedLeasesAreKeptAliveByTheHeartbeat) {
  ManagerOptions options;
  options.lease_seconds = 0.3;
  options.task_boxes = 1000000;
  options.task_ms = 700;  // a queued task waits longer than a lease lasts
  Coordinator c(options);
  const std::string id = Submit(c.manager(), Fourbar("0.002"), 1);
  SplitLevels(c.manager(), 3);
  WorkerOptions o = Options("w", 1);
  o.prefetch = 2;
  RunningWorker worker(c.channel(), o);
  std::this_thread::sleep_for(milliseconds(2500));
  worker.Stop();
  EXPECT_GE(worker.counters().tasks.load(), 2u);
  EXPECT_EQ(c.manager().Get(id, false).statistics().leases_expired(), 0u);
  EXPECT_EQ(worker.counters().rejected.load(), 0u);
  EXPECT_EQ(c.manager().Get(id, false).statistics().leased_boxes(), 0u);
}

TEST(Worker, CancelledJobsQueuedTasksAreDroppedNotRun) {
  ManagerOptions options;
  options.lease_seconds = 30;
  options.task_boxes = 1000000;
  options.task_ms = 20000;
  Coordinator c(options);
  const std::string id = Submit(c.manager(), Fourbar("0.002"), 1);
  SplitLevels(c.manager(), 3);
  WorkerOptions o = Options("w", 1);
  o.prefetch = 3;
  RunningWorker worker(c.channel(), o);
  WaitFor([&] { return c.manager().Get(id, false).statistics().leased_boxes() == 4; },
          "four leases");
  c.manager().Cancel(id, "alice", false);
  std::this_thread::sleep_for(milliseconds(500));
  EXPECT_LT(worker.Stop(), 1.0);
  EXPECT_EQ(worker.counters().tasks.load(), 0u);
  EXPECT_EQ(worker.counters().returned.load(), 0u) << "revoked queued tasks were returned";
  EXPECT_EQ(worker.counters().rejected.load(), 0u) << "a revoked task was run or delivered";
  EXPECT_EQ(c.manager().counters().duplicates, 0u);
}

// One-box tasks: the round trip dominates, results go out in batches and tasks are prefetched;
// two workers still give exactly the local boxes.
TEST(Worker, TinyTasksThroughTheBatchingPipelineGiveTheLocalBoxes) {
  ManagerOptions options;
  options.lease_seconds = 30;
  options.task_boxes = 1;
  Coordinator c(options);
  const ProblemTexts texts = Fourbar("0.02");
  const std::string id = Submit(c.manager(), texts, 4);
  RunningWorker a(c.channel(), Options("a", 2));
  RunningWorker b(c.channel(), Options("b", 2));
  WaitFor([&] { return c.manager().Get(id, false).state() == v1::JOB_STATE_SUCCEEDED; },
          "the job to finish");
  a.Stop();
  b.Stop();
  const uint64_t tasks = a.counters().tasks + b.counters().tasks;
  const uint64_t calls = a.counters().complete_calls + b.counters().complete_calls;
  EXPECT_EQ(tasks, c.manager().Get(id, false).statistics().boxes_processed()) << "one box per task";
  EXPECT_LE(calls, tasks);
  RecordProperty("tasks_per_complete_call", std::to_string(static_cast<double>(tasks) / calls));
  EXPECT_EQ(a.counters().rejected + b.counters().rejected, 0u);
  ExpectLocalBoxes(c.manager(), id, texts, 4);
}

}  // namespace
}  // namespace cuik
