// Hostile requests, each answered with a clear status and never a crash: problems over the size
// limit or over the transport limit, deeply nested expressions, absurd parameters and ranges,
// unknown or malformed job ids, absurd lease and heartbeat requests, and completions of tasks
// the caller does not hold or that carry malformed boxes. After all of it the coordinator still
// solves a job correctly.
#include <gtest/gtest.h>

#include <grpcpp/grpcpp.h>

#include <cmath>
#include <functional>
#include <regex>
#include <string>

#include "../server/manager_test_support.h"
#include "cuik/v1/jobs.grpc.pb.h"
#include "cuik/v1/work.grpc.pb.h"
#include "server/services.h"

namespace cuik::test {
namespace {

using grpc::StatusCode;

// A coordinator on an in-process channel, with the receive limit cuik-coordinator sets.
class Served {
 public:
  explicit Served(ManagerOptions options) : manager_(options), jobs_(manager_, auth_), work_(manager_, auth_) {
    grpc::ServerBuilder builder;
    builder.RegisterService(&jobs_);
    builder.RegisterService(&work_);
    builder.SetMaxReceiveMessageSize(static_cast<int>(options.max_problem_bytes * 2 + (1 << 20)));
    server_ = builder.BuildAndStart();
    channel_ = server_->InProcessChannel(grpc::ChannelArguments());
    job_stub_ = v1::JobService::NewStub(channel_);
    work_stub_ = v1::WorkService::NewStub(channel_);
  }
  ~Served() {
    manager_.Shutdown();
    server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1));
  }
  JobManager& manager() { return manager_; }
  grpc::Status Submit(const v1::SubmitJobRequest& req, std::string* id = nullptr) {
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    v1::SubmitJobResponse resp;
    grpc::Status s = job_stub_->SubmitJob(&ctx, req, &resp);
    if (id) *id = resp.job().job_id();
    return s;
  }
  v1::JobService::Stub& jobs() { return *job_stub_; }
  v1::WorkService::Stub& work() { return *work_stub_; }

 private:
  Authenticator auth_;
  JobManager manager_;
  JobServiceImpl jobs_;
  WorkServiceImpl work_;
  std::unique_ptr<grpc::Server> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::JobService::Stub> job_stub_;
  std::unique_ptr<v1::WorkService::Stub> work_stub_;
};

// A string literal with its embedded NULs (without the terminator).
template <size_t N>
std::string Bytes(const char (&s)[N]) {
  return std::string(s, N - 1);
}

std::unique_ptr<grpc::ClientContext> Ctx() {
  auto ctx = std::make_unique<grpc::ClientContext>();
  ctx->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  return ctx;
}

class HostileRequestTest : public ManagerFixture {};

TEST_F(HostileRequestTest, HugeProblemsAreResourceExhausted) {
  options_.max_problem_bytes = 1 << 20;
  Served s(options_);
  // Over the coordinator's limit, under the transport's.
  std::string text = "[SYSTEM VARS]\n x : [0, 1]\n[SYSTEM EQS]\n x^2 = 0.25;\n%";
  text.append((1 << 20) + 10, ' ');
  grpc::Status st = s.Submit(Request(text));
  EXPECT_EQ(st.error_code(), StatusCode::RESOURCE_EXHAUSTED) << st.error_message();
  EXPECT_NE(st.error_message().find("too large"), std::string::npos) << st.error_message();
  // Over the transport's limit: refused before any parsing.
  text.append(2 << 20, ' ');
  st = s.Submit(Request(text));
  EXPECT_EQ(st.error_code(), StatusCode::RESOURCE_EXHAUSTED) << st.error_message();
  // 2,000 variables in 2,000 equations, under the byte limit: either refused clearly or queued.
  std::string many = "[SYSTEM VARS]\n";
  for (int i = 0; i < 2000; ++i) many += " v" + std::to_string(i) + " : [-1, 1]\n";
  many += "[SYSTEM EQS]\n";
  for (int i = 0; i < 2000; ++i) many += " v" + std::to_string(i) + "^2 = 0.25;\n";
  std::string id;
  st = s.Submit(Request(many), &id);
  EXPECT_TRUE(st.ok() || st.error_code() == StatusCode::INVALID_ARGUMENT ||
              st.error_code() == StatusCode::RESOURCE_EXHAUSTED)
      << st.error_code() << " " << st.error_message();
  EXPECT_TRUE(s.manager().List(true).size() == (st.ok() ? 1u : 0u));
}

TEST_F(HostileRequestTest, DeeplyNestedExpressionsAreInvalidArgumentWithLocation) {
  Served s(options_);
  for (int depth : {1000, 100000}) {
    const std::string nested = std::string(depth, '(') + "x" + std::string(depth, ')');
    for (const std::string& body : {nested + "^2 = 0.25;", "x^2 = " + nested + ";", std::string(depth, '-') + "x = 0;"}) {
      const grpc::Status st = s.Submit(Request("[SYSTEM VARS]\n x : [-1, 1]\n[SYSTEM EQS]\n " + body + "\n"));
      if (st.ok()) continue;  // a depth the reader accepts is fine; crashing is not
      EXPECT_EQ(st.error_code(), StatusCode::INVALID_ARGUMENT) << st.error_message();
      EXPECT_TRUE(std::regex_search(st.error_message(), std::regex(R"(^bad\.cuik:\d+:\d+: )"))) << st.error_message();
    }
  }
  const std::string unbalanced = std::string(50000, '(') + "x";
  const grpc::Status st = s.Submit(Request("[SYSTEM VARS]\n x : [-1, 1]\n[SYSTEM EQS]\n " + unbalanced + " = 0;\n"));
  EXPECT_EQ(st.error_code(), StatusCode::INVALID_ARGUMENT) << st.error_message();
}

TEST_F(HostileRequestTest, AbsurdParametersAndRangesAreRefusedWithLocation) {
  Served s(options_);
  const std::string good_eqs = "[SYSTEM EQS]\n x^2 = 0.25;\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[SYSTEM VARS]\n x : [1, -1]\n" + good_eqs, ""},                          // empty range
      {"[SYSTEM VARS]\n x : [0, 1e999]\n" + good_eqs, ""},                       // overflowing literal
      {"[SYSTEM VARS]\n x : [-1, 1]\n" + good_eqs, "SIGMA = -1\n"},              // negative precision
      {"[SYSTEM VARS]\n x : [-1, 1]\n" + good_eqs, "SIGMA = 1e999\n"},
      {"[SYSTEM VARS]\n x : [-1, 1]\n" + good_eqs, "N_SOLUTIONS = -5\n"},
      {"[SYSTEM VARS]\n x : [-1, 1]\n" + good_eqs, "NO_SUCH_PARAMETER = 3\n"},
      {"[SYSTEM VARS]\n x : [-1, 1]\n" + good_eqs, Bytes("SIGMA = \0\x01\x7f\n")},
      {Bytes("[SYSTEM VARS]\n x : [-1, 1]\n\0\x01\x1b[2J\u00e9"), ""},  // control bytes
  };
  for (const auto& [cuik, param] : cases) {
    v1::SubmitJobRequest req = Request(cuik, param);
    if (param.empty()) req.mutable_problem()->clear_param_text();
    const grpc::Status st = s.Submit(req);
    EXPECT_EQ(st.error_code(), StatusCode::INVALID_ARGUMENT) << cuik << param << " -> " << st.error_message();
    EXPECT_TRUE(std::regex_search(st.error_message(), std::regex(R"(^bad\.(cuik|param):\d+:\d+: )")))
        << st.error_message();
  }
  EXPECT_TRUE(s.manager().List(true).empty());
}

TEST_F(HostileRequestTest, UnknownAndMalformedJobIdsAreNotFound) {
  Served s(options_);
  for (const std::string& id : {std::string(), std::string("j-none"), std::string(100000, 'j'),
                                Bytes("\0\x01/../'; DROP TABLE jobs;--")}) {
    v1::GetJobRequest get;
    get.set_job_id(id);
    v1::JobInfo info;
    EXPECT_EQ(s.jobs().GetJob(Ctx().get(), get, &info).error_code(), StatusCode::NOT_FOUND);
    v1::CancelJobRequest cancel;
    cancel.set_job_id(id);
    EXPECT_EQ(s.jobs().CancelJob(Ctx().get(), cancel, &info).error_code(), StatusCode::NOT_FOUND);
    v1::DeleteJobRequest del;
    del.set_job_id(id);
    v1::DeleteJobResponse del_resp;
    EXPECT_EQ(s.jobs().DeleteJob(Ctx().get(), del, &del_resp).error_code(), StatusCode::NOT_FOUND);
    v1::WatchJobRequest watch;
    watch.set_job_id(id);
    watch.set_from_solution(~0ull);
    auto ctx = Ctx();
    auto reader = s.jobs().WatchJob(ctx.get(), watch);
    v1::JobEvent e;
    EXPECT_FALSE(reader->Read(&e));
    EXPECT_EQ(reader->Finish().error_code(), StatusCode::NOT_FOUND);
    v1::GetProblemRequest problem;
    problem.set_problem_hash(id);
    v1::GetProblemResponse problem_resp;
    EXPECT_EQ(s.work().GetProblem(Ctx().get(), problem, &problem_resp).error_code(), StatusCode::NOT_FOUND);
  }
}

// Strings that are not UTF-8 cannot even be parsed as the request (proto3 `string` fields): the
// wire layer refuses them with INTERNAL before any handler runs, and the coordinator carries on.
TEST_F(HostileRequestTest, InvalidUtf8IsRefusedBeforeAnyHandler) {
  Served s(options_);
  v1::GetJobRequest get;
  get.set_job_id(Bytes("j-\xff\xfe"));
  v1::JobInfo info;
  EXPECT_EQ(s.jobs().GetJob(Ctx().get(), get, &info).error_code(), StatusCode::INTERNAL);
  EXPECT_EQ(s.Submit(Request(Bytes("[SYSTEM VARS]\n x : [-1, 1]\n\xff"))).error_code(), StatusCode::INTERNAL);
  EXPECT_TRUE(s.manager().List(true).empty());
  EXPECT_TRUE(s.Submit(Request("[SYSTEM VARS]\n x : [-1, 1]\n[SYSTEM EQS]\n x^2 = 0.25;\n")).ok());
}

// One-box tasks of the fourbar; returns the job id.
std::string SubmitFourbar(Served& s) {
  std::string id;
  EXPECT_TRUE(s.Submit(Request(ExampleTexts("fourbar/fourbar")), &id).ok());
  return id;
}

TEST_F(HostileRequestTest, AbsurdLeaseAndHeartbeatRequestsAreBounded) {
  options_.lease_seconds = 5;
  Served s(options_);
  SubmitFourbar(s);
  v1::LeaseTasksRequest lease;
  lease.set_worker_id(std::string(10000, 'w'));
  lease.set_max_tasks(~0u);
  lease.set_wait_ms(~0u);  // capped by the service: must not hang
  v1::LeaseTasksResponse leased;
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(s.work().LeaseTasks(Ctx().get(), lease, &leased).ok());
  EXPECT_EQ(leased.tasks_size(), 1);  // the root: nothing else exists yet
  lease.set_max_tasks(0);
  lease.set_wait_ms(100);
  leased.Clear();
  EXPECT_TRUE(s.work().LeaseTasks(Ctx().get(), lease, &leased).ok());  // nothing left, bounded wait
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(31));
  v1::HeartbeatRequest beat;
  beat.set_worker_id("w");
  for (uint64_t i = 0; i < 100000; ++i) beat.add_lease_ids(i * 7919 + 1);
  beat.set_threads(~0u);
  v1::HeartbeatResponse beat_resp;
  EXPECT_TRUE(s.work().Heartbeat(Ctx().get(), beat, &beat_resp).ok());
}

TEST_F(HostileRequestTest, CompletingATaskNotHeldOrMalformedIsRejectedAndHarmless) {
  options_.lease_seconds = 5;
  Served s(options_);
  const std::string id = SubmitFourbar(s);
  HandWorker hand(s.manager());
  const std::vector<v1::Task> tasks = s.manager().Lease("w", 1, 0);
  ASSERT_EQ(tasks.size(), 1u);
  const v1::TaskResult good = hand.Explore(tasks[0]);

  auto complete = [&](const v1::TaskResult& r) {
    v1::CompleteTasksRequest req;
    req.set_worker_id("w");
    *req.add_results() = r;
    v1::CompleteTasksResponse resp;
    const grpc::Status st = s.work().CompleteTasks(Ctx().get(), req, &resp);
    EXPECT_TRUE(st.ok()) << st.error_message();
    return resp.accepted_size() == 1 && resp.accepted(0);
  };
  v1::TaskResult never = good;  // a lease id never granted
  never.set_lease_id(987654321);
  EXPECT_FALSE(complete(never));
  v1::TaskResult other_job = good;  // the right lease, another job's id
  other_job.set_job_id("j-other");
  EXPECT_FALSE(complete(other_job));
  ASSERT_GT(good.unfinished_size(), 0);  // a 64-box budget leaves boxes of the fourbar open
  auto mutated = [&](const std::function<void(v1::BoxNode*)>& change) {
    v1::TaskResult r = good;
    change(r.mutable_unfinished(0));
    return r;
  };
  EXPECT_FALSE(complete(mutated([](v1::BoxNode* b) { b->add_bounds(0); b->add_bounds(1); })));  // dimension
  EXPECT_FALSE(complete(mutated([](v1::BoxNode* b) { b->add_bounds(0); })));   // odd bound count
  EXPECT_FALSE(complete(mutated([](v1::BoxNode* b) { b->set_bounds(0, 5); b->set_bounds(1, -5); })));  // empty
  EXPECT_FALSE(complete(mutated([](v1::BoxNode* b) { b->set_bounds(0, std::nan("")); })));
  EXPECT_FALSE(complete(mutated([](v1::BoxNode* b) { b->set_bounds(1, 1e9); })));  // outside the lease
  v1::TaskResult bad_solution = good;
  *bad_solution.add_solutions()->mutable_box() = mutated([](v1::BoxNode* b) { b->set_bounds(0, -1e9); }).unfinished(0);
  EXPECT_FALSE(complete(bad_solution));
  v1::JobInfo info = s.manager().Get(id, false);
  EXPECT_EQ(info.statistics().boxes_processed(), 0u);  // nothing of the above was applied

  EXPECT_TRUE(complete(good));   // the genuine result still counts, once
  EXPECT_FALSE(complete(good));  // and a replay does not
  hand.Finish(id);
  v1::JobInfo done;
  SolveStatistics local;
  ExpectSameBoxes(FeedSolutions(s.manager(), id, 0, &done), LocalSolutions("fourbar/fourbar", 1, &local),
                  ReadyFromTexts(ExampleTexts("fourbar/fourbar")));
  EXPECT_EQ(done.statistics().boxes_processed(), local.boxes_processed);
}

}  // namespace
}  // namespace cuik::test
