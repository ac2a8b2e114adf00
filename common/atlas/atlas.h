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
  ChartFrame frame;             ///< centre, tangent basis, independent rows
  ChartPolytope polytope;       ///< domain in tangent coordinates
  int parent = -1;              ///< chart it was expanded from (-1: start or branch switch)
  bool frontier = false;        ///< some expansion left the domain (ranges, inequalities, filter)
  bool singular = false;        ///< marks a bifurcation point (no polytope, never expanded)
  int degree = 0;               ///< sign det([J_B(c); T^T]) with its own frame (0: not computed)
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
  // Visits every regular (or with singular, every singular) chart whose centre lies within 2R
  // of x (the short way round on circular coordinates), by increasing id (callers test their own,
  // smaller distances), until visit returns false. The grid only gathers candidates, so the result
  // does not depend on its layout.
  template <typename Visit>
  void ForEachNear(const Eigen::Ref<const Eigen::VectorXd>& x, bool singular, Visit visit) const;
  // Adds chart id to the grid; every so often re-chooses the grid's axes (Regrid).
  void Insert(int id);
  // Takes as grid axes the principal directions of the centres so far and re-files every chart.
  void Regrid();
  // Chart id's centre in the contiguous copy.
  Eigen::Map<const Eigen::VectorXd> Centre(int id) const {
    return {centres_.data() + static_cast<size_t>(id) * m_, m_};
  }
  using Cell = std::array<int64_t, 3>;  // grid cell (unused coordinates are 0)
  Cell CellOf(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  // The cells along grid coordinate i to visit around x (whose cell there is base), in cells:
  // base and its two neighbours, and on a circular coordinate near +-pi also those around x's
  // image one turn away. Returns their number.
  int GridCellsAround(const Eigen::Ref<const Eigen::VectorXd>& x, int i, int64_t base,
                      std::array<int64_t, 9>& cells) const;
  struct CellHash {
    size_t operator()(const Cell& c) const;
  };

  int m_;
  ChartSettings settings_;
  Topology topology_;
  std::vector<Chart> charts_;
  std::vector<double> centres_;  // m values per chart, contiguous for the neighbour scan
  // Cells of side 2R over the projections of the centres on g <= 3 orthonormal axes (rows),
  // which shorten distances, so the 3^g cells around x hold every centre within 2R of x. With
  // circular coordinates the axes stay the coordinates grid_dims_ chosen at the first chart.
  Eigen::MatrixXd grid_axes_;
  std::vector<int> grid_dims_;
  int next_regrid_ = 64;  // chart count at which the axes are next re-chosen
  using Grid = std::unordered_map<Cell, std::vector<int>, CellHash>;
  Grid& GridOf(bool singular) { return singular ? singular_grid_ : grid_; }
  Grid grid_;           // regular charts
  Grid singular_grid_;  // singular charts, apart: no query wants both
};

}  // namespace cuik::atlas
