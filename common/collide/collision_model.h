// Collision checking of a world (FORMATS.md §2 `[COLLISIONS]`): built once from a World, then
// queried at any number of link poses from any number of threads.
//
// Only the pairs in World::collisions are checked (link–link and link–obstacle); shapes that do
// not collide (decorations, lines, segments) are left out when the model is built. A query first
// rejects pairs whose world-space bounding boxes (per link, then per shape) are apart, and only
// then calls FCL on the shapes' geometry at their poses (narrow_phase.h says what collides).
// Shapes are rigid in their link's frame: the shapes of a kDeformX link are not stretched with
// its length.
//
// Thread safety: a CollisionModel is immutable after construction; a query keeps its state in
// its own locals, calls FCL's free functions (no CollisionObject) and takes no lock, so one model
// serves many threads at once. Copies share the geometry.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "collide/aabb.h"
#include "collide/query_result.h"
#include "collide/shape_geometry.h"
#include "world/world.h"

namespace cuik::collide {

/// The collision geometry of a world and the pairs to check.
class CollisionModel {
 public:
  /// Builds an FCL geometry for every colliding shape of world's links and obstacles (meshes
  /// shared between shapes are converted once). The model keeps no reference to world.
  /// Throws InputError for degenerate shapes (shape_geometry.h) and std::invalid_argument for a
  /// collision pair that indexes nothing or pairs a link with itself.
  explicit CollisionModel(const world::World& world);

  /// Whether the world is collision free with link i at link_poses[i] (link frame -> world
  /// frame; one pose per link, the ground included). Stops at the first colliding pair.
  /// Poses of links in no checked pair are not read. Throws std::invalid_argument for a wrong
  /// number of poses or a non-finite pose of a checked link.
  QueryResult Check(const std::vector<Eigen::Isometry3d>& link_poses) const;

  /// As Check, and when collision free also the smallest distance over the checked pairs and
  /// which pair has it.
  QueryResult Distance(const std::vector<Eigen::Isometry3d>& link_poses) const;

  /// Number of links the poses must cover.
  int link_count() const { return link_count_; }
  /// Number of pairs of World::collisions that are tested (colliding shapes on both sides).
  int active_pair_count() const { return static_cast<int>(pairs_.size()); }

 private:
  // A link or an obstacle: its colliding shapes and their joint bounding box, in its own frame.
  struct Body {
    std::vector<PlacedGeometry> parts;
    Aabb box;
    bool fixed = false;  // obstacles: the body frame is the world frame
    int first_slot = 0;  // where its parts' world boxes go in Scratch::part_boxes
  };
  // A pair of bodies to test; a is always the link of source.
  struct Pair {
    int a = 0, b = 0;
    world::CollisionPair source;
  };
  // Per-query world-space bounding boxes.
  struct Scratch {
    std::vector<Aabb> body_boxes;
    std::vector<Aabb> part_boxes;
  };

  void AddBody(const std::vector<world::Shape>& shapes, bool fixed, MeshGeometryCache* cache);
  void AddPairs(const world::World& world);
  const Eigen::Isometry3d& BodyPose(int body, const std::vector<Eigen::Isometry3d>& poses) const;
  Scratch Prepare(const std::vector<Eigen::Isometry3d>& poses) const;
  bool PairCollides(const Pair& pair, const std::vector<Eigen::Isometry3d>& poses,
                    const Scratch& scratch, QueryResult* result) const;
  QueryResult CheckPrepared(const std::vector<Eigen::Isometry3d>& poses,
                            const Scratch& scratch) const;
  void MinimisePairDistance(const Pair& pair, const std::vector<Eigen::Isometry3d>& poses,
                            const Scratch& scratch, QueryResult* result) const;

  int link_count_ = 0;
  std::vector<Body> bodies_;      // links first (index = link index), then obstacles
  std::vector<Pair> pairs_;       // in World::collisions order
  std::vector<int> moving_;       // link bodies that appear in some pair
  Scratch fixed_boxes_;           // obstacles' boxes filled in; the template of every Scratch
};

}  // namespace cuik::collide
