// The preparation pipeline of ALGORITHMS.md §6.1: removal of what the solver does not need,
// simplification (substitution, then a cautious elimination), removal of what became unused,
// dummification and classification. The result owns its system and the map back to the original.
#pragma once

#include <string>
#include <vector>

#include "param/params.h"
#include "prepare/variable_map.h"
#include "system/system.h"

namespace cuik {

/// A system ready for the solver, with the way back to the original variables.
struct PreparedSystem {
  System system;                       ///< simplified + dummified system the solver works on
  VariableMap map;                     ///< maps solver boxes back to the original variables
  std::vector<EquationClass> classes;  ///< Classify() of every equation of `system`
  bool inconsistent = false;           ///< simplification proved there is no solution
  std::string inconsistency;           ///< why (with the equation's location)

  /// Human-readable `%` comment lines describing the mapping (for `cuik simplify` and `.sol`),
  /// e.g. "% x = 0.5 - 2*y" and "% z = 3 (constant)"; one line per original variable that is not
  /// kept as it is, each ending in '\n'.
  std::string DescribeMapping(const System& original) const;
};

/// Runs the pipeline with params.simplification_level, params.dummify and params.epsilon (the
/// tolerance, scaled by the coefficients' magnitude, of equations that simplify to constants).
/// Surviving variables keep their original relative order; new dummies come last. The original
/// system is not modified.
PreparedSystem Prepare(const System& original, const Params& params);

}  // namespace cuik
