// The one pruning interface: a contractor shrinks a box without losing any solution of the system
// it was built for. Contractors compose (prune/fixpoint.h) in the style of Ibex's Ctc.
#pragma once

#include <cstdint>

#include "interval/box.h"

namespace cuik {

/// Outcome of one contraction.
enum class ContractResult : uint8_t {
  kEmpty,      ///< proven to hold no solution; the box contents are unspecified
  kReduced,    ///< some side shrank
  kUnchanged,  ///< no side shrank
};

/// Counters every contractor may add to; summed into the solver statistics.
struct PruneStats {
  uint64_t contractions = 0;   ///< contract() calls
  uint64_t lps_solved = 0;     ///< LP optimisations run
  uint64_t simplex_pivots = 0; ///< simplex iterations of those LPs
  uint64_t lp_failures = 0;    ///< LPs that ended without a usable answer (box kept)
  uint64_t empty_proofs = 0;   ///< boxes proven empty
};

/// Shrinks boxes. Implementations hold scratch space, so one instance is used by one thread at a
/// time; make one per thread.
class Contractor {
 public:
  virtual ~Contractor() = default;
  /// Shrinks box in place; never removes a point that satisfies the system.
  virtual ContractResult Contract(Box& box) = 0;
  /// Counters accumulated since construction.
  virtual const PruneStats& stats() const = 0;
};

}  // namespace cuik
