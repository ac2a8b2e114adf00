// The JSON form of a solve result, for programs (`cuik solve --json`).
#pragma once

#include <nlohmann/json.hpp>

#include "io/sol_format.h"

namespace cuik {

/// {"problem", "variables": [names], "solutions": [{"index", "box": [[lo,hi],...], "error",
/// "verified", "lp_error", "seconds"}], "statistics": {...}}; boxes over ReportedVariables.
nlohmann::json JsonReport(const SolReport& report);

}  // namespace cuik
