// What a collision query over a world's pairs answers (collision_model.h runs the queries).
#pragma once

#include <limits>
#include <optional>

#include "world/world.h"

namespace cuik::collide {

/// A checked pair together with the shapes that decided it, for messages.
struct PairHit {
  world::CollisionPair pair;  ///< as listed in World::collisions
  int link_shape = 0;         ///< index into Links[pair.link].shapes
  int other_shape = 0;        ///< index into the other link's shapes (0 for an obstacle)
  friend bool operator==(const PairHit&, const PairHit&) = default;
};

/// The answer to one query at one set of link poses.
struct QueryResult {
  bool collision_free = true;  ///< no checked pair collides
  /// The first colliding pair in World::collisions order (and its first colliding shapes).
  std::optional<PairHit> first_collision;
  /// Distance queries: the smallest distance over the checked pairs; 0 when a pair collides;
  /// +infinity when no pair has colliding shapes on both sides. Not computed by Check (+infinity).
  double min_distance = std::numeric_limits<double>::infinity();
  /// Distance queries: the pair at min_distance (the first collision when colliding).
  std::optional<PairHit> closest;
  /// FCL calls made (collide and distance): what the broad phase did not reject.
  int narrow_phase_calls = 0;
};

}  // namespace cuik::collide
