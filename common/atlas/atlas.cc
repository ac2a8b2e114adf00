#include "atlas/atlas.h"

namespace cuik::atlas {

Atlas::Atlas(int m, const ChartSettings& settings) : m_(m), settings_(settings) {}

int Atlas::AddChart(ChartFrame frame, int parent) {
  const int id = size();
  Chart chart;
  chart.polytope = ChartPolytope(settings_.k, settings_.radius);
  chart.parent = parent;
  chart.frame = std::move(frame);
  const Eigen::Map<const Eigen::VectorXd> c(chart.frame.centre.data(), m_);
  const double reach2 = 4 * settings_.radius * settings_.radius;
  for (int j = 0; j < id; ++j) {
    Chart& other = charts_[j];
    if (other.singular) continue;
    const Eigen::Map<const Eigen::VectorXd> cj(centres_.data() + static_cast<size_t>(j) * m_, m_);
    if ((cj - c).squaredNorm() >= reach2) continue;
    if (!AreNeighbours(chart.frame, other.frame, settings_)) continue;
    // Equal radii: the bisecting plane of the two centres, seen from each chart.
    const Eigen::VectorXd tj = ManifoldToChart(chart.frame, cj);
    const Eigen::VectorXd ti = ManifoldToChart(other.frame, c);
    chart.polytope.Cut(tj, tj.squaredNorm() / 2, j);
    other.polytope.Cut(ti, ti.squaredNorm() / 2, id);
    chart.neighbours.push_back(j);
    other.neighbours.push_back(id);
  }
  centres_.insert(centres_.end(), chart.frame.centre.data(), chart.frame.centre.data() + m_);
  charts_.push_back(std::move(chart));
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
  return id;
}

int Atlas::RestoreChart(Chart chart) {
  const int id = size();
  centres_.insert(centres_.end(), chart.frame.centre.data(), chart.frame.centre.data() + m_);
  charts_.push_back(std::move(chart));
  return id;
}

int Atlas::FindChart(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const double r = settings_.radius;
  int in_ball = -1;
  double nearest = 0;
  for (int j = 0; j < size(); ++j) {
    const Chart& chart = charts_[j];
    if (chart.singular) continue;
    const Eigen::Map<const Eigen::VectorXd> cj(centres_.data() + static_cast<size_t>(j) * m_, m_);
    const Eigen::VectorXd d = x - cj;
    if (d.squaredNorm() > 4 * r * r) continue;
    const Eigen::VectorXd t = chart.frame.tangent.transpose() * d;
    const double t2 = t.squaredNorm();
    if (t2 > r * r * (1 + 1e-9)) continue;
    if ((d - chart.frame.tangent * t).norm() > settings_.error) continue;
    if (chart.polytope.Contains(t, 1e-9 * r)) return j;
    if (in_ball < 0 || t2 < nearest) {
      in_ball = j;
      nearest = t2;
    }
  }
  return in_ball;
}

int Atlas::FindCompatibleChart(const ChartFrame& frame) const {
  const double r = settings_.radius;
  for (int j = 0; j < size(); ++j) {
    const Chart& chart = charts_[j];
    if (chart.singular) continue;
    if (ManifoldToChart(chart.frame, frame.centre).squaredNorm() > r * r) continue;
    if (AreNeighbours(chart.frame, frame, settings_)) return j;
  }
  return -1;
}

int Atlas::SingularChartNear(const Eigen::Ref<const Eigen::VectorXd>& x, double d) const {
  for (int j = 0; j < size(); ++j)
    if (charts_[j].singular && (charts_[j].frame.centre - x).norm() < d) return j;
  return -1;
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
