// The original's path file, `NAME_path.sol` (FORMATS.md §4.3): a header `ns nvs da hasTime`, then
// per step [the da action values] [the time when hasTime] and the nvs values, then three blank
// lines and the same points as degenerate boxes `{ nvs [v,v] ... }` so that box readers (plots,
// the viewer, `cuik check`) read it too. Cuik writes kinematic paths: da = 0, hasTime = 0; it
// reads any of them (actions and times are skipped).
#pragma once

#include <string>
#include <vector>

namespace cuik::plan {

/// The text of a path file whose points are given in the variables the file should hold
/// (normally the SYSTEM variables of the original, unsimplified system). Values use %.12f.
std::string PathFileText(const std::vector<std::vector<double>>& points);

/// Reads the points of a path file (the part before the boxes). Throws InputError with the
/// line and column of the first malformed number, a wrong count or a missing header.
std::vector<std::vector<double>> ParsePathFile(const std::string& text, const std::string& file);

}  // namespace cuik::plan
