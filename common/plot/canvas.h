// Where a Figure is drawn: pixel coordinates (origin top-left, y down). SvgCanvas writes SVG text,
// PngCanvas rasterises with cairo.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "plot/colour.h"

namespace cuik::plot {

/// How a shape is painted.
struct Paint {
  Rgb fill;                 ///< fill colour
  double fill_alpha = 0;    ///< 0: not filled
  Rgb stroke;               ///< outline colour
  double stroke_width = 0;  ///< 0: no outline
  const char* role = "";    ///< what the shape is ("box", "axis", ...): an SVG class, for tests
};

/// Horizontal anchoring of text.
enum class Anchor { kStart, kMiddle, kEnd };

/// A drawing surface. Implementations own their output until Finish.
class Canvas {
 public:
  virtual ~Canvas() = default;
  /// Rectangle with top-left (x, y), width w and height h.
  virtual void Rectangle(double x, double y, double w, double h, const Paint& paint) = 0;
  /// Closed polygon.
  virtual void Polygon(const std::vector<Eigen::Vector2d>& points, const Paint& paint) = 0;
  /// Open polyline (stroke only).
  virtual void Polyline(const std::vector<Eigen::Vector2d>& points, const Paint& paint) = 0;
  /// Text whose baseline starts (kStart), centres or ends at (x, y); rotated by -90 degrees
  /// (reading upwards) when vertical.
  virtual void Text(double x, double y, const std::string& text, double size, Anchor anchor,
                    bool vertical = false) = 0;
  /// The file contents (SVG text, PNG bytes).
  virtual std::string Finish() = 0;
};

}  // namespace cuik::plot
