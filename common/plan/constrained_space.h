// The space a planner moves in: the manifold F(x) = 0 of a problem's simplified system (the atlas's
// ManifoldEquations), restricted to the variables' ranges, the inequalities and an optional
// validity filter (the world's collision test), explored in steps of DELTA. Shared, read-only,
// by every planner: the atlas-based ones build charts over it, the ambient ones (cc-RRT, CBiRRT)
// project ambient steps onto it with Newton.
#pragma once

#include <Eigen/Dense>

#include "atlas/chart.h"
#include "atlas/chart_expansion.h"
#include "atlas/manifold.h"

namespace cuik::plan {

/// Where and how finely to plan. Holds pointers: equations (and whatever valid captures) must
/// outlive it.
struct ConstrainedSpace {
  const atlas::ManifoldEquations* equations = nullptr;  ///< F(x) = 0, domain and inequalities
  atlas::ChartSettings chart;   ///< k, EPSILON, Newton cap, R, E, CE
  double delta = 0.04;          ///< DELTA: step length; validity is checked at every step
  double sampling_radius = 1.25;  ///< SR: tangent sampling radius
  atlas::PointFilter valid;     ///< extra validity test (collisions); empty = always valid

  /// Ambient dimension m.
  int ambient_dim() const { return equations->ambient_dim(); }
  /// The circular coordinates (angles of period 2 pi) of the space.
  const atlas::Topology& topology() const { return equations->topology(); }
  /// Distance from a to b, the short way round on circular coordinates.
  double Distance(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b) const {
    return equations->topology().Distance(a, b);
  }
  /// True when x is in the domain (ranges, inequalities) and passes valid.
  bool IsValid(const Eigen::Ref<const Eigen::VectorXd>& x) const {
    return equations->InDomain(x, chart.epsilon) && (!valid || valid(x));
  }
};

}  // namespace cuik::plan
