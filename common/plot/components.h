// Connected components of a set of boxes (the original's `cuiksort`): two boxes are connected
// when, on every variable, their intervals widened by `tolerance` overlap; on a circular
// variable (S^1, period 2·pi) the intervals may also overlap through the wrap-around at ±pi.
// Union-find over the pairs that share a cell of a uniform grid on up to three variables, so
// that large sets are not compared pairwise.
#pragma once

#include <vector>

#include "interval/box.h"

namespace cuik::plot {

/// How boxes are compared.
struct ComponentOptions {
  double tolerance = 1e-3;     ///< widening of every interval (the original's INTERSECT_TOL)
  std::vector<bool> circular;  ///< per variable: period 2·pi (empty: none)
};

/// The component of each box.
struct Components {
  std::vector<int> label;  ///< per box: its component, numbered 0.. in order of first box
  int count = 0;           ///< number of components
  /// The boxes of each component, in depth-first order of a spanning tree of the touching
  /// relation from the component's first box, so that consecutive boxes are mostly neighbours
  /// (what an animation stepping through the boxes wants, as the original's cuiksort).
  std::vector<std::vector<int>> members;
};

/// True when a and b touch or overlap within options (the relation whose transitive closure the
/// components are).
bool BoxesTouch(const Box& a, const Box& b, const ComponentOptions& options);

/// Components of boxes (all of the same size).
Components ConnectedComponents(const std::vector<Box>& boxes, const ComponentOptions& options);

}  // namespace cuik::plot
