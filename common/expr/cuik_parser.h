// Reader of `.cuik` equation files (FORMATS.md §1) into a System.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "param/params.h"
#include "system/system.h"

namespace cuik {

/// Parses `.cuik` text; `file_name` is used in error locations. PARAMETER(NAME) reads params.
/// Throws InputError("file:line:column: what is wrong") on every malformed input.
///
/// Representation choices (the System model leaves them open):
/// * circular variables get the range [-pi, pi] widened by one ulp on each side, so that it
///   contains the real pi (the double nearest pi is below it);
/// * `[NON DYNAMIC VARS]` entries are system variables with non_dynamic = true;
/// * `diff(x) : [lo,hi]` in `[VELOCITY VARS]` is a kVelocity variable named "diff(x)";
/// * one-argument transforms (Tx..Rz, dRx.., ddRx..) store constants = {value or 0} and
///   vars = {variable index or -1}; Tv stores 3 constants and the variable; Pa (and its
///   derivatives) 12 constants and {u, v}; Tr 12 constants and no variable;
/// * the scale of a velocity product (`2*diff(q)*Rz(q)*...`) is kept in its first factor.
/// Identifiers may also start with '_' (names generated from worlds), an extension of §1.1.
System ParseCuik(std::string_view text, const std::string& file_name, const Params& params);

/// Parses `.cuik` text that extends base: base's variables are known by name and the given
/// constants are defined (as world constants are for a world's `[EQUATIONS]` file). Returns base
/// plus what the text declares; a `[SEARCH]` in the text replaces base's criterion.
System ParseCuikExtension(std::string_view text, const std::string& file_name,
                          const Params& params, const System& base,
                          const std::vector<std::pair<std::string, double>>& constants);

/// Reads and parses a file (error if missing/unreadable or larger than the size limit).
System ReadCuikFile(const std::string& path, const Params& params);

}  // namespace cuik
