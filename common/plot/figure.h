// A 2-D plot in data coordinates: filled rectangles (boxes), polygons (charts), polylines (trees,
// paths), axis labels and an optional colour bar. DrawFigure (figure_render.h) lays it out with
// axes and ticks on any Canvas (SVG or PNG).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "plot/colour.h"

namespace cuik::plot {

/// What a 2-D plot shows. Value type.
struct Figure {
  /// An axis-aligned rectangle [x0, x1] x [y0, y1] (a projected box).
  struct Rect {
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  ///< corners
    Rgb fill = kBoxColour;                  ///< fill (drawn with fill_alpha)
  };
  /// A filled polygon.
  struct Polygon {
    std::vector<Eigen::Vector2d> points;  ///< vertices in order
    Rgb fill = kBoxColour;                ///< fill (drawn with fill_alpha)
  };
  /// An open polyline.
  struct Polyline {
    std::vector<Eigen::Vector2d> points;  ///< vertices in order
    Rgb colour = kPathColour;             ///< stroke colour
    double width = 1.5;                   ///< stroke width in pixels
  };
  /// The colour scale of costs, drawn beside the plot.
  struct ColourBar {
    double lo = 0, hi = 1;  ///< the costs at the ends of the map
    std::string label;      ///< e.g. the cost file name
  };

  /// A text at a point.
  struct Label {
    Eigen::Vector2d at;  ///< data coordinates
    std::string text;    ///< the text
  };

  std::string title;              ///< above the plot (may be empty)
  std::string x_label, y_label;   ///< axis names
  std::vector<Rect> rects;        ///< drawn first
  std::vector<Polygon> polygons;  ///< drawn second
  std::vector<Polyline> lines;    ///< drawn after polygons
  std::vector<Label> labels;      ///< drawn last
  bool axes = true;         ///< frame, ticks and axis names (false: a picture, e.g. a 3-D view)
  double fill_alpha = 0.6;  ///< opacity of rectangles and polygons
  double edge_width = 0.5;  ///< outline of rectangles and polygons in pixels (0: none)
  std::optional<ColourBar> colour_bar;  ///< set when colouring by cost
};

}  // namespace cuik::plot
