// The `.atlas` text format (docs/atlas-format.md): the settings, the variable names and every
// chart with its centre, tangent basis, independent rows, neighbours and polytope (faces and
// vertices), written with 17 significant digits so that reading it back gives the same atlas.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "atlas/atlas.h"

namespace cuik::atlas {

/// Charts whose centre is near the forward-singularity locus of a split into inputs (the
/// `near_singular` line of the format, written by `cuik atlas --inputs`).
struct NearSingularFlags {
  double margin = 0;                 ///< charts with σ_min below this are flagged
  std::vector<std::string> inputs;   ///< the inputs, as given
  std::vector<int> charts;           ///< flagged chart ids, increasing
};

/// An atlas with the names of the variables its coordinates refer to.
struct AtlasFile {
  std::vector<std::string> variables;  ///< one name per ambient coordinate
  Atlas atlas;                         ///< charts
  std::optional<NearSingularFlags> near_singular;  ///< when the file has the line
};

/// The text of an `.atlas` file; with near, also its near-singular line (without, the text is
/// the same as before the line existed).
std::string AtlasText(const Atlas& atlas, const std::vector<std::string>& variables,
                      const NearSingularFlags* near = nullptr);
/// Parses an `.atlas` text; throws InputError (file:line:column) on malformed input.
AtlasFile ParseAtlasText(const std::string& text, const std::string& file);

}  // namespace cuik::atlas
