// The Krawczyk operator K(X) = c - Y f(c) + (I - Y J(X)) (X - c): a contractor for square systems
// that also certifies boxes holding exactly one solution (K(X) inside the interior of X).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "numeric/jacobian.h"
#include "prune/contractor.h"
#include "system/system.h"

namespace cuik {

/// Krawczyk contraction on the equality equations of roles SYSTEM, COORD and DUMMY (see
/// NewtonEquations). Only acts when their number equals the number of variables; otherwise every
/// Contract() is kUnchanged. Holds scratch space: one instance per thread.
class KrawczykContractor : public Contractor {
 public:
  /// Keeps a reference to system (must outlive the contractor).
  explicit KrawczykContractor(const System& system);

  /// X <- X ∩ K(X); kEmpty when that is empty. Skipped (kUnchanged) on unbounded boxes and when
  /// the point Jacobian at the centre is singular.
  ContractResult Contract(Box& box) override;
  /// Counters since construction.
  const PruneStats& stats() const override { return stats_; }
  /// True after a Contract() that proved the box holds exactly one solution of the equations used
  /// (inequalities and non-dynamic equations are not checked).
  bool last_box_verified() const { return verified_; }
  /// True when the system is square, so that Contract() can act.
  bool applicable() const { return square_; }

 private:
  bool ComputePreconditioner(const Box& box);
  void ComputeK(const Box& box);

  Jacobian jacobian_;
  int n_ = 0;
  bool square_ = false;
  bool verified_ = false;
  PruneStats stats_;
  // Scratch, sized at construction.
  std::vector<double> centre_;
  Box centre_box_;
  Eigen::MatrixXd point_jacobian_;
  Eigen::MatrixXd y_;
  Eigen::FullPivLU<Eigen::MatrixXd> lu_;
  std::vector<Interval> f_centre_;  // f([c, c])
  std::vector<Interval> interval_jacobian_;
  std::vector<Interval> k_;
};

}  // namespace cuik
