// CollisionModel over whole worlds: which pairs are checked, decorations, obstacles, link poses,
// the first colliding pair, the broad phase, and errors.
#include "collide/collision_model.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "collide/narrow_phase.h"
#include "diag/diagnostic.h"
#include "world_fixtures.h"

namespace cuik::collide {
namespace {

using namespace testing;  // NOLINT: fixtures only
using Eigen::Vector3d;

// Three unit spheres, all at the origin of their links.
world::World ThreeBalls(std::vector<world::CollisionPair> pairs) {
  world::World w;
  w.links = {MakeLink("ground", {}), MakeLink("a", {Sphere(1, Vector3d::Zero())}),
             MakeLink("b", {Sphere(1, Vector3d::Zero())}),
             MakeLink("c", {Sphere(1, Vector3d::Zero())})};
  w.collisions = std::move(pairs);
  return w;
}

TEST(CollisionModelTest, PairsNotListedAreNotChecked) {
  // a and b far apart; c overlaps both.
  const std::vector<Eigen::Isometry3d> poses = {Eigen::Isometry3d::Identity(), Translation(0, 0, 0),
                                                Translation(3, 0, 0), Translation(1.5, 0, 0)};
  EXPECT_TRUE(CollisionModel(ThreeBalls({LinkPair(1, 2)})).Check(poses).collision_free);
  EXPECT_TRUE(CollisionModel(ThreeBalls({})).Check(poses).collision_free);
  const QueryResult hit = CollisionModel(ThreeBalls({LinkPair(1, 2), LinkPair(2, 3)})).Check(poses);
  EXPECT_FALSE(hit.collision_free);
  ASSERT_TRUE(hit.first_collision.has_value());
  EXPECT_EQ(hit.first_collision->pair, LinkPair(2, 3));
}

TEST(CollisionModelTest, FirstCollisionFollowsTheListOrder) {
  const std::vector<Eigen::Isometry3d> poses(4, Eigen::Isometry3d::Identity());
  const CollisionModel model(ThreeBalls({LinkPair(1, 2), LinkPair(1, 3), LinkPair(2, 3)}));
  const QueryResult check = model.Check(poses);
  ASSERT_TRUE(check.first_collision.has_value());
  EXPECT_EQ(check.first_collision->pair, LinkPair(1, 2));
  EXPECT_EQ(check.narrow_phase_calls, 1);  // stopped at the first
  const QueryResult distance = model.Distance(poses);
  EXPECT_EQ(distance.first_collision, check.first_collision);
  EXPECT_EQ(distance.closest, check.first_collision);
  EXPECT_EQ(distance.min_distance, 0.0);
}

TEST(CollisionModelTest, ReportsTheShapesThatCollide) {
  world::World w;
  w.links = {MakeLink("ground", {}),
             MakeLink("a", {Line({0, 0, 0}, {1, 0, 0}), Sphere(0.1, {5, 5, 5}),
                            Box({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5})}),
             MakeLink("b", {Sphere(0.1, {-5, 0, 0}), Sphere(0.3, {0.6, 0, 0})})};
  w.collisions = {LinkPair(1, 2)};
  const QueryResult r = CollisionModel(w).Check(Identities(w));
  ASSERT_TRUE(r.first_collision.has_value());
  EXPECT_EQ(r.first_collision->link_shape, 2);
  EXPECT_EQ(r.first_collision->other_shape, 1);
}

TEST(CollisionModelTest, DecorationsLinesAndSegmentsNeverCollideHiddenShapesDo) {
  world::World w;
  world::Shape segments = Line({-1, 0, 0}, {1, 0, 0});
  segments.kind = world::ShapeKind::kSegments;
  w.links = {MakeLink("ground", {}),
             MakeLink("a", {Decoration(Sphere(1, Vector3d::Zero())), Line({-2, 0, 0}, {2, 0, 0}),
                            segments}),
             MakeLink("b", {Sphere(1, Vector3d::Zero())})};
  w.obstacles = {MakeObstacle("deco", Decoration(Box({-3, -3, -3}, {3, 3, 3})))};
  w.collisions = {LinkPair(1, 2), ObstaclePair(2, 0)};
  const CollisionModel model(w);
  EXPECT_EQ(model.active_pair_count(), 0);
  EXPECT_TRUE(model.Check(Identities(w)).collision_free);
  EXPECT_EQ(model.Distance(Identities(w)).min_distance, std::numeric_limits<double>::infinity());

  w.links[1].shapes.push_back(Hidden(Sphere(0.5, Vector3d::Zero())));
  const CollisionModel with_hidden(w);
  EXPECT_EQ(with_hidden.active_pair_count(), 1);
  EXPECT_FALSE(with_hidden.Check(Identities(w)).collision_free);
}

TEST(CollisionModelTest, ObstaclesStayInTheWorldFrame) {
  world::World w;
  w.links = {MakeLink("ground", {}), MakeLink("bar", {Box({0, -0.1, -0.1}, {2, 0.1, 0.1})})};
  w.obstacles = {MakeObstacle("ball", Sphere(0.1, {0, 1.5, 0})),
                 MakeObstacle("unchecked", Sphere(5, Vector3d::Zero()))};
  w.collisions = {ObstaclePair(1, 0)};
  const CollisionModel model(w);
  const auto at = [&](const Eigen::Isometry3d& pose) {
    return std::vector<Eigen::Isometry3d>{Eigen::Isometry3d::Identity(), pose};
  };
  EXPECT_TRUE(model.Check(at(Eigen::Isometry3d::Identity())).collision_free);
  EXPECT_NEAR(model.Distance(at(Eigen::Isometry3d::Identity())).min_distance, 1.3, 1e-6);
  const QueryResult turned = model.Check(at(Rotation(M_PI / 2, Vector3d::UnitZ())));
  EXPECT_FALSE(turned.collision_free);
  EXPECT_EQ(turned.first_collision->pair, ObstaclePair(1, 0));
  // Rotated the other way the bar fills y in [-2, 0]: its end face is 1.5 from the ball's centre.
  EXPECT_NEAR(model.Distance(at(Rotation(-M_PI / 2, Vector3d::UnitZ()))).min_distance, 1.5 - 0.1,
              1e-6);
}

TEST(CollisionModelTest, LinkPoseAppliesAfterTheShapePlacement) {
  // Cylinder from (1,0,0) to (2,0,0) in the link; the pose turns +x into +y and lifts by 5, so in
  // the world it runs from (0,1,5) to (0,2,5).
  world::World w;
  w.links = {MakeLink("ground", {}), MakeLink("arm", {Cylinder(0.1, {1, 0, 0}, {2, 0, 0})})};
  w.obstacles = {MakeObstacle("on", Sphere(0.05, {0, 1.5, 5})),
                 MakeObstacle("off", Sphere(0.05, {1.5, 0, 5}))};
  w.collisions = {ObstaclePair(1, 0)};
  const std::vector<Eigen::Isometry3d> poses = {
      Eigen::Isometry3d::Identity(), Translation(0, 0, 5) * Rotation(M_PI / 2, Vector3d::UnitZ())};
  EXPECT_FALSE(CollisionModel(w).Check(poses).collision_free);
  w.collisions = {ObstaclePair(1, 1)};
  EXPECT_TRUE(CollisionModel(w).Check(poses).collision_free);
  // Nearest to (1.5,0,5) is the rim of the end disc at y=1: the point (0.1,1,5).
  EXPECT_NEAR(CollisionModel(w).Distance(poses).min_distance, std::hypot(1.4, 1.0) - 0.05, 1e-6);
}

TEST(CollisionModelTest, BroadPhaseSkipsFarPairs) {
  const CollisionModel model(ThreeBalls({LinkPair(1, 2), LinkPair(1, 3), LinkPair(2, 3)}));
  const std::vector<Eigen::Isometry3d> far = {Eigen::Isometry3d::Identity(), Translation(0, 0, 0),
                                              Translation(10, 0, 0), Translation(0, 10, 0)};
  EXPECT_EQ(model.Check(far).narrow_phase_calls, 0);
  const QueryResult distance = model.Distance(far);
  EXPECT_NEAR(distance.min_distance, 8.0, 1e-9);
  // (1,3) and (2,3) are pruned: their boxes are no nearer than 8, the distance (1,2) gave.
  EXPECT_EQ(distance.narrow_phase_calls, 1);
  ASSERT_TRUE(distance.closest.has_value());
  EXPECT_EQ(distance.closest->pair, LinkPair(1, 2));
}

TEST(CollisionModelTest, SharedMeshesAreConvertedOnce) {
  const auto mesh = SphereMesh(1.0, 8, 4);
  MeshGeometryCache cache;
  const PlacedGeometry a = MakeShapeGeometry(MeshShape(mesh), 0, &cache);
  const PlacedGeometry b = MakeShapeGeometry(MeshShape(mesh), 3, &cache);
  EXPECT_EQ(a.geometry.get(), b.geometry.get());
  EXPECT_EQ(b.shape, 3);
  EXPECT_EQ(a.geometry->triangle_count(), 2 * 8 * 3);
}

// The minimum over pairs with the broad phase's pruning equals the plain minimum over all
// shape pairs, and Check and Distance agree, at random poses of a mixed world.
TEST(CollisionModelTest, DistanceEqualsBruteForceOverAllShapePairs) {
  world::World w;
  w.links = {MakeLink("ground", {Box({-5, -5, -1.2}, {5, 5, -1})}),
             MakeLink("a", {Sphere(0.3, {0, 0, 0}), Cylinder(0.1, {0, 0, 0}, {1, 0, 0})}),
             MakeLink("b", {MeshShape(SphereMesh(0.4, 12, 6)), Box({0, 0, 0}, {0.5, 0.2, 0.2})}),
             MakeLink("c", {Prism({0, 0, 0}, {0.6, 0, 0}, {0, 0.6, 0}, 0.2)})};
  w.obstacles = {MakeObstacle("post", Cylinder(0.2, {1, 1, -1}, {1, 1, 1}))};
  w.collisions = {LinkPair(0, 1), LinkPair(0, 2), LinkPair(1, 2), LinkPair(1, 3),
                  LinkPair(2, 3), ObstaclePair(1, 0), ObstaclePair(3, 0)};
  const CollisionModel model(w);
  MeshGeometryCache cache;
  std::vector<std::vector<PlacedGeometry>> parts;
  for (const auto& link : w.links) {
    parts.emplace_back();
    for (size_t i = 0; i < link.shapes.size(); ++i)
      parts.back().push_back(MakeShapeGeometry(link.shapes[i], static_cast<int>(i), &cache));
  }
  parts.push_back({MakeShapeGeometry(w.obstacles[0].shape, 0, &cache)});

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int free_count = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Eigen::Isometry3d> poses = {Eigen::Isometry3d::Identity()};
    for (int l = 1; l < 4; ++l)
      poses.push_back(Translation(u(rng), u(rng), u(rng)) *
                      Rotation(u(rng) * 2, Vector3d(u(rng), u(rng), u(rng) + 2)));
    bool brute_free = true;
    double brute_min = std::numeric_limits<double>::infinity();
    for (const auto& pair : w.collisions) {
      const int other = pair.with_obstacle ? 4 : pair.other;
      const Eigen::Isometry3d pose_b =
          pair.with_obstacle ? Eigen::Isometry3d::Identity() : poses[pair.other];
      for (const auto& pa : parts[pair.link])
        for (const auto& pb : parts[other]) {
          const Eigen::Isometry3d ta = poses[pair.link] * pa.local, tb = pose_b * pb.local;
          if (GeometriesCollide(*pa.geometry, ta, *pb.geometry, tb)) brute_free = false;
          else brute_min = std::min(brute_min, GeometryDistance(*pa.geometry, ta, *pb.geometry, tb));
        }
    }
    const QueryResult check = model.Check(poses);
    const QueryResult distance = model.Distance(poses);
    ASSERT_EQ(check.collision_free, brute_free) << "trial " << trial;
    ASSERT_EQ(distance.collision_free, brute_free) << "trial " << trial;
    ASSERT_EQ(distance.first_collision, check.first_collision) << "trial " << trial;
    if (brute_free) {
      ++free_count;
      ASSERT_DOUBLE_EQ(distance.min_distance, brute_min) << "trial " << trial;
    } else {
      ASSERT_EQ(distance.min_distance, 0.0);
    }
  }
  // Both outcomes must be exercised for the comparison to mean anything.
  EXPECT_GT(free_count, 10);
  EXPECT_LT(free_count, 190);
}

TEST(CollisionModelTest, DegenerateShapesAreInputErrorsAtTheShape) {
  auto attempt = [](world::Shape shape) {
    shape.where = {"robot.world", 12, 7};
    world::World w;
    w.links = {MakeLink("ground", {std::move(shape)})};
    try {
      CollisionModel model(w);
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().line, 12);
      return std::string(e.message());
    }
    return std::string("no error");
  };
  EXPECT_NE(attempt(Sphere(0, Vector3d::Zero())).find("radius"), std::string::npos);
  EXPECT_NE(attempt(Cylinder(1, {1, 1, 1}, {1, 1, 1})).find("zero length"), std::string::npos);
  EXPECT_NE(attempt(Prism({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, 1)).find("collinear"),
            std::string::npos);
  EXPECT_NE(attempt(Prism({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0)).find("height"), std::string::npos);
  auto bad = BoxMesh({0, 0, 0}, {1, 1, 1});
  bad->faces[2][1] = 8;
  EXPECT_NE(attempt(MeshShape(bad)).find("out of range"), std::string::npos);
  auto flat = BoxMesh({0, 0, 0}, {1, 1, 1});
  flat->faces[0] = {0, 1};
  EXPECT_NE(attempt(MeshShape(flat)).find("fewer than 3"), std::string::npos);
  EXPECT_NE(attempt(MeshShape(nullptr)).find("no mesh"), std::string::npos);
  EXPECT_NE(attempt(Sphere(1, Vector3d(NAN, 0, 0))).find("non-finite"), std::string::npos);
  // A decoration is never converted, so it may be anything.
  EXPECT_EQ(attempt(Decoration(Sphere(0, Vector3d::Zero()))), "no error");
}

TEST(CollisionModelTest, MisuseIsRejected) {
  EXPECT_THROW(CollisionModel(ThreeBalls({LinkPair(1, 4)})), std::invalid_argument);
  EXPECT_THROW(CollisionModel(ThreeBalls({LinkPair(2, 2)})), std::invalid_argument);
  EXPECT_THROW(CollisionModel(ThreeBalls({ObstaclePair(1, 0)})), std::invalid_argument);
  const CollisionModel model(ThreeBalls({LinkPair(1, 2)}));
  EXPECT_THROW(model.Check(std::vector<Eigen::Isometry3d>(3)), std::invalid_argument);
  std::vector<Eigen::Isometry3d> poses(4, Eigen::Isometry3d::Identity());
  poses[2].translation().x() = NAN;
  EXPECT_THROW(model.Check(poses), std::invalid_argument);
  EXPECT_THROW(model.Distance(poses), std::invalid_argument);
}

}  // namespace
}  // namespace cuik::collide
