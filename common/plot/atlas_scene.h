// The 3-D scene of an atlas (docs/atlas-format.md): for a 2-D manifold each chart is the polygon
// of its polytope (vertices ordered around it, clipped to the chart's ball of radius R) mapped to
// the ambient space by centre + T·t; for a 1-D manifold a segment; singular charts are a cross.
// Charts are coloured by state: open, frontier, singular, closed (one part each).
#pragma once

#include <array>

#include "atlas/atlas.h"
#include "plot/scene.h"

namespace cuik::plot {

/// Chart polygons in tangent coordinates (k = 2): the polytope vertices in angular order, clipped
/// to the disc of radius radius (a 48-gon).
std::vector<Eigen::Vector2d> ChartPolygon(const atlas::ChartPolytope& polytope, double radius);

/// The scene of atlas projected on ambient coordinates v (0-based); names label the axes. Throws
/// std::invalid_argument for manifolds of dimension other than 1 or 2.
Scene AtlasScene(const atlas::Atlas& atlas, const std::vector<std::string>& names,
                 const std::array<int, 3>& v);

}  // namespace cuik::plot
