// `cuik sort problem.sol`: the connected components of a box file (common/plot/components.h),
// one file per component.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace cuik {

/// Adds `cuik sort` (called by RegisterPlotCommands).
void RegisterSortCommand(CLI::App& app, int* exit_code);

/// Names of the variables declared circular (`name ~ [-pi, pi]`) in the problem text a `.sol`
/// echoes (every line before `SOLUTIONS`).
std::vector<std::string> CircularVariablesInSol(const std::string& sol_text);

}  // namespace cuik
