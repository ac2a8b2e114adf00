// The forward-singularity margin of planning jobs on the wire (cuik/v1/jobs.proto SingularMargin)
// and the validity test it adds: the client resolves `--inputs` to MeasureInputs, the coordinator
// (checking returned paths) and the workers (planning) build the same σ_min measure from them
// and the job's prepared system, so the service accepts exactly the states `cuik plan
// --avoid-singularities` accepts. A submitted margin is untrusted input: indices are checked.
#pragma once

#include <memory>
#include <vector>

#include "atlas/chart_expansion.h"
#include "cuik/v1/jobs.pb.h"
#include "singular/forward_measure.h"
#include "system/system.h"

namespace cuik {

/// The wire form of inputs and margin.
v1::SingularMargin ToProto(const std::vector<singular::MeasureInput>& inputs, double margin);

/// The measure of system for msg's inputs (seeded as the client's, so the same rows are chosen).
/// Throws std::invalid_argument when an index is not a variable of system, the margin is negative
/// or not finite, there is no input, or the measure cannot be built (see ForwardSingularityMeasure).
std::shared_ptr<const singular::ForwardSingularityMeasure> MeasureOf(const System& system,
                                                                     const v1::SingularMargin& msg);

/// valid (may be empty) and σ_min(x) >= margin: the test `--avoid-singularities` plans with.
atlas::PointFilter WithMargin(atlas::PointFilter valid, std::shared_ptr<const singular::ForwardSingularityMeasure> measure,
                              double margin);

}  // namespace cuik
