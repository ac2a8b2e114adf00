// Turning a finished search (local or from the service) into the `.sol` file, the JSON report
// and the one-line summary.
#pragma once

#include <string>

#include "client/job_client.h"
#include "client/problem_loader.h"
#include "solve/solve_result.h"

namespace cuik {

/// Progress counters from the service's statistics message.
SolveProgress ProgressOf(const v1::JobStatistics& st);
/// The solutions (canonically ordered) and statistics of a watched job. Moves job.solutions out;
/// job.final_info stays.
SolveResult ResultOfJob(const ReadyProblem& problem, WatchedJob&& job);
/// Writes the `.sol` to out_path (atomically) and, when json, the JSON report to stdout.
void WriteSolOutput(const LoadedProblem& p, const SolveResult& result, uint64_t seed, const std::string& out_path,
                    bool json);
/// For a problem read from a world: the joint values of every solution's centre, one line each
/// (FORMATS.md §4.2), written to path. Does nothing for `.cuik` problems.
void WriteJointsOutput(const LoadedProblem& p, const SolveResult& result, const std::string& path);
/// `name.cuik: N solution boxes (V verified), ...` on stderr.
void PrintSummary(const LoadedProblem& p, const SolveResult& result, const std::string& out_path);

}  // namespace cuik
