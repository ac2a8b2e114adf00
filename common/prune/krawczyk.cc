#include "prune/krawczyk.h"

#include <cmath>

namespace cuik {

KrawczykContractor::KrawczykContractor(const System& system)
    : jacobian_(system, NewtonEquations(system)), n_(static_cast<int>(system.variables.size())) {
  square_ = n_ > 0 && jacobian_.rows() == n_;
  if (!square_) return;
  centre_.resize(n_);
  centre_box_.resize(n_);
  point_jacobian_.resize(n_, n_);
  y_.resize(n_, n_);
  lu_ = Eigen::FullPivLU<Eigen::MatrixXd>(n_, n_);
  f_centre_.resize(n_);
  interval_jacobian_.resize(static_cast<size_t>(n_) * n_);
  k_.resize(n_);
}

// Y = inverse of the point Jacobian at the centre. Any Y keeps K sound; a singular or badly
// conditioned one only makes K useless, so it is skipped.
bool KrawczykContractor::ComputePreconditioner(const Box& box) {
  for (int i = 0; i < n_; ++i) {
    centre_[i] = box[i].Mid();
    centre_box_[i] = Interval(centre_[i]);
  }
  jacobian_.EvaluateAt(centre_, point_jacobian_);
  if (!point_jacobian_.allFinite()) return false;
  lu_.compute(point_jacobian_);
  if (!lu_.isInvertible() || lu_.rcond() < 1e-14) return false;
  y_ = lu_.inverse();
  return y_.allFinite();
}

void KrawczykContractor::ComputeK(const Box& box) {
  jacobian_.ResidualsOver(centre_box_, f_centre_);
  jacobian_.EvaluateOver(box, interval_jacobian_);
  for (int i = 0; i < n_; ++i) {
    // c_i - (Y f(c))_i
    Interval yf(0.0);
    for (int k = 0; k < n_; ++k) yf += Interval(y_(i, k)) * f_centre_[k];
    Interval ki = Interval(centre_[i]) - yf;
    // + sum_j (delta_ij - (Y J(X))_ij) (X_j - c_j)
    for (int j = 0; j < n_; ++j) {
      Interval m(i == j ? 1.0 : 0.0);
      for (int k = 0; k < n_; ++k) {
        const Interval& jkj = interval_jacobian_[static_cast<size_t>(k) * n_ + j];
        if (jkj.lo == 0.0 && jkj.hi == 0.0) continue;
        m -= Interval(y_(i, k)) * jkj;
      }
      ki += m * (box[j] - Interval(centre_[j]));
    }
    k_[i] = ki;
  }
}

ContractResult KrawczykContractor::Contract(Box& box) {
  verified_ = false;
  ++stats_.contractions;
  if (!square_) return ContractResult::kUnchanged;
  for (int i = 0; i < n_; ++i)
    if (!box[i].IsBounded() || box[i].IsEmpty()) return ContractResult::kUnchanged;
  if (!ComputePreconditioner(box)) return ContractResult::kUnchanged;
  ComputeK(box);
  bool interior = true;
  bool changed = false;
  for (int i = 0; i < n_; ++i) {
    const Interval& ki = k_[i];
    if (std::isnan(ki.lo) || std::isnan(ki.hi)) return ContractResult::kUnchanged;
    if (ki.lo > box[i].hi || ki.hi < box[i].lo) {
      ++stats_.empty_proofs;
      return ContractResult::kEmpty;
    }
    interior = interior && box[i].ContainsInInterior(ki);
  }
  for (int i = 0; i < n_; ++i) {
    const Interval narrowed = Intersect(box[i], k_[i]);
    if (!(narrowed == box[i])) changed = true;
    box[i] = narrowed;
  }
  verified_ = interior;
  return changed ? ContractResult::kReduced : ContractResult::kUnchanged;
}

}  // namespace cuik
