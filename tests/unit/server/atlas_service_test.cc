// Atlas jobs of the service: the coordinator's atlas equals the local continuation's (BuildAtlas
// with the same batch and seed) chart for chart, however the expansions are spread over workers,
// whatever order their results arrive in, with leases that expire, duplicate and malformed
// completions, and across a coordinator restart from its store; and through real gRPC with the
// real worker code (EmbeddedService).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "atlas/atlas_builder.h"
#include "atlas/atlas_format.h"
#include "client/atlas_problem.h"
#include "client/embedded_service.h"
#include "client/job_client.h"
#include "proto/convert.h"
#include "server/job_manager.h"
#include "worker/atlas_expansions.h"

namespace cuik {
namespace {

// An example's atlas problem, its start in the atlas's coordinates and the local atlas text.
struct AtlasCase {
  std::unique_ptr<AtlasProblem> problem;
  Eigen::VectorXd start;
  std::string local_text;  // BuildAtlas with the job's batch and seed
  ProblemTexts texts;      // what a client submits
};

AtlasCase MakeCase(const std::string& example, int batch, const std::vector<std::string>& overrides = {}) {
  AtlasCase c;
  const std::string path = std::string(CUIK_SOURCE_DIR) + "/examples/" + example + ".cuik";
  c.problem = LoadAtlasProblem({path, "", overrides});
  c.start = c.problem->SimplifiedStart(c.problem->StartFromFile(c.problem->DefaultStartFile()), "start");
  atlas::AtlasOptions o = c.problem->options;
  o.batch = batch;
  if (o.chart.k <= 0) o.chart.k = atlas::ManifoldDimensionAt(*c.problem->equations, c.start, o.chart.epsilon);
  c.local_text = atlas::AtlasText(atlas::BuildAtlas(*c.problem->equations, c.start, o).atlas, c.problem->VariableNames());
  c.texts = c.problem->loaded.texts;
  c.texts.overrides.push_back("DUMMIFY=0");
  return c;
}

v1::SubmitJobRequest AtlasRequest(const AtlasCase& c, int batch) {
  v1::SubmitJobRequest req;
  req.set_kind(v1::JOB_KIND_ATLAS);
  *req.mutable_problem() = ToProto(c.texts, 1);
  req.mutable_atlas()->mutable_start()->Add(c.start.data(), c.start.data() + c.start.size());
  req.mutable_atlas()->set_batch(batch);
  return req;
}

// Plays the workers' part by hand: leases tasks and runs their expansions with the worker's code.
class HandAtlasWorker {
 public:
  explicit HandAtlasWorker(JobManager& manager) : manager_(manager) {}

  v1::TaskResult Expand(const v1::Task& task) {
    auto& problem = problems_[task.problem_hash()];
    if (!problem) {
      const v1::Problem p = manager_.ProblemByHash(task.problem_hash());
      problem = MakeCachedProblem(p, {});
    }
    v1::TaskResult r;
    r.set_lease_id(task.lease_id());
    r.set_job_id(task.job_id());
    RunExpansions(task, *problem, cache_, &r);
    return r;
  }

  // Leases up to n tasks, expands them and completes them in reverse order, one call each.
  int Step(uint32_t n) {
    std::vector<v1::TaskResult> results;
    for (const v1::Task& t : manager_.Lease("hand", n, 0)) results.push_back(Expand(t));
    for (auto it = results.rbegin(); it != results.rend(); ++it) {
      google::protobuf::RepeatedPtrField<v1::TaskResult> one;
      *one.Add() = *it;
      EXPECT_TRUE(manager_.Complete("hand", one)[0]);
    }
    return static_cast<int>(results.size());
  }

  void Finish(const std::string& job, uint32_t n) {
    for (int i = 0; i < 100000 && manager_.Get(job, false).state() < v1::JOB_STATE_SUCCEEDED; ++i) Step(n);
  }

 private:
  JobManager& manager_;
  std::map<std::string, std::shared_ptr<const CachedProblem>> problems_;
  ManifoldCache cache_;
};

std::string AtlasOfJob(JobManager& manager, const std::string& job) {
  const v1::JobInfo info = manager.Get(job, false, /*include_result=*/true);
  EXPECT_EQ(info.state(), v1::JOB_STATE_SUCCEEDED) << info.message();
  return info.atlas_text();
}

TEST(AtlasServiceTest, AtlasDoesNotDependOnHowManyTasksAreOut) {
  const AtlasCase c = MakeCase("welding2D/welding2D", 16);
  for (uint32_t n : {1u, 3u, 64u}) {
    JobManager manager(ManagerOptions{});
    const std::string job = manager.Submit(AtlasRequest(c, 16), "").job_id();
    HandAtlasWorker(manager).Finish(job, n);
    EXPECT_EQ(AtlasOfJob(manager, job), c.local_text) << n << " tasks at a time";
    const v1::JobStatistics st = manager.Get(job, false).statistics();
    EXPECT_EQ(st.open_charts(), 0u);
    EXPECT_GT(st.rounds(), 1u);
  }
}

TEST(AtlasServiceTest, ExpiredLeasesDuplicatesAndMalformedResultsLeaveTheAtlasUnchanged) {
  const AtlasCase c = MakeCase("welding2D/welding2D", 8);
  ManagerOptions options;
  options.lease_seconds = 0.05;
  JobManager manager(options);
  const std::string job = manager.Submit(AtlasRequest(c, 8), "").job_id();
  HandAtlasWorker worker(manager);
  // A task whose worker vanished: its lease expires and the expansions are leased again.
  std::vector<v1::Task> lost = manager.Lease("lost", 1, 0);
  ASSERT_EQ(lost.size(), 1u);
  const v1::TaskResult late = worker.Expand(lost[0]);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  // A malformed result (a chart off the manifold) for a live lease is refused.
  std::vector<v1::Task> tasks = manager.Lease("bad", 1, 0);
  ASSERT_EQ(tasks.size(), 1u);
  v1::TaskResult bad = worker.Expand(tasks[0]);
  bool corrupted = false;
  for (v1::ExpansionOutcome& o : *bad.mutable_expansions())
    if (o.status() == v1::ExpansionOutcome::STATUS_NEW_CHART) {
      o.mutable_frame()->set_centre(0, o.frame().centre(0) + 0.1);
      corrupted = true;
    }
  ASSERT_TRUE(corrupted);
  google::protobuf::RepeatedPtrField<v1::TaskResult> batch;
  *batch.Add() = bad;
  EXPECT_FALSE(manager.Complete("bad", batch)[0]);
  // The late result of the expired lease is dropped.
  *batch.Mutable(0) = late;
  EXPECT_FALSE(manager.Complete("lost", batch)[0]);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));  // the refused lease expires too
  worker.Finish(job, 2);
  EXPECT_EQ(AtlasOfJob(manager, job), c.local_text);
  const v1::JobStatistics st = manager.Get(job, false).statistics();
  EXPECT_GE(st.leases_expired(), 2u);
  EXPECT_GE(st.duplicate_completions(), 1u);
}

TEST(AtlasServiceTest, RestartedCoordinatorReplaysItsRoundsAndEndsWithTheSameAtlas) {
  const AtlasCase c = MakeCase("cyclooctane/cyclooctane", 16, {"DETECT_BIFURCATIONS=1"});
  const std::string dir = std::string(CUIK_BINARY_DIR) + "/atlas_service_test_store";
  std::filesystem::remove_all(dir);
  ManagerOptions options;
  options.data_dir = dir;
  std::string job;
  {
    JobManager manager(options);
    job = manager.Submit(AtlasRequest(c, 16), "").job_id();
    HandAtlasWorker worker(manager);
    for (int i = 0; i < 60; ++i) worker.Step(3);
    // Tasks out when the coordinator stops are redone after the restart.
    EXPECT_FALSE(manager.Lease("gone", 2, 0).empty());
    EXPECT_EQ(manager.Get(job, false).state(), v1::JOB_STATE_RUNNING);
  }
  {
    JobManager manager(options);
    const v1::JobStatistics st = manager.Get(job, false).statistics();
    EXPECT_GT(st.rounds(), 5u);
    EXPECT_GT(st.charts(), 5u);
    HandAtlasWorker(manager).Finish(job, 4);
    EXPECT_EQ(AtlasOfJob(manager, job), c.local_text);
  }
  {  // a finished job serves its stored atlas
    JobManager manager(options);
    EXPECT_EQ(AtlasOfJob(manager, job), c.local_text);
    EXPECT_EQ(manager.Get(job, false).statistics().open_charts(), 0u);
  }
  std::filesystem::remove_all(dir);
}

TEST(AtlasServiceTest, BadAtlasRequestsAreRefused) {
  const AtlasCase c = MakeCase("welding2D/welding2D", 4);
  JobManager manager(ManagerOptions{});
  v1::SubmitJobRequest off = AtlasRequest(c, 4);
  off.mutable_atlas()->set_start(0, off.atlas().start(0) + 0.5);  // off the manifold
  v1::SubmitJobRequest short_start = AtlasRequest(c, 4);
  short_start.mutable_atlas()->mutable_start()->RemoveLast();
  v1::SubmitJobRequest huge_batch = AtlasRequest(c, 1 << 20);
  v1::SubmitJobRequest huge_dimension = AtlasRequest(c, 4);
  huge_dimension.mutable_atlas()->set_dimension(4000000000u);
  for (const auto* req : {&off, &short_start, &huge_batch, &huge_dimension}) {
    try {
      manager.Submit(*req, "");
      ADD_FAILURE() << "accepted";
    } catch (const ServiceError& e) {
      EXPECT_EQ(e.code(), ServiceError::Code::kInvalidArgument) << e.what();
    }
  }
}

TEST(AtlasServiceTest, EmbeddedServiceBuildsTheLocalAtlasOverGrpc) {
  const AtlasCase c = MakeCase("cyclooctane/cyclooctane", 32, {"DETECT_BIFURCATIONS=0"});
  for (int threads : {1, 2}) {
    EmbeddedService service(threads);
    JobClient client(service.channel(), "");
    v1::AtlasSpec spec = AtlasRequest(c, 32).atlas();
    const v1::JobInfo job = client.SubmitAtlas(c.texts, 1, 0, spec);
    const WatchedJob watched = client.Watch(job.job_id(), nullptr, nullptr);
    ASSERT_EQ(watched.final_info.state(), v1::JOB_STATE_SUCCEEDED) << watched.final_info.message();
    EXPECT_EQ(client.Get(job.job_id(), false, true).atlas_text(), c.local_text) << threads << " threads";
  }
}

}  // namespace
}  // namespace cuik
