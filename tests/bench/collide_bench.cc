// Collision benchmark: what a query of collide::CollisionModel costs.
//   meshes  two 1,000-triangle meshes (UV spheres, and tori at random rotations): check and
//           distance in colliding poses, in separated poses whose boxes overlap (the narrow
//           phase runs) and far apart (the broad phase rejects), and a sphere mesh nested in
//           another (the inside test runs)
//   world   50 links in a random chain (cylinders, spheres, boxes, 200-triangle meshes), three
//           obstacles, every non-adjacent link pair and every link-obstacle pair checked
//   threads the world queries from 1 and 2 threads at once (queries/s)
// Figures are means over at least --seconds of repeated queries per line.
//
//   cuik_collide_bench [--part all|meshes|world|threads] [--seconds 0.5]
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "../unit/collide/world_fixtures.h"
#include "collide/collision_model.h"

namespace {

using namespace cuik;              // NOLINT: benchmark
using namespace cuik::collide;     // NOLINT
using namespace cuik::collide::testing;  // NOLINT
using Clock = std::chrono::steady_clock;
using Poses = std::vector<Eigen::Isometry3d>;

double g_seconds = 0.5;

// Mean microseconds per call of query over the pose sets, repeated for at least g_seconds.
double MicrosPerQuery(const std::vector<Poses>& sets, const std::function<void(const Poses&)>& query) {
  long calls = 0;
  const Clock::time_point start = Clock::now();
  double elapsed = 0;
  do {
    for (const Poses& p : sets) query(p);
    calls += static_cast<long>(sets.size());
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < g_seconds);
  return elapsed / calls * 1e6;
}

Eigen::Isometry3d RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return Eigen::Isometry3d(q.normalized());
}

// Link 1 and link 2 each hold mesh; only their pair is checked.
world::World MeshPair(std::shared_ptr<const world::Mesh> a, std::shared_ptr<const world::Mesh> b) {
  world::World w;
  w.links = {MakeLink("ground", {}), MakeLink("a", {MeshShape(a)}), MakeLink("b", {MeshShape(b)})};
  w.collisions = {LinkPair(1, 2)};
  return w;
}

void Line(const char* what, const CollisionModel& model, const std::vector<Poses>& sets) {
  int free_count = 0;
  long calls = 0;
  for (const Poses& p : sets) {
    const QueryResult r = model.Check(p);
    free_count += r.collision_free;
    calls += r.narrow_phase_calls;
  }
  const double check = MicrosPerQuery(sets, [&](const Poses& p) { model.Check(p); });
  const double distance = MicrosPerQuery(sets, [&](const Poses& p) { model.Distance(p); });
  std::printf("  %-44s %4zu poses  %3d%% free  %5.2f FCL calls  check %8.2f us  distance %8.2f us\n",
              what, sets.size(), static_cast<int>(100.0 * free_count / sets.size()),
              static_cast<double>(calls) / sets.size(), check, distance);
}

void SpherePairs() {
  const auto sphere = SphereMesh(1.0, 25, 21);  // 2*25*20 = 1000 triangles
  const CollisionModel model(MeshPair(sphere, sphere));
  std::mt19937 rng(1);
  auto at = [&](double centre_distance) {
    std::vector<Poses> sets;
    for (int k = 0; k < 64; ++k) {
      Eigen::Vector3d dir = RandomRotation(rng) * Eigen::Vector3d::UnitX();
      sets.push_back({Eigen::Isometry3d::Identity(), RandomRotation(rng),
                      Eigen::Translation3d(centre_distance * dir) * RandomRotation(rng)});
    }
    return sets;
  };
  std::printf("two UV spheres, radius 1, 1000 triangles each:\n");
  Line("colliding (centres 1.5 apart)", model, at(1.5));
  Line("touching region (centres 1.98 apart)", model, at(1.98));
  Line("separated, boxes overlap (centres 2.05)", model, at(2.05));
  Line("far (centres 5 apart, broad phase)", model, at(5.0));

  const CollisionModel nested(MeshPair(sphere, SphereMesh(0.3, 25, 21)));
  std::vector<Poses> inside;
  for (int k = 0; k < 64; ++k)
    inside.push_back({Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(),
                      Eigen::Translation3d(0.2, 0.1, -0.1) * RandomRotation(rng)});
  Line("small sphere nested in the big one", nested, inside);
}

void TorusPairs() {
  const auto torus = TorusMesh(1.0, 0.3, 25, 20);  // 2*25*20 = 1000 triangles
  const CollisionModel model(MeshPair(torus, torus));
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> offset(0.0, 2.0);
  std::vector<Poses> colliding, separated;
  while (colliding.size() < 200 || separated.size() < 200) {
    Eigen::Vector3d dir = RandomRotation(rng) * Eigen::Vector3d::UnitX();
    Poses p = {Eigen::Isometry3d::Identity(), RandomRotation(rng),
               Eigen::Translation3d(offset(rng) * dir) * RandomRotation(rng)};
    auto& bucket = model.Check(p).collision_free ? separated : colliding;
    if (bucket.size() < 200) bucket.push_back(std::move(p));
  }
  std::printf("two tori (R 1, r 0.3), 1000 triangles each, random rotations, centres 0-2 apart:\n");
  Line("colliding", model, colliding);
  Line("separated (mostly boxes overlapping)", model, separated);
}

// A chain of links: link i starts where link i-1 ends, turned at random.
std::vector<Poses> ChainPoses(int links, int count, std::mt19937& rng) {
  std::normal_distribution<double> n(0, 0.9);
  std::vector<Poses> sets;
  for (int k = 0; k < count; ++k) {
    Poses p = {Eigen::Isometry3d::Identity()};
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    for (int l = 1; l < links; ++l) {
      frame = frame * Eigen::Translation3d(0.5, 0, 0) *
              Eigen::AngleAxisd(n(rng), Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized());
      p.push_back(frame);
    }
    sets.push_back(std::move(p));
  }
  return sets;
}

world::World FiftyLinks() {
  world::World w;
  const auto ball = SphereMesh(0.12, 10, 11);  // 200 triangles
  w.links.push_back(MakeLink("ground", {Box({-0.3, -0.3, -0.3}, {0.3, 0.3, 0.0})}));
  for (int l = 1; l < 50; ++l) {
    std::vector<world::Shape> shapes = {Cylinder(0.05, {0, 0, 0}, {0.5, 0, 0})};
    if (l % 3 == 0) shapes.push_back(MeshShape(ball));
    if (l % 3 == 1) shapes.push_back(Sphere(0.08, {0.5, 0, 0}));
    if (l % 3 == 2) shapes.push_back(Box({0.2, -0.08, -0.08}, {0.3, 0.08, 0.08}));
    w.links.push_back(MakeLink("l" + std::to_string(l), std::move(shapes)));
  }
  w.obstacles = {MakeObstacle("floor", Box({-20, -20, -20.1}, {20, 20, -20})),
                 MakeObstacle("wall", MeshShape(BoxMesh({3, -5, -5}, {3.2, 5, 5}))),
                 MakeObstacle("post", Cylinder(0.3, {-2, 0, -5}, {-2, 0, 5}))};
  for (int a = 0; a < 50; ++a)
    for (int b = a + 2; b < 50; ++b) w.collisions.push_back(LinkPair(a, b));  // not connected
  for (int a = 1; a < 50; ++a)
    for (int o = 0; o < 3; ++o) w.collisions.push_back(ObstaclePair(a, o));
  return w;
}

void World50() {
  const world::World w = FiftyLinks();
  const Clock::time_point build = Clock::now();
  const CollisionModel model(w);
  const double build_ms = std::chrono::duration<double>(Clock::now() - build).count() * 1e3;
  std::mt19937 rng(3);
  std::printf("world: 50 links, 3 obstacles, %d pairs checked (model built in %.2f ms):\n",
              model.active_pair_count(), build_ms);
  Line("random chain poses", model, ChainPoses(50, 200, rng));
}

void Threads() {
  const CollisionModel model(FiftyLinks());
  std::mt19937 rng(4);
  const std::vector<Poses> sets = ChainPoses(50, 200, rng);
  std::printf("world queries (check + distance) from several threads on one model:\n");
  double single = 0;
  for (int threads : {1, 2}) {
    long total = 0;
    const Clock::time_point start = Clock::now();
    std::vector<std::thread> pool;
    std::vector<long> counts(threads, 0);
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        const Clock::time_point mine = Clock::now();
        while (std::chrono::duration<double>(Clock::now() - mine).count() < g_seconds)
          for (const Poses& p : sets) {
            model.Check(p);
            model.Distance(p);
            counts[t] += 2;
          }
      });
    for (auto& thread : pool) thread.join();
    for (long c : counts) total += c;
    const double rate = total / std::chrono::duration<double>(Clock::now() - start).count();
    if (threads == 1) single = rate;
    std::printf("  %d thread(s): %9.0f queries/s  (x%.2f)\n", threads, rate, rate / single);
  }
  std::printf("  (hardware threads: %u)\n", std::thread::hardware_concurrency());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Collision query benchmark");
  std::string part = "all";
  app.add_option("--part", part, "all, meshes, world or threads");
  app.add_option("--seconds", g_seconds, "minimum time per figure");
  CLI11_PARSE(app, argc, argv);
  if (part == "all" || part == "meshes") {
    SpherePairs();
    TorusPairs();
  }
  if (part == "all" || part == "world") World50();
  if (part == "all" || part == "threads") Threads();
  return 0;
}
