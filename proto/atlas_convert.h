// Conversions between the atlas messages of cuik/v1/work.proto and common/atlas's types. The
// readers check sizes and finiteness: a worker's result is untrusted input to the coordinator.
#pragma once

#include "atlas/chart.h"
#include "atlas/chart_expansion.h"
#include "cuik/v1/work.pb.h"

namespace cuik {

/// ChartFrame -> message.
v1::ChartFrameMsg ToProto(const atlas::ChartFrame& frame);
/// Message -> ChartFrame of an m-dimensional ambient space and a k-dimensional manifold; false
/// when sizes do not match, a value is not finite or a row index is out of range.
bool FromProto(const v1::ChartFrameMsg& msg, int m, int k, atlas::ChartFrame* frame);
/// ExpansionResult -> message at position index of the round.
v1::ExpansionOutcome ToProto(uint32_t index, const atlas::ExpansionResult& result);
/// Message -> ExpansionResult (sizes checked as for frames).
bool FromProto(const v1::ExpansionOutcome& msg, int m, int k, atlas::ExpansionResult* result);

}  // namespace cuik
