// JobManager driven by hand, as a worker would drive it (Lease -> ExploreSubtree -> Complete):
// submission errors map to the right codes, a whole job gives exactly SolveLocally's boxes,
// late completions are dropped without losing or repeating work, cancellation and failure stop
// every lease, and the event feed delivers every solution exactly once.
#include "server/job_manager.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <thread>

#include "manager_test_support.h"

namespace cuik {
namespace {

using namespace cuik::test;  // NOLINT: the shared helpers
using Code = ServiceError::Code;

class JobManagerTest : public ManagerFixture {};

TEST_F(JobManagerTest, MalformedProblemIsInvalidArgumentWithLocation) {
  JobManager m(options_);
  const std::regex location(R"(^bad\.cuik:\d+:\d+: )");
  auto [code, message] = ErrorOf(
      [&] { m.Submit(Request("[SYSTEM VARS]\n x : [0, 1]\n[SYSTEM EQS]\n x^2 = ;\n"), "a"); });
  EXPECT_EQ(code, Code::kInvalidArgument);
  EXPECT_TRUE(std::regex_search(message, location)) << message;
  EXPECT_EQ(message.rfind("bad.cuik:4:", 0), 0u) << message;

  std::tie(code, message) =
      ErrorOf([&] { m.Submit(Request("[SYSTEM VARS]\n x : [0, 1]\n", "SIGMA = banana\n"), "a"); });
  EXPECT_EQ(code, Code::kInvalidArgument);
  EXPECT_EQ(message.rfind("bad.param:1:", 0), 0u) << message;
  EXPECT_TRUE(m.List(true).empty());  // nothing was queued
}

TEST_F(JobManagerTest, UnknownJobIsNotFound) {
  JobManager m(options_);
  EXPECT_EQ(ErrorOf([&] { m.Get("j-none", false); }).first, Code::kNotFound);
  EXPECT_EQ(ErrorOf([&] { m.Cancel("j-none", "", true); }).first, Code::kNotFound);
  EXPECT_EQ(ErrorOf([&] { m.Delete("j-none", "", true); }).first, Code::kNotFound);
  EXPECT_EQ(ErrorOf([&] { m.ProblemByHash("00ff"); }).first, Code::kNotFound);
  WatchCursor cursor;
  std::vector<v1::JobEvent> events;
  EXPECT_EQ(ErrorOf([&] { m.NextEvents("j-none", cursor, 0.01, &events); }).first, Code::kNotFound);
}

TEST_F(JobManagerTest, LimitsAndUnsupportedProblemsAreRefused) {
  ManagerOptions tiny = options_;
  tiny.max_problem_bytes = 64;
  JobManager small(tiny);
  auto [code, message] =
      ErrorOf([&] { small.Submit(Request(ExampleTexts("fourbar/fourbar")), "a"); });
  EXPECT_EQ(code, Code::kResourceExhausted);
  EXPECT_NE(message.find("too large"), std::string::npos) << message;

  options_.max_jobs = 1;
  JobManager m(options_);
  std::tie(code, message) = ErrorOf([&] {
    m.Submit(Request("[SYSTEM VARS] q ~ [-pi,pi]\n[SYSTEM EQS]\n Rz(q)*Rz(q)^-1 = Id;\n"), "a");
  });
  EXPECT_EQ(code, Code::kInvalidArgument);
  EXPECT_NE(message.find("matrix"), std::string::npos) << message;
  EXPECT_TRUE(std::regex_search(message, std::regex(R"(^bad\.cuik:\d+:\d+: )"))) << message;

  v1::SubmitJobRequest other_kind = Request(ExampleTexts("fourbar/fourbar"));
  other_kind.set_kind(static_cast<v1::JobKind>(42));
  EXPECT_EQ(ErrorOf([&] { m.Submit(other_kind, "a"); }).first, Code::kInvalidArgument);

  m.Submit(Request(ExampleTexts("fourbar/fourbar")), "a");
  EXPECT_EQ(ErrorOf([&] { m.Submit(Request(ExampleTexts("fourbar/fourbar")), "a"); }).first,
            Code::kResourceExhausted);  // max_jobs unfinished jobs
  EXPECT_EQ(m.List(false).size(), 1u);
}

TEST_F(JobManagerTest, HandDrivenJobGivesTheLocalBoxes) {
  options_.lease_seconds = 5;
  JobManager m(options_);
  const ProblemTexts texts = ExampleTexts("fourbar/fourbar");
  const v1::JobInfo info = m.Submit(Request(texts), "alice");
  EXPECT_EQ(info.state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(info.owner(), "alice");
  EXPECT_EQ(info.statistics().pending_boxes(), 1u);
  EXPECT_EQ(info.variables(), 6);
  HandWorker worker(m);
  worker.Finish(info.job_id());
  v1::JobInfo done;
  const std::vector<SolutionBox> got = FeedSolutions(m, info.job_id(), 0, &done);
  EXPECT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED);
  SolveStatistics local;
  const std::vector<SolutionBox>& want = LocalSolutions("fourbar/fourbar", 1, &local);
  ExpectSameBoxes(got, want, ReadyFromTexts(texts));
  EXPECT_EQ(done.statistics().boxes_processed(), local.boxes_processed);
  EXPECT_EQ(done.statistics().solutions(), want.size());
  EXPECT_EQ(done.statistics().pending_boxes(), 0u);
  EXPECT_EQ(done.statistics().leased_boxes(), 0u);
  EXPECT_EQ(done.statistics().remaining_fraction(), 0.0);
  EXPECT_FALSE(done.statistics().stopped_early());
  EXPECT_EQ(m.counters().duplicates, 0u);
  EXPECT_TRUE(m.Lease("hand", 4, 0).empty());
  EXPECT_EQ(m.active_jobs(), 0);
}

TEST_F(JobManagerTest, SolutionMessagesOfOlderWorkersGiveTheSameBoxes) {
  options_.lease_seconds = 5;
  JobManager m(options_);
  const ProblemTexts texts = ExampleTexts("fourbar/fourbar");
  const std::string id = m.Submit(Request(texts), "alice").job_id();
  HandWorker packed(m), messages(m, true);
  // Taking turns, so that both forms reach the same job.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(40);
  for (int round = 0; m.Get(id, false).state() < v1::JOB_STATE_SUCCEEDED; ++round) {
    ASSERT_LT(std::chrono::steady_clock::now(), give_up) << "job did not finish";
    (round % 2 ? packed : messages).Round();
  }
  ExpectLocalResult(m, id, "fourbar/fourbar");
}

TEST_F(JobManagerTest, MalformedPackedSolutionsAreRefusedWhole) {
  options_.lease_seconds = 5;
  JobManager m(options_);
  const std::string id = m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice").job_id();
  HandWorker worker(m);
  // A result with solutions: explore until one comes back with some, completing the others.
  v1::TaskResult good;
  for (int i = 0; i < 1000 && good.packed_count() == 0; ++i) {
    const std::vector<v1::Task> tasks = m.Lease("hand", 1, 0);
    ASSERT_EQ(tasks.size(), 1u);
    ASSERT_TRUE(tasks[0].packed_solutions());
    v1::TaskResult r = worker.Explore(tasks[0]);
    if (r.packed_count() == 0)
      ASSERT_EQ(worker.Complete({r}), 1);
    else
      good = r;
  }
  ASSERT_GT(good.packed_count(), 0u);
  const uint64_t processed = m.Get(id, false).statistics().boxes_processed();
  const uint64_t found = m.Get(id, false).statistics().solutions();
  v1::TaskResult truncated = good, miscounted = good, outside = good;
  truncated.mutable_packed_solutions()->pop_back();
  miscounted.set_packed_count(good.packed_count() + 1);
  // The first solution's first lower bound far below the leased box.
  std::vector<SolutionBox> sols = SolutionRun::Decode(good.packed_solutions(), good.packed_count());
  sols[0].box[0].lo -= 1e3;
  outside.set_packed_solutions(SolutionRun(sols).data());
  for (const v1::TaskResult& bad : {truncated, miscounted, outside}) EXPECT_EQ(worker.Complete({bad}), 0);
  EXPECT_EQ(m.Get(id, false).statistics().boxes_processed(), processed);
  EXPECT_EQ(m.Get(id, false).statistics().solutions(), found);
  EXPECT_EQ(worker.Complete({good}), 1);  // the lease is still active
  worker.Finish(id);
  EXPECT_EQ(FeedSolutions(m, id, 0, nullptr, true, true).size(), LocalSolutions("fourbar/fourbar").size());
}

TEST_F(JobManagerTest, LateCompletionIsRejectedAndTheBoxIsDoneOnce) {
  JobManager m(options_);
  const ProblemTexts texts = ExampleTexts("fourbar/fourbar");
  const std::string id = m.Submit(Request(texts), "alice").job_id();
  HandWorker worker(m);
  const std::vector<v1::Task> tasks = m.Lease("slow", 1, 0);
  ASSERT_EQ(tasks.size(), 1u);
  const v1::TaskResult late = worker.Explore(tasks[0]);
  std::this_thread::sleep_for(std::chrono::milliseconds(900));  // 3 lease times
  v1::JobInfo info = m.Get(id, false);
  EXPECT_EQ(info.statistics().leases_expired(), 1u);
  EXPECT_EQ(info.statistics().pending_boxes(), 1u);
  EXPECT_EQ(info.statistics().leased_boxes(), 0u);
  EXPECT_EQ(m.Heartbeat("slow", {tasks[0].lease_id()}), std::vector<uint64_t>{tasks[0].lease_id()});
  EXPECT_EQ(worker.Complete({late}), 0);
  EXPECT_EQ(worker.Complete({late}), 0);
  info = m.Get(id, false);
  EXPECT_EQ(info.statistics().duplicate_completions(), 2u);
  EXPECT_EQ(info.statistics().boxes_processed(), 0u);
  EXPECT_EQ(info.statistics().pending_boxes(), 1u);
  EXPECT_EQ(m.counters().duplicates, 2u);

  // The same root goes out again under a new lease id.
  const std::vector<v1::Task> again = m.Lease("fast", 1, 0);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_NE(again[0].lease_id(), tasks[0].lease_id());
  EXPECT_EQ(again[0].root().path(), tasks[0].root().path());
  EXPECT_EQ(worker.Complete({worker.Explore(again[0])}), 1);
  worker.Finish(id);
  ExpectLocalResult(m, id, "fourbar/fourbar");
}

TEST_F(JobManagerTest, HeartbeatKeepsLeasesAlive) {
  JobManager m(options_);
  const std::string id = m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice").job_id();
  const std::vector<v1::Task> tasks = m.Lease("w", 1, 0);
  ASSERT_EQ(tasks.size(), 1u);
  for (int i = 0; i < 8; ++i) {  // 8 x 0.1 s > 2 lease times
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_TRUE(m.Heartbeat("w", {tasks[0].lease_id()}).empty());
  }
  EXPECT_EQ(m.Get(id, false).statistics().leases_expired(), 0u);
  HandWorker worker(m);
  EXPECT_EQ(worker.Complete({worker.Explore(tasks[0])}), 1);
}

TEST_F(JobManagerTest, CancelStopsEveryLease) {
  options_.lease_seconds = 5;
  JobManager m(options_);
  const std::string id = m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice").job_id();
  HandWorker worker(m);
  ASSERT_EQ(worker.Round(1), 1);  // the root, split into pending boxes
  const std::vector<v1::Task> tasks = m.Lease("w", 3, 0);
  ASSERT_EQ(tasks.size(), 3u);
  std::vector<uint64_t> ids;
  std::vector<v1::TaskResult> results;
  for (const v1::Task& t : tasks) {
    ids.push_back(t.lease_id());
    results.push_back(worker.Explore(t));
  }
  EXPECT_TRUE(m.Heartbeat("w", ids).empty());

  EXPECT_EQ(ErrorOf([&] { m.Cancel(id, "bob", false); }).first, Code::kPermissionDenied);
  EXPECT_EQ(ErrorOf([&] { m.Delete(id, "alice", false); }).first, Code::kFailedPrecondition);
  const v1::JobInfo cancelled = m.Cancel(id, "alice", false);
  EXPECT_EQ(cancelled.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(cancelled.statistics().pending_boxes(), 0u);
  EXPECT_EQ(cancelled.statistics().leased_boxes(), 0u);
  std::vector<uint64_t> abandoned = m.Heartbeat("w", ids);
  std::sort(abandoned.begin(), abandoned.end());
  EXPECT_EQ(abandoned, ids);
  EXPECT_EQ(worker.Complete(results), 0);
  EXPECT_TRUE(m.Lease("w", 4, 0).empty());
  v1::JobInfo finished;
  FeedSolutions(m, id, 0, &finished);
  EXPECT_EQ(finished.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(m.active_jobs(), 0);

  EXPECT_EQ(ErrorOf([&] { m.Delete(id, "bob", false); }).first, Code::kPermissionDenied);
  m.Delete(id, "alice", false);
  EXPECT_EQ(ErrorOf([&] { m.Get(id, false); }).first, Code::kNotFound);
}

TEST_F(JobManagerTest, AdminMayCancelAnyJob) {
  JobManager m(options_);
  const std::string id = m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice").job_id();
  EXPECT_EQ(m.Cancel(id, "root", true).state(), v1::JOB_STATE_CANCELLED);
}

TEST_F(JobManagerTest, FailedJobStopsItsLeases) {
  options_.lease_seconds = 5;
  options_.max_pending_boxes = 2;
  JobManager m(options_);
  const std::string id = m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice").job_id();
  HandWorker worker(m);
  // Split the root into exactly two children (a one-box budget), then lease both (as the worker
  // that completes them: another worker seen without a box would be left one of the two).
  const std::vector<v1::Task> root = m.Lease("hand", 1, 0);
  ASSERT_EQ(root.size(), 1u);
  v1::Task one_box = root[0];
  one_box.set_budget_boxes(1);
  ASSERT_EQ(worker.Complete({worker.Explore(one_box)}), 1);
  ASSERT_EQ(m.Get(id, false).statistics().pending_boxes(), 2u);
  const std::vector<v1::Task> tasks = m.Lease("hand", 2, 0);
  ASSERT_EQ(tasks.size(), 2u);
  // The first child comes back with three unfinished boxes: more than the limit, the job fails.
  v1::TaskResult big;
  big.set_lease_id(tasks[0].lease_id());
  big.set_job_id(id);
  for (const char* suffix : {"00", "01", "1"}) {
    v1::BoxNode* node = big.add_unfinished();
    *node = tasks[0].root();
    node->set_path(tasks[0].root().path() + suffix);
  }
  EXPECT_EQ(worker.Complete({big}), 1);
  const v1::JobInfo failed = m.Get(id, false);
  ASSERT_EQ(failed.state(), v1::JOB_STATE_FAILED);
  EXPECT_NE(failed.message().find("pending boxes"), std::string::npos) << failed.message();
  // The other lease is of no use any more: the worker is told to stop, its result is dropped.
  EXPECT_EQ(m.Heartbeat("hand", {tasks[1].lease_id()}), std::vector<uint64_t>{tasks[1].lease_id()});
  EXPECT_EQ(worker.Complete({worker.Explore(tasks[1])}), 0);
  EXPECT_EQ(m.Get(id, false).statistics().leased_boxes(), 0u);
  EXPECT_TRUE(m.Lease("hand", 1, 0).empty());
  EXPECT_EQ(m.active_jobs(), 0);
}

TEST_F(JobManagerTest, EventFeedDeliversEverySolutionOnce) {
  options_.lease_seconds = 5;
  options_.task_boxes = 16;
  JobManager m(options_);
  const ProblemTexts texts = ExampleTexts("fourbar/fourbar");
  const std::string id = m.Submit(Request(texts), "alice").job_id();
  HandWorker worker(m);
  WatchCursor cursor;
  std::vector<v1::JobEvent> events;
  m.NextEvents(id, cursor, 0.01, &events);
  ASSERT_FALSE(events.empty());
  EXPECT_TRUE(events[0].has_accepted());
  EXPECT_EQ(events[0].accepted().job_id(), id);
  // Nothing new: the call waits out its timeout and reports progress.
  std::vector<v1::JobEvent> idle;
  m.NextEvents(id, cursor, 0.01, &idle);
  ASSERT_EQ(idle.size(), 1u);
  EXPECT_TRUE(idle[0].has_progress());

  // Interleave work and feed reads; the feed must be in sequence without gaps or repeats.
  std::vector<uint64_t> sequences;
  int rounds = 0;
  while (!cursor.finished_sent) {
    ASSERT_LT(rounds++, 100000);
    if (m.Get(id, false).state() < v1::JOB_STATE_SUCCEEDED) worker.Round(1);
    std::vector<v1::JobEvent> batch;
    m.NextEvents(id, cursor, 0.001, &batch);
    for (const v1::JobEvent& e : batch) {
      EXPECT_FALSE(e.has_accepted());
      if (e.has_solution()) sequences.push_back(e.solution().sequence());
    }
  }
  const size_t n = LocalSolutions("fourbar/fourbar").size();
  ASSERT_EQ(sequences.size(), n);
  for (size_t i = 0; i < n; ++i) EXPECT_EQ(sequences[i], i);

  // Re-attaching from solution k gives exactly the tail, equal to the full feed's.
  const std::vector<SolutionBox> all = FeedSolutions(m, id);
  const uint64_t k = n / 3;
  const std::vector<SolutionBox> tail = FeedSolutions(m, id, k);
  ASSERT_EQ(tail.size(), n - k);
  for (size_t i = 0; i < tail.size(); ++i) {
    EXPECT_EQ(tail[i].path, all[k + i].path);
    EXPECT_EQ(tail[i].box, all[k + i].box);
  }
  EXPECT_TRUE(FeedSolutions(m, id, n + 5).empty());
  ExpectSameBoxes(all, LocalSolutions("fourbar/fourbar"), ReadyFromTexts(texts));
}

TEST_F(JobManagerTest, LingerHintGrowsWithTheActiveWorkers) {
  options_.max_complete_rate = 100;  // calls per second for the whole pool
  JobManager m(options_);
  EXPECT_EQ(m.LingerHintMs(), 0u) << "no worker yet";
  m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice");
  m.Heartbeat("w0", {});
  EXPECT_EQ(m.LingerHintMs(), 10u) << "1 worker x 1000 / 100 calls/s";
  for (int i = 1; i < 5; ++i) m.Heartbeat("w" + std::to_string(i), {});
  EXPECT_EQ(m.LingerHintMs(), 50u);
  for (int i = 5; i < 100; ++i) m.Heartbeat("w" + std::to_string(i), {});
  EXPECT_EQ(m.LingerHintMs(), 250u) << "capped";
  options_.max_complete_rate = 0;
  JobManager off(options_);
  off.Heartbeat("w0", {});
  EXPECT_EQ(off.LingerHintMs(), 0u) << "0 disables the hint";
}

TEST_F(JobManagerTest, HigherPriorityJobLeasesFirst) {
  options_.lease_seconds = 5;
  JobManager m(options_);
  const ProblemTexts texts = ExampleTexts("fourbar/fourbar");
  const std::string low = m.Submit(Request(texts, 1, 0), "a").job_id();
  const std::string high = m.Submit(Request(texts, 2, 5), "a").job_id();
  const std::vector<v1::Task> first = m.Lease("w", 1, 0);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].job_id(), high);
  EXPECT_EQ(m.Get(high, false).state(), v1::JOB_STATE_RUNNING);
  EXPECT_EQ(m.Get(low, false).state(), v1::JOB_STATE_QUEUED);
  const std::vector<v1::Task> second = m.Lease("w", 1, 0);  // high has nothing pending now
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].job_id(), low);
  EXPECT_NE(second[0].problem_hash(), first[0].problem_hash());  // the seeds differ
}

// A coordinator destroyed mid-job (one lease outstanding) and restarted on its store finishes the
// job with exactly the boxes of an uninterrupted run; a third start sees the finished job.
TEST_F(JobManagerTest, RestartResumesTheJob) {
  const ProblemTexts texts = ExampleTexts("fourbar/fourbar");
  std::string id;
  uint64_t solutions_before = 0;
  {
    JobManager first(options_);
    id = first.Submit(Request(texts), "alice").job_id();
    HandWorker worker(first);
    for (int i = 0; i < 6; ++i) worker.Round(1);
    ASSERT_EQ(first.Lease("w", 1, 0).size(), 1u);  // never completed
    const v1::JobInfo info = first.Get(id, false);
    ASSERT_EQ(info.state(), v1::JOB_STATE_RUNNING);
    solutions_before = info.statistics().solutions();
  }
  {
    JobManager second(options_);
    const v1::JobInfo restored = second.Get(id, false);
    EXPECT_EQ(restored.state(), v1::JOB_STATE_RUNNING);
    EXPECT_EQ(restored.owner(), "alice");
    EXPECT_EQ(restored.statistics().solutions(), solutions_before);
    EXPECT_EQ(restored.statistics().leased_boxes(), 0u);
    EXPECT_GE(restored.statistics().pending_boxes(), 1u);  // the outstanding lease came back
    HandWorker worker(second);
    worker.Finish(id);
  }
  JobManager third(options_);
  EXPECT_EQ(ExpectLocalResult(third, id, "fourbar/fourbar").state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_TRUE(third.Lease("w", 1, 0).empty());
}

// A worker that held a lease before the restart delivers its result afterwards (workers retry
// CompleteTasks across a coordinator restart). It must be recognised as stale even though the new
// coordinator has granted leases of its own meanwhile.
TEST_F(JobManagerTest, CompletionFromBeforeARestartIsStale) {
  options_.lease_seconds = 5;
  const ProblemTexts texts = ExampleTexts("fourbar/fourbar");
  std::string id;
  std::vector<v1::TaskResult> stale;
  {
    JobManager first(options_);
    id = first.Submit(Request(texts), "alice").job_id();
    HandWorker worker(first);
    v1::Task root = first.Lease("hand", 1, 0).at(0);
    root.set_budget_boxes(1);
    ASSERT_EQ(worker.Complete({worker.Explore(root)}), 1);
    const std::vector<v1::Task> children = first.Lease("hand", 2, 0);
    ASSERT_EQ(children.size(), 2u);
    for (const v1::Task& t : children) stale.push_back(worker.Explore(t));
  }
  JobManager second(options_);
  HandWorker worker(second);
  std::vector<v1::Task> fresh = second.Lease("w", 2, 0);
  ASSERT_EQ(fresh.size(), 2u);
  for (const v1::TaskResult& r : stale)
    EXPECT_EQ(worker.Complete({r}), 0)
        << "lease " << r.lease_id() << " was granted before the restart";
  std::vector<v1::TaskResult> results;
  for (const v1::Task& t : fresh) results.push_back(worker.Explore(t));
  EXPECT_EQ(worker.Complete(results), 2);
  worker.Finish(id);
  ExpectLocalResult(second, id, "fourbar/fourbar");
}

// The coordinator stopped after committing a job's last completion but before marking the job
// finished (two separate store writes): the restarted coordinator must finish it, not leave it
// running forever with nothing to lease. The same for a job that had reached N_SOLUTIONS.
TEST_F(JobManagerTest, RestoredJobWithNothingLeftIsFinished) {
  const ReadyProblem ready = ReadyFromTexts(ExampleTexts("fourbar/fourbar"));
  const size_t n = ready.prepared.system.variables.size();
  ProblemTexts limited = ExampleTexts("fourbar/fourbar");
  limited.overrides = {"N_SOLUTIONS=1"};
  const std::vector<SearchNode> none;
  const std::vector<SearchNode> one_left = {{Box(n, Interval(0, 1)), "1"}};
  const std::vector<SolutionBox> solution = {{Box(n, Interval(0.5)), "0", true, false, 0.1}};
  const std::string stats = v1::JobStatistics().SerializeAsString();
  {
    JobStore store(dir_);
    const SearchNode root{Box(n, Interval(0, 1)), ""};
    store.CreateJob(
        {"exhausted", 1, v1::JOB_STATE_RUNNING, "a", 0,
         Request(ExampleTexts("fourbar/fourbar")).problem().SerializeAsString(), 1, "", stats},
        root);
    store.ApplyCompletions({{"exhausted", "", none, solution, 0, stats}});
    store.CreateJob({"enough", 1, v1::JOB_STATE_RUNNING, "a", 0,
                     Request(limited).problem().SerializeAsString(), 2, "", stats},
                    root);
    store.ApplyCompletions({{"enough", "", one_left, solution, 0, stats}});
    store.CreateJob({"broken", 1, v1::JOB_STATE_RUNNING, "a", 0,
                     Request("[SYSTEM VARS] x : [0,").problem().SerializeAsString(), 3, "", stats},
                    root);
  }
  JobManager m(options_);
  for (const char* id : {"exhausted", "enough"}) {
    const v1::JobInfo info = m.Get(id, false);
    ASSERT_EQ(info.state(), v1::JOB_STATE_SUCCEEDED) << id;
    EXPECT_EQ(info.statistics().pending_boxes(), 0u) << id;
    EXPECT_EQ(FeedSolutions(m, id).size(), 1u) << id;
  }
  EXPECT_TRUE(m.Get("enough", false).statistics().stopped_early());
  const v1::JobInfo broken = m.Get("broken", false);
  EXPECT_EQ(broken.state(), v1::JOB_STATE_FAILED);
  EXPECT_NE(broken.message().find("bad.cuik:1:"), std::string::npos) << broken.message();
  EXPECT_EQ(m.active_jobs(), 0);
  EXPECT_TRUE(m.Lease("w", 1, 0).empty());
}

// Two jobs of the same problem share its content hash; deleting one must leave the problem
// fetchable for the other's workers.
TEST_F(JobManagerTest, SharedProblemStaysFetchableAfterADelete) {
  options_.lease_seconds = 5;
  const v1::SubmitJobRequest req = Request(ExampleTexts("fourbar/fourbar"));
  for (const bool delete_newer : {true, false}) {
    JobManager m(options_);
    const v1::JobInfo older = m.Submit(req, "alice");
    const v1::JobInfo newer = m.Submit(req, "alice");
    const std::string hash = ProblemHash(req.problem());
    const std::string gone = delete_newer ? newer.job_id() : older.job_id();
    const std::string kept = delete_newer ? older.job_id() : newer.job_id();
    m.Cancel(gone, "alice", false);
    m.Delete(gone, "alice", false);
    EXPECT_EQ(m.ProblemByHash(hash).cuik_text(), req.problem().cuik_text())
        << "deleted the newer: " << delete_newer;
    HandWorker worker(m);  // fetches the problem afresh
    worker.Finish(kept);
    EXPECT_EQ(m.Get(kept, false).state(), v1::JOB_STATE_SUCCEEDED);
    m.Delete(kept, "alice", false);
    EXPECT_EQ(ErrorOf([&] { m.ProblemByHash(hash); }).first, Code::kNotFound);
  }
}

// A zero budget would hand out tasks that process no box: the job would never progress.
TEST_F(JobManagerTest, ZeroTaskBudgetsStillMakeProgress) {
  options_.lease_seconds = 5;
  options_.task_boxes = 0;
  options_.task_ms = 0;
  JobManager m(options_);
  const std::string id = m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice").job_id();
  const std::vector<v1::Task> tasks = m.Lease("w", 1, 0);
  ASSERT_EQ(tasks.size(), 1u);
  EXPECT_GE(tasks[0].budget_boxes(), 1u);
  EXPECT_GE(tasks[0].budget_ms(), 1u);
  HandWorker worker(m);
  ASSERT_EQ(worker.Complete({worker.Explore(tasks[0])}), 1);
  EXPECT_GE(m.Get(id, false).statistics().boxes_processed(), 1u);
}

}  // namespace
}  // namespace cuik
