// Jacobians of a selection of a system's equations, at points (floating point, for Newton) and
// over boxes (interval enclosures, for Krawczyk), with the sparsity worked out once.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "interval/box.h"
#include "system/system.h"

namespace cuik {

/// Indices of the equality equations of roles SYSTEM, COORD and DUMMY: the equations Newton and
/// Krawczyk solve (non-dynamic and velocity equations and all inequalities are left out).
std::vector<int> NewtonEquations(const System& system);

/// The Jacobian of rows (equations) with respect to all variables of a system. Keeps a reference
/// to the system, which must outlive it. Holds scratch space: one instance per thread.
class Jacobian {
 public:
  /// rows are indices into system.equations; row r of every result is equation rows[r].
  Jacobian(const System& system, std::vector<int> rows);

  /// Number of rows (selected equations).
  int rows() const { return static_cast<int>(rows_.size()); }
  /// Number of columns (all variables of the system).
  int cols() const { return cols_; }
  /// The selected equation indices, one per row.
  const std::vector<int>& equations() const { return rows_; }
  /// Number of structurally non-zero entries.
  int nonzeros() const { return static_cast<int>(entry_col_.size()); }
  /// True when entry (r, c) may be non-zero (variable c occurs in equation rows[r]).
  bool IsStructurallyNonZero(int r, int c) const;

  /// Point Jacobian at point (size cols()); out is resized to rows() x cols() if needed.
  void EvaluateAt(const std::vector<double>& point, Eigen::MatrixXd& out);
  /// Interval Jacobian over box, row-major: out[r * cols() + c] (resized if needed). Each entry
  /// encloses the partial derivative at every point of the box.
  void EvaluateOver(const Box& box, std::vector<Interval>& out) const;
  /// Residuals lhs - rhs of the rows at point, in floating point.
  void ResidualsAt(const std::vector<double>& point, Eigen::VectorXd& out) const;
  /// Rigorous enclosures of lhs - rhs of the rows over box (use a degenerate box for f(c)).
  void ResidualsOver(const Box& box, std::vector<Interval>& out) const;

 private:
  // One product-rule summand of d(monomial)/dx: Derivative(differentiated, x) * Evaluate(kept).
  // differentiated holds exactly one factor of x (derivatives.h assumes that: it multiplies the
  // derivatives of repeated factors such as x*sin(x) instead of applying the product rule); kept
  // holds the other factors of x (empty when x occurs once).
  struct Piece {
    Monomial differentiated;
    Monomial kept;
  };
  void AddPieces(const Monomial& m, int var);
  Interval EntryOver(int e, const Box& box) const;

  const System& system_;
  std::vector<int> rows_;
  int cols_ = 0;
  // Non-zero entries in CSR order: row r owns entries [row_start_[r], row_start_[r + 1]); entry e
  // is column entry_col_[e], whose derivative is the sum of pieces [piece_start_[e],
  // piece_start_[e + 1]).
  std::vector<int> row_start_;
  std::vector<int> entry_col_;
  std::vector<int> piece_start_;
  std::vector<Piece> pieces_;
  Box point_box_;  // scratch: the degenerate box of a point
};

}  // namespace cuik
