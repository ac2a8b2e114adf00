// Plots of box files (`.sol`, FORMATS.md §4.1): the boxes projected on two variables (a Figure)
// or three (a Scene of cuboids), optionally coloured by a `.cost` file (one number per box).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "io/sol_format.h"
#include "plot/figure.h"
#include "plot/scene.h"

namespace cuik::plot {

/// The boxes of a file with the names of their variables.
struct BoxSet {
  std::vector<SolFileBox> boxes;   ///< in file order
  std::vector<std::string> names;  ///< from the first box ("" where unnamed)
  int dimension = 0;               ///< intervals per box
};

/// Reads a box file; throws InputError when it has no box or boxes of different sizes.
BoxSet ReadBoxSet(const std::string& path);
/// The same from the file's text.
BoxSet ParseBoxSet(const std::string& text, const std::string& path);

/// Reads a `.cost` file (FORMATS.md §4.4): whitespace-separated numbers, one per item. Throws
/// InputError (file:line:column) on a malformed number or when the count is not `expected`.
std::vector<double> ReadCostFile(const std::string& path, size_t expected);

/// Options of box plots.
struct BoxPlotOptions {
  std::vector<double> costs;  ///< one per box (empty: a single colour)
  std::string cost_label;     ///< the colour bar's caption
  std::string title;          ///< figure title
};

/// The 2-D plot of the boxes on variables x and y (0-based).
Figure BoxFigure(const BoxSet& set, int x, int y, const BoxPlotOptions& options);
/// The 3-D scene of the boxes on variables v (0-based), one part named "boxes".
Scene BoxScene(const BoxSet& set, const std::array<int, 3>& v, const BoxPlotOptions& options);

}  // namespace cuik::plot
