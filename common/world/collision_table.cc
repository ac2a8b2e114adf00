#include "world/collision_table.h"

namespace cuik::world {

void CollisionTable::AddLink() {
  for (auto& row : link_link_) row.push_back(false);
  link_link_.emplace_back(link_link_.size() + 1, false);
  link_obstacle_.emplace_back(decoration_.size(), false);
}

void CollisionTable::AddObstacle(bool decoration) {
  decoration_.push_back(decoration);
  for (auto& row : link_obstacle_) row.push_back(false);
}

void CollisionTable::SetSelf(int first_link, bool check) {
  for (int i = first_link; i < links(); ++i)
    for (int j = first_link; j < links(); ++j) link_link_[i][j] = check && i != j;
}

void CollisionTable::SetAll(int first_link, int first_obstacle, bool check) {
  SetSelf(first_link, check);
  for (int i = first_link; i < links(); ++i)
    for (int j = first_obstacle; j < obstacles(); ++j)
      link_obstacle_[i][j] = check && i != 0 && !decoration_[j];
}

void CollisionTable::UncheckConnected(int first_link, const std::vector<Joint>& joints) {
  for (const Joint& joint : joints)
    if (joint.link_a >= first_link && joint.link_b >= first_link && joint.link_a != joint.link_b)
      SetLinkLink(joint.link_a, joint.link_b, false);
}

void CollisionTable::SetObstacle(int first_link, int obstacle, bool check) {
  for (int i = first_link; i < links(); ++i) SetLinkObstacle(i, obstacle, check);
}

void CollisionTable::SetLinkLink(int a, int b, bool check) {
  link_link_[a][b] = link_link_[b][a] = check;
}

void CollisionTable::SetLinkObstacle(int link, int obstacle, bool check) {
  if (check && link == 0) return;  // the ground never collides with obstacles
  link_obstacle_[link][obstacle] = check;
}

std::vector<CollisionPair> CollisionTable::Pairs() const {
  std::vector<CollisionPair> pairs;
  for (int i = 0; i < links(); ++i)
    for (int j = i + 1; j < links(); ++j)
      if (link_link_[i][j]) pairs.push_back({i, j, false});
  for (int i = 0; i < links(); ++i)
    for (int j = 0; j < obstacles(); ++j)
      if (link_obstacle_[i][j]) pairs.push_back({i, j, true});
  return pairs;  // generated in (with_obstacle, link, other) order
}

}  // namespace cuik::world
