// Collision benchmark: what a query of collide::CollisionModel costs.
//   meshes  two 1,000-triangle meshes (UV spheres, and tori at random rotations): check and
//           distance in colliding poses, in separated poses whose boxes overlap (the narrow
//           phase runs) and far apart (the broad phase rejects), and a sphere mesh nested in
//           another (the inside test runs)
//   world   50 links in a random chain (cylinders, spheres, boxes, 200-triangle meshes), three
//           obstacles, every non-adjacent link pair and every link-obstacle pair checked
//   threads the world queries from 1 and 2 threads at once (queries/s)
// Figures are means over at least --seconds of CPU time of repeated queries per line, given as
// CPU time per query (the cost, little affected by other load) and wall-clock time.
//
//   cuik_collide_bench [--part all|meshes|world|threads] [--seconds 0.5]
#include <CLI/CLI.hpp>
#include <chrono>
#include <ctime>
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

double ThreadCpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

// Microseconds per query: CPU time of this thread (what the query costs, little affected by
// other load on the machine) and wall-clock time.
struct Timing {
  double cpu_us = 0;
  double wall_us = 0;
};

// Mean time per call of query over the pose sets, repeated for at least g_seconds of CPU time.
Timing TimePerQuery(const std::vector<Poses>& sets, const std::function<void(const Poses&)>& query) {
  long calls = 0;
  const Clock::time_point start = Clock::now();
  const double cpu_start = ThreadCpuSeconds();
  double cpu = 0;
  do {
    for (const Poses& p : sets) query(p);
    calls += static_cast<long>(sets.size());
    cpu = ThreadCpuSeconds() - cpu_start;
  } while (cpu < g_seconds);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  return {cpu / calls * 1e6, wall / calls * 1e6};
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
  long calls = 0, distance_calls = 0;
  for (const Poses& p : sets) {
    const QueryResult r = model.Check(p);
    free_count += r.collision_free;
    calls += r.narrow_phase_calls;
    distance_calls += model.Distance(p).narrow_phase_calls;
  }
  const Timing check = TimePerQuery(sets, [&](const Poses& p) { model.Check(p); });
  const Timing distance = TimePerQuery(sets, [&](const Poses& p) { model.Distance(p); });
  const double n = static_cast<double>(sets.size());
  std::printf("  %-40s %4zu poses %3d%% free | check %7.2f us (wall %7.2f, %4.2f FCL calls) | "
              "distance %7.2f us (wall %7.2f, %4.2f FCL calls)\n",
              what, sets.size(), static_cast<int>(100.0 * free_count / n), check.cpu_us,
              check.wall_us, calls / n, distance.cpu_us, distance.wall_us, distance_calls / n);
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

// A chain of links: link i starts where link i-1 ends, turned at random (normal angles of the
// given spread about random axes).
std::vector<Poses> ChainPoses(int links, int count, double spread, std::mt19937& rng) {
  std::normal_distribution<double> n(0, spread);
  std::vector<Poses> sets;
  for (int k = 0; k < count; ++k) {
    Poses p = {Eigen::Isometry3d::Identity()};
    Eigen::Isometry3d frame = RandomRotation(rng);  // the chain leaves the ground any way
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
  Line("chain, joint angles sd 0.3 rad", model, ChainPoses(50, 200, 0.3, rng));
  Line("chain, joint angles sd 0.9 rad (folded)", model, ChainPoses(50, 200, 0.9, rng));
}

void Threads() {
  const CollisionModel model(FiftyLinks());
  std::mt19937 rng(4);
  const std::vector<Poses> sets = ChainPoses(50, 200, 0.3, rng);
  std::printf("world queries (check + distance) from several threads on one model:\n");
  double single = 0;
  for (int threads : {1, 2}) {
    std::vector<long> counts(threads, 0);
    std::vector<double> cpu(threads, 0);
    const Clock::time_point start = Clock::now();
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        const double cpu_start = ThreadCpuSeconds();
        while (ThreadCpuSeconds() - cpu_start < g_seconds)
          for (const Poses& p : sets) {
            model.Check(p);
            model.Distance(p);
            counts[t] += 2;
          }
        cpu[t] = ThreadCpuSeconds() - cpu_start;
      });
    for (auto& thread : pool) thread.join();
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    long total = 0;
    double cpu_total = 0;
    for (int t = 0; t < threads; ++t) total += counts[t], cpu_total += cpu[t];
    const double rate = total / wall;
    if (threads == 1) single = rate;
    std::printf("  %d thread(s): %8.0f queries/s wall (x%.2f), %7.2f us CPU per query\n", threads,
                rate, rate / single, cpu_total / total * 1e6);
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
