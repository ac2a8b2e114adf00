#include "world/world.h"

namespace cuik::world {

int Joint::Dof() const {
  switch (kind) {
    case JointKind::kFix:
    case JointKind::kCRevolute:
      return 0;
    case JointKind::kRevolute:
    case JointKind::kPrismatic:
      return 1;
    case JointKind::kUniversal:
      return 2;
    case JointKind::kSpherical:
    case JointKind::kInPatch:
      return 3;
    case JointKind::kFree:
      return 6;
  }
  return 0;
}

namespace {
template <typename Items>
int FindByName(const Items& items, const std::string& name) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}
}  // namespace

int World::FindLink(const std::string& name) const { return FindByName(links, name); }
int World::FindObstacle(const std::string& name) const { return FindByName(obstacles, name); }

}  // namespace cuik::world
