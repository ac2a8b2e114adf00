#include "atlas/topology.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cuik::atlas {
namespace {

constexpr double kTurn = 2 * std::numbers::pi;

}  // namespace

double WrapAngle(double a) {
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;
  if (!std::isfinite(a)) return a;
  double w = std::remainder(a, kTurn);  // in [-pi, pi]
  if (w <= -std::numbers::pi) w += kTurn;
  if (w > std::numbers::pi) w -= kTurn;  // rounding of remainder near an odd multiple of pi
  return w;
}

Topology::Topology(const std::vector<bool>& circular) {
  for (size_t i = 0; i < circular.size(); ++i)
    if (circular[i]) indices_.push_back(static_cast<int>(i));
}

bool Topology::circular(int i) const { return std::binary_search(indices_.begin(), indices_.end(), i); }

Eigen::VectorXd Topology::Difference(const Eigen::Ref<const Eigen::VectorXd>& a,
                                     const Eigen::Ref<const Eigen::VectorXd>& b) const {
  Eigen::VectorXd d = a - b;
  for (int i : indices_) d(i) = WrapAngle(d(i));
  return d;
}

double Topology::Distance(const Eigen::Ref<const Eigen::VectorXd>& a,
                          const Eigen::Ref<const Eigen::VectorXd>& b) const {
  if (indices_.empty()) return (a - b).norm();
  return std::sqrt(SquaredDistance(a, b));
}

double Topology::SquaredDistance(const Eigen::Ref<const Eigen::VectorXd>& a,
                                 const Eigen::Ref<const Eigen::VectorXd>& b) const {
  if (indices_.empty()) return (a - b).squaredNorm();
  // No temporary: the neighbour scans call this for every candidate chart.
  const int n = static_cast<int>(a.size());
  size_t next = 0;  // indices_ is increasing: the next circular coordinate
  double s = 0;
  for (int i = 0; i < n; ++i) {
    double d = a(i) - b(i);
    if (next < indices_.size() && indices_[next] == i) {
      d = WrapAngle(d);
      ++next;
    }
    s += d * d;
  }
  return s;
}

void Topology::Normalise(Eigen::Ref<Eigen::VectorXd> x) const {
  for (int i : indices_) x(i) = WrapAngle(x(i));
}

void Topology::Unwrap(Eigen::Ref<Eigen::VectorXd> x, const Eigen::Ref<const Eigen::VectorXd>& reference) const {
  for (int i : indices_) {
    const double d = x(i) - reference(i);
    if (std::fabs(d) > std::numbers::pi) x(i) -= kTurn * std::round(d / kTurn);
  }
}

Eigen::VectorXd Topology::Interpolate(const Eigen::Ref<const Eigen::VectorXd>& a,
                                      const Eigen::Ref<const Eigen::VectorXd>& b, double s) const {
  if (indices_.empty()) return a + s * (b - a);
  Eigen::VectorXd x = a + s * Difference(b, a);
  Normalise(x);
  return x;
}

}  // namespace cuik::atlas
