// The linear relaxation of a system over a box (ALGORITHMS.md §6.2, step 2): one row per equation
// plus secant/tangent rows for squares and McCormick rows for bilinear products, every row valid
// for all points of the box. Pure arithmetic, no LP solver: prune/lp_relaxation.h feeds the rows
// to GLPK and prune/lp_safe_bound.h turns GLPK's duals into rigorous bounds.
#pragma once

#include <span>
#include <vector>

#include "interval/box.h"
#include "prune/lp_safe_bound.h"
#include "system/system.h"

namespace cuik {

/// Thresholds of the relaxation (FORMATS.md §3: EPSILON, LR2TM_Q, LR2TM_S).
struct LpRowOptions {
  double epsilon = 1e-6;  ///< smaller coefficients and narrower columns move into the row bounds
  double lr2tm_q = 0.25;  ///< below this side, equations with squares become Taylor rows
  double lr2tm_s = 0.1;   ///< below this side, equations with products become Taylor rows
};

/// A quadratic monomial x_a * x_b (a == b for a square) replaced by an auxiliary LP column.
struct QuadraticMonomial {
  int var_a = 0;  ///< first variable (the smaller index)
  int var_b = 0;  ///< second variable (== var_a for x^2)
  /// True for x^2.
  bool IsSquare() const { return var_a == var_b; }
  friend bool operator==(const QuadraticMonomial&, const QuadraticMonomial&) = default;
};

/// True when an equation of this role takes part in the position relaxation.
bool UsedByRelaxation(EquationRole role);

/// Builds the rows of the relaxation of one system for successive boxes. Columns: the system's
/// variables (0..n-1) then one auxiliary column per distinct quadratic monomial (n..n+K-1). Rows:
/// the used equations in system order, then 3 rows per square and 4 per product, in aux() order.
/// The number of rows and the candidate columns of each row are fixed at construction; Build()
/// only changes coefficients and bounds, reusing its buffers (no allocation once warmed up).
class LpRelaxationRows {
 public:
  /// Keeps a reference to system, which must outlive this object.
  LpRelaxationRows(const System& system, LpRowOptions options);

  /// Number of system variables (the first columns).
  int num_vars() const { return num_vars_; }
  /// Variables plus auxiliary columns.
  int num_columns() const { return num_vars_ + static_cast<int>(aux_.size()); }
  /// Fixed number of rows.
  int num_rows() const { return static_cast<int>(rows_.size()); }
  /// Largest number of non-zeros any row can have.
  int max_row_length() const { return max_row_length_; }
  /// The auxiliary monomials, column num_vars() + k for entry k.
  const std::vector<QuadraticMonomial>& aux() const { return aux_; }
  /// True when variable v occurs in some used equation.
  bool IsUsed(int v) const { return used_var_[v]; }

  /// Relaxes the system over box (one interval per variable). Returns false when a row alone
  /// proves that no point of the box solves the system; rows() is then incomplete.
  bool Build(const Box& box);
  /// Rows of the last Build(); a row with entire bounds is free (redundant on the box).
  std::span<const SparseLpRow> rows() const { return rows_; }
  /// Column bounds of the last Build(), updated by TightenVariable().
  std::span<const Interval> col_bounds() const { return col_bounds_; }
  /// Narrows variable v to range (inside its current bound) and the auxiliary columns using it.
  /// The rows stay valid: they hold on the larger box they were built for.
  void TightenVariable(int v, const Interval& range);
  /// Auxiliary column indices (absolute) whose monomial involves variable v.
  std::span<const int> AuxColumnsOf(int v) const { return aux_of_var_[v]; }

 private:
  // What one used equation contributes, split once at construction.
  struct EquationPlan {
    const Equation* eq = nullptr;
    std::vector<std::pair<int, double>> linear;     // (variable, coefficient)
    std::vector<std::pair<int, double>> quadratic;  // (aux index, coefficient)
    std::vector<int> other_terms;                   // indices of terms relaxed by Taylor
    std::vector<int> other_vars;                    // variables of those terms
    std::vector<int> vars;                          // all variables of the equation
    std::vector<int> quad_vars;                     // variables of quadratic terms
    std::vector<int> columns;                       // every column the row may use
    double taylor_below = 0.0;                      // Taylor row when max quad side is below
  };

  void PlanEquation(const Equation& eq);
  int AuxIndex(const QuadraticMonomial& q);
  bool UsesTaylorRow(const EquationPlan& plan, const Box& box) const;
  void AddTaylor(const Equation& eq, bool whole, std::span<const int> terms,
                 std::span<const int> vars, const Box& box);
  bool BuildEquationRow(const EquationPlan& plan, const Box& box, SparseLpRow& row);
  bool BuildSquareRows(int k, const Box& box, SparseLpRow* rows);
  bool BuildProductRows(int k, const Box& box, SparseLpRow* rows);
  bool BuildSquareRow(int aux_col, int x, double s, const Box& box, bool upper, SparseLpRow& row);
  bool BuildPlaneRow(int aux_col, int x, double p, int y, double q, const Box& box, bool lower,
                     SparseLpRow& row);
  bool Finish(std::span<const int> columns, const Interval& target, SparseLpRow& row);

  const System& system_;
  LpRowOptions options_;
  int num_vars_ = 0;
  int max_row_length_ = 0;
  std::vector<QuadraticMonomial> aux_;
  std::vector<EquationPlan> plans_;
  std::vector<std::vector<int>> aux_of_var_;
  std::vector<bool> used_var_;
  std::vector<SparseLpRow> rows_;
  std::vector<Interval> col_bounds_;
  // Per-Build scratch.
  Box center_;                    // degenerate box at the centre
  std::vector<Interval> acc_;     // coefficient accumulated per column (exact enclosure)
  Interval remainder_;            // lhs = sum acc * z + remainder
  std::vector<bool> aux_in_use_;  // an equation row uses the aux column this box
  std::vector<int> two_cols_;     // scratch column list for relaxation rows
};

}  // namespace cuik
