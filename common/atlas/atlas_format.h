// The `.atlas` text format (docs/atlas-format.md): the settings, the variable names and every
// chart with its centre, tangent basis, independent rows, neighbours and polytope (faces and
// vertices), written with 17 significant digits so that reading it back gives the same atlas.
#pragma once

#include <string>
#include <vector>

#include "atlas/atlas.h"

namespace cuik::atlas {

/// An atlas with the names of the variables its coordinates refer to.
struct AtlasFile {
  std::vector<std::string> variables;  ///< one name per ambient coordinate
  Atlas atlas;                         ///< charts
};

/// The text of an `.atlas` file.
std::string AtlasText(const Atlas& atlas, const std::vector<std::string>& variables);
/// Parses an `.atlas` text; throws InputError (file:line:column) on malformed input.
AtlasFile ParseAtlasText(const std::string& text, const std::string& file);

}  // namespace cuik::atlas
