// The branch-and-prune step as a pure function of (system, box, parameters): reduce the box with
// the contractors, then classify it as empty, a solution, or split it in two (ALGORITHMS.md §6.2).
// The coordinator, the worker and the local driver all call this; nothing here knows about threads
// or the network.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "param/params.h"
#include "prune/contractor.h"
#include "solve/bisector.h"
#include "solve/search_node.h"
#include "system/system.h"

namespace cuik {

class FixpointContractor;
class KrawczykContractor;
class LpRelaxationContractor;

/// What became of a processed box.
enum class StepOutcome : uint8_t {
  kEmpty,     ///< proven to hold no solution
  kSolution,  ///< reduced to at most SIGMA on every system/secondary side
  kSplit,     ///< bisected into two children
};

/// The result of processing one box.
struct StepResult {
  StepOutcome outcome = StepOutcome::kEmpty;  ///< what happened
  Box box;                        ///< the reduced box (the solution box for kSolution)
  bool verified = false;          ///< a Krawczyk test proved one solution inside (`<S>`)
  bool lp_error = false;          ///< an LP failed while reducing this box (`E`)
  int reductions = 0;             ///< fixpoint rounds run
  std::array<SearchNode, 2> children;  ///< the halves, for kSplit
};

/// Processes boxes of one prepared system. Holds per-thread scratch (one GLPK problem), so use one
/// instance per thread; results depend only on (system, params, seed, node).
class BranchAndPruneStep {
 public:
  /// system must outlive the step (it is the prepared, solver-side system).
  BranchAndPruneStep(const System& system, const Params& params, uint64_t seed);
  ~BranchAndPruneStep();
  BranchAndPruneStep(const BranchAndPruneStep&) = delete;
  BranchAndPruneStep& operator=(const BranchAndPruneStep&) = delete;

  /// Reduces, classifies and possibly splits node.
  StepResult Process(const SearchNode& node);
  /// Counters of the contractors since construction.
  const PruneStats& stats() const;
  /// The variables that count for the solution size and may be split (system and secondary).
  const std::vector<bool>& size_mask() const { return size_mask_; }

 private:
  bool IsSolutionSized(const Box& box) const;
  bool CertifyInflated(const Box& node_box, Box& box);
  void TightenVerified(Box& box);

  const System& system_;
  Params params_;
  uint64_t seed_;
  std::vector<bool> size_mask_;
  std::unique_ptr<FixpointContractor> reducer_;
  LpRelaxationContractor* lp_ = nullptr;  // owned by reducer_
  std::unique_ptr<KrawczykContractor> certifier_;
  std::unique_ptr<Bisector> bisector_;
};

/// Which variables count for box size and splitting: system and secondary variables.
std::vector<bool> SizeMask(const System& system);

}  // namespace cuik
