// Cheap small steps on the manifold F(x) = 0 for the tangent-bundle planner (tangent_connect.h):
// a step is taken in the tangent space of an anchor point (the kernel of the Jacobian there) and
// projected back with chord Newton, x <- x - J_B^T (J_B J_B^T)^-1 F_B(x), reusing the anchor's
// factorisation: a projection then costs residual evaluations only, and the Jacobian is
// evaluated and factored once per anchor instead of once per Newton iteration. B are the rows of
// F independent at the query's start (structurally redundant rows, as matrix equations have,
// would make J J^T singular); every accepted point is checked on all rows.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "plan/constrained_space.h"

namespace cuik::plan {

/// Tangent steps and chord projections around one anchor at a time. Borrows space.
class ManifoldStepper {
 public:
  /// Chooses the independent rows of F at x (a regular point of the manifold).
  ManifoldStepper(const ConstrainedSpace& space, const Eigen::VectorXd& x);

  /// Evaluates and factors the Jacobian at x (on the manifold). False when J_B is singular there.
  bool Anchor(const Eigen::Ref<const Eigen::VectorXd>& x);
  /// d minus its component normal to the anchor's tangent space.
  void ToTangent(Eigen::VectorXd& d);
  /// Chord Newton from x with the anchor's factorisation until ||F(x)|| < EPSILON (true) or
  /// kMaxChord iterations (false). *iterations gets the iterations used.
  bool Project(Eigen::VectorXd& x, int* iterations);

  /// Chord iterations allowed per projection.
  static constexpr int kMaxChord = 6;

 private:
  const ConstrainedSpace& space_;
  std::vector<int> rows_;     // independent rows B
  Eigen::VectorXd f_;         // F(x), all rows
  Eigen::MatrixXd j_;         // J(x), all rows
  Eigen::MatrixXd jb_;        // J_B at the anchor
  Eigen::MatrixXd gram_;      // J_B J_B^T at the anchor
  Eigen::MatrixXd z_;         // scratch
  Eigen::MatrixXd pinv_;      // J_B^T (J_B J_B^T)^-1 at the anchor: one product per iteration
  Eigen::VectorXd fb_, jd_;   // F_B, J_B d
  Eigen::LLT<Eigen::MatrixXd> llt_;  // of gram_
};

}  // namespace cuik::plan
