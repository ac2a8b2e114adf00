// The reserved words of the `.cuik` language (FORMATS.md §1.1) and the matrix-transform names.
#pragma once

#include <string_view>

#include "expr/lexer.h"

namespace cuik {

/// True when name, in any case, is a reserved `.cuik` keyword (so it cannot name a variable or a
/// constant).
bool IsCuikKeyword(std::string_view name);

/// True when the token names a matrix transform (Tx ... ddPa_vv).
bool IsMatrixFunction(const Token& token);

/// Canonical spelling of a matrix transform given its lower-case name ("drx" -> "dRx"), or ""
/// when the name is not a transform.
std::string_view MatrixFunctionSpelling(std::string_view lower_name);

}  // namespace cuik
