// A path on the manifold: the configurations a planner or smoother returns, in the coordinates of
// the simplified system. Consecutive points are at most a few DELTA apart, so that checking the
// points checks the path (the original's convention: validity only at DELTA steps).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "atlas/topology.h"

namespace cuik::plan {

/// An ordered list of manifold points, start first. Value type.
struct Path {
  std::vector<Eigen::VectorXd> points;  ///< configurations, start first, goal last
};

/// Sum of the lengths of the segments, the short way round on topology's circular coordinates
/// (0 for fewer than two points).
double PathLength(const Path& path, const atlas::Topology& topology = {});

}  // namespace cuik::plan
