// One elimination step of the simplification: x = alpha + beta*y (or x = alpha), and how it
// rewrites monomials (binomial expansion of powers, symmetry of sin/cos/tan for x = -y, constant
// folding of functions of x = c) and the range of y.
#pragma once

#include <string>
#include <vector>

#include "prepare/affine_image.h"
#include "system/system.h"

namespace cuik {

/// x = alpha + beta*y, or x = alpha when y < 0.
struct Substitution {
  int x = -1;                ///< eliminated variable
  int y = -1;                ///< remaining variable, -1 for a constant
  double alpha = 0.0;        ///< rounded constant
  double beta = 0.0;         ///< rounded coefficient of y
  Interval alpha_enclosure;  ///< contains the exact constant
  Interval beta_enclosure;   ///< contains the exact coefficient
  bool exact = false;        ///< alpha and beta are the exact values

  /// True for x = alpha.
  bool IsConstant() const { return y < 0; }
  /// The image of x as an affine expression.
  AffineImage Image() const;
  /// "x = 0.5 - 2*y" with the given variable names.
  std::string Describe(const std::vector<Variable>& variables) const;
};

/// True when the substitution may rewrite factor kind `kind` of x: powers always; for x = c every
/// function (folded into the coefficient); for x = -y only sin, cos and tan; for x = y all.
bool CanRewrite(const Substitution& s, FactorKind kind);

/// The monomials replacing m (m unchanged in a one-element result when it does not use x).
/// Constant monomials may appear in the result (Equation::Normalize folds them into rhs).
/// Clears `exact` when some coefficient had to be rounded (or came from libm).
std::vector<Monomial> Rewrite(const Monomial& m, const Substitution& s, bool& exact);

/// Rewrites every term; returns true when some term used x. Clears `exact` as Rewrite does.
bool RewriteTerms(std::vector<Monomial>& terms, const Substitution& s, bool& exact);

/// The part of range_y compatible with x's range: {y : alpha + beta*y in range_x}, rounded
/// outward (beta's enclosure must not contain 0).
Interval CropRange(const Substitution& s, const Interval& range_x, const Interval& range_y);

}  // namespace cuik
