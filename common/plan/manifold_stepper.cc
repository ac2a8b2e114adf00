#include "plan/manifold_stepper.h"

#include <cmath>

#include "atlas/chart.h"

namespace cuik::plan {

ManifoldStepper::ManifoldStepper(const ConstrainedSpace& space, const Eigen::VectorXd& x)
    : space_(space), f_(space.equations->rows()), j_(space.equations->rows(), space.ambient_dim()) {
  space.equations->Evaluate(x, f_, j_);
  rows_ = atlas::KernelOf(j_, space.chart.epsilon / 100).rows;
  jb_.resize(static_cast<Eigen::Index>(rows_.size()), space.ambient_dim());
  fb_.resize(jb_.rows());
  jd_.resize(jb_.rows());
}

bool ManifoldStepper::Anchor(const Eigen::Ref<const Eigen::VectorXd>& x) {
  space_.equations->Evaluate(x, f_, j_);
  for (size_t i = 0; i < rows_.size(); ++i) jb_.row(static_cast<Eigen::Index>(i)) = j_.row(rows_[i]);
  gram_.setZero(jb_.rows(), jb_.rows());
  gram_.selfadjointView<Eigen::Lower>().rankUpdate(jb_);
  llt_.compute(gram_);  // reads the lower triangle only
  if (llt_.info() != Eigen::Success) return false;
  // A nearly singular J_B J_B^T (close to a singularity) gives useless huge steps.
  const auto diag = llt_.matrixLLT().diagonal();
  if (!(diag.minCoeff() > 1e-6 * diag.maxCoeff())) return false;
  z_ = jb_;
  llt_.solveInPlace(z_);  // (J_B J_B^T)^-1 J_B, the transpose of the pseudo-inverse
  pinv_ = z_.transpose();
  return true;
}

void ManifoldStepper::ToTangent(Eigen::VectorXd& d) {
  jd_.noalias() = jb_ * d;
  d.noalias() -= pinv_ * jd_;
}

bool ManifoldStepper::Project(Eigen::VectorXd& x, int* iterations) {
  const double eps = space_.chart.epsilon;
  for (int it = 0;; ++it) {
    space_.equations->Residuals(x, f_);
    const double r = f_.norm();
    if (!std::isfinite(r)) break;
    if (r < eps) {
      *iterations = it;
      return true;
    }
    if (it >= kMaxChord) break;
    for (size_t i = 0; i < rows_.size(); ++i) fb_(static_cast<Eigen::Index>(i)) = f_(rows_[i]);
    x.noalias() -= pinv_ * fb_;
  }
  *iterations = kMaxChord;
  return false;
}

}  // namespace cuik::plan
