// A box: one interval per variable of a system, the unit of work of branch-and-prune.
#pragma once

#include <vector>

#include "interval/interval.h"

namespace cuik {

/// An axis-aligned box; index i is variable i of the system it belongs to.
using Box = std::vector<Interval>;

/// True when some side of the box is empty.
inline bool IsEmpty(const Box& box) {
  for (const Interval& x : box)
    if (x.IsEmpty()) return true;
  return false;
}

/// Largest side over the variables flagged in mask (all variables when mask is empty).
inline double MaxWidth(const Box& box, const std::vector<bool>& mask = {}) {
  double w = 0.0;
  for (size_t i = 0; i < box.size(); ++i)
    if (mask.empty() || mask[i]) w = std::max(w, box[i].Width());
  return w;
}

/// The midpoint of every side.
inline std::vector<double> Center(const Box& box) {
  std::vector<double> c(box.size());
  for (size_t i = 0; i < box.size(); ++i) c[i] = box[i].Mid();
  return c;
}

}  // namespace cuik
