// Shared helpers of the atlas tests: small manifolds written as `.cuik` text, atlas options and
// coverage checks.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "atlas/atlas_builder.h"
#include "atlas/manifold.h"
#include "expr/cuik_parser.h"

namespace cuik::atlas::testing {

/// Parses a `.cuik` text (no preparation: the atlas works on any System).
inline System ParseSystem(const std::string& text) { return ParseCuik(text, "test.cuik", Params{}); }

/// x^2 + y^2 = 1 in [-2, 2]^2.
inline const char* kCircle = R"([SYSTEM VARS]
 x : [-2, 2]
 y : [-2, 2]
[SYSTEM EQS]
 x^2 + y^2 = 1;
)";

/// The unit sphere in [-2, 2]^3.
inline const char* kSphere = R"([SYSTEM VARS]
 x : [-2, 2]
 y : [-2, 2]
 z : [-2, 2]
[SYSTEM EQS]
 x^2 + y^2 + z^2 = 1;
)";

/// The torus of radii 1 (centre circle) and 0.5 (tube): (|p|^2 + 0.75)^2 = 4 (x^2 + y^2),
/// expanded.
inline const char* kTorus = R"([SYSTEM VARS]
 x : [-2, 2]
 y : [-2, 2]
 z : [-2, 2]
[SYSTEM EQS]
 x^4 + y^4 + z^4 + 2*x^2*y^2 + 2*x^2*z^2 + 2*y^2*z^2 - 2.5*x^2 - 2.5*y^2 + 1.5*z^2 = -0.5625;
)";

/// Bernoulli's lemniscate (x^2 + y^2)^2 = 2 (x^2 - y^2): a figure eight with a node at 0.
inline const char* kLemniscate = R"([SYSTEM VARS]
 x : [-2, 2]
 y : [-2, 2]
[SYSTEM EQS]
 x^4 + 2*x^2*y^2 + y^4 - 2*x^2 + 2*y^2 = 0;
)";

/// Two planes crossing along the z axis: x*y = 0 in [-1, 1]^3.
inline const char* kCrossingPlanes = R"([SYSTEM VARS]
 x : [-1, 1]
 y : [-1, 1]
 z : [-1, 1]
[SYSTEM EQS]
 x*y = 0;
)";

/// Options with R, k and bifurcation detection set, the other settings at their defaults.
inline AtlasOptions Options(int k, double r = 0.4, int detect = 0, uint64_t seed = 1) {
  Params p;
  p.r = r;
  p.n_dof = k;
  p.detect_bifurcations = detect;
  p.epsilon = 1e-9;
  AtlasOptions o = AtlasOptionsFromParams(p);
  o.seed = seed;
  return o;
}

/// Number of points (rows of the list) not covered by any chart's domain.
inline int Uncovered(const Atlas& atlas, const std::vector<Eigen::VectorXd>& points) {
  int n = 0;
  for (const Eigen::VectorXd& p : points) n += atlas.FindChart(p) < 0;
  return n;
}

/// True when the neighbour graph of the regular charts is connected.
inline bool Connected(const Atlas& atlas) {
  std::vector<int> seen(atlas.size(), 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    for (int n : atlas.chart(c).neighbours)
      if (!seen[n]) {
        seen[n] = 1;
        stack.push_back(n);
      }
  }
  for (int i = 0; i < atlas.size(); ++i)
    if (!atlas.chart(i).singular && !seen[i]) return false;
  return true;
}

}  // namespace cuik::atlas::testing
