// Choice of the variable to split and the cut point (SPLIT_TYPE, ALGORITHMS.md §6.2).
#pragma once

#include <utility>
#include <vector>

#include "interval/box.h"
#include "solve/search_node.h"
#include "system/system.h"

namespace cuik {

/// Which side to split.
enum class SplitRule {
  kLargestSide = 0,        ///< the widest candidate side
  kLinearisationError = 1, ///< the largest contribution to the second-order linearisation error
  kRandom = 2,             ///< uniform among the splittable candidates
};

/// Splits boxes of one system. Stateless apart from precomputed data; thread-safe.
class Bisector {
 public:
  /// candidates flags the variables that may be split (system and secondary ones).
  Bisector(const System& system, std::vector<bool> candidates, SplitRule rule, double epsilon);
  /// The variable to split, or -1 when no candidate is wider than 10*epsilon.
  int ChooseVariable(const Box& box, NodeRandom& random) const;
  /// The two halves of node (reduced to `reduced`), cut across variable var (from
  /// ChooseVariable) at a point uniform in [0.45, 0.55] of its side.
  std::pair<SearchNode, SearchNode> Split(const SearchNode& node, const Box& reduced, int var,
                                          NodeRandom& random) const;

 private:
  double ErrorContribution(const Box& box, int var) const;

  const System& system_;
  std::vector<bool> candidates_;
  SplitRule rule_;
  double epsilon_;
  std::vector<int> nonlinear_equations_;
  std::vector<std::vector<int>> equation_vars_;
};

}  // namespace cuik
