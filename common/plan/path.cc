#include "plan/path.h"

namespace cuik::plan {

double PathLength(const Path& path, const atlas::Topology& topology) {
  double length = 0;
  for (size_t i = 1; i < path.points.size(); ++i) length += topology.Distance(path.points[i], path.points[i - 1]);
  return length;
}

}  // namespace cuik::plan
