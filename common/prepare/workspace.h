// The state of a system during preparation, still indexed like the original: the equations being
// rewritten, the current variable ranges, and for each original variable whether it is still in the
// system and how it is recovered.
#pragma once

#include <string>
#include <vector>

#include "prepare/affine_image.h"
#include "prepare/substitution.h"
#include "system/system.h"

namespace cuik {

/// What happened to an original variable.
enum class VariableStatus : uint8_t {
  kAlive,       ///< still a variable of the system
  kEliminated,  ///< replaced by its image (a constant or an affine function of alive variables)
  kRemoved,     ///< unused: free in its range
};

/// True for the equations simplification may take relations from: polynomial equalities of role
/// SYSTEM, COORD or DUMMY (never inequalities, velocity or non-dynamic equations).
inline bool IsSubstitutionSource(const Equation& eq) {
  return eq.IsEquality() && eq.IsPolynomial() &&
         (eq.role == EquationRole::kSystem || eq.role == EquationRole::kCoord ||
          eq.role == EquationRole::kDummy);
}

/// True for a*x.
inline bool IsLinearTerm(const Monomial& m) {
  return m.factors.size() == 1 && m.factors[0].kind == FactorKind::kPower &&
         m.factors[0].exponent == 1;
}

/// Relative bound (to an equation's scale) assumed for the rounding accumulated in the
/// coefficients of a tainted equation; enclosures derived from it are widened by this much.
inline constexpr double kTaintTolerance = 1e-12;

/// Preparation state over the original indexing. Owns a copy of the original system.
struct Workspace {
  System system;                       ///< rewritten equations, current (cropped) ranges
  std::vector<VariableStatus> status;  ///< per original variable
  std::vector<AffineImage> images;     ///< per original variable, over original indices
  std::vector<double> scale;           ///< per equation: magnitude used for constant checks
  std::vector<bool> tainted;           ///< per equation: some coefficient was rounded
  double epsilon = 1e-6;               ///< tolerance of the constant-equation checks
  bool inconsistent = false;           ///< no solution exists
  std::string inconsistency;           ///< why

  /// Copies the system; every variable alive with its identity image.
  Workspace(const System& original, double eps);

  /// Marks the system inconsistent (the first reason is kept).
  void Fail(const std::string& why);
  /// Number of equations.
  int size() const { return static_cast<int>(system.equations.size()); }
  /// Records the magnitudes of equation e's coefficients into its scale.
  void UpdateScale(int e);
  /// Equation e has no term left: drops it when it holds within tolerance, else fails.
  /// Returns true when the equation was constant (and is now erased).
  bool CheckConstant(int e);
  /// Erases equation e (and its bookkeeping).
  void EraseEquation(int e);
  /// Applies s everywhere: equations (renormalised, constant ones checked), objective, images,
  /// and the range of y. Marks x eliminated. The source equation must already be erased; origin
  /// names it (location or "range of x") in inconsistency messages.
  void Apply(const Substitution& s, const std::string& origin);
};

}  // namespace cuik
