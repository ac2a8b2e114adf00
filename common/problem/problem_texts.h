// A problem given as texts (a `.cuik` file, an optional `.param` file and KEY=VALUE overrides),
// read and prepared. The CLI reads the texts from disk; the coordinator and every worker receive
// them over the wire and prepare them the same way, so only boxes need to travel.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "param/params.h"
#include "prepare/prepare.h"
#include "system/system.h"

namespace cuik {

/// The texts that define a problem.
struct ProblemTexts {
  std::string cuik_file;               ///< name used in error locations
  std::string cuik_text;               ///< the `.cuik` file
  std::string param_file;              ///< name of the `.param` file ("" when none)
  std::string param_text;              ///< its text
  std::vector<std::string> overrides;  ///< `KEY=VALUE`, applied after param_text
};

/// A parsed and prepared problem. Self-contained (no references to outside data).
struct ReadyProblem {
  Params params;            ///< parameters in force
  System original;          ///< as parsed
  PreparedSystem prepared;  ///< simplified and dummified
};

/// Parameters from the texts: defaults, then param_text, then overrides. Throws InputError.
Params ParamsFromTexts(const ProblemTexts& texts);
/// Parses and prepares; throws InputError on any bad input (with file, line and column).
ReadyProblem ReadyFromTexts(const ProblemTexts& texts, bool prepare = true);

/// The criterion key of a prepared-system box for MIN search (evaluated in the original
/// variables); an empty function for other search orders. Refers to problem: keep it alive.
std::function<double(const Box&)> CriterionOf(const ReadyProblem& problem);

}  // namespace cuik
