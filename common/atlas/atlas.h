// The state of an atlas: its charts with their polytopes and neighbour links, and the queries on
// them (which chart covers a point, how many are open). The continuation that fills it is in
// atlas_builder.h; a coordinator distributing expansions would own one Atlas and feed it the
// frames that workers compute with chart_expansion.h.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "atlas/chart.h"
#include "atlas/chart_polytope.h"

namespace cuik::atlas {

/// One chart of an atlas.
struct Chart {
  ChartFrame frame;          ///< centre, tangent basis, independent rows
  ChartPolytope polytope;    ///< domain in tangent coordinates
  int parent = -1;           ///< chart it was expanded from (-1: start or branch switch)
  bool frontier = false;     ///< some expansion left the domain (ranges, inequalities, filter)
  bool singular = false;     ///< marks a bifurcation point (no polytope, never expanded)
  int degree = 0;            ///< sign det([J_B(c); T^T]) with its own frame (0: not computed)
  std::vector<int> neighbours;  ///< charts whose half-spaces cut this one
};

/// Charts of one manifold. Owns them; ids are indices in insertion order.
class Atlas {
 public:
  /// An empty atlas of k-dimensional charts in an m-dimensional ambient space whose circular
  /// coordinates topology gives.
  Atlas(int m, const ChartSettings& settings, Topology topology);

  /// Adds a regular chart and cuts it and every neighbour with their bisecting half-spaces.
  /// Returns its id.
  int AddChart(ChartFrame frame, int parent);
  /// Adds a singular chart at a bifurcation point (not cut, never expanded). Returns its id.
  int AddSingularChart(ChartFrame frame, int parent);

  /// Appends a chart as stored (no cutting): for readers of `.atlas` files.
  int RestoreChart(Chart chart);

  /// Number of charts (regular and singular).
  int size() const { return static_cast<int>(charts_.size()); }
  /// Chart id.
  const Chart& chart(int id) const { return charts_[id]; }
  /// Mutable chart id (to mark it frontier or give up a vertex).
  Chart& mutable_chart(int id) { return charts_[id]; }
  /// All charts.
  const std::vector<Chart>& charts() const { return charts_; }
  /// The settings the charts were built with.
  const ChartSettings& settings() const { return settings_; }
  /// Ambient dimension m.
  int ambient_dim() const { return m_; }
  /// Manifold dimension k.
  int dim() const { return settings_.k; }
  /// The ambient space's circular coordinates.
  const Topology& topology() const { return topology_; }

  /// A regular chart covering x: x within E of its tangent space and its tangent coordinates in
  /// the ball of radius R. Charts whose polytope also contains them are preferred (the
  /// polytopes of curved charts leave thin gaps between them, the balls overlap); -1 when none.
  int FindChart(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// A regular chart that is a neighbour of frame (AreNeighbours) and whose ball contains its
  /// centre, or -1: frame would only duplicate it.
  int FindCompatibleChart(const ChartFrame& frame) const;
  /// Singular chart within distance d of x, or -1.
  int SingularChartNear(const Eigen::Ref<const Eigen::VectorXd>& x, double d) const;
  /// Number of open regular charts (with an expandable vertex outside the ball).
  int CountOpen() const;
  /// Number of frontier charts.
  int CountFrontier() const;
  /// Number of singular charts.
  int CountSingular() const;

 private:
  // Charts whose centres may lie within 2R of x: those in the 3^g grid cells (of side 2R, over g
  // <= 3 coordinates) around x, and on a circular coordinate near +-pi also those around x's
  // image one turn away. A pre-filter only; callers test the real distance.
  template <typename Visit>
  void ForEachNear(const Eigen::Ref<const Eigen::VectorXd>& x, Visit visit) const;
  void Insert(int id);
  using Cell = std::array<int64_t, 3>;  // grid cell (unused coordinates are 0)
  struct CellHash {
    size_t operator()(const Cell& c) const;
  };

  int m_;
  ChartSettings settings_;
  Topology topology_;
  std::vector<Chart> charts_;
  std::vector<double> centres_;  // m values per chart, contiguous for the neighbour scan
  // The grid coordinates: chosen at the first chart, where its tangent space moves most.
  std::vector<int> grid_dims_;
  std::unordered_map<Cell, std::vector<int>, CellHash> grid_;
};

}  // namespace cuik::atlas
