// Atlas and planning jobs of a world with collisions: the client ships the world and its files
// (content-addressed), the coordinator and the workers rebuild the same FCL model, so the job's
// path is the local collision-checked planner's for the lowest seed that succeeds and the job's
// atlas is the local one; a forged path through the obstacle is refused; world files are fetched
// once by hash, with clear errors for a wrong hash or a missing file; a restarted coordinator
// still has the geometry.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "atlas/atlas_builder.h"
#include "atlas/atlas_format.h"
#include "client/atlas_problem.h"
#include "client/embedded_service.h"
#include "client/job_client.h"
#include "client/plan_query.h"
#include "client/world_geometry.h"
#include "plan/planner_registry.h"
#include "proto/convert.h"
#include "proto/plan_convert.h"
#include "hand_worker.h"
#include "server/job_manager.h"
#include "worker/atlas_expansions.h"
#include "worker/plan_attempts.h"

namespace cuik {
namespace {

const std::string kWelding = std::string(CUIK_SOURCE_DIR) + "/examples/welding_plan/welding_plan";

// The welding query with the beam checked (as `cuik plan` without --no-collisions).
struct Case {
  std::unique_ptr<AtlasProblem> problem;
  plan::ConstrainedSpace space;
  plan::PlanQuery query;
  ProblemTexts texts;
  v1::WorldGeometry geometry;
};

Case MakeCase(const std::string& base, bool collisions = true) {
  Case c;
  c.problem = LoadAtlasProblem({base + ".world", "", {}}, collisions);
  c.space = PlanningSpace(*c.problem, 2);
  c.query = ReadPlanQuery(*c.problem, c.space, kWelding + ".joints");
  c.texts = c.problem->loaded.texts;
  c.texts.overrides.push_back("DUMMIFY=0");
  if (auto g = ShippedGeometry(*c.problem)) c.geometry = *g;
  return c;
}

v1::SubmitJobRequest PlanRequest(const Case& c, int attempts, uint64_t seed) {
  v1::SubmitJobRequest req;
  req.set_kind(v1::JOB_KIND_PLAN);
  *req.mutable_problem() = ToProto(c.texts, seed);
  if (c.geometry.files_size() > 0) *req.mutable_problem()->mutable_world() = c.geometry;
  v1::PlanSpec* spec = req.mutable_plan();
  spec->set_planner("atlasrrt");
  spec->mutable_start()->Add(c.query.start.data(), c.query.start.data() + c.query.start.size());
  spec->mutable_goal()->Add(c.query.goal.data(), c.query.goal.data() + c.query.goal.size());
  spec->set_attempts(attempts);
  spec->set_dimension(2);
  return req;
}

std::vector<double> Flat(const plan::Path& path) {
  std::vector<double> flat;
  for (const Eigen::VectorXd& x : path.points) flat.insert(flat.end(), x.data(), x.data() + x.size());
  return flat;
}

plan::PlanResult LocalPlan(const Case& c, uint64_t seed) {
  return plan::MakePlanner("atlasrrt")->Plan(c.space, c.query, PlanningLimits(c.problem->loaded.ready.params, seed),
                                             PlanningOptions(*c.problem));
}

// The local result of the lowest seed in [first, first + attempts) that finds a path.
plan::PlanResult LowestLocal(const Case& c, uint64_t first, int attempts, uint64_t* seed) {
  for (uint64_t s = first; s < first + attempts; ++s) {
    plan::PlanResult r = LocalPlan(c, s);
    if (r.solved) {
      *seed = s;
      return r;
    }
  }
  ADD_FAILURE() << "no local seed solved the query";
  return {};
}

bool PathCollisionFree(const Case& c, const google::protobuf::RepeatedField<double>& flat) {
  const int m = c.space.ambient_dim();
  for (int i = 0; i + m <= flat.size(); i += m)
    if (!c.problem->options.valid(Eigen::Map<const Eigen::VectorXd>(flat.data() + i, m))) return false;
  return true;
}

using testing::HandWorker;

TEST(CollisionServiceTest, PlanningJobGivesTheLocalCollisionFreePathAndTree) {
  const Case c = MakeCase(kWelding);
  ASSERT_TRUE(c.problem->options.valid) << "welding_plan checks the beam";
  ASSERT_EQ(c.geometry.files_size(), 1);  // the world alone: no include, mesh or equations file
  uint64_t seed = 0;
  const plan::PlanResult local = LowestLocal(c, 3, 4, &seed);
  JobManager manager(ManagerOptions{});
  const std::string job = manager.Submit(PlanRequest(c, 4, 3), "").job_id();
  HandWorker worker(manager);
  worker.Finish(job, 2);
  const v1::JobInfo info = manager.Get(job, false, true);
  ASSERT_EQ(info.state(), v1::JOB_STATE_SUCCEEDED) << info.message();
  const v1::PlanOutcome& best = info.plan_result();
  EXPECT_EQ(best.seed(), seed);
  EXPECT_EQ(std::vector<double>(best.path().begin(), best.path().end()), Flat(local.path));
  EXPECT_TRUE(PathCollisionFree(c, best.path()));
  plan::SearchTree tree;
  ASSERT_TRUE(FromProto(best.tree(), c.space.ambient_dim(), &tree));
  ASSERT_EQ(tree.nodes.size(), local.tree.nodes.size());
  for (size_t i = 0; i < tree.nodes.size(); ++i) {
    EXPECT_EQ(tree.nodes[i].x, local.tree.nodes[i].x);
    EXPECT_EQ(tree.nodes[i].parent, local.tree.nodes[i].parent);
  }
}

TEST(CollisionServiceTest, ForgedPathThroughTheBeamIsRefused) {
  const Case c = MakeCase(kWelding);
  const Case blind = MakeCase(kWelding, /*collisions=*/false);
  // A path planned on the equations alone that crosses the beam: on the manifold, from start to
  // goal, refused only for its collisions.
  std::vector<double> through;
  for (uint64_t s = 1; s <= 20 && through.empty(); ++s) {
    const plan::PlanResult r = LocalPlan(blind, s);
    google::protobuf::RepeatedField<double> flat;
    for (double v : Flat(r.path)) flat.Add(v);
    if (r.solved && !PathCollisionFree(c, flat)) through = Flat(r.path);
  }
  ASSERT_FALSE(through.empty()) << "no collision-blind path hits the beam";
  JobManager manager(ManagerOptions{});
  const std::string job = manager.Submit(PlanRequest(c, 1, 1), "").job_id();
  HandWorker worker(manager);
  std::vector<v1::Task> tasks = manager.Lease("hand", 1, 0);
  ASSERT_EQ(tasks.size(), 1u);
  v1::TaskResult forged = worker.Run(tasks[0]);
  forged.mutable_plan()->set_solved(true);
  forged.mutable_plan()->clear_path();
  for (double v : through) forged.mutable_plan()->add_path(v);
  EXPECT_FALSE(worker.Complete(forged));
  EXPECT_EQ(manager.Get(job, false).statistics().attempts_done(), 0u);
  // The same path is accepted by a job without geometry (the refusal is the collision check's).
  const std::string job2 = manager.Submit(PlanRequest(blind, 1, 1), "").job_id();
  tasks = manager.Lease("hand", 1, 0);
  ASSERT_EQ(tasks.size(), 1u);
  ASSERT_EQ(tasks[0].job_id(), job2);
  v1::TaskResult ok = worker.Run(tasks[0]);
  ok.mutable_plan()->set_solved(true);
  ok.mutable_plan()->clear_path();
  for (double v : through) ok.mutable_plan()->add_path(v);
  EXPECT_TRUE(worker.Complete(ok));
}

// welding_plan with an extra obstacle from a mesh file in a subfolder.
std::string WorldWithMesh(const std::string& dir) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "/meshes");
  std::ifstream in(kWelding + ".world");
  std::string world((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  world += "\n[OBSTACLES]\n block : body \"meshes/cube.off\"\n";
  std::ofstream(dir + "/welding_mesh.world") << world;
  std::ofstream off(dir + "/meshes/cube.off");
  off << "OFF\n8 12 0\n";
  for (int i = 0; i < 8; ++i) off << 10 + (i & 1) << " " << 10 + ((i >> 1) & 1) << " " << ((i >> 2) & 1) << "\n";
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) off << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  off.close();
  for (const char* ext : {".param", ".joints"})
    std::filesystem::copy_file(kWelding + ext, dir + "/welding_mesh" + ext);
  return dir + "/welding_mesh";
}

TEST(CollisionServiceTest, WorldFilesAreFetchedOnceByHashWithClearErrors) {
  const std::string base = WorldWithMesh(std::string(CUIK_BINARY_DIR) + "/collision_service_mesh");
  const Case c = MakeCase(base);
  ASSERT_EQ(c.geometry.files_size(), 2);
  const v1::WorldFile* mesh = nullptr;
  for (const v1::WorldFile& f : c.geometry.files())
    if (f.path().find("cube.off") != std::string::npos) mesh = &f;
  ASSERT_NE(mesh, nullptr);
  JobManager manager(ManagerOptions{});

  v1::SubmitJobRequest tampered = PlanRequest(c, 1, 1);
  for (v1::WorldFile& f : *tampered.mutable_problem()->mutable_world()->mutable_files())
    if (f.path() == mesh->path()) (*f.mutable_content())[20] ^= 1;
  try {
    manager.Submit(tampered, "");
    ADD_FAILURE() << "a mesh whose bytes do not have its hash was accepted";
  } catch (const ServiceError& e) {
    EXPECT_EQ(e.code(), ServiceError::Code::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("SHA-256"), std::string::npos) << e.what();
  }
  v1::SubmitJobRequest missing = PlanRequest(c, 1, 1);
  auto* files = missing.mutable_problem()->mutable_world()->mutable_files();
  for (int i = 0; i < files->size(); ++i)
    if (files->Get(i).path() == mesh->path()) files->DeleteSubrange(i, 1);
  try {
    manager.Submit(missing, "");
    ADD_FAILURE() << "a world without its mesh was accepted";
  } catch (const ServiceError& e) {
    EXPECT_EQ(e.code(), ServiceError::Code::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("not shipped"), std::string::npos) << e.what();
  }
  ManagerOptions small;
  small.max_problem_bytes = c.texts.cuik_text.size() + c.texts.param_text.size() + 100;
  JobManager limited(small);
  try {
    limited.Submit(PlanRequest(c, 1, 1), "");
    ADD_FAILURE() << "the world's files were not counted in the request size limit";
  } catch (const ServiceError& e) {
    EXPECT_EQ(e.code(), ServiceError::Code::kResourceExhausted);
  }

  const v1::JobInfo job = manager.Submit(PlanRequest(c, 3, 1), "");
  const v1::Problem served = manager.Get(job.job_id(), true).problem();
  ASSERT_EQ(served.world().files_size(), 2);
  for (const v1::WorldFile& f : served.world().files()) EXPECT_TRUE(f.content().empty());
  EXPECT_EQ(manager.WorldFileByHash(mesh->sha256()), mesh->content());
  try {
    manager.WorldFileByHash(std::string(64, '0'));
    ADD_FAILURE() << "an unknown hash gave a file";
  } catch (const ServiceError& e) {
    EXPECT_EQ(e.code(), ServiceError::Code::kNotFound);
  }
  // A worker fetches each file once, however many tasks it runs.
  HandWorker worker(manager);
  worker.Finish(job.job_id(), 1);
  EXPECT_EQ(manager.Get(job.job_id(), false).state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(worker.problems().files_fetched(), 2u);
  // Bytes that do not have the listed hash (a corrupted transfer) are a clear error.
  ProblemCache corrupt([&](const std::string& h) { return manager.ProblemByHash(h); },
                       [](const std::string&) { return std::string("not the mesh"); });
  try {
    corrupt.Get(ProblemHash(served));
    ADD_FAILURE() << "corrupted world files were used";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("hash"), std::string::npos) << e.what();
  }
}

TEST(CollisionServiceTest, RestartedCoordinatorKeepsTheGeometry) {
  const std::string base = WorldWithMesh(std::string(CUIK_BINARY_DIR) + "/collision_service_restart_mesh");
  const Case c = MakeCase(base);
  const std::string dir = std::string(CUIK_BINARY_DIR) + "/collision_service_store";
  std::filesystem::remove_all(dir);
  ManagerOptions options;
  options.data_dir = dir;
  uint64_t seed = 0;
  const plan::PlanResult local = LowestLocal(c, 1, 3, &seed);
  std::string job;
  {
    JobManager manager(options);
    job = manager.Submit(PlanRequest(c, 3, 1), "").job_id();
    HandWorker worker(manager);
    const std::vector<v1::Task> first = manager.Lease("hand", 1, 0);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_TRUE(worker.Complete(worker.Run(first[0])));
  }
  JobManager manager(options);
  for (const v1::WorldFile& f : c.geometry.files()) EXPECT_EQ(manager.WorldFileByHash(f.sha256()), f.content());
  HandWorker worker(manager);
  worker.Finish(job, 2);
  const v1::JobInfo info = manager.Get(job, false, true);
  ASSERT_EQ(info.state(), v1::JOB_STATE_SUCCEEDED) << info.message();
  EXPECT_EQ(info.plan_result().seed(), seed);
  EXPECT_EQ(std::vector<double>(info.plan_result().path().begin(), info.plan_result().path().end()),
            Flat(local.path));
  // Deleting the job deletes its files.
  manager.Delete(job, "", true);
  EXPECT_THROW(manager.WorldFileByHash(c.geometry.files(0).sha256()), ServiceError);
}

TEST(CollisionServiceTest, AtlasJobEqualsTheLocalCollisionCheckedAtlas) {
  const Case c = MakeCase(kWelding);
  const Case blind = MakeCase(kWelding, false);
  for (int batch : {1, 8}) {
    atlas::AtlasOptions o = c.problem->options;
    o.batch = batch;
    o.chart.k = 2;
    const std::string local =
        atlas::AtlasText(atlas::BuildAtlas(*c.problem->equations, c.query.start, o).atlas, c.problem->VariableNames());
    atlas::AtlasOptions ob = blind.problem->options;
    ob.batch = batch;
    ob.chart.k = 2;
    const std::string without =
        atlas::AtlasText(atlas::BuildAtlas(*blind.problem->equations, c.query.start, ob).atlas, c.problem->VariableNames());
    ASSERT_NE(local, without) << "the beam changes the atlas";
    JobManager manager(ManagerOptions{});
    v1::SubmitJobRequest req;
    req.set_kind(v1::JOB_KIND_ATLAS);
    *req.mutable_problem() = ToProto(c.texts, 1);
    *req.mutable_problem()->mutable_world() = c.geometry;
    req.mutable_atlas()->mutable_start()->Add(c.query.start.data(), c.query.start.data() + c.query.start.size());
    req.mutable_atlas()->set_batch(batch);
    req.mutable_atlas()->set_dimension(2);
    const std::string job = manager.Submit(req, "").job_id();
    HandWorker(manager).Finish(job, 3);
    const v1::JobInfo info = manager.Get(job, false, true);
    ASSERT_EQ(info.state(), v1::JOB_STATE_SUCCEEDED) << info.message();
    EXPECT_EQ(info.atlas_text(), local) << "batch " << batch;
  }
}

TEST(CollisionServiceTest, EmbeddedServicePlansAroundTheBeamOverGrpc) {
  const Case c = MakeCase(kWelding);
  uint64_t seed = 0;
  const plan::PlanResult local = LowestLocal(c, 1, 4, &seed);
  EmbeddedService service(2);
  JobClient client(service.channel(), "");
  const v1::JobInfo job = client.Submit(PlanRequest(c, 4, 1));
  const WatchedJob watched = client.Watch(job.job_id(), nullptr, nullptr);
  ASSERT_EQ(watched.final_info.state(), v1::JOB_STATE_SUCCEEDED) << watched.final_info.message();
  const v1::PlanOutcome best = client.Get(job.job_id(), false, true).plan_result();
  EXPECT_EQ(best.seed(), seed);
  EXPECT_EQ(std::vector<double>(best.path().begin(), best.path().end()), Flat(local.path));
  EXPECT_TRUE(PathCollisionFree(c, best.path()));
  EXPECT_EQ(best.tree().parent_size(), static_cast<int>(local.tree.nodes.size()));
}

}  // namespace
}  // namespace cuik
