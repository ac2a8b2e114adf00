// A Canvas that writes SVG 1.1 text by hand: one element per shape, with the shape's role as its
// class (tests count `<rect class="box">`), so the file stays readable and diffable.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "plot/canvas.h"

namespace cuik::plot {

/// SVG text of a width x height drawing.
class SvgCanvas : public Canvas {
 public:
  /// An empty drawing.
  SvgCanvas(int width, int height);
  void Rectangle(double x, double y, double w, double h, const Paint& paint) override;
  void Polygon(const std::vector<Eigen::Vector2d>& points, const Paint& paint) override;
  void Polyline(const std::vector<Eigen::Vector2d>& points, const Paint& paint) override;
  void Text(double x, double y, const std::string& text, double size, Anchor anchor,
            bool vertical) override;
  /// The complete document.
  std::string Finish() override;

 private:
  std::ostringstream out_;
};

/// text with &, <, >, " escaped for XML.
std::string XmlEscape(const std::string& text);

}  // namespace cuik::plot
