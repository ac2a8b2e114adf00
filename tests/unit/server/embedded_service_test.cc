// The whole service in one process over gRPC (EmbeddedService: coordinator + a 2-thread worker,
// driven through JobClient): a job gives exactly SolveLocally's boxes, a watcher re-attaching
// from solution k gets only the rest, and bad requests come back with the right status codes.
#include "client/embedded_service.h"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <vector>

#include "client/job_client.h"
#include "client/problem_loader.h"
#include "proto/convert.h"
#include "solve/local_driver.h"

namespace cuik {
namespace {

ProblemTexts ExampleTexts(const std::string& name) {
  std::string base;
  return ReadProblemTexts({std::string(CUIK_SOURCE_DIR) + "/examples/" + name + ".cuik", "", {}},
                          &base);
}

SolveResult SolveHere(const ReadyProblem& ready, uint64_t seed) {
  LocalDriverOptions options;
  options.seed = seed;
  options.criterion = CriterionOf(ready);
  return SolveLocally(ready.prepared.system, ready.params, options);
}

// Solutions of a raw WatchJob stream from `from` on; checks the stream's shape.
std::vector<v1::Solution> WatchFrom(const std::shared_ptr<grpc::Channel>& channel,
                                    const std::string& id, uint64_t from) {
  auto stub = v1::JobService::NewStub(channel);
  grpc::ClientContext ctx;
  v1::WatchJobRequest req;
  req.set_job_id(id);
  req.set_from_solution(from);
  auto reader = stub->WatchJob(&ctx, req);
  std::vector<v1::JobEvent> events;
  for (v1::JobEvent e; reader->Read(&e);) events.push_back(e);
  EXPECT_TRUE(reader->Finish().ok());
  std::vector<v1::Solution> out;
  if (events.empty()) {
    ADD_FAILURE() << "no events";
    return out;
  }
  EXPECT_TRUE(events.front().has_accepted());
  EXPECT_TRUE(events.back().has_finished());
  for (const v1::JobEvent& e : events)
    if (e.has_solution()) out.push_back(e.solution());
  return out;
}

class EmbeddedServiceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { service_ = new EmbeddedService(2); }
  static void TearDownTestSuite() {
    delete service_;
    service_ = nullptr;
  }
  static EmbeddedService* service_;
};
EmbeddedService* EmbeddedServiceTest::service_ = nullptr;

void ExpectSolvesLikeLocally(EmbeddedService& service, const std::string& name, uint64_t seed) {
  const ProblemTexts texts = ExampleTexts(name);
  const ReadyProblem ready = ReadyFromTexts(texts);
  JobClient client(service.channel(), "");
  const v1::JobInfo job = client.Submit(texts, seed, 0);
  size_t streamed = 0;
  const WatchedJob watched =
      client.Watch(job.job_id(), nullptr, [&](const SolutionBox&) { ++streamed; });
  ASSERT_EQ(watched.final_info.state(), v1::JOB_STATE_SUCCEEDED) << watched.final_info.message();
  EXPECT_EQ(streamed, watched.solutions.size());

  const SolveResult local = SolveHere(ready, seed);
  std::vector<SolutionBox> got = watched.solutions;
  SortCanonically(got, ready.prepared.system.search, CriterionOf(ready));
  ASSERT_EQ(got.size(), local.solutions.size()) << name;
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].path, local.solutions[i].path) << name << " " << i;
    EXPECT_EQ(got[i].box, local.solutions[i].box) << name << " " << i;
    EXPECT_EQ(got[i].verified, local.solutions[i].verified) << name << " " << i;
  }
  EXPECT_EQ(watched.final_info.statistics().boxes_processed(), local.statistics.boxes_processed)
      << name;
  EXPECT_EQ(watched.final_info.statistics().solutions(), local.solutions.size()) << name;
  // Every box starts its LPs from its parent's basis whichever thread solves it, so the LP work is
  // the local run's to the pivot.
  EXPECT_EQ(watched.final_info.statistics().lps_solved(), local.statistics.lps_solved) << name;
  EXPECT_EQ(watched.final_info.statistics().simplex_pivots(), local.statistics.simplex_pivots) << name;
  if (local.statistics.lps_solved > 0) EXPECT_GT(local.statistics.simplex_pivots, 0u) << name;

  // A second client re-attaching from solution k gets exactly solutions k.. of the first watch.
  const uint64_t k = watched.solutions.size() / 2;
  const std::vector<v1::Solution> tail = WatchFrom(service.channel(), job.job_id(), k);
  ASSERT_EQ(tail.size(), watched.solutions.size() - k);
  for (size_t i = 0; i < tail.size(); ++i) {
    EXPECT_EQ(tail[i].sequence(), k + i);
    SolutionBox s;
    ASSERT_TRUE(FromProto(tail[i], &s));
    EXPECT_EQ(s.path, watched.solutions[k + i].path);
    EXPECT_EQ(s.box, watched.solutions[k + i].box);
  }
  const v1::JobInfo info = client.Get(job.job_id(), true);
  EXPECT_EQ(info.state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(info.problem().cuik_text(), texts.cuik_text);
}

TEST_F(EmbeddedServiceTest, Rpr3GivesTheLocalBoxes) {
  ExpectSolvesLikeLocally(*service_, "rpr3/rpr3", 3);
}

TEST_F(EmbeddedServiceTest, FourbarGivesTheLocalBoxes) {
  ExpectSolvesLikeLocally(*service_, "fourbar/fourbar", 5);
}

// The three forms a watcher can ask for (packed batches, the default; batches of Solution
// messages, what clients before packed_solutions got; one event per solution) give the same
// solutions, in the same order, with the same flags.
TEST_F(EmbeddedServiceTest, EveryWatchFormGivesTheSameSolutions) {
  JobClient client(service_->channel(), "");
  const v1::JobInfo job = client.Submit(ExampleTexts("fourbar/fourbar"), 5, 0);
  const WatchedJob packed = client.Watch(job.job_id(), nullptr, nullptr);
  ASSERT_EQ(packed.final_info.state(), v1::JOB_STATE_SUCCEEDED);
  ASSERT_GT(packed.solutions.size(), 100u);
  client.set_packed_solutions(false);
  const WatchedJob messages = client.Watch(job.job_id(), nullptr, nullptr);
  client.set_batch_solutions(false);
  const WatchedJob single = client.Watch(job.job_id(), nullptr, nullptr);
  for (const WatchedJob* other : {&messages, &single}) {
    ASSERT_EQ(other->solutions.size(), packed.solutions.size());
    for (size_t i = 0; i < packed.solutions.size(); ++i) {
      EXPECT_EQ(other->solutions[i].path, packed.solutions[i].path);
      EXPECT_EQ(other->solutions[i].box, packed.solutions[i].box);
      EXPECT_EQ(other->solutions[i].verified, packed.solutions[i].verified);
      EXPECT_EQ(other->solutions[i].seconds, packed.solutions[i].seconds);
    }
  }
}

TEST_F(EmbeddedServiceTest, BadProblemIsInvalidArgumentWithLocation) {
  JobClient client(service_->channel(), "");
  const ProblemTexts bad{
      "bad.cuik", "[SYSTEM VARS]\n x : [0, 1]\n[SYSTEM EQS]\n x^2 = ;\n", "", "", {}};
  try {
    client.Submit(bad, 1, 0);
    ADD_FAILURE() << "no error";
  } catch (const ClientError& e) {
    EXPECT_EQ(e.code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_EQ(std::string(e.what()).rfind("bad.cuik:4:", 0), 0u) << e.what();
  }
  ProblemTexts bad_override = ExampleTexts("rpr3/rpr3");
  bad_override.overrides = {"SIGMA"};
  try {
    client.Submit(bad_override, 1, 0);
    ADD_FAILURE() << "no error";
  } catch (const ClientError& e) {
    EXPECT_EQ(e.code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_NE(std::string(e.what()).find("KEY=VALUE"), std::string::npos) << e.what();
  }
}

TEST_F(EmbeddedServiceTest, UnknownJobIsNotFound) {
  JobClient client(service_->channel(), "");
  for (const auto& call : std::vector<std::function<void()>>{
           [&] { client.Watch("j-none", nullptr, nullptr, 1); },
           [&] { client.Get("j-none", false); }, [&] { client.Cancel("j-none"); }}) {
    try {
      call();
      ADD_FAILURE() << "no error";
    } catch (const ClientError& e) {
      EXPECT_EQ(e.code(), grpc::StatusCode::NOT_FOUND) << e.what();
      EXPECT_NE(std::string(e.what()).find("j-none"), std::string::npos) << e.what();
    }
  }
}

// Reads retry an unreachable coordinator for the window set, and only then fail, as UNAVAILABLE;
// a NOT_FOUND is not retried (UnknownJobIsNotFound runs with the default window of 0).
TEST(JobClientReads, RetryUnreachableForTheWindowSet) {
  JobClient client(grpc::CreateChannel("127.0.0.1:1", grpc::InsecureChannelCredentials()), "");
  for (const double window : {0.0, 1.0}) {
    client.set_read_retry_seconds(window);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      client.Get("j-any", false);
      ADD_FAILURE() << "no error";
    } catch (const ClientError& e) {
      EXPECT_EQ(e.code(), grpc::StatusCode::UNAVAILABLE) << e.what();
    }
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_GE(waited, window);
    EXPECT_LT(waited, window + 5);
  }
}

TEST_F(EmbeddedServiceTest, NotFoundIsNotRetried) {
  JobClient client(service_->channel(), "");
  client.set_read_retry_seconds(30);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(client.Get("j-none", false), ClientError);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5);
}

TEST_F(EmbeddedServiceTest, CancelEndsTheWatch) {
  JobClient client(service_->channel(), "");
  ProblemTexts texts = ExampleTexts("fourbar/fourbar");
  texts.overrides = {"SIGMA=0.001"};  // far too long to finish during the test
  const v1::JobInfo job = client.Submit(texts, 1, 0);
  EXPECT_EQ(client.Cancel(job.job_id()).state(), v1::JOB_STATE_CANCELLED);
  const WatchedJob watched = client.Watch(job.job_id(), nullptr, nullptr);
  EXPECT_EQ(watched.final_info.state(), v1::JOB_STATE_CANCELLED);
  bool listed = false;
  const v1::ListJobsResponse all = client.List(true);
  for (const v1::JobInfo& j : all.jobs()) listed |= j.job_id() == job.job_id();
  EXPECT_TRUE(listed);
  const v1::ListJobsResponse running = client.List(false);
  for (const v1::JobInfo& j : running.jobs()) EXPECT_NE(j.job_id(), job.job_id());
}

}  // namespace
}  // namespace cuik

namespace cuik {
namespace {

// A job that finds solutions all the time still sends periodic progress (0.5 s by default), so
// progress bars move: before, progress went out only when no solution arrived for a whole period.
TEST_F(EmbeddedServiceTest, ProgressFlowsWhileSolutionsStream) {
  JobClient client(service_->channel(), "");
  ProblemTexts texts = ExampleTexts("welding2D/welding2D");
  texts.overrides = {"SIGMA=0.1"};  // about 15,000 solutions over a few seconds
  const v1::JobInfo job = client.Submit(texts, 1, 0);
  int progress = 0;
  uint64_t last_processed = 0;
  bool monotone = true;
  const WatchedJob watched = client.Watch(job.job_id(), [&](const v1::JobStatistics& st) {
    ++progress;
    monotone = monotone && st.boxes_processed() >= last_processed;
    last_processed = st.boxes_processed();
  }, nullptr);
  EXPECT_EQ(watched.final_info.state(), v1::JOB_STATE_SUCCEEDED);
  const ReadyProblem ready = ReadyFromTexts(texts);
  EXPECT_EQ(watched.solutions.size(), SolveHere(ready, 1).solutions.size());
  EXPECT_GE(progress, 1) << "wall " << watched.final_info.statistics().wall_seconds() << " s";
  EXPECT_TRUE(monotone);
}

}  // namespace
}  // namespace cuik
