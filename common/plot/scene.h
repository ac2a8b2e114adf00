// A 3-D plot before it becomes a file: cuboids (projected boxes), polygons (charts) and polylines
// (tree edges, paths), each in a part (a layer with a name and colour: the `.gcl` objects, the
// glTF colours). Meshes (mesh.h), Geomview files (gcl_writer.h) and 2-D views (SceneFigure) are
// made from it.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "plot/colour.h"
#include "plot/figure.h"

namespace cuik::plot {

/// What a 3-D plot shows. Value type.
struct Scene {
  /// A layer.
  struct Part {
    std::string name;  ///< e.g. "boxes", "frontier"
    Rgb colour;        ///< default colour of its primitives
    double alpha = 1;  ///< opacity
  };
  /// An axis-aligned box [lo, hi] (sides may be 0).
  struct Cuboid {
    Eigen::Vector3d lo, hi;     ///< corners
    int part = 0;               ///< index in parts
    std::optional<Rgb> colour;  ///< overrides the part's colour (cost colouring)
  };
  /// A planar convex polygon, vertices in order.
  struct Polygon {
    std::vector<Eigen::Vector3d> points;  ///< at least 3
    int part = 0;                         ///< index in parts
    std::optional<Rgb> colour;            ///< overrides the part's colour
  };
  /// An open polyline, drawn as a tube in meshes.
  struct Polyline {
    std::vector<Eigen::Vector3d> points;  ///< at least 2
    int part = 0;                         ///< index in parts
  };

  std::array<std::string, 3> axes;  ///< names of the three projected variables
  std::vector<Part> parts;          ///< layers
  std::vector<Cuboid> cuboids;      ///< boxes
  std::vector<Polygon> polygons;    ///< charts
  std::vector<Polyline> polylines;  ///< edges and paths

  /// Adds a part and returns its index.
  int AddPart(std::string name, Rgb colour, double alpha = 1);
  /// Corners of the bounding box of everything (zero vectors for an empty scene).
  std::pair<Eigen::Vector3d, Eigen::Vector3d> Bounds() const;
  /// Length of the bounding box's diagonal (1 for an empty or point-like scene).
  double Diagonal() const;
};

/// The 2-D view of a scene on its first two axes (the third is dropped).
Figure SceneFigure(const Scene& scene, const std::string& title);

}  // namespace cuik::plot
