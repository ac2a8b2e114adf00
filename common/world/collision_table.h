// The `[COLLISIONS]` state while a world is read (FORMATS.md §2.2): which link-link and
// link-obstacle pairs are checked. Directives are applied in order; bulk ones only touch links
// and obstacles from the first of the current include level onward (`first_link`,
// `first_obstacle`). Nothing is checked by default and the ground (link 0) never collides with
// obstacles.
#pragma once

#include <vector>

#include "world/world.h"

namespace cuik::world {

/// Growable boolean tables of checked pairs, with the original's directives.
class CollisionTable {
 public:
  /// A new link (its pairs are unchecked).
  void AddLink();
  /// A new obstacle; `decoration` obstacles are skipped by CheckAll.
  void AddObstacle(bool decoration);
  /// Number of links / obstacles known.
  int links() const { return static_cast<int>(link_link_.size()); }
  int obstacles() const { return static_cast<int>(decoration_.size()); }

  /// `check: all` / `do not check: all`.
  void SetAll(int first_link, int first_obstacle, bool check);
  /// `check: selfcollisions` / `do not check: selfcollisions`: every pair of distinct links.
  void SetSelf(int first_link, bool check);
  /// `do not check: connected`: the links of each joint (both at or after first_link).
  void UncheckConnected(int first_link, const std::vector<Joint>& joints);
  /// `check: obst` / `do not check: obst`: every link (but the ground) against one obstacle.
  void SetObstacle(int first_link, int obstacle, bool check);
  /// A named link-link pair (a != b).
  void SetLinkLink(int a, int b, bool check);
  /// A named link-obstacle pair; checking the ground against an obstacle is ignored.
  void SetLinkObstacle(int link, int obstacle, bool check);

  /// Whether a pair is checked.
  bool LinkLink(int a, int b) const { return link_link_[a][b]; }
  bool LinkObstacle(int link, int obstacle) const { return link_obstacle_[link][obstacle]; }

  /// The checked pairs in World::collisions order.
  std::vector<CollisionPair> Pairs() const;

 private:
  std::vector<std::vector<bool>> link_link_;      // symmetric, false on the diagonal
  std::vector<std::vector<bool>> link_obstacle_;  // [link][obstacle]
  std::vector<bool> decoration_;                  // per obstacle
};

}  // namespace cuik::world
