// The atlas an atlas-based planner grows while it plans (ALGORITHMS.md §6.7): charts are created
// lazily, at tree nodes where a branch leaves the chart it was following, and each remembers the
// tree that created it (tangent sampling draws from the charts of the tree being extended) and
// its sampling radius. Also the planner's single gate to ConstrainedSpace::IsValid, so that the
// validity checks are counted.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "atlas/atlas.h"
#include "plan/constrained_space.h"

namespace cuik::plan {

/// Charts of one planning run, with per-chart planning data. Borrows space (must outlive it).
class PlannerAtlas {
 public:
  /// An empty atlas over space.
  explicit PlannerAtlas(const ConstrainedSpace& space);

  /// A chart usable at the manifold point x: a chart whose centre is x (or nearly: within
  /// kReuse * DELTA), else a new chart centred at x, oriented like parent's (when >= 0) and owned
  /// by tree. -1 when no chart can be built at x (off the manifold or singular).
  int ChartAt(const Eigen::VectorXd& x, int parent, int tree);
  /// A chart covering x (Atlas::FindChart), -1 when none.
  int Find(const Eigen::Ref<const Eigen::VectorXd>& x) const { return atlas_.FindChart(x); }

  /// The charts.
  const atlas::Atlas& atlas() const { return atlas_; }
  /// Frame of chart id.
  const atlas::ChartFrame& frame(int id) const { return atlas_.chart(id).frame; }
  /// Tree that created chart id.
  int tree_of(int id) const { return owner_[id]; }
  /// Charts created by tree (0 or 1), in creation order.
  const std::vector<int>& charts_of(int tree) const { return by_tree_[tree]; }
  /// Radius of the ball tangent samples of chart id are drawn from (SR).
  double sampling_radius(int id) const { return sampling_radius_[id]; }
  /// True when t (tangent coordinates of chart id) is on the chart's side of every neighbour's
  /// bisecting half-space (the box sides do not count: exploration samples lie beyond them).
  bool InNeighbourCuts(int id, const Eigen::Ref<const Eigen::VectorXd>& t) const;

  /// The space planned in.
  const ConstrainedSpace& space() const { return space_; }
  /// IsValid of the space, counted.
  bool Valid(const Eigen::Ref<const Eigen::VectorXd>& x) {
    ++validity_checks_;
    return space_.IsValid(x);
  }
  /// Number of Valid calls so far.
  int validity_checks() const { return validity_checks_; }
  /// Newton scratch space of the planning thread.
  atlas::ChartWorkspace& workspace() { return ws_; }

  /// Hands the charts over (this object is then empty).
  atlas::Atlas Release() { return std::move(atlas_); }

  /// A chart whose centre is this close to x (in units of DELTA) is reused by ChartAt.
  static constexpr double kReuse = 0.25;

 private:
  const ConstrainedSpace& space_;
  atlas::Atlas atlas_;
  atlas::ChartWorkspace ws_;
  std::vector<int> owner_;
  std::vector<double> sampling_radius_;
  std::vector<int> by_tree_[2];
  int validity_checks_ = 0;
};

}  // namespace cuik::plan
