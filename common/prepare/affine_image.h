// The affine expression of one variable in terms of others, kept twice: in plain doubles (the
// values written into the rewritten equations, so the map and the equations agree) and as interval
// enclosures (so mapping solver boxes back never loses a point to rounding).
#pragma once

#include <vector>

#include "interval/box.h"

namespace cuik {

/// coefficient * x_var, with an enclosure of the exact coefficient.
struct AffineTerm {
  int var = 0;               ///< variable index (in whichever indexing the owner uses)
  double coefficient = 0.0;  ///< rounded-to-nearest value used in the equations
  Interval enclosure{0.0};   ///< contains the exact coefficient
};

/// constant + sum of terms; `free` marks a variable no equation constrains (any value of its
/// range).
struct AffineImage {
  double constant = 0.0;             ///< rounded constant
  Interval constant_enclosure{0.0};  ///< contains the exact constant
  std::vector<AffineTerm> terms;     ///< at most one term per variable
  bool free = false;                 ///< unconstrained: the image is the variable's whole range

  /// The identity image of variable var.
  static AffineImage Identity(int var);
  /// The constant image c (exact).
  static AffineImage Constant(double c, Interval enclosure);

  /// Coefficient of var, or nullptr.
  const AffineTerm* Find(int var) const;
  /// Interval enclosure of the image over a box indexed like the terms.
  Interval Enclose(const Box& box) const;
  /// Point value (plain doubles).
  double Value(const std::vector<double>& point) const;
  /// Replaces variable var (if present) by `replacement` (an image over other variables).
  void Compose(int var, const AffineImage& replacement);
};

}  // namespace cuik
