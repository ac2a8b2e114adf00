#include "atlas/matrix_rows.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "diag/diagnostic.h"

namespace cuik::atlas {
namespace {

using Eigen::Matrix4d;

bool IsPosition(const MatrixEquation& eq) {
  return eq.role == EquationRole::kSystem || eq.role == EquationRole::kCoord ||
         eq.role == EquationRole::kDummy;
}

// Products of this length or shorter keep their partial products on the stack.
constexpr int kInlineFactors = 48;

// A point of the variables' box, from a fixed pseudo-random sequence (probe i), for the test of
// identically vanishing entries.
Eigen::VectorXd ProbePoint(const System& system, uint64_t i) {
  Eigen::VectorXd x(system.variables.size());
  uint64_t state = 0x9E3779B97F4A7C15ULL * (i + 1);
  for (size_t v = 0; v < system.variables.size(); ++v) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state >> 11) / static_cast<double>(1ULL << 53);
    const Interval& r = system.variables[v].range;
    const double lo = std::isfinite(r.lo) ? r.lo : -10.0;
    const double hi = std::isfinite(r.hi) ? r.hi : 10.0;
    x(static_cast<Eigen::Index>(v)) = lo + u * (std::max(hi, lo) - lo);
  }
  return x;
}

}  // namespace

MatrixRows::MatrixRows(const System& system) {
  for (const MatrixEquation& eq : system.matrix_equations) {
    if (!IsPosition(eq)) continue;
    Compiled c;
    c.target = eq.equals_zero ? Matrix4d(Matrix4d::Zero()) : Matrix4d(Matrix4d::Identity());
    for (const auto& product : eq.products) {
      std::vector<CompiledMatrixFactor>& out = c.products.emplace_back();
      for (const MatrixFactor& f : product) {
        if (f.scale_var >= 0 || f.scale != 1.0)
          throw InputError(eq.where, "a scaled matrix product (velocity equation) is not a position "
                                     "equation: the atlas cannot use it");
        try {
          out.push_back(CompileFactor(f));
        } catch (const std::invalid_argument& e) {
          throw InputError(eq.where, std::string(e.what()) + " (the atlas evaluates Tx Ty Tz Rx Ry "
                                                             "Rz Tr Tv factors)");
        }
        if (out.back().var >= static_cast<int>(system.variables.size()))
          throw InputError(eq.where, "a matrix factor names an unknown variable");
      }
    }
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 4; ++col) c.entries.emplace_back(r, col);
    c.first_row = rows_;
    rows_ += static_cast<int>(c.entries.size());
    equations_.push_back(std::move(c));
  }
  DropVanishingEntries(system);
}

// An entry whose value and gradient vanish at a few points of the box vanishes identically (a
// trigonometric polynomial that is not zero vanishes with its gradient only on a null set).
void MatrixRows::DropVanishingEntries(const System& system) {
  if (equations_.empty()) return;
  const int m = static_cast<int>(system.variables.size());
  std::vector<bool> alive(rows_, false);
  Eigen::VectorXd f(rows_);
  Eigen::MatrixXd j(rows_, m);
  constexpr double kZero = 1e-12;
  for (uint64_t probe = 0; probe < 4; ++probe) {
    Evaluate(ProbePoint(system, probe), f, j);
    for (int r = 0; r < rows_; ++r)
      if (std::fabs(f(r)) > kZero || (m > 0 && j.row(r).cwiseAbs().maxCoeff() > kZero)) alive[r] = true;
  }
  rows_ = 0;
  for (Compiled& c : equations_) {
    std::vector<std::pair<int, int>> kept;
    for (size_t i = 0; i < c.entries.size(); ++i)
      if (alive[c.first_row + static_cast<int>(i)]) kept.push_back(c.entries[i]);
    c.entries = std::move(kept);
    c.first_row = rows_;
    rows_ += static_cast<int>(c.entries.size());
  }
}

void MatrixRows::EvaluateMatrix(const Compiled& eq, const double* x, Matrix4d& value,
                                Eigen::Ref<Eigen::MatrixXd>* j) {
  value.setZero();
  std::array<Matrix4d, kInlineFactors> inline_a, inline_d, inline_s;
  std::vector<Matrix4d> heap_a, heap_d, heap_s;
  for (const std::vector<CompiledMatrixFactor>& product : eq.products) {
    const int n = static_cast<int>(product.size());
    Matrix4d* a = inline_a.data();
    Matrix4d* d = inline_d.data();
    Matrix4d* s = inline_s.data();
    if (n + 1 > kInlineFactors) {
      heap_a.resize(n + 1), heap_d.resize(n + 1), heap_s.resize(n + 1);
      a = heap_a.data(), d = heap_d.data(), s = heap_s.data();
    }
    for (int i = 0; i < n; ++i) a[i] = EvaluateFactor(product[i], x, j ? &d[i] : nullptr);
    if (!j) {
      Matrix4d p = Matrix4d::Identity();
      for (int i = 0; i < n; ++i) p = p * a[i];
      value += p;
      continue;
    }
    // s[i] = a[i] * ... * a[n-1]; the prefix is accumulated on the way forward.
    s[n].setIdentity();
    for (int i = n - 1; i >= 0; --i) s[i].noalias() = a[i] * s[i + 1];
    Matrix4d prefix = Matrix4d::Identity();
    for (int i = 0; i < n; ++i) {
      const int var = product[i].var;
      if (var >= 0) {
        const Matrix4d g = prefix * d[i] * s[i + 1];
        for (size_t e = 0; e < eq.entries.size(); ++e)
          (*j)(static_cast<Eigen::Index>(e), var) += g(eq.entries[e].first, eq.entries[e].second);
      }
      prefix = prefix * a[i];
    }
    value += prefix;
  }
}

void MatrixRows::EvaluateRows(const Eigen::Ref<const Eigen::VectorXd>& x,
                              Eigen::Ref<Eigen::VectorXd> f, Eigen::Ref<Eigen::MatrixXd>* j) const {
  if (j) j->setZero();
  Matrix4d value;
  for (const Compiled& c : equations_) {
    const int rows = static_cast<int>(c.entries.size());
    if (j) {
      Eigen::Ref<Eigen::MatrixXd> block = j->middleRows(c.first_row, rows);
      EvaluateMatrix(c, x.data(), value, &block);
    } else {
      EvaluateMatrix(c, x.data(), value, nullptr);
    }
    for (int e = 0; e < rows; ++e) {
      const auto [r, col] = c.entries[e];
      f(c.first_row + e) = value(r, col) - c.target(r, col);
    }
  }
}

void MatrixRows::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> f,
                          Eigen::Ref<Eigen::MatrixXd> j) const {
  EvaluateRows(x, f, &j);
}

void MatrixRows::Residuals(const Eigen::Ref<const Eigen::VectorXd>& x,
                           Eigen::Ref<Eigen::VectorXd> f) const {
  EvaluateRows(x, f, nullptr);
}

}  // namespace cuik::atlas
