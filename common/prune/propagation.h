// Constraint propagation: HC4-revise style forward-backward projection of every equation onto its
// variables, scheduled by an AC-3 like queue. Every equation is a two-level tree (a sum of
// monomials, each a coefficient times factors g(x)^n), so the projection needs no expression DAG.
#pragma once

#include <vector>

#include "prune/contractor.h"
#include "system/system.h"

namespace cuik {

/// Tuning of PropagationContractor.
struct PropagationOptions {
  double epsilon = 1e-6;  ///< sides narrower than this are not contracted further
  double min_relative_gain =
      0.01;             ///< re-propagate a variable's equations only if it shrank by this fraction
  int max_sweeps = 50;  ///< bound on full passes (termination guarantee)
};

/// Shrinks a box by projecting each equation and inequality on each of its variables; sound
/// (outward rounding throughout). Holds scratch space: one instance per thread.
class PropagationContractor : public Contractor {
 public:
  /// Keeps a reference to system (must outlive the contractor); uses equations of roles
  /// SYSTEM, COORD, DUMMY, NON_DYNAMIC (not VELOCITY).
  PropagationContractor(const System& system, PropagationOptions options = {});

  /// Propagates until the queue empties or max_sweeps passes over all equations are spent.
  ContractResult Contract(Box& box) override;
  /// Counters since construction.
  const PruneStats& stats() const override { return stats_; }

 private:
  // Flattened equation trees. Equation e owns terms [eq_term_start_[e], eq_term_start_[e+1]);
  // term t owns factors [term_factor_start_[t], term_factor_start_[t+1]).
  struct FlatFactor {
    int var;
    FactorKind kind;
    int exponent;
  };

  /// Outcome of revising one equation.
  enum class Revise { kEmpty, kDone };

  Revise ReviseEquation(int e, Box& box);
  bool Forward(int e, const Box& box);
  Revise Backward(int e, Box& box);
  Revise NarrowFactor(int f, const Interval& allowed, Box& box);
  void Enqueue(int e);

  PropagationOptions options_;
  int num_vars_ = 0;
  std::vector<Interval> eq_relation_;  // allowed range of each equation's lhs
  std::vector<int> eq_term_start_;
  std::vector<double> term_coefficient_;
  std::vector<int> term_factor_start_;
  std::vector<FlatFactor> factors_;
  std::vector<int> var_eq_start_;  // CSR: equations using variable v
  std::vector<int> var_eqs_;

  // Scratch, sized at construction.
  std::vector<Interval> factor_base_;   // g(x) of each factor
  std::vector<Interval> factor_image_;  // g(x)^n
  std::vector<Interval> term_image_;    // coefficient * product
  std::vector<Interval> prefix_;        // partial sums / products
  std::vector<Interval> suffix_;
  std::vector<Interval> before_;  // box at the start of an equation's revision
  std::vector<int> queue_;        // circular buffer of equation indices
  std::vector<char> queued_;
  int queue_head_ = 0;
  int queue_size_ = 0;
  std::vector<int> touched_;        // variables narrowed during the current revision
  std::vector<char> touched_mark_;  // membership flags of touched_
  PruneStats stats_;
};

}  // namespace cuik
