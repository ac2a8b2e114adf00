// Readers of the geometry files a `.world` names with `body "file"` (FORMATS.md §2.2): the
// extended OFF format of the original suite (`OFF`, `COFF`, or a primitive: `CYLINDER`, `SPHERE`,
// `LINE`, `SEGMENTS`) and binary STL. The format is chosen like the original does: by the
// extension (none, `.off` or `.coff`: extended OFF; `.stl`: binary STL; anything else, which the
// original handed to assimp, is refused).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "diag/diagnostic.h"
#include "world/world.h"

namespace cuik::world {

/// Largest mesh file read (bytes).
inline constexpr uint64_t kMaxMeshFileBytes = 256ull << 20;
/// Most vertices, and most faces, in one mesh.
inline constexpr int kMaxMeshElements = 10'000'000;
/// STL vertices closer than this are merged into one (the original's rule, which also fixes the
/// vertex numbering that `N` point references use).
inline constexpr double kStlMergeDistance = 1e-3;

/// The geometry of one file: a polygon mesh, or the primitive an extended OFF file names.
struct MeshFile {
  ShapeKind kind = ShapeKind::kMesh;    ///< kMesh, kCylinder, kSphere, kLine or kSegments
  std::shared_ptr<const Mesh> mesh;     ///< kMesh: the mesh (shared, immutable)
  std::vector<Eigen::Vector3d> points;  ///< primitives: defining points (as ShapeKind says)
  double radius = 0.0;                  ///< kCylinder, kSphere
};

/// Parses extended OFF text. Errors are InputErrors at `where` whose message names `name` and the
/// line inside the file. Vertex colours of COFF and face colours are ignored; faces with fewer
/// than 3 vertices are dropped (they bound no area).
MeshFile ParseOffText(std::string_view text, const std::string& name, const SourceLocation& where);

/// Parses a binary STL file's bytes, merging vertices closer than kStlMergeDistance.
MeshFile ParseBinaryStl(std::string_view bytes, const std::string& name,
                        const SourceLocation& where);

/// Reads and parses the file at path; a missing, unreadable, oversized or malformed file is an
/// InputError located at `where` (the `body` token that names it).
MeshFile ReadMeshFile(const std::string& path, const SourceLocation& where);

/// The defining points of a shape, which `N` / `B:N` point references index: box corners in the
/// original's order, prism vertices, sphere centre, cylinder/line end points, segment points, mesh
/// vertices.
std::vector<Eigen::Vector3d> DefiningPoints(const Shape& shape);

}  // namespace cuik::world
