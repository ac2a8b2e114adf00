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

void Atlas::Insert(int id) {
  const Chart& chart = charts_[id];
  if (grid_dims_.empty()) {
    // The coordinates along which the first chart's tangent space moves most spread the charts.
    std::vector<int> order(m_);
    std::iota(order.begin(), order.end(), 0);
    const Eigen::VectorXd w = chart.frame.tangent.rowwise().squaredNorm();
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return w(a) > w(b); });
    grid_dims_.assign(order.begin(), order.begin() + std::min(m_, 3));
  }
  Cell cell{0, 0, 0};
  const double side = 2 * settings_.radius;
  for (size_t i = 0; i < grid_dims_.size(); ++i) {
    const int d = grid_dims_[i];
    const double v = topology_.circular(d) ? WrapAngle(chart.frame.centre(d)) : chart.frame.centre(d);
    cell[i] = static_cast<int64_t>(std::floor(v / side));
  }
  grid_[cell].push_back(id);
}

template <typename Visit>
void Atlas::ForEachNear(const Eigen::Ref<const Eigen::VectorXd>& x, Visit visit) const {
  if (grid_dims_.empty()) return;
  const int g = static_cast<int>(grid_dims_.size());
  const double side = 2 * settings_.radius;
  // The cells to visit along each grid coordinate, in increasing order.
  std::array<std::array<int64_t, 6>, 3> cells;
  std::array<int, 3> n{0, 0, 0};
  int count = 1;
  for (int i = 0; i < g; ++i) {
    const int d = grid_dims_[i];
    if (!topology_.circular(d)) {
      const int64_t base = static_cast<int64_t>(std::floor(x(d) / side));
      for (int o = -1; o <= 1; ++o) cells[i][n[i]++] = base + o;
    } else {
      // Centres are in (-pi, pi]: the cells of x's images one turn either side that hold such
      // centres, merged with x's own.
      const double w = WrapAngle(x(d));
      const int64_t lowest = static_cast<int64_t>(std::floor(-M_PI / side));
      const int64_t highest = static_cast<int64_t>(std::floor(M_PI / side));
      for (double image : {w - 2 * M_PI, w, w + 2 * M_PI}) {
        const int64_t base = static_cast<int64_t>(std::floor(image / side));
        for (int o = -1; o <= 1; ++o) {
          const int64_t c = base + o;
          if (c < lowest || c > highest) continue;
          if (std::find(cells[i].begin(), cells[i].begin() + n[i], c) != cells[i].begin() + n[i]) continue;
          cells[i][n[i]++] = c;
        }
      }
      std::sort(cells[i].begin(), cells[i].begin() + n[i]);
    }
    count *= n[i];
  }
  // Cells in a fixed order, each listing its charts by increasing id: the visiting order does
  // not depend on the hash table's layout.
  for (int code = 0; code < count; ++code) {
    Cell cell{0, 0, 0};
    int c = code;
    for (int i = 0; i < g; ++i) {
      cell[i] = cells[i][c % n[i]];
      c /= n[i];
    }
    const auto it = grid_.find(cell);
    if (it == grid_.end()) continue;
    for (int id : it->second)
      if (!visit(id)) return;
  }
}

Atlas::Atlas(int m, const ChartSettings& settings, Topology topology)
    : m_(m), settings_(settings), topology_(std::move(topology)) {}

int Atlas::AddChart(ChartFrame frame, int parent) {
  const int id = size();
  Chart chart;
  // Each chart's border draws have their own stream (seeded by its id): reproducible.
  chart.polytope = ChartPolytope::ForDimension(settings_.k, settings_.radius, settings_.max_vertex_dim,
                                               static_cast<uint64_t>(id));
  chart.parent = parent;
  chart.frame = std::move(frame);
  const Eigen::Map<const Eigen::VectorXd> c(chart.frame.centre.data(), m_);
  const double reach2 = 4 * settings_.radius * settings_.radius;
  ForEachNear(c, [&](int j) {
    Chart& other = charts_[j];
    if (other.singular) return true;
    const Eigen::Map<const Eigen::VectorXd> cj(centres_.data() + static_cast<size_t>(j) * m_, m_);
    if (topology_.SquaredDistance(cj, c) >= reach2) return true;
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
  ForEachNear(x, [&](int j) {
    const Chart& chart = charts_[j];
    if (chart.singular) return true;
    const Eigen::VectorXd d = topology_.any() ? topology_.Difference(x, chart.frame.centre)
                                              : Eigen::VectorXd(x - chart.frame.centre);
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
  ForEachNear(frame.centre, [&](int j) {
    const Chart& chart = charts_[j];
    if (chart.singular) return true;
    // Neighbours are closer than 2R: this cheap test skips most of the grid's candidates.
    if (topology_.SquaredDistance(chart.frame.centre, frame.centre) >= 4 * r * r) return true;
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
  ForEachNear(x, [&](int j) {
    if (!charts_[j].singular || topology_.Distance(charts_[j].frame.centre, x) >= d) return true;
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
