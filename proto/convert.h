// Conversions between the wire messages (cuik/v1/*.proto) and the solver's own types.
#pragma once

#include "cuik/v1/jobs.pb.h"
#include "cuik/v1/work.pb.h"
#include "problem/problem_texts.h"
#include "solve/search_node.h"
#include "solve/solve_result.h"

namespace cuik {

/// SearchNode -> BoxNode.
v1::BoxNode ToProto(const SearchNode& node);
/// BoxNode -> SearchNode; false when the bounds are not lo,hi pairs.
bool FromProto(const v1::BoxNode& msg, SearchNode* node);
/// SolutionBox -> Solution with its sequence number.
v1::Solution ToProto(const SolutionBox& s, uint64_t sequence);
/// As ToProto, into a message in place (e.g. one just added to a repeated field).
void FillSolution(const SolutionBox& s, uint64_t sequence, v1::Solution* msg);
/// Solution -> SolutionBox.
bool FromProto(const v1::Solution& msg, SolutionBox* s);
/// Counters -> message (the fields SolveStatistics has).
v1::JobStatistics ToProto(const SolveStatistics& st);
/// Message -> counters.
SolveStatistics FromProto(const v1::JobStatistics& msg);
/// Problem message -> texts.
ProblemTexts TextsFromProto(const v1::Problem& msg);
/// Texts -> Problem message.
v1::Problem ToProto(const ProblemTexts& texts, uint64_t seed);

}  // namespace cuik
