// Load: 1,000 small jobs submitted at once by 20 concurrent clients through the gRPC service keep
// the coordinator's memory bounded (at the max_jobs limit further submissions are refused with
// RESOURCE_EXHAUSTED and hold nothing; a wave after cancel + delete does not grow it again); 50
// watchers on one job each receive every solution exactly once, in order.
#include <gtest/gtest.h>
#include <unistd.h>

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <fstream>
#include <thread>

#include "../server/manager_test_support.h"
#include "cuik/v1/jobs.grpc.pb.h"
#include "server/services.h"
#include "worker/worker.h"

namespace cuik::test {
namespace {

using grpc::StatusCode;

// Resident set size of this process, in MiB.
double RssMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

class Served {
 public:
  explicit Served(ManagerOptions options) : manager_(options), jobs_(manager_, auth_), work_(manager_, auth_) {
    grpc::ServerBuilder builder;
    builder.RegisterService(&jobs_);
    builder.RegisterService(&work_);
    server_ = builder.BuildAndStart();
  }
  ~Served() {
    manager_.Shutdown();
    server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1));
  }
  JobManager& manager() { return manager_; }
  std::shared_ptr<grpc::Channel> Channel() { return server_->InProcessChannel(grpc::ChannelArguments()); }

 private:
  Authenticator auth_;
  JobManager manager_;
  JobServiceImpl jobs_;
  WorkServiceImpl work_;
  std::unique_ptr<grpc::Server> server_;
};

std::unique_ptr<grpc::ClientContext> Ctx() {
  auto ctx = std::make_unique<grpc::ClientContext>();
  ctx->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  return ctx;
}

// 20 clients submit 50 distinct one-variable problems each, all at once; the count accepted.
int SubmitWave(Served& s, int wave, int* exhausted, int* other) {
  std::atomic<int> ok{0}, full{0}, bad{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < 20; ++c)
    clients.emplace_back([&, c] {
      auto stub = v1::JobService::NewStub(s.Channel());
      for (int k = 0; k < 50; ++k) {
        const double rhs = 0.25 + 1e-6 * (wave * 1000 + c * 50 + k);  // no two problems alike
        v1::SubmitJobRequest req =
            Request("[SYSTEM VARS]\n x : [-1, 1]\n[SYSTEM EQS]\n x^2 = " + std::to_string(rhs) + ";\n");
        v1::SubmitJobResponse resp;
        const grpc::Status st = stub->SubmitJob(Ctx().get(), req, &resp);
        (st.ok() ? ok : st.error_code() == StatusCode::RESOURCE_EXHAUSTED ? full : bad)++;
      }
    });
  for (auto& t : clients) t.join();
  *exhausted = full;
  *other = bad;
  return ok;
}

void CancelAndDeleteAll(Served& s) {
  for (const v1::JobInfo& j : s.manager().List(true)) {
    s.manager().Cancel(j.job_id(), "", true);
    s.manager().Delete(j.job_id(), "", true);
  }
}

class LoadTest : public ManagerFixture {};

TEST_F(LoadTest, ThousandJobsFromTwentyClientsKeepMemoryBounded) {
  options_.max_jobs = 1000;
  Served s(options_);
  const double rss0 = RssMiB();
  int exhausted = 0, other = 0;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(SubmitWave(s, 0, &exhausted, &other), 1000);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(exhausted + other, 0);
  EXPECT_EQ(s.manager().active_jobs(), 1000);
  const double rss1 = RssMiB();
  // The limit: the 1,001st unfinished job is refused, all 1,000 of the next wave too.
  EXPECT_EQ(SubmitWave(s, 1, &exhausted, &other), 0);
  EXPECT_EQ(exhausted, 1000);
  EXPECT_EQ(other, 0);
  const double rss2 = RssMiB();
  CancelAndDeleteAll(s);
  EXPECT_EQ(SubmitWave(s, 2, &exhausted, &other), 1000);
  const double rss3 = RssMiB();
  CancelAndDeleteAll(s);
  std::printf("[ figures ] 1000 jobs submitted by 20 clients in %.2f s; RSS %.1f -> %.1f MiB (%.1f KiB/job); "
              "after 1000 refused: %.1f MiB; after cancel+delete and another 1000: %.1f MiB\n",
              seconds, rss0, rss1, (rss1 - rss0) * 1024 / 1000, rss2, rss3);
  EXPECT_LT(rss1 - rss0, 200.0) << "1000 one-variable jobs should take far less";
  EXPECT_LT(rss2 - rss1, 16.0) << "refused submissions must not hold memory";
  // A later wave reuses what the first freed: growth well under the first wave's.
  EXPECT_LT(rss3 - rss2, 0.5 * (rss1 - rss0) + 16.0);
}

TEST_F(LoadTest, FiftyWatchersEachReceiveEverySolution) {
  options_.lease_seconds = 5;
  Served s(options_);
  const ProblemTexts texts = ExampleTexts("fourbar/fourbar");
  const std::string id = s.manager().Submit(Request(texts), "alice").job_id();
  constexpr int kWatchers = 50;
  std::vector<std::vector<SolutionBox>> got(kWatchers);
  std::vector<grpc::Status> status(kWatchers);
  std::vector<std::thread> watchers;
  for (int w = 0; w < kWatchers; ++w)
    watchers.emplace_back([&, w] {
      auto stub = v1::JobService::NewStub(s.Channel());
      v1::WatchJobRequest req;
      req.set_job_id(id);
      req.set_batch_solutions(w % 2 == 1);  // half read batches, half single events
      req.set_progress_period(0.05);
      auto ctx = Ctx();
      auto reader = stub->WatchJob(ctx.get(), req);
      v1::JobEvent e;
      auto take = [&](const v1::Solution& sol) {
        EXPECT_EQ(sol.sequence(), got[w].size()) << "watcher " << w;
        SolutionBox b;
        EXPECT_TRUE(FromProto(sol, &b));
        got[w].push_back(std::move(b));
      };
      while (reader->Read(&e)) {
        if (e.has_solution()) take(e.solution());
        for (const v1::Solution& sol : e.solutions().solutions()) take(sol);
      }
      status[w] = reader->Finish();
    });
  WorkerOptions wo;
  wo.worker_id = "w";
  wo.threads = 2;
  wo.heartbeat_seconds = 0.05;
  wo.lease_wait_ms = 50;
  Worker worker(s.Channel(), wo);
  std::atomic<bool> stop{false};
  std::thread run([&] { worker.Run(stop); });
  for (auto& t : watchers) t.join();
  stop = true;
  run.join();
  const std::vector<SolutionBox>& want = LocalSolutions("fourbar/fourbar");
  for (int w = 0; w < kWatchers; ++w) {
    EXPECT_TRUE(status[w].ok()) << w << ": " << status[w].error_message();
    ExpectSameBoxes(got[w], want, ReadyFromTexts(texts));
  }
  std::printf("[ figures ] %d watchers each received %zu solutions\n", kWatchers, want.size());
}

}  // namespace
}  // namespace cuik::test
