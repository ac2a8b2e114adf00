// Atlas and planning jobs the service runs like the local commands beyond scalar equations with
// collisions: a JOINTS world (welding_plan with REPRESENTATION = JOINTS: matrix loop equations
// over the joint angles, the beam checked by forward kinematics) gives the local atlas and the
// local path, tree and atlas of the lowest seed that succeeds, whatever the tasks out or the
// worker threads; and `--avoid-singularities` on the five-bar leg (examples/fivebar_avoid) gives
// the local margin-keeping path, with every point at sigma_min >= margin, while a path that
// breaks the margin is refused by the coordinator.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "../singular_plan/fivebar_avoid_support.h"
#include "atlas/atlas_builder.h"
#include "atlas/atlas_format.h"
#include "client/atlas_problem.h"
#include "client/embedded_service.h"
#include "client/job_client.h"
#include "client/plan_query.h"
#include "client/singular_margin.h"
#include "client/world_geometry.h"
#include "plan/planner_registry.h"
#include "proto/convert.h"
#include "proto/plan_convert.h"
#include "proto/singular_convert.h"
#include "hand_worker.h"
#include "server/job_manager.h"
#include "worker/atlas_expansions.h"
#include "worker/plan_attempts.h"

namespace cuik {
namespace {

const std::string kWelding = std::string(CUIK_SOURCE_DIR) + "/examples/welding_plan/welding_plan";

// A query as `cuik plan` reads it, and what `--server` submits for it.
struct Case {
  std::unique_ptr<AtlasProblem> problem;
  plan::ConstrainedSpace space;
  plan::PlanQuery query;
  ProblemTexts texts;
  std::optional<v1::WorldGeometry> geometry;
};

Case MakeCase(const std::string& base, const std::vector<std::string>& overrides, bool collisions = true) {
  Case c;
  c.problem = LoadAtlasProblem({base + ".world", "", overrides}, collisions);
  c.space = PlanningSpace(*c.problem, 2);
  c.query = ReadPlanQuery(*c.problem, c.space, base + ".joints");
  c.texts = c.problem->loaded.texts;
  c.texts.overrides.push_back("DUMMIFY=0");
  c.geometry = ShippedGeometry(*c.problem);
  return c;
}

Case JointsCase(bool collisions = true) { return MakeCase(kWelding, {"REPRESENTATION=JOINTS"}, collisions); }

v1::SubmitJobRequest JobRequest(const Case& c, v1::JobKind kind, uint64_t seed) {
  v1::SubmitJobRequest req;
  req.set_kind(kind);
  *req.mutable_problem() = ToProto(c.texts, seed);
  if (c.geometry) *req.mutable_problem()->mutable_world() = *c.geometry;
  return req;
}

v1::SubmitJobRequest PlanRequest(const Case& c, int attempts, uint64_t seed) {
  v1::SubmitJobRequest req = JobRequest(c, v1::JOB_KIND_PLAN, seed);
  v1::PlanSpec* spec = req.mutable_plan();
  spec->set_planner("atlasrrt");
  spec->mutable_start()->Add(c.query.start.data(), c.query.start.data() + c.query.start.size());
  spec->mutable_goal()->Add(c.query.goal.data(), c.query.goal.data() + c.query.goal.size());
  spec->set_attempts(attempts);
  spec->set_dimension(2);
  return req;
}

v1::SubmitJobRequest AtlasRequest(const Case& c, int batch) {
  v1::SubmitJobRequest req = JobRequest(c, v1::JOB_KIND_ATLAS, 1);
  req.mutable_atlas()->mutable_start()->Add(c.query.start.data(), c.query.start.data() + c.query.start.size());
  req.mutable_atlas()->set_batch(batch);
  req.mutable_atlas()->set_dimension(2);
  return req;
}

std::vector<double> Flat(const plan::Path& path) {
  std::vector<double> flat;
  for (const Eigen::VectorXd& x : path.points) flat.insert(flat.end(), x.data(), x.data() + x.size());
  return flat;
}

std::vector<double> Flat(const google::protobuf::RepeatedField<double>& values) {
  return {values.begin(), values.end()};
}

// The local result of the lowest seed in [first, first + attempts) that finds a path in space.
plan::PlanResult LowestLocal(const Case& c, const plan::ConstrainedSpace& space, uint64_t first, int attempts,
                             uint64_t* seed) {
  for (uint64_t s = first; s < first + attempts; ++s) {
    plan::PlanResult r = plan::MakePlanner("atlasrrt")->Plan(
        space, c.query, PlanningLimits(c.problem->loaded.ready.params, s), PlanningOptions(*c.problem));
    if (r.solved) {
      *seed = s;
      return r;
    }
  }
  ADD_FAILURE() << "no local seed solved the query";
  return {};
}

using testing::HandWorker;

TEST(JointsServiceTest, JointsWorldIsShippedAsJoints) {
  const Case c = JointsCase();
  ASSERT_TRUE(c.problem->joints_world());
  ASSERT_TRUE(c.problem->prepared.system.HasMatrixEquations()) << "the loop stays a matrix equation";
  ASSERT_TRUE(c.problem->options.valid) << "the beam is checked";
  ASSERT_TRUE(c.geometry);
  EXPECT_TRUE(c.geometry->keep_joints());
  EXPECT_EQ(c.space.ambient_dim(), c.problem->loaded.world->mechanism->dofs().size) << "joint angles only";
  // Without the flag the coordinator regenerates the solvable (FLINKS) equations, which are not
  // the problem's: refused, never a silent switch of representation.
  v1::SubmitJobRequest req = PlanRequest(c, 1, 1);
  req.mutable_problem()->mutable_world()->set_keep_joints(false);
  JobManager manager(ManagerOptions{});
  try {
    manager.Submit(req, "");
    ADD_FAILURE() << "a JOINTS problem with the FLINKS geometry was accepted";
  } catch (const ServiceError& e) {
    EXPECT_EQ(e.code(), ServiceError::Code::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("does not generate"), std::string::npos) << e.what();
  }
}

TEST(JointsServiceTest, AtlasJobEqualsTheLocalJointsAtlas) {
  const Case c = JointsCase();
  const Case blind = JointsCase(/*collisions=*/false);
  for (int batch : {1, 8}) {
    atlas::AtlasOptions o = c.problem->options;
    o.batch = batch;
    o.chart.k = 2;
    const atlas::AtlasBuild build = atlas::BuildAtlas(*c.problem->equations, c.query.start, o);
    const std::string local = atlas::AtlasText(build.atlas, c.problem->VariableNames());
    atlas::AtlasOptions ob = blind.problem->options;
    ob.batch = batch;
    ob.chart.k = 2;
    ASSERT_NE(local, atlas::AtlasText(atlas::BuildAtlas(*blind.problem->equations, c.query.start, ob).atlas,
                                      c.problem->VariableNames()))
        << "the beam changes the atlas";
    for (uint32_t tasks_out : {1u, 3u}) {
      JobManager manager(ManagerOptions{});
      const std::string job = manager.Submit(AtlasRequest(c, batch), "").job_id();
      HandWorker(manager).Finish(job, tasks_out);
      const v1::JobInfo info = manager.Get(job, false, true);
      ASSERT_EQ(info.state(), v1::JOB_STATE_SUCCEEDED) << info.message();
      EXPECT_EQ(info.statistics().charts(), static_cast<uint64_t>(build.atlas.size()));
      EXPECT_EQ(info.atlas_text(), local) << "batch " << batch << ", " << tasks_out << " tasks out";
    }
  }
}

TEST(JointsServiceTest, PlanJobGivesTheLocalJointsPathTreeAndAtlas) {
  const Case c = JointsCase();
  uint64_t seed = 0;
  const plan::PlanResult local = LowestLocal(c, c.space, 1, 4, &seed);
  ASSERT_TRUE(local.atlas);
  const std::string local_atlas = atlas::AtlasText(*local.atlas, c.problem->VariableNames());
  for (uint32_t tasks_out : {1u, 2u}) {
    JobManager manager(ManagerOptions{});
    const std::string job = manager.Submit(PlanRequest(c, 4, 1), "").job_id();
    HandWorker(manager).Finish(job, tasks_out);
    const v1::JobInfo info = manager.Get(job, false, true);
    ASSERT_EQ(info.state(), v1::JOB_STATE_SUCCEEDED) << info.message();
    const v1::PlanOutcome& best = info.plan_result();
    EXPECT_EQ(best.seed(), seed);
    EXPECT_EQ(Flat(best.path()), Flat(local.path)) << tasks_out << " tasks out";
    EXPECT_EQ(best.atlas_text(), local_atlas) << "the `.atlas` `cuik plan` writes";
    plan::SearchTree tree;
    ASSERT_TRUE(FromProto(best.tree(), c.space.ambient_dim(), &tree));
    EXPECT_EQ(tree.nodes.size(), local.tree.nodes.size());
  }
  // Every point on the loop equations and collision free (forward kinematics of the joints).
  Eigen::VectorXd f(c.space.equations->rows());
  for (const Eigen::VectorXd& x : local.path.points) {
    c.space.equations->Residuals(x, f);
    EXPECT_LE(f.norm(), 10 * c.space.chart.epsilon);
    EXPECT_TRUE(c.space.IsValid(x));
  }
}

TEST(JointsServiceTest, RestartKeepsTheChosenAttemptsAtlas) {
  const Case c = JointsCase();
  uint64_t seed = 0;
  const plan::PlanResult local = LowestLocal(c, c.space, 1, 4, &seed);
  ASSERT_TRUE(local.atlas);
  const std::string dir = std::string(CUIK_BINARY_DIR) + "/joints_service_store";
  std::filesystem::remove_all(dir);
  ManagerOptions options;
  options.data_dir = dir;
  options.lease_seconds = 0.2;
  std::string job;
  {
    // The higher seeds complete first (each the best so far when it arrives), the lowest never
    // before the coordinator goes away.
    JobManager manager(options);
    job = manager.Submit(PlanRequest(c, 4, 1), "").job_id();
    HandWorker worker(manager);
    const std::vector<v1::Task> tasks = manager.Lease("hand", 4, 0);
    ASSERT_EQ(tasks.size(), 4u);
    for (size_t i = tasks.size(); i-- > 1;) EXPECT_TRUE(worker.Complete(worker.Run(tasks[i])));
  }
  JobManager manager(options);
  HandWorker(manager).Finish(job, 2);
  const v1::JobInfo info = manager.Get(job, false, true);
  ASSERT_EQ(info.state(), v1::JOB_STATE_SUCCEEDED) << info.message();
  EXPECT_EQ(info.plan_result().seed(), seed);
  EXPECT_EQ(Flat(info.plan_result().path()), Flat(local.path));
  EXPECT_EQ(info.plan_result().atlas_text(), atlas::AtlasText(*local.atlas, c.problem->VariableNames()));
  std::filesystem::remove_all(dir);
}

TEST(JointsServiceTest, EmbeddedServiceWithOneAndTwoThreads) {
  const Case c = JointsCase();
  uint64_t seed = 0;
  const plan::PlanResult local = LowestLocal(c, c.space, 1, 4, &seed);
  atlas::AtlasOptions o = c.problem->options;
  o.batch = 8;
  o.chart.k = 2;
  const std::string local_atlas =
      atlas::AtlasText(atlas::BuildAtlas(*c.problem->equations, c.query.start, o).atlas, c.problem->VariableNames());
  for (int threads : {1, 2}) {
    EmbeddedService service(threads);
    JobClient client(service.channel(), "");
    const v1::JobInfo plan = client.Submit(PlanRequest(c, 4, 1));
    const v1::JobInfo atlas = client.Submit(AtlasRequest(c, 8));
    for (const std::string& id : {plan.job_id(), atlas.job_id()}) {
      const WatchedJob watched = client.Watch(id, nullptr, nullptr);
      ASSERT_EQ(watched.final_info.state(), v1::JOB_STATE_SUCCEEDED) << watched.final_info.message();
    }
    const v1::PlanOutcome best = client.Get(plan.job_id(), false, true).plan_result();
    EXPECT_EQ(best.seed(), seed);
    EXPECT_EQ(Flat(best.path()), Flat(local.path)) << threads << " threads";
    EXPECT_EQ(client.Get(atlas.job_id(), false, true).atlas_text(), local_atlas) << threads << " threads";
  }
}

// --- The forward-singularity margin ---------------------------------------------------------

constexpr double kMargin = 0.1;

struct AvoidCase {
  Case c;
  std::shared_ptr<const singular::ForwardSingularityMeasure> measure;  // the client's
  plan::ConstrainedSpace avoiding;                                     // with the margin
};

AvoidCase MakeAvoid() {
  AvoidCase a{MakeCase(testing::kAvoidBase, {}), nullptr, {}};
  a.measure = MakeForwardMeasure(*a.c.problem, testing::kHipInputs);
  a.avoiding = a.c.space;
  a.avoiding.valid = WithSingularMargin(a.c.space.valid, a.measure, kMargin);
  return a;
}

v1::SubmitJobRequest AvoidRequest(const AvoidCase& a, int attempts, uint64_t seed, double margin = kMargin) {
  v1::SubmitJobRequest req = PlanRequest(a.c, attempts, seed);
  *req.mutable_plan()->mutable_avoid_singularities() =
      ToProto(ResolveMeasureInputs(*a.c.problem, testing::kHipInputs), margin);
  return req;
}

TEST(AvoidServiceTest, PathKeepsTheMarginAndIsTheLocalOne) {
  const AvoidCase a = MakeAvoid();
  // A measure built independently of the client's: hip angles by their variables, other samples.
  const singular::ForwardSingularityMeasure independent(a.c.problem->prepared.system,
                                                        testing::HipAngleInputs(*a.c.problem), 1234);
  // What a worker builds once per thread and problem (worker/atlas_expansions.h, Measure).
  const auto t0 = std::chrono::steady_clock::now();
  const auto rebuilt = MeasureOf(a.c.problem->prepared.system, AvoidRequest(a, 1, 1).plan().avoid_singularities());
  std::cerr << "measure built from the wire in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
  EXPECT_EQ(rebuilt->SmallestSingularValue(a.c.query.start), a.measure->SmallestSingularValue(a.c.query.start));
  uint64_t seed = 0;
  const plan::PlanResult local = LowestLocal(a.c, a.avoiding, 1, 3, &seed);
  for (uint32_t tasks_out : {1u, 3u}) {
    JobManager manager(ManagerOptions{});
    const std::string job = manager.Submit(AvoidRequest(a, 3, 1), "").job_id();
    HandWorker(manager).Finish(job, tasks_out);
    const v1::JobInfo info = manager.Get(job, false, true);
    ASSERT_EQ(info.state(), v1::JOB_STATE_SUCCEEDED) << info.message();
    const v1::PlanOutcome& best = info.plan_result();
    EXPECT_EQ(best.seed(), seed);
    ASSERT_EQ(Flat(best.path()), Flat(local.path)) << tasks_out << " tasks out";
  }
  ASSERT_GE(local.path.points.size(), 2u);
  double smallest = 1e300;
  for (const Eigen::VectorXd& x : local.path.points) smallest = std::min(smallest, independent.SmallestSingularValue(x));
  EXPECT_GE(smallest, kMargin);
  // Through gRPC with two worker threads.
  EmbeddedService service(2);
  JobClient client(service.channel(), "");
  const v1::JobInfo job = client.Submit(AvoidRequest(a, 3, 1));
  ASSERT_EQ(client.Watch(job.job_id(), nullptr, nullptr).final_info.state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(Flat(client.Get(job.job_id(), false, true).plan_result().path()), Flat(local.path));
}

TEST(AvoidServiceTest, PathsBreakingTheMarginAndBadMarginsAreRefused) {
  const AvoidCase a = MakeAvoid();
  // An unconstrained local path that comes closer to the locus than the margin.
  std::vector<double> close;
  for (uint64_t s = 1; s <= 6 && close.empty(); ++s) {
    const plan::PlanResult r = plan::MakePlanner("atlasrrt")->Plan(
        a.c.space, a.c.query, PlanningLimits(a.c.problem->loaded.ready.params, s), PlanningOptions(*a.c.problem));
    if (!r.solved) continue;
    for (const Eigen::VectorXd& x : r.path.points)
      if (a.measure->SmallestSingularValue(x) < kMargin) {
        close = Flat(r.path);
        break;
      }
  }
  ASSERT_FALSE(close.empty()) << "no unconstrained path comes within the margin";
  JobManager manager(ManagerOptions{});
  HandWorker worker(manager);
  for (bool avoid : {true, false}) {
    const std::string job = manager.Submit(avoid ? AvoidRequest(a, 1, 1) : PlanRequest(a.c, 1, 1), "").job_id();
    const std::vector<v1::Task> tasks = manager.Lease("hand", 1, 0);
    ASSERT_EQ(tasks.size(), 1u);
    ASSERT_EQ(tasks[0].job_id(), job);
    EXPECT_EQ(tasks[0].attempt().has_avoid_singularities(), avoid) << "the margin travels to the worker";
    v1::TaskResult forged = worker.Run(tasks[0]);
    forged.mutable_plan()->set_solved(true);
    forged.mutable_plan()->clear_path();
    for (double v : close) forged.mutable_plan()->add_path(v);
    EXPECT_EQ(worker.Complete(forged), !avoid) << (avoid ? "refused: it breaks the margin" : "accepted: no margin");
  }
  // A start inside the margin, and inputs that are not variables, are refused at submission.
  v1::SubmitJobRequest tight = AvoidRequest(a, 1, 1, 50);
  v1::SubmitJobRequest bad_index = AvoidRequest(a, 1, 1);
  bad_index.mutable_plan()->mutable_avoid_singularities()->mutable_inputs(0)->set_cos_variable(9999);
  v1::SubmitJobRequest negative = AvoidRequest(a, 1, 1, -1);
  for (const auto* req : {&tight, &bad_index, &negative}) {
    try {
      manager.Submit(*req, "");
      ADD_FAILURE() << "accepted";
    } catch (const ServiceError& e) {
      EXPECT_EQ(e.code(), ServiceError::Code::kInvalidArgument) << e.what();
    }
  }
}

}  // namespace
}  // namespace cuik
