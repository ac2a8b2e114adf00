// Geomview command-language files (FORMATS.md §4.5), as the original's plots: a comment header
// (command, date, host), a `(progn ...)` of display settings, then per part one
// `(geometry sol_<name>_<k> { LIST {OFF ...} {VECT ...} ... })` with an OFF cuboid per box
// (8 vertices, 6 quads), an OFF polygon per chart and a VECT per polyline, followed by its
// `(merge-ap ...)` appearance (flat shading, the part's colour).
#pragma once

#include <string>

#include "plot/scene.h"

namespace cuik::plot {

/// The `.gcl` text of scene; name (made a valid identifier) names its objects, command_line is
/// echoed in the header.
std::string GclText(const Scene& scene, const std::string& name, const std::string& command_line);

}  // namespace cuik::plot
