// Reader and printer of `.param` files (FORMATS.md §3).
#pragma once

#include <string>
#include <string_view>

#include "param/params.h"

namespace cuik {

/// Reads a `.param` file over `base` (keys not in the file keep base's values). Throws InputError
/// (also when the file is missing or unreadable).
Params ReadParams(const std::string& path, const Params& base = {});

/// Parses `.param` text (for tests and for reading from memory). Expressions may use keys set
/// earlier in the same text only. Redefinitions warn on stderr. After the text, checks
/// SMALL_SIGMA <= SIGMA, EPSILON <= SIGMA and DELTA < R on the result.
Params ParseParams(std::string_view text, const std::string& file_name, const Params& base = {});

/// Looks up a parameter by its upper-case key (e.g. "SIGMA") as a number (symbolic values and
/// booleans as their numeric codes). False if unknown.
///
/// Codes: REPRESENTATION LINKS 0, FLINKS 1, QLINKS 2, JOINTS 3; CD_ENGINE SOLID 0 ... NONE 8 in
/// the order of §3; SAMPLING AMBIENT 0, KDTREE 1, TANGENT 2; DYNAMICS 0..5; G_AXIS 0 none,
/// 1 X, 2 Y, 3 Z, 4 -X, 5 -Y, 6 -Z; booleans 0/1.
bool LookupParameter(const Params& params, std::string_view key, double* value);

/// "KEY = value" lines for every key, in the documented order (for the `.sol` header); the text
/// reads back with ParseParams to the same Params.
std::string FormatParams(const Params& params);

}  // namespace cuik
