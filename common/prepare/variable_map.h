// The correspondence between the variables of an original system and those of its prepared
// (simplified + dummified) version: every original variable is an affine image of the simplified
// ones (or free within its range when it was removed as unused), and every simplified variable is
// either an original variable or a dummy standing for a monomial of other simplified variables.
#pragma once

#include <utility>
#include <vector>

#include "interval/box.h"
#include "prepare/affine_image.h"
#include "system/system.h"

namespace cuik {

/// How one original variable is recovered from the simplified system's variables:
/// value = constant + sum coef_k * simplified_var_k (an affine map; an identity is one term with
/// coefficient 1). Coefficients are the doubles written into the simplified equations.
struct VariableImage {
  double constant = 0;                        ///< constant part
  std::vector<std::pair<int, double>> terms;  ///< (simplified variable, coefficient)
  bool free = false;  ///< removed as unused: any value of its range (constant/terms unused)
};

/// Where a variable of the simplified system comes from.
struct SimplifiedSource {
  int original = -1;             ///< index in the original system, or -1 for a new dummy
  std::vector<Factor> monomial;  ///< for a new dummy: the power product it stands for
};

/// Original <-> simplified variables. Immutable once built by Prepare().
class VariableMap {
 public:
  VariableMap() = default;
  /// images[i]: original variable i over simplified indices; bounds[i]: the range its value is
  /// known to lie in; sources[k]: origin of simplified variable k; ranges[k]: its range.
  VariableMap(std::vector<AffineImage> images, std::vector<Interval> bounds,
              std::vector<SimplifiedSource> sources, Box ranges);

  /// Box over the original variables from a box over the simplified ones (interval-evaluates
  /// every affine image, intersected with the original variable's range).
  Box ToOriginal(const Box& simplified) const;
  /// Point in original variables from a point in simplified ones (free variables: range middle).
  std::vector<double> ToOriginal(const std::vector<double>& simplified) const;
  /// Box over the simplified variables from a box over the original ones (for restarting):
  /// copies kept variables, crops them with the images of eliminated ones, encloses dummies.
  Box ToSimplified(const Box& original) const;
  /// Point over the simplified variables from an original point (dummies = their monomials).
  std::vector<double> ToSimplified(const std::vector<double>& original) const;
  /// For each original variable, its image.
  const std::vector<VariableImage>& images() const { return images_; }
  /// For each original variable, the interval-enclosed image used by the box maps.
  const std::vector<AffineImage>& enclosures() const { return enclosures_; }
  /// For each original variable, the range its value is known to lie in.
  const std::vector<Interval>& bounds() const { return bounds_; }
  /// For each simplified variable, where it comes from.
  const std::vector<SimplifiedSource>& sources() const { return sources_; }
  /// Number of original variables.
  int original_size() const { return static_cast<int>(images_.size()); }
  /// Number of simplified variables.
  int simplified_size() const { return static_cast<int>(sources_.size()); }

 private:
  std::vector<VariableImage> images_;
  std::vector<AffineImage> enclosures_;
  std::vector<Interval> bounds_;
  std::vector<SimplifiedSource> sources_;
  Box ranges_;
};

}  // namespace cuik
