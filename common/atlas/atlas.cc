#include "atlas/atlas.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cuik::atlas {

size_t Atlas::CellHash::operator()(const Cell& c) const {
  uint64_t h = 1469598103934665603ULL;
  for (int64_t v : c) h = (h ^ static_cast<uint64_t>(v)) * 1099511628211ULL;
  return static_cast<size_t>(h);
}

Atlas::Cell Atlas::CellOf(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  Cell cell{0, 0, 0};
  const double side = 2 * settings_.radius;
  for (int i = 0; i < grid_axes_.rows(); ++i) {
    double v;
    if (topology_.any()) {  // axis-aligned: circular coordinates are filed by their wrapped value
      const int d = grid_dims_[i];
      v = topology_.circular(d) ? WrapAngle(x(d)) : x(d);
    } else {
      v = grid_axes_.row(i).dot(x);
    }
    cell[i] = static_cast<int64_t>(std::floor(v / side));
  }
  return cell;
}

void Atlas::Insert(int id) {
  if (grid_axes_.rows() == 0) {
    // Until there are charts to spread, the coordinates along which the first chart's tangent
    // space moves most.
    std::vector<int> order(m_);
    std::iota(order.begin(), order.end(), 0);
    const Eigen::VectorXd w = charts_[id].frame.tangent.rowwise().squaredNorm();
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return w(a) > w(b); });
    grid_dims_.assign(order.begin(), order.begin() + std::min(m_, 3));
    grid_axes_ = Eigen::MatrixXd::Zero(static_cast<int>(grid_dims_.size()), m_);
    for (int i = 0; i < grid_axes_.rows(); ++i) grid_axes_(i, grid_dims_[i]) = 1.0;
  }
  // A projection mixes coordinates, which a circular one cannot be: those grids stay on axes.
  if (!topology_.any() && size() >= next_regrid_) {
    next_regrid_ *= 4;
    Regrid();  // files every chart, this one included
    return;
  }
  GridOf(charts_[id].singular)[CellOf(Centre(id))].push_back(id);
}

// Fixed coordinates spread a curved manifold badly (cyclooctane: about 880 candidates per query
// for 8 within 2R); its principal directions spread it as well as any three can. The covariance
// comes from at most 1024 evenly spaced centres, so a re-grid costs O(1024·m² + m³) plus
// O(n·m) to re-file the charts; with the chart count quadrupling between re-grids, re-filing
// stays O(n·m) in all.
void Atlas::Regrid() {
  const int n = size();
  const int stride = std::max(1, n / 1024);
  const Eigen::Map<const Eigen::MatrixXd> all(centres_.data(), m_, n);
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(m_);
  int used = 0;
  for (int j = 0; j < n; j += stride, ++used) mean += all.col(j);
  mean /= used;
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(m_, m_);
  for (int j = 0; j < n; j += stride)
    cov.selfadjointView<Eigen::Lower>().rankUpdate(all.col(j) - mean);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov.selfadjointView<Eigen::Lower>());
  const int g = static_cast<int>(grid_axes_.rows());
  grid_axes_ = eig.eigenvectors().rightCols(g).transpose();  // the g largest variances
  grid_.clear();
  singular_grid_.clear();
  for (int j = 0; j < n; ++j) GridOf(charts_[j].singular)[CellOf(all.col(j))].push_back(j);
}

int Atlas::GridCellsAround(const Eigen::Ref<const Eigen::VectorXd>& x, int i, int64_t base,
                           std::array<int64_t, 9>& cells) const {
  if (!topology_.any() || !topology_.circular(grid_dims_[i])) {
    for (int o = 0; o < 3; ++o) cells[o] = base + o - 1;
    return 3;
  }
  // Centres are in (-pi, pi]: the cells of x's images one turn either side that hold such
  // centres, merged with x's own.
  const double side = 2 * settings_.radius;
  const double w = WrapAngle(x(grid_dims_[i]));
  const int64_t lowest = static_cast<int64_t>(std::floor(-M_PI / side));
  const int64_t highest = static_cast<int64_t>(std::floor(M_PI / side));
  int n = 0;
  for (double image : {w - 2 * M_PI, w, w + 2 * M_PI}) {
    const int64_t at = static_cast<int64_t>(std::floor(image / side));
    for (int64_t c = at - 1; c <= at + 1; ++c)
      if (c >= lowest && c <= highest &&
          std::find(cells.begin(), cells.begin() + n, c) == cells.begin() + n)
        cells[n++] = c;
  }
  return n;
}

template <typename Visit>
void Atlas::ForEachNear(const Eigen::Ref<const Eigen::VectorXd>& x, bool singular,
                        Visit visit) const {
  const Grid& grid = singular ? singular_grid_ : grid_;
  if (grid_axes_.rows() == 0) return;
  const int g = static_cast<int>(grid_axes_.rows());
  const Cell base = CellOf(x);
  std::array<std::array<int64_t, 9>, 3> cells;
  std::array<int, 3> n{1, 1, 1};
  int count = 1;
  for (int i = 0; i < g; ++i) count *= (n[i] = GridCellsAround(x, i, base[i], cells[i]));
  const double reach2 = 4 * settings_.radius * settings_.radius;
  std::vector<int> near;
  for (int code = 0; code < count; ++code) {
    Cell cell{0, 0, 0};
    int c = code;
    for (int i = 0; i < g; ++i) {
      cell[i] = cells[i][c % n[i]];
      c /= n[i];
    }
    const auto it = grid.find(cell);
    if (it == grid.end()) continue;
    for (int id : it->second) {
      if (topology_.SquaredDistance(Centre(id), x) < reach2) near.push_back(id);
    }
  }
  std::sort(near.begin(), near.end());
  for (int id : near)
    if (!visit(id)) return;
}

Atlas::Atlas(int m, const ChartSettings& settings, Topology topology)
    : m_(m), settings_(settings), topology_(std::move(topology)) {}

int Atlas::AddChart(ChartFrame frame, int parent) {
  const int id = size();
  Chart chart;
  // Each chart's border draws have their own stream (seeded by its id): reproducible.
  chart.polytope = ChartPolytope::ForDimension(settings_.k, settings_.radius,
                                               settings_.max_vertex_dim, static_cast<uint64_t>(id));
  chart.parent = parent;
  chart.frame = std::move(frame);
  const Eigen::Map<const Eigen::VectorXd> c(chart.frame.centre.data(), m_);
  ForEachNear(c, false, [&](int j) {
    Chart& other = charts_[j];
    const Eigen::Map<const Eigen::VectorXd> cj = Centre(j);
    if (!AreNeighbours(topology_, chart.frame, other.frame, settings_)) return true;
    // Equal radii: the bisecting plane of the two centres, seen from each chart.
    const Eigen::VectorXd tj = ManifoldToChart(topology_, chart.frame, cj);
    const Eigen::VectorXd ti = ManifoldToChart(topology_, other.frame, c);
    chart.polytope.Cut(tj, tj.squaredNorm() / 2, j);
    other.polytope.Cut(ti, ti.squaredNorm() / 2, id);
    chart.neighbours.push_back(j);
    other.neighbours.push_back(id);
    return true;
  });
  centres_.insert(centres_.end(), chart.frame.centre.data(), chart.frame.centre.data() + m_);
  charts_.push_back(std::move(chart));
  Insert(id);
  return id;
}

int Atlas::AddSingularChart(ChartFrame frame, int parent) {
  const int id = size();
  Chart chart;
  chart.parent = parent;
  chart.singular = true;
  chart.frame = std::move(frame);
  centres_.insert(centres_.end(), chart.frame.centre.data(), chart.frame.centre.data() + m_);
  charts_.push_back(std::move(chart));
  Insert(id);
  return id;
}

int Atlas::RestoreChart(Chart chart) {
  const int id = size();
  centres_.insert(centres_.end(), chart.frame.centre.data(), chart.frame.centre.data() + m_);
  charts_.push_back(std::move(chart));
  Insert(id);
  return id;
}

int Atlas::FindChart(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const double r = settings_.radius;
  int in_polytope = -1;
  int in_ball = -1;
  double nearest = 0;
  ForEachNear(x, false, [&](int j) {
    const Chart& chart = charts_[j];
    const Eigen::VectorXd d = topology_.Difference(x, chart.frame.centre);
    if (d.squaredNorm() > 4 * r * r) return true;
    const Eigen::VectorXd t = chart.frame.tangent.transpose() * d;
    const double t2 = t.squaredNorm();
    if (t2 > r * r * (1 + 1e-9)) return true;
    if ((d - chart.frame.tangent * t).norm() > settings_.error) return true;
    if (chart.polytope.Contains(t, 1e-9 * r)) {
      in_polytope = j;
      return false;
    }
    if (in_ball < 0 || t2 < nearest) {
      in_ball = j;
      nearest = t2;
    }
    return true;
  });
  return in_polytope >= 0 ? in_polytope : in_ball;
}

int Atlas::FindCompatibleChart(const ChartFrame& frame) const {
  const double r = settings_.radius;
  int found = -1;
  ForEachNear(frame.centre, false, [&](int j) {
    const Chart& chart = charts_[j];
    if (ManifoldToChart(topology_, chart.frame, frame.centre).squaredNorm() > r * r) return true;
    if (!AreNeighbours(topology_, chart.frame, frame, settings_)) return true;
    found = j;
    return false;
  });
  return found;
}

int Atlas::SingularChartNear(const Eigen::Ref<const Eigen::VectorXd>& x, double d) const {
  if (d > 2 * settings_.radius)  // beyond the grid's reach: scan everything
    for (int j = 0; j < size(); ++j)
      if (charts_[j].singular && topology_.Distance(charts_[j].frame.centre, x) < d) return j;
  int found = -1;
  ForEachNear(x, true, [&](int j) {
    if (topology_.Distance(charts_[j].frame.centre, x) >= d) return true;
    found = j;
    return false;
  });
  return found;
}

int Atlas::CountOpen() const {
  int n = 0;
  for (const Chart& c : charts_) n += !c.singular && c.polytope.open();
  return n;
}

int Atlas::CountFrontier() const {
  int n = 0;
  for (const Chart& c : charts_) n += c.frontier;
  return n;
}

int Atlas::CountSingular() const {
  int n = 0;
  for (const Chart& c : charts_) n += c.singular;
  return n;
}

}  // namespace cuik::atlas
