// The reserved words of the `.world` language (FORMATS.md §2.1, §5): they are case-insensitive
// and cannot name links, obstacles, constants or include prefixes.
#pragma once

#include <string_view>

namespace cuik::world {

/// True when word (any case) is a `.world` keyword.
bool IsWorldKeyword(std::string_view word);

}  // namespace cuik::world
