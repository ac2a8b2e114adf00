// The scalar rows an atlas sees in a system's matrix (loop) equations (the JOINTS formulation,
// FORMATS.md §1.5 and §2.5): the entries (r, c), r < 3, of (sum of products) - Id, or of the sum
// for `= ZE`. All nine rotation entries are kept, not the three that would be independent: near
// the identity three entries suffice, but they also vanish at half-turns, where the redundant
// ones do not, so Newton from afar cannot settle on a spurious solution. The redundancy is
// structural (a product of rotations stays in SO(3), so the nine rows have rank <= 3 at every
// point, on the manifold or not) and is resolved by the rank-revealing kernel of chart.h.
// Entries that vanish identically (the out-of-plane ones of a planar loop) are dropped. Derivatives
// are analytic: d(A1...An) = sum_i A1..A(i-1) dAi A(i+1)..An with prefix and suffix products.
#pragma once

#include <Eigen/Dense>
#include <utility>
#include <vector>

#include "numeric/matrix_equation.h"
#include "system/system.h"

namespace cuik::atlas {

/// Compiled matrix equations of a system, evaluated in floating point. Immutable after
/// construction; safe to share between threads.
class MatrixRows {
 public:
  MatrixRows() = default;
  /// Compiles the position matrix equations of system (roles SYSTEM, COORD, DUMMY). Throws
  /// InputError located at the equation for factors that cannot be evaluated at a point
  /// (derivative transforms, patches) and for velocity scalings.
  explicit MatrixRows(const System& system);

  /// Number of scalar rows (kept entries over all equations).
  int rows() const { return rows_; }
  /// Number of matrix equations compiled.
  int equations() const { return static_cast<int>(equations_.size()); }
  /// Rows of equation e: [first_row(e), first_row(e) + entries) in the order of entry(e, i).
  int first_row(int e) const { return equations_[e].first_row; }
  /// The (row, column) of the matrix that scalar row i of equation e is.
  std::pair<int, int> entry(int e, int i) const { return equations_[e].entries[i]; }

  /// f (rows() entries) = the kept entries minus their targets at x, and j (rows() x dim(x),
  /// fully overwritten) their gradients.
  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> f,
                Eigen::Ref<Eigen::MatrixXd> j) const;
  /// Only f.
  void Residuals(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> f) const;

 private:
  struct Compiled {
    std::vector<std::vector<CompiledMatrixFactor>> products;  ///< summands
    Eigen::Matrix4d target;                                   ///< Id or 0
    std::vector<std::pair<int, int>> entries;                 ///< kept (row, column)
    int first_row = 0;                                        ///< of entries[0]
  };
  // value = sum of products of eq at x; when j is not null, adds the gradients of eq's entries
  // to its rows (entry i to row i).
  static void EvaluateMatrix(const Compiled& eq, const double* x, Eigen::Matrix4d& value,
                             Eigen::Ref<Eigen::MatrixXd>* j);
  void EvaluateRows(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> f,
                    Eigen::Ref<Eigen::MatrixXd>* j) const;
  void DropVanishingEntries(const System& system);

  std::vector<Compiled> equations_;
  int rows_ = 0;
};

}  // namespace cuik::atlas
