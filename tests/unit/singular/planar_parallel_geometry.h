// Independent geometry of examples/planar_parallel_ws: for an end-effector position p = (x, z)
// and a platform direction u = (cos phi, sin phi), the platform anchors are p - u (legs 1, 2)
// and p + u (leg 3), so every leg length is explicit. Reachability is a sweep over phi; the
// critical set of the projection on p (boundary and barriers) is sampled from its two kinds of
// points: one leg at a limit with its length stationary in phi, or two legs at limits.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <vector>

namespace cuik::singular::planar_parallel {

/// The world's constants: base pivots on the x axis, leg length ranges, anchor side.
inline const std::array<Eigen::Vector2d, 3> kPivot = {Eigen::Vector2d(-1, 0), Eigen::Vector2d(1, 0),
                                                     Eigen::Vector2d(2, 0)};
inline const std::array<double, 3> kShortest = {std::sqrt(2.0), std::sqrt(2.0), 1.0};
inline const std::array<double, 3> kLongest = {2.0, 2.0, 3.0};
inline constexpr std::array<double, 3> kSide = {-1.0, -1.0, 1.0};  // anchor = p + side * u

/// Length of leg i for the end effector at p and platform direction u.
inline double LegLength(int i, const Eigen::Vector2d& p, const Eigen::Vector2d& u) {
  return (p + kSide[i] * u - kPivot[i]).norm();
}

/// True when every leg length is within its range (widened by tol).
inline bool LegsInRange(const Eigen::Vector2d& p, const Eigen::Vector2d& u, double tol) {
  for (int i = 0; i < 3; ++i) {
    const double r = LegLength(i, p, u);
    if (r < kShortest[i] - tol || r > kLongest[i] + tol) return false;
  }
  return true;
}

/// Reachability by a sweep of `steps` platform directions.
inline bool Reachable(const Eigen::Vector2d& p, int steps) {
  for (int k = 0; k < steps; ++k) {
    const double phi = 2 * M_PI * k / steps;
    if (LegsInRange(p, Eigen::Vector2d(std::cos(phi), std::sin(phi)), 0.0)) return true;
  }
  return false;
}

/// Points of the critical set: leg i at a limit L is stationary in phi when u is parallel to
/// p - pivot_i, i.e. |p - pivot_i| = L +- 1 (circles), with the other legs in range; two legs at
/// limits are, for each phi, the intersections of two circles of p, with the third leg in range.
inline std::vector<Eigen::Vector2d> CriticalSamples(int steps, double tol) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < 3; ++i)
    for (double limit : {kShortest[i], kLongest[i]})
      for (double radius : {limit + 1, std::abs(limit - 1)}) {
        if (radius < 1e-9) continue;
        for (int k = 0; k < steps; ++k) {
          const double psi = 2 * M_PI * k / steps;
          const Eigen::Vector2d d(std::cos(psi), std::sin(psi));
          const Eigen::Vector2d p = kPivot[i] + radius * d;
          for (double s : {1.0, -1.0})
            if (std::abs(LegLength(i, p, s * d) - limit) < 1e-9 && LegsInRange(p, s * d, tol)) out.push_back(p);
        }
      }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      for (double li : {kShortest[i], kLongest[i]})
        for (double lj : {kShortest[j], kLongest[j]})
          for (int k = 0; k < steps; ++k) {
            const double phi = 2 * M_PI * k / steps;
            const Eigen::Vector2d u(std::cos(phi), std::sin(phi));
            // |p - a| = li and |p - b| = lj with a, b the circle centres for this u.
            const Eigen::Vector2d a = kPivot[i] - kSide[i] * u, b = kPivot[j] - kSide[j] * u;
            const double dist = (b - a).norm();
            if (dist < 1e-12 || dist > li + lj || dist < std::abs(li - lj)) continue;
            const double along = (li * li - lj * lj + dist * dist) / (2 * dist);
            const double across = std::sqrt(std::max(0.0, li * li - along * along));
            const Eigen::Vector2d e = (b - a) / dist, n(-e.y(), e.x());
            for (double s : {1.0, -1.0}) {
              const Eigen::Vector2d p = a + along * e + s * across * n;
              if (LegsInRange(p, u, tol)) out.push_back(p);
            }
          }
  return out;
}

}  // namespace cuik::singular::planar_parallel
