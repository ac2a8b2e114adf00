// Turns a problem name as users type it (`robot`, `robot.cuik`) into its texts and a parsed,
// prepared system: defaults, then `robot.param` beside it (or --param), then --set overrides.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "client/world_problem.h"
#include "problem/problem_texts.h"

namespace cuik {

/// What the user named and how to read it.
struct ProblemRequest {
  std::string problem;                 ///< `name`, `name.cuik` or `name.world`
  std::string param_file;              ///< explicit `.param` (empty: `name.param` if it exists)
  std::vector<std::string> overrides;  ///< `KEY=VALUE` strings from --set
  /// Worlds: generate REPRESENTATION = JOINTS as asked (matrix equations, which the atlas and
  /// planners read) rather than the solvable representation that replaces it by default.
  bool keep_joints = false;
};

/// A loaded problem.
struct LoadedProblem {
  std::string base;        ///< path without extension, for output names
  ProblemTexts texts;      ///< what was read (sent as is to a remote coordinator)
  ReadyProblem ready;      ///< parsed (and prepared, unless asked otherwise)
  std::shared_ptr<const WorldProblem> world;  ///< the world the equations came from, if any

  /// The `.cuik` path read.
  const std::string& cuik_path() const { return texts.cuik_file; }
};

/// Reads the files named by request into texts; throws InputError when one cannot be read.
/// For a world, the `.cuik` text is the generated system (in a solvable representation) and
/// *world receives the world (world may be null when the caller does not need it).
ProblemTexts ReadProblemTexts(const ProblemRequest& request, std::string* base,
                              std::shared_ptr<const WorldProblem>* world = nullptr);
/// Reads, parses and (when prepare) prepares; throws InputError on any bad input.
LoadedProblem LoadProblem(const ProblemRequest& request, bool prepare = true);

}  // namespace cuik
