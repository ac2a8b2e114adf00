// Planning jobs of the service: the job's path is the local planner's path for the lowest seed that
// succeeds, whatever the number of tasks out and across a coordinator restart; forged paths,
// unknown planners and queries off the manifold are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "atlas/atlas_format.h"
#include "client/atlas_problem.h"
#include "client/embedded_service.h"
#include "client/job_client.h"
#include "client/plan_query.h"
#include "plan/planner_registry.h"
#include "proto/convert.h"
#include "proto/plan_convert.h"
#include "server/job_manager.h"
#include "worker/plan_attempts.h"

namespace cuik {
namespace {

// The welding query on the equations alone (the service does not check collisions).
struct PlanCase {
  std::unique_ptr<AtlasProblem> problem;
  plan::ConstrainedSpace space;
  plan::PlanQuery query;
  ProblemTexts texts;
};

PlanCase MakeCase() {
  PlanCase c;
  const std::string base = std::string(CUIK_SOURCE_DIR) + "/examples/welding_plan/welding_plan";
  c.problem = LoadAtlasProblem({base + ".world", "", {}}, /*with_collisions=*/false);
  c.space = PlanningSpace(*c.problem, 2);
  c.query = ReadPlanQuery(*c.problem, c.space, base + ".joints");
  c.texts = c.problem->loaded.texts;
  c.texts.overrides.push_back("DUMMIFY=0");
  return c;
}

v1::SubmitJobRequest PlanRequest(const PlanCase& c, const std::string& planner, int attempts, uint64_t seed) {
  v1::SubmitJobRequest req;
  req.set_kind(v1::JOB_KIND_PLAN);
  *req.mutable_problem() = ToProto(c.texts, seed);
  v1::PlanSpec* spec = req.mutable_plan();
  spec->set_planner(planner);
  spec->mutable_start()->Add(c.query.start.data(), c.query.start.data() + c.query.start.size());
  spec->mutable_goal()->Add(c.query.goal.data(), c.query.goal.data() + c.query.goal.size());
  spec->set_attempts(attempts);
  spec->set_dimension(2);
  return req;
}

// The path the planner gives here for seed, flattened as the wire holds it.
std::vector<double> LocalPath(const PlanCase& c, const std::string& planner, uint64_t seed) {
  const plan::PlanResult r = plan::MakePlanner(planner)->Plan(
      c.space, c.query, PlanningLimits(c.problem->loaded.ready.params, seed), PlanningOptions(*c.problem));
  EXPECT_TRUE(r.solved);
  std::vector<double> flat;
  for (const Eigen::VectorXd& x : r.path.points) flat.insert(flat.end(), x.data(), x.data() + x.size());
  return flat;
}

std::vector<double> JobPath(JobManager& manager, const std::string& job) {
  const v1::JobInfo info = manager.Get(job, false, true);
  EXPECT_EQ(info.state(), v1::JOB_STATE_SUCCEEDED) << info.message();
  return {info.plan_result().path().begin(), info.plan_result().path().end()};
}

class HandPlanWorker {
 public:
  explicit HandPlanWorker(JobManager& manager) : manager_(manager) {}
  v1::TaskResult Run(const v1::Task& task) {
    auto& problem = problems_[task.problem_hash()];
    if (!problem) {
      const v1::Problem p = manager_.ProblemByHash(task.problem_hash());
      problem = MakeCachedProblem(p, {});
    }
    v1::TaskResult r;
    r.set_lease_id(task.lease_id());
    r.set_job_id(task.job_id());
    RunPlanAttempt(task, *problem, cache_, &r);
    return r;
  }
  bool Complete(const v1::TaskResult& r) {
    google::protobuf::RepeatedPtrField<v1::TaskResult> one;
    *one.Add() = r;
    return manager_.Complete("hand", one)[0];
  }
  // Leases up to n attempts and completes them in reverse order.
  void Finish(const std::string& job, uint32_t n) {
    while (manager_.Get(job, false).state() < v1::JOB_STATE_SUCCEEDED) {
      std::vector<v1::TaskResult> results;
      for (const v1::Task& t : manager_.Lease("hand", n, 0)) results.push_back(Run(t));
      for (auto it = results.rbegin(); it != results.rend(); ++it) EXPECT_TRUE(Complete(*it));
    }
  }

 private:
  JobManager& manager_;
  std::map<std::string, std::shared_ptr<const CachedProblem>> problems_;
  ManifoldCache cache_;
};

TEST(PlanServiceTest, PathIsTheLowestSeedsWhateverTheTasksOut) {
  const PlanCase c = MakeCase();
  for (const char* planner : {"atlasrrt", "atlastrrt"}) {
    const std::vector<double> want = LocalPath(c, planner, 5);
    for (uint32_t n : {1u, 4u}) {
      JobManager manager(ManagerOptions{});
      const std::string job = manager.Submit(PlanRequest(c, planner, 4, 5), "").job_id();
      HandPlanWorker(manager).Finish(job, n);
      EXPECT_EQ(JobPath(manager, job), want) << planner << " " << n;
      EXPECT_EQ(manager.Get(job, false).statistics().attempts_done(), 4u);
    }
  }
}

TEST(PlanServiceTest, ForgedPathsAreRefusedAndOutcomesSurviveARestart) {
  const PlanCase c = MakeCase();
  const std::string dir = std::string(CUIK_BINARY_DIR) + "/plan_service_test_store";
  std::filesystem::remove_all(dir);
  ManagerOptions options;
  options.data_dir = dir;
  options.lease_seconds = 0.2;
  std::string job;
  {
    JobManager manager(options);
    job = manager.Submit(PlanRequest(c, "atlasrrt", 3, 1), "").job_id();
    HandPlanWorker worker(manager);
    std::vector<v1::Task> tasks = manager.Lease("hand", 2, 0);
    ASSERT_EQ(tasks.size(), 2u);
    v1::TaskResult forged = worker.Run(tasks[0]);
    ASSERT_TRUE(forged.plan().solved());
    forged.mutable_plan()->set_path(2, forged.plan().path(2) + 0.3);  // a point off the manifold
    EXPECT_FALSE(worker.Complete(forged));
    v1::TaskResult wrong_seed = worker.Run(tasks[1]);
    wrong_seed.mutable_plan()->set_seed(77);
    EXPECT_FALSE(worker.Complete(wrong_seed));
    EXPECT_TRUE(worker.Complete(worker.Run(tasks[1])));  // seed 2's outcome is recorded
  }
  {
    JobManager manager(options);
    EXPECT_EQ(manager.Get(job, false).statistics().attempts_done(), 1u);
    HandPlanWorker(manager).Finish(job, 3);
    EXPECT_EQ(JobPath(manager, job), LocalPath(c, "atlasrrt", 1));
  }
  std::filesystem::remove_all(dir);
}

// A query no attempt solves: MAX_NODES_RRT = 2 leaves AtlasRRT its two roots and their charts (with
// more nodes its first branch, straight to the goal, succeeds here). The job fails, and its result
// is the first seed's attempt with the tree and atlas `cuik plan --seed` writes for it, however the
// attempts complete and after a restart.
TEST(PlanServiceTest, AJobWithNoPathReturnsTheFirstSeedsTreeAndAtlas) {
  PlanCase c = MakeCase();
  c.texts.overrides.push_back("MAX_NODES_RRT=2");
  const uint64_t first = 3;
  plan::PlannerLimits limits = PlanningLimits(c.problem->loaded.ready.params, first);
  limits.max_nodes = 2;
  const plan::PlanResult local =
      plan::MakePlanner("atlasrrt")->Plan(c.space, c.query, limits, PlanningOptions(*c.problem));
  ASSERT_FALSE(local.solved) << "the query must stay unsolved for this test to mean anything";
  ASSERT_TRUE(local.atlas);
  const std::string local_atlas = atlas::AtlasText(*local.atlas, c.problem->VariableNames());
  const std::string dir = std::string(CUIK_BINARY_DIR) + "/plan_service_failed_store";
  const auto expect_first_seeds = [&](JobManager& manager, const std::string& job, const std::string& what) {
    const v1::JobInfo info = manager.Get(job, false, true);
    EXPECT_EQ(info.state(), v1::JOB_STATE_FAILED) << what;
    const v1::PlanOutcome& r = info.plan_result();
    EXPECT_FALSE(r.solved()) << what;
    EXPECT_EQ(r.seed(), first) << what;
    plan::SearchTree tree;
    ASSERT_TRUE(FromProto(r.tree(), c.space.ambient_dim(), &tree)) << what;
    ASSERT_EQ(tree.nodes.size(), local.tree.nodes.size()) << what;
    for (size_t i = 0; i < tree.nodes.size(); ++i) {
      EXPECT_EQ(tree.nodes[i].x, local.tree.nodes[i].x) << what << ", node " << i;
      EXPECT_EQ(tree.nodes[i].parent, local.tree.nodes[i].parent) << what << ", node " << i;
    }
    EXPECT_EQ(r.atlas_text(), local_atlas) << what;
  };
  for (uint32_t n : {1u, 3u}) {  // 3: the later seeds complete first
    std::filesystem::remove_all(dir);
    ManagerOptions options;
    options.data_dir = dir;
    std::string job;
    {
      JobManager manager(options);
      job = manager.Submit(PlanRequest(c, "atlasrrt", 3, first), "").job_id();
      HandPlanWorker(manager).Finish(job, n);
      EXPECT_EQ(manager.Get(job, false).statistics().attempts_done(), 3u);
      EXPECT_EQ(manager.Get(job, false).statistics().attempts_solved(), 0u);
      expect_first_seeds(manager, job, std::to_string(n) + " out");
    }
    JobManager restarted(options);
    expect_first_seeds(restarted, job, std::to_string(n) + " out, restarted");
  }
  std::filesystem::remove_all(dir);
}

TEST(PlanServiceTest, BadPlanningRequestsAreRefused) {
  const PlanCase c = MakeCase();
  JobManager manager(ManagerOptions{});
  v1::SubmitJobRequest unknown = PlanRequest(c, "nosuchplanner", 1, 1);
  v1::SubmitJobRequest off = PlanRequest(c, "atlasrrt", 1, 1);
  off.mutable_plan()->set_goal(0, off.plan().goal(0) + 0.5);
  v1::SubmitJobRequest short_start = PlanRequest(c, "atlasrrt", 1, 1);
  short_start.mutable_plan()->mutable_start()->RemoveLast();
  for (const auto* req : {&unknown, &off, &short_start}) {
    try {
      manager.Submit(*req, "");
      ADD_FAILURE() << "accepted";
    } catch (const ServiceError& e) {
      EXPECT_EQ(e.code(), ServiceError::Code::kInvalidArgument) << e.what();
    }
  }
}

TEST(PlanServiceTest, EmbeddedServicePlansOverGrpc) {
  const PlanCase c = MakeCase();
  EmbeddedService service(2);
  JobClient client(service.channel(), "");
  const v1::JobInfo job = client.Submit(PlanRequest(c, "atlasrrt", 6, 11));
  const WatchedJob watched = client.Watch(job.job_id(), nullptr, nullptr);
  ASSERT_EQ(watched.final_info.state(), v1::JOB_STATE_SUCCEEDED) << watched.final_info.message();
  const v1::PlanOutcome best = client.Get(job.job_id(), false, true).plan_result();
  EXPECT_EQ(best.seed(), 11u);
  EXPECT_EQ(std::vector<double>(best.path().begin(), best.path().end()), LocalPath(c, "atlasrrt", 11));
}

}  // namespace
}  // namespace cuik
