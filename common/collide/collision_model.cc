#include "collide/collision_model.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "collide/narrow_phase.h"

namespace cuik::collide {

CollisionModel::CollisionModel(const world::World& world)
    : link_count_(static_cast<int>(world.links.size())) {
  MeshGeometryCache cache;
  for (const world::Link& link : world.links) AddBody(link.shapes, /*fixed=*/false, &cache);
  for (const world::Obstacle& obstacle : world.obstacles)
    AddBody({obstacle.shape}, /*fixed=*/true, &cache);
  AddPairs(world);
}

void CollisionModel::AddBody(const std::vector<world::Shape>& shapes, bool fixed,
                             MeshGeometryCache* cache) {
  Body body;
  body.fixed = fixed;
  body.first_slot = static_cast<int>(fixed_boxes_.part_boxes.size());
  for (size_t i = 0; i < shapes.size(); ++i) {
    if (!shapes[i].Collides()) continue;
    PlacedGeometry part = MakeShapeGeometry(shapes[i], static_cast<int>(i), cache);
    body.box = body.parts.empty() ? part.box : body.box.Union(part.box);
    fixed_boxes_.part_boxes.push_back(part.box);
    body.parts.push_back(std::move(part));
  }
  fixed_boxes_.body_boxes.push_back(body.box);
  bodies_.push_back(std::move(body));
}

void CollisionModel::AddPairs(const world::World& world) {
  const int obstacle_count = static_cast<int>(world.obstacles.size());
  std::vector<bool> moving(bodies_.size(), false);
  for (const world::CollisionPair& pair : world.collisions) {
    const int limit = pair.with_obstacle ? obstacle_count : link_count_;
    if (pair.link < 0 || pair.link >= link_count_ || pair.other < 0 || pair.other >= limit)
      throw std::invalid_argument("collision pair (" + std::to_string(pair.link) + ", " +
                                  std::to_string(pair.other) + ") indexes no link or obstacle");
    if (!pair.with_obstacle && pair.link == pair.other)
      throw std::invalid_argument("collision pair of link " + std::to_string(pair.link) +
                                  " with itself");
    const int b = pair.with_obstacle ? link_count_ + pair.other : pair.other;
    if (bodies_[pair.link].parts.empty() || bodies_[b].parts.empty()) continue;
    pairs_.push_back({pair.link, b, pair});
    moving[pair.link] = true;
    if (!pair.with_obstacle) moving[b] = true;
  }
  for (int i = 0; i < link_count_; ++i)
    if (moving[i]) moving_.push_back(i);
}

const Eigen::Isometry3d& CollisionModel::BodyPose(
    int body, const std::vector<Eigen::Isometry3d>& poses) const {
  static const Eigen::Isometry3d kWorld = Eigen::Isometry3d::Identity();
  return bodies_[body].fixed ? kWorld : poses[body];
}

CollisionModel::Scratch CollisionModel::Prepare(
    const std::vector<Eigen::Isometry3d>& poses) const {
  if (static_cast<int>(poses.size()) != link_count_)
    throw std::invalid_argument("collision query with " + std::to_string(poses.size()) +
                                " poses for " + std::to_string(link_count_) + " links");
  Scratch scratch = fixed_boxes_;
  for (int link : moving_) {
    const Eigen::Isometry3d& pose = poses[link];
    if (!pose.matrix().allFinite())
      throw std::invalid_argument("collision query: pose of link " + std::to_string(link) +
                                  " is not finite");
    const Body& body = bodies_[link];
    scratch.body_boxes[link] = body.box.Transformed(pose);
    for (size_t i = 0; i < body.parts.size(); ++i)
      scratch.part_boxes[body.first_slot + i] = body.parts[i].box.Transformed(pose);
  }
  return scratch;
}

bool CollisionModel::PairCollides(const Pair& pair, const std::vector<Eigen::Isometry3d>& poses,
                                  const Scratch& scratch, QueryResult* result) const {
  if (!scratch.body_boxes[pair.a].Overlaps(scratch.body_boxes[pair.b])) return false;
  const Body& a = bodies_[pair.a];
  const Body& b = bodies_[pair.b];
  for (size_t i = 0; i < a.parts.size(); ++i) {
    const Aabb& box_i = scratch.part_boxes[a.first_slot + i];
    if (!box_i.Overlaps(scratch.body_boxes[pair.b])) continue;
    for (size_t j = 0; j < b.parts.size(); ++j) {
      if (!box_i.Overlaps(scratch.part_boxes[b.first_slot + j])) continue;
      ++result->narrow_phase_calls;
      if (GeometriesCollide(*a.parts[i].geometry, BodyPose(pair.a, poses) * a.parts[i].local,
                            *b.parts[j].geometry, BodyPose(pair.b, poses) * b.parts[j].local)) {
        result->first_collision = PairHit{pair.source, a.parts[i].shape, b.parts[j].shape};
        return true;
      }
    }
  }
  return false;
}

QueryResult CollisionModel::CheckPrepared(const std::vector<Eigen::Isometry3d>& poses,
                                          const Scratch& scratch) const {
  QueryResult result;
  for (const Pair& pair : pairs_) {
    if (PairCollides(pair, poses, scratch, &result)) {
      result.collision_free = false;
      break;
    }
  }
  return result;
}

QueryResult CollisionModel::Check(const std::vector<Eigen::Isometry3d>& link_poses) const {
  return CheckPrepared(link_poses, Prepare(link_poses));
}

void CollisionModel::MinimisePairDistance(const Pair& pair,
                                          const std::vector<Eigen::Isometry3d>& poses,
                                          const Scratch& scratch, QueryResult* result) const {
  const Body& a = bodies_[pair.a];
  const Body& b = bodies_[pair.b];
  for (size_t i = 0; i < a.parts.size(); ++i) {
    const Aabb& box_i = scratch.part_boxes[a.first_slot + i];
    for (size_t j = 0; j < b.parts.size(); ++j) {
      // Box distance bounds the shapes' distance from below: no need to ask FCL.
      if (box_i.DistanceTo(scratch.part_boxes[b.first_slot + j]) >= result->min_distance) continue;
      ++result->narrow_phase_calls;
      const double d =
          GeometryDistance(*a.parts[i].geometry, BodyPose(pair.a, poses) * a.parts[i].local,
                           *b.parts[j].geometry, BodyPose(pair.b, poses) * b.parts[j].local);
      if (d < result->min_distance) {
        result->min_distance = d;
        result->closest = PairHit{pair.source, a.parts[i].shape, b.parts[j].shape};
      }
    }
  }
}

QueryResult CollisionModel::Distance(const std::vector<Eigen::Isometry3d>& link_poses) const {
  const Scratch scratch = Prepare(link_poses);
  QueryResult result = CheckPrepared(link_poses, scratch);
  if (!result.collision_free) {
    result.min_distance = 0.0;
    result.closest = result.first_collision;
    return result;
  }
  // Nearest boxes first, so that the bound prunes most of the remaining pairs.
  std::vector<std::pair<double, int>> order;
  order.reserve(pairs_.size());
  for (size_t k = 0; k < pairs_.size(); ++k)
    order.emplace_back(scratch.body_boxes[pairs_[k].a].DistanceTo(scratch.body_boxes[pairs_[k].b]),
                       static_cast<int>(k));
  std::sort(order.begin(), order.end());
  for (const auto& [bound, k] : order) {
    if (bound >= result.min_distance) break;
    MinimisePairDistance(pairs_[k], link_poses, scratch, &result);
  }
  return result;
}

}  // namespace cuik::collide
