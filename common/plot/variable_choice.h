// Choosing the plotted variables: by name (as the input file names them) or by 1-based index.
#pragma once

#include <string>
#include <vector>

namespace cuik::plot {

/// The 0-based index of the variable spec names: a 1-based index ("3") or a name among names
/// (exact match first, then case-insensitive). `count` is the number of variables (names may be
/// empty when the file has none). Throws InputError on `file` listing the choices otherwise.
int ResolveVariable(const std::string& spec, const std::vector<std::string>& names, int count,
                    const std::string& file);

/// The label of variable i: its name, or `x<i+1>` when unnamed.
std::string VariableLabel(const std::vector<std::string>& names, int i);

}  // namespace cuik::plot
