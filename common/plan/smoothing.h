// Path smoothing (ALGORITHMS.md §6.7): SHORTCUT tries, from each point, a direct on-manifold
// connection to a point as far down the path as possible (the last point, then halfway, a
// quarter ... of the way there); RANDOM tries random pairs of points. A connection is a branch
// grown through charts of the manifold (plan/branch.h, with every step checked for validity)
// that reaches the other point; it replaces the segment between the two only when it is shorter,
// so smoothing never lengthens a path and keeps its steps below ~2 DELTA.
#pragma once

#include <cstdint>
#include <string>

#include "plan/constrained_space.h"
#include "plan/path.h"

namespace cuik::plan {

/// The smoothing methods.
enum class SmoothingMethod {
  kShortcut,  ///< systematic shortcuts, repeated while they shorten the path
  kRandom,    ///< random pairs
};

/// The method called name ("shortcut" or "random"); false when there is none.
bool ParseSmoothingMethod(const std::string& name, SmoothingMethod* method);

/// How to smooth.
struct SmoothingOptions {
  SmoothingMethod method = SmoothingMethod::kShortcut;  ///< which method
  int iterations = 100;  ///< RANDOM: pairs tried; SHORTCUT: passes at most
  uint64_t seed = 1;     ///< RANDOM's pairs
};

/// Counters of a smoothing run.
struct SmoothingStats {
  int attempts = 0;   ///< connections tried
  int replaced = 0;   ///< segments replaced
  int charts = 0;     ///< charts built for the connections
  double seconds = 0;  ///< wall time
};

/// The smoothed path (path itself when nothing shortens it). path's points must be on the
/// manifold and valid; the first and last points are kept.
Path SmoothPath(const ConstrainedSpace& space, const Path& path, const SmoothingOptions& options,
                SmoothingStats* stats = nullptr);

}  // namespace cuik::plan
