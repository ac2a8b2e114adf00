// Which coordinates of the ambient space are angles of period 2 pi (a variable's `circular`
// flag: `~ [-pi, pi]` in a .cuik file, an unlimited revolute joint of a JOINTS system), and the
// arithmetic on points that respects it: there the space is a torus, points are kept in
// (-pi, pi] and a difference takes the short way round. With no circular coordinate every
// operation is the plain Euclidean one, evaluated exactly as before (same expressions, so the
// outputs of scalar systems do not change by a bit).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace cuik::atlas {

/// The angle a moved by whole turns into (-pi, pi] (a itself when already there).
double WrapAngle(double a);

/// The circular coordinates of an ambient space. Value type; default: none (Euclidean).
class Topology {
 public:
  /// Euclidean: no circular coordinate.
  Topology() = default;
  /// Coordinate i is circular when circular[i].
  explicit Topology(const std::vector<bool>& circular);

  /// True when some coordinate is circular.
  bool any() const { return !indices_.empty(); }
  /// The circular coordinates, increasing.
  const std::vector<int>& indices() const { return indices_; }
  /// True when coordinate i is circular.
  bool circular(int i) const;

  /// a - b, circular entries wrapped into (-pi, pi] (the shortest way from b to a).
  Eigen::VectorXd Difference(const Eigen::Ref<const Eigen::VectorXd>& a,
                             const Eigen::Ref<const Eigen::VectorXd>& b) const;
  /// |Difference(a, b)|.
  double Distance(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b) const;
  /// |Difference(a, b)|^2.
  double SquaredDistance(const Eigen::Ref<const Eigen::VectorXd>& a,
                         const Eigen::Ref<const Eigen::VectorXd>& b) const;
  /// Circular entries of x wrapped into (-pi, pi].
  void Normalise(Eigen::Ref<Eigen::VectorXd> x) const;
  /// x's circular entries moved by whole turns to within pi of reference's (so that Newton
  /// iterations and plain differences near reference see no jump).
  void Unwrap(Eigen::Ref<Eigen::VectorXd> x, const Eigen::Ref<const Eigen::VectorXd>& reference) const;
  /// a + s (b - a) the short way round, normalised.
  Eigen::VectorXd Interpolate(const Eigen::Ref<const Eigen::VectorXd>& a,
                              const Eigen::Ref<const Eigen::VectorXd>& b, double s) const;

 private:
  std::vector<int> indices_;
};

}  // namespace cuik::atlas
