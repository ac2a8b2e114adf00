// Laying out a Figure: the plot area, data-to-pixel mapping, axes with nice ticks, labels, the
// colour bar; and the file writers choosing SVG or PNG by extension.
#pragma once

#include <string>

#include "plot/canvas.h"
#include "plot/figure.h"

namespace cuik::plot {

/// Pixel size of a rendered figure.
struct ImageSize {
  int width = 800;   ///< pixels
  int height = 600;  ///< pixels
};

/// Draws figure on canvas (of size size): background, data, frame, ticks, labels, colour bar.
void DrawFigure(const Figure& figure, const ImageSize& size, Canvas& canvas);

/// The SVG text of figure.
std::string FigureSvg(const Figure& figure, const ImageSize& size);
/// The PNG bytes of figure (cairo).
std::string FigurePng(const Figure& figure, const ImageSize& size);

/// True when path ends with .svg or .png (case-insensitively).
bool IsImagePath(const std::string& path);
/// Writes figure to path as SVG or PNG according to its extension; throws InputError for
/// another extension or an unwritable file.
void WriteFigure(const Figure& figure, const ImageSize& size, const std::string& path);

}  // namespace cuik::plot
