// The forward-singularity margin of `cuik atlas`, `cuik plan` and `cuik check`: the inputs
// (actuated coordinates) named on the command line, resolved to the planner's simplified
// variables, the measure σ_min (singular/forward_measure.h) and the validity filter that keeps
// σ_min >= margin, composed with the collision test.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "atlas/atlas.h"
#include "atlas/atlas_format.h"
#include "atlas/chart_expansion.h"
#include "client/atlas_problem.h"
#include "singular/forward_measure.h"

namespace cuik {

/// Default margin: a thin band around the locus (on the planar five-bar σ_min is 0.28 to 0.34
/// times the knee distance, so 0.05 keeps the knees about 0.16 apart, with links of 1 and 1.6).
inline constexpr double kDefaultSingularMargin = 0.05;

/// The options, as given.
struct SingularMarginOptions {
  std::vector<std::string> inputs;         ///< variables of the simplified system or LINK.rz
  double margin = kDefaultSingularMargin;  ///< smallest σ_min accepted
  bool avoid = false;                      ///< plan: --avoid-singularities
};

/// Adds --inputs and --singular-margin (and --avoid-singularities when with_avoid) to cmd.
void AddSingularMarginOptions(CLI::App& cmd, SingularMarginOptions& o, const std::string& purpose,
                              bool with_avoid);

/// inputs resolved to p's simplified variables (what MakeForwardMeasure measures with, and what
/// `cuik plan --server` sends, cuik/v1/jobs.proto SingularInput). Throws InputError as MakeForwardMeasure.
std::vector<singular::MeasureInput> ResolveMeasureInputs(const AtlasProblem& p, const std::vector<std::string>& inputs);

/// The measure of p for inputs: each a variable of p's simplified system (the names of the
/// `.atlas` file) or, for worlds, LINK.rz (the angle of the link's +X axis about world Z, from
/// its axis variables). Throws InputError (located at the problem) on unknown inputs or a split
/// that leaves no square block.
std::shared_ptr<const singular::ForwardSingularityMeasure> MakeForwardMeasure(const AtlasProblem& p,
                                                                              const std::vector<std::string>& inputs);

/// valid (may be empty) and σ_min(x) >= margin (proto/singular_convert.h WithMargin, which the
/// service's workers plan with).
atlas::PointFilter WithSingularMargin(atlas::PointFilter valid,
                                      std::shared_ptr<const singular::ForwardSingularityMeasure> measure,
                                      double margin);

/// The charts of atlas (regular and singular) whose centre has σ_min below margin.
atlas::NearSingularFlags NearSingularCharts(const atlas::Atlas& atlas, const singular::ForwardSingularityMeasure& measure,
                                            double margin, const std::vector<std::string>& inputs);

}  // namespace cuik
