// Text mesh files that common viewers (MeshLab, Blender, assimp) open: PLY (ASCII, per-vertex
// RGBA), Wavefront OBJ (`v x y z r g b` vertex colours) and OFF (COFF with per-vertex RGBA).
// Faces are written as the polygons they are (quads for boxes), not triangulated.
#pragma once

#include <string>

#include "plot/mesh.h"

namespace cuik::plot {

/// ASCII PLY 1.0 text with `comment` in its header.
std::string PlyText(const Mesh& mesh, const std::string& comment);
/// OBJ text with `comment` as its first line.
std::string ObjText(const Mesh& mesh, const std::string& comment);
/// COFF text (OFF with vertex colours as floats in [0, 1]) with `comment` after the header.
std::string OffText(const Mesh& mesh, const std::string& comment);

}  // namespace cuik::plot
