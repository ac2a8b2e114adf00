#include "plan/path.h"

namespace cuik::plan {

double PathLength(const Path& path) {
  double length = 0;
  for (size_t i = 1; i < path.points.size(); ++i) length += (path.points[i] - path.points[i - 1]).norm();
  return length;
}

}  // namespace cuik::plan
