// One CollisionModel queried from many threads at once gives, pose for pose, the answers one
// thread gives (same verdicts, pairs, distances to the last bit).
#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "collide/collision_model.h"
#include "world_fixtures.h"

namespace cuik::collide {
namespace {

using namespace testing;  // NOLINT: fixtures only
using Eigen::Vector3d;

world::World MixedWorld() {
  world::World w;
  const auto ball = SphereMesh(0.5, 16, 8);  // shared by two links
  w.links = {MakeLink("ground", {Box({-3, -3, -1.1}, {3, 3, -1})}),
             MakeLink("a", {MeshShape(ball), Cylinder(0.1, {0, 0, 0}, {1, 0, 0})}),
             MakeLink("b", {MeshShape(ball)}),
             MakeLink("c", {MeshShape(TorusMesh(0.6, 0.15, 16, 8))}),
             MakeLink("d", {Box({-0.3, -0.2, -0.1}, {0.3, 0.2, 0.1}), Sphere(0.2, {0.5, 0, 0})}),
             MakeLink("e", {Prism({0, 0, 0}, {0.5, 0, 0}, {0, 0.5, 0}, 0.3)})};
  w.obstacles = {MakeObstacle("box", MeshShape(BoxMesh({1, 1, -1}, {2, 2, 1}))),
                 MakeObstacle("post", Cylinder(0.2, {-1, 1, -1}, {-1, 1, 1}))};
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) w.collisions.push_back(LinkPair(i, j));
  for (int i = 1; i < 6; ++i)
    for (int k = 0; k < 2; ++k) w.collisions.push_back(ObstaclePair(i, k));
  return w;
}

std::vector<std::vector<Eigen::Isometry3d>> RandomPoses(int count, int links) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<std::vector<Eigen::Isometry3d>> all;
  for (int k = 0; k < count; ++k) {
    std::vector<Eigen::Isometry3d> poses = {Eigen::Isometry3d::Identity()};
    for (int l = 1; l < links; ++l)
      poses.push_back(Translation(u(rng), u(rng), u(rng)) *
                      Rotation(u(rng) * 2, Vector3d(u(rng), u(rng), u(rng) + 3)));
    all.push_back(std::move(poses));
  }
  return all;
}

void ExpectSame(const QueryResult& a, const QueryResult& b, int k) {
  EXPECT_EQ(a.collision_free, b.collision_free) << "pose " << k;
  EXPECT_EQ(a.first_collision, b.first_collision) << "pose " << k;
  EXPECT_EQ(a.min_distance, b.min_distance) << "pose " << k;
  EXPECT_EQ(a.closest, b.closest) << "pose " << k;
}

TEST(ThreadsTest, ManyThreadsAgreeWithOne) {
  const world::World w = MixedWorld();
  const CollisionModel model(w);
  const auto poses = RandomPoses(600, static_cast<int>(w.links.size()));
  std::vector<QueryResult> checks, distances;
  for (const auto& p : poses) {
    checks.push_back(model.Check(p));
    distances.push_back(model.Distance(p));
  }
  int free_count = 0;
  for (const auto& r : checks) free_count += r.collision_free;
  ASSERT_GT(free_count, 30);  // both outcomes occur
  ASSERT_LT(free_count, 570);

  constexpr int kThreads = 8;
  std::vector<std::vector<QueryResult>> thread_checks(kThreads), thread_distances(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      // Each thread walks the poses from a different start, so threads hit different pairs.
      const size_t n = poses.size();
      thread_checks[t].resize(n);
      thread_distances[t].resize(n);
      for (size_t i = 0; i < n; ++i) {
        const size_t k = (i + t * n / kThreads) % n;
        thread_checks[t][k] = model.Check(poses[k]);
        thread_distances[t][k] = model.Distance(poses[k]);
      }
    });
  }
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t)
    for (size_t k = 0; k < poses.size(); ++k) {
      ExpectSame(thread_checks[t][k], checks[k], static_cast<int>(k));
      ExpectSame(thread_distances[t][k], distances[k], static_cast<int>(k));
    }
}

TEST(ThreadsTest, CopiesShareGeometryAndAnswerTheSame) {
  const world::World w = MixedWorld();
  const CollisionModel model(w);
  const CollisionModel copy = model;
  for (const auto& p : RandomPoses(50, static_cast<int>(w.links.size())))
    ExpectSame(copy.Distance(p), model.Distance(p), 0);
}

}  // namespace
}  // namespace cuik::collide
