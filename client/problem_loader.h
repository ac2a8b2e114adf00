// Turns a problem name as users type it (`robot`, `robot.cuik`) into its texts and a parsed,
// prepared system: defaults, then `robot.param` beside it (or --param), then --set overrides.
#pragma once

#include <string>
#include <vector>

#include "problem/problem_texts.h"

namespace cuik {

/// What the user named and how to read it.
struct ProblemRequest {
  std::string problem;                 ///< `name` or `name.cuik`
  std::string param_file;              ///< explicit `.param` (empty: `name.param` if it exists)
  std::vector<std::string> overrides;  ///< `KEY=VALUE` strings from --set
};

/// A loaded problem.
struct LoadedProblem {
  std::string base;        ///< path without extension, for output names
  ProblemTexts texts;      ///< what was read (sent as is to a remote coordinator)
  ReadyProblem ready;      ///< parsed (and prepared, unless asked otherwise)

  /// The `.cuik` path read.
  const std::string& cuik_path() const { return texts.cuik_file; }
};

/// Reads the files named by request into texts; throws InputError when one cannot be read.
ProblemTexts ReadProblemTexts(const ProblemRequest& request, std::string* base);
/// Reads, parses and (when prepare) prepares; throws InputError on any bad input.
LoadedProblem LoadProblem(const ProblemRequest& request, bool prepare = true);

}  // namespace cuik
