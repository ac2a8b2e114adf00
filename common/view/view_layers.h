// The configuration-space layers of `cuik view` (docs/viewer.md) as JSON for the page: boxes,
// atlas charts, trees and paths, each with the names of its coordinates and every coordinate
// kept, so that the page can project on any three variables without asking again.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atlas/atlas_format.h"
#include "io/sol_format.h"
#include "plan/tree_format.h"

namespace cuik::view {

/// `{variables, lo, hi}`: the boxes of a box file, lower and upper corners per box. Boxes must
/// all have the names of the first one (names "" become `x<i>`, 1-based); throws InputError
/// (at file) when a box has another size.
nlohmann::json BoxesLayer(const std::vector<SolFileBox>& boxes, const std::string& file);

/// `{variables, k, charts, polygons, segments, points}`: charts of dimension 2 as their polygons
/// (vertices in order round the centre, mapped to the ambient space by c + T t), of dimension 1
/// as segments, of other dimensions and singular charts as their centres.
nlohmann::json AtlasLayer(const atlas::AtlasFile& atlas);

/// `{variables, nodes, parents, trees}`: every node's coordinates, parent (-1: root) and tree.
nlohmann::json TreeLayer(const plan::TreeFile& tree);

/// `{variables, points}`: the steps of a path, named by variables (one name per coordinate).
/// Throws InputError (at file) when a step has another size than variables.
nlohmann::json PathLayer(const std::vector<std::vector<double>>& points,
                         const std::vector<std::string>& variables, const std::string& file);

}  // namespace cuik::view
