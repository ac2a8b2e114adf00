// The manifold an atlas covers: the solution set of a system's equality equations (roles SYSTEM,
// COORD and DUMMY, as numeric/jacobian.h's NewtonEquations selects them) and of its matrix (loop)
// equations (the entries of atlas/matrix_rows.h, after the scalar rows; they are row-redundant),
// within the variables' ranges and the system's inequalities. Compiled once into flat arrays of monomials so that
// residuals and Jacobians are evaluated in floating point without allocating (the atlas's Newton
// loops call them thousands of times); immutable, so one instance is shared by all threads.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "atlas/matrix_rows.h"
#include "atlas/topology.h"
#include "system/system.h"

namespace cuik::atlas {

/// F(x) = 0 of a system, in floating point. Self-contained copy: the system may be discarded.
class ManifoldEquations {
 public:
  /// Compiles the equality equations (and inequalities, for the domain test) of system and its
  /// matrix equations. Throws InputError (located at the equation) for matrix factors that
  /// cannot be evaluated at a point (see MatrixRows).
  explicit ManifoldEquations(const System& system);

  /// Number of variables (the ambient dimension m).
  int ambient_dim() const { return static_cast<int>(ranges_.size()); }
  /// Number of rows of F: the scalar equalities, then the matrix equations' entries.
  int rows() const { return scalar_rows() + matrix_.rows(); }
  /// Number of scalar equality rows (the first rows of F).
  int scalar_rows() const { return static_cast<int>(equalities_.row_start.size()) - 1; }
  /// The matrix equations' rows (the last matrix_rows().rows() rows of F).
  const MatrixRows& matrix_rows() const { return matrix_; }

  /// f = F(x) (lhs - rhs of every equality); f must have rows() entries.
  void Residuals(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> f) const;
  /// j = dF/dx at x; j must be rows() x ambient_dim() (fully overwritten).
  void Jacobian(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> j) const;
  /// Both at once (shares the factor evaluations).
  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> f,
                Eigen::Ref<Eigen::MatrixXd> j) const;
  /// True when x lies in every non-circular variable's range (widened by epsilon) and violates
  /// no inequality by more than epsilon (a circular variable is in range at any value).
  bool InDomain(const Eigen::Ref<const Eigen::VectorXd>& x, double epsilon) const;
  /// Range of variable i (lower, upper).
  std::pair<double, double> range(int i) const { return ranges_[i]; }
  /// The variables declared circular (period 2 pi): the ambient space's topology.
  const Topology& topology() const { return topology_; }

 private:
  // A set of rows, each a sum of monomials: row r owns terms [row_start[r], row_start[r + 1]),
  // term t owns factors [term_start[t], term_start[t + 1]).
  struct Rows {
    std::vector<int> row_start{0};
    std::vector<double> rhs;
    std::vector<Comparison> cmp;
    std::vector<double> coefficient;
    std::vector<int> term_start{0};
    std::vector<Factor> factors;
  };
  static void Append(const Equation& eq, Rows& rows);
  static double Lhs(const Rows& rows, int r, const Eigen::Ref<const Eigen::VectorXd>& x);

  Rows equalities_;
  Rows inequalities_;
  MatrixRows matrix_;
  std::vector<std::pair<double, double>> ranges_;
  Topology topology_;
};

}  // namespace cuik::atlas
