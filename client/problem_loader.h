// Turns a problem name as users type it (`robot`, `robot.cuik`) into a parsed and prepared system
// with its parameters: defaults, then `robot.param` beside it (or --param), then --set overrides.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "param/params.h"
#include "prepare/prepare.h"
#include "system/system.h"

namespace cuik {

/// What the user named and how to read it.
struct ProblemRequest {
  std::string problem;                 ///< `name` or `name.cuik`
  std::string param_file;              ///< explicit `.param` (empty: `name.param` if it exists)
  std::vector<std::string> overrides;  ///< `KEY=VALUE` strings from --set
};

/// A loaded problem. The prepared system refers to nothing outside this struct.
struct LoadedProblem {
  std::string base;         ///< path without extension, for output names
  std::string cuik_path;    ///< the `.cuik` read
  std::string param_path;   ///< the `.param` read ("" when defaults only)
  Params params;            ///< parameters in force
  System original;          ///< as parsed
  PreparedSystem prepared;  ///< simplified and dummified
};

/// Reads parameters and the `.cuik` file; throws InputError on any bad input.
LoadedProblem LoadParamsAndSystem(const ProblemRequest& request);
/// LoadParamsAndSystem, then Prepare().
LoadedProblem LoadProblem(const ProblemRequest& request);

}  // namespace cuik
