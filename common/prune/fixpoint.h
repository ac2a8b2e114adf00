// Composition of contractors iterated to a fixpoint (ALGORITHMS.md §6.2, ReduceBox), cheapest
// first: contractor i+1 runs only once contractor i has stalled, i.e. did not shrink any watched
// side below RHO of its length. Whenever a contractor does shrink the box that much, the cascade
// starts again from the cheapest one. It stops when the most expensive contractor stalls too, or
// once the box is no larger than SMALL_SIGMA. (With [propagation, LP] this runs the LP only when
// propagation has stalled.)
#pragma once

#include <memory>
#include <vector>

#include "prune/contractor.h"

namespace cuik {

/// When to stop iterating.
struct FixpointOptions {
  double rho = 0.45;           ///< repeat while some side shrank to < rho of its previous length
  double small_sigma = 1e-4;   ///< stop once the watched sides are all at most this wide
  int max_rounds = 100;        ///< bound on contractor calls (termination guarantee)
  std::vector<bool> watched;   ///< sides that count for rho and small_sigma (empty = all)
};

/// Runs a sequence of contractors to a fixpoint. Owns them.
class FixpointContractor : public Contractor {
 public:
  /// Takes ownership of the contractors, run in the given order in each round.
  FixpointContractor(std::vector<std::unique_ptr<Contractor>> contractors, FixpointOptions options);
  ContractResult Contract(Box& box) override;
  /// Sum of the members' counters plus this composition's own contractions.
  const PruneStats& stats() const override;
  /// Contractor calls made by the last Contract() call.
  int last_rounds() const { return last_rounds_; }

 private:
  bool ShouldRepeat(const Box& before, const Box& after) const;

  std::vector<std::unique_ptr<Contractor>> contractors_;
  FixpointOptions options_;
  mutable PruneStats stats_;
  Box round_start_;  // scratch: the box at the start of a round
  int last_rounds_ = 0;
};

}  // namespace cuik
