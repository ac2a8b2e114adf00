#include "numeric/jacobian.h"

#include <algorithm>

#include "system/derivatives.h"

namespace cuik {

std::vector<int> NewtonEquations(const System& system) {
  std::vector<int> rows;
  for (size_t i = 0; i < system.equations.size(); ++i) {
    const Equation& eq = system.equations[i];
    const bool role_ok = eq.role == EquationRole::kSystem || eq.role == EquationRole::kCoord ||
                         eq.role == EquationRole::kDummy;
    if (role_ok && eq.IsEquality()) rows.push_back(static_cast<int>(i));
  }
  return rows;
}

Jacobian::Jacobian(const System& system, std::vector<int> rows)
    : system_(system), rows_(std::move(rows)), cols_(static_cast<int>(system.variables.size())) {
  row_start_.push_back(0);
  piece_start_.push_back(0);
  for (int eq_index : rows_) {
    const Equation& eq = system_.equations[eq_index];
    for (int var : VariablesOf(eq)) {
      entry_col_.push_back(var);
      for (const Monomial& m : eq.terms) AddPieces(m, var);
      piece_start_.push_back(static_cast<int>(pieces_.size()));
    }
    row_start_.push_back(static_cast<int>(entry_col_.size()));
  }
  point_box_.resize(cols_);
}

void Jacobian::AddPieces(const Monomial& m, int var) {
  std::vector<int> occurrences;
  for (size_t i = 0; i < m.factors.size(); ++i)
    if (m.factors[i].var == var) occurrences.push_back(static_cast<int>(i));
  for (int j : occurrences) {
    Piece piece;
    piece.differentiated.coefficient = m.coefficient;
    piece.kept.coefficient = 1.0;
    for (size_t i = 0; i < m.factors.size(); ++i) {
      if (m.factors[i].var == var && static_cast<int>(i) != j) {
        piece.kept.factors.push_back(m.factors[i]);
      } else {
        piece.differentiated.factors.push_back(m.factors[i]);
      }
    }
    pieces_.push_back(std::move(piece));
  }
}

Interval Jacobian::EntryOver(int e, const Box& box) const {
  Interval d(0.0);
  for (int k = piece_start_[e]; k < piece_start_[e + 1]; ++k) {
    const Piece& piece = pieces_[k];
    Interval part = Derivative(piece.differentiated, entry_col_[e], box);
    if (!piece.kept.factors.empty()) part *= Evaluate(piece.kept, box);
    d += part;
  }
  return d;
}

bool Jacobian::IsStructurallyNonZero(int r, int c) const {
  const auto begin = entry_col_.begin() + row_start_[r];
  const auto end = entry_col_.begin() + row_start_[r + 1];
  return std::binary_search(begin, end, c);
}

void Jacobian::EvaluateAt(const std::vector<double>& point, Eigen::MatrixXd& out) {
  if (out.rows() != rows() || out.cols() != cols_) out.resize(rows(), cols_);
  out.setZero();
  for (int c = 0; c < cols_; ++c) point_box_[c] = Interval(point[c]);
  // The interval derivative over the degenerate box is a tight enclosure; its midpoint is the
  // floating-point value (and this avoids the allocating point overload).
  for (int r = 0; r < rows(); ++r)
    for (int e = row_start_[r]; e < row_start_[r + 1]; ++e)
      out(r, entry_col_[e]) = EntryOver(e, point_box_).Mid();
}

void Jacobian::EvaluateOver(const Box& box, std::vector<Interval>& out) const {
  out.assign(static_cast<size_t>(rows()) * cols_, Interval(0.0));
  for (int r = 0; r < rows(); ++r)
    for (int e = row_start_[r]; e < row_start_[r + 1]; ++e)
      out[static_cast<size_t>(r) * cols_ + entry_col_[e]] = EntryOver(e, box);
}

void Jacobian::ResidualsAt(const std::vector<double>& point, Eigen::VectorXd& out) const {
  if (out.size() != rows()) out.resize(rows());
  for (int r = 0; r < rows(); ++r) {
    const Equation& eq = system_.equations[rows_[r]];
    out(r) = EvaluateLhs(eq, point) - eq.rhs;
  }
}

void Jacobian::ResidualsOver(const Box& box, std::vector<Interval>& out) const {
  out.resize(rows());
  for (int r = 0; r < rows(); ++r) {
    const Equation& eq = system_.equations[rows_[r]];
    out[r] = EvaluateLhs(eq, box) - Interval(eq.rhs);
  }
}

}  // namespace cuik
