// A polygon mesh made from a Scene: every cuboid becomes 8 vertices and 6 quads, every polygon
// one face, every polyline a tube (rings of vertices joined by quads). Vertices are not shared
// between primitives, so each carries its primitive's colour. The writers are in
// mesh_writers.h and glb_writer.h.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <vector>

#include "plot/scene.h"

namespace cuik::plot {

/// Vertices with colours and polygonal faces. Value type.
struct Mesh {
  std::vector<Eigen::Vector3f> positions;       ///< vertex coordinates
  std::vector<std::array<uint8_t, 4>> colours;  ///< RGBA per vertex
  std::vector<uint32_t> indices;                ///< face vertex indices, face after face
  std::vector<uint32_t> face_start = {0};  ///< face f is indices[face_start[f] .. face_start[f+1])

  /// Number of faces.
  size_t face_count() const { return face_start.size() - 1; }
  /// Number of vertices of face f.
  uint32_t face_size(size_t f) const { return face_start[f + 1] - face_start[f]; }
  /// Number of triangles after fanning every face.
  size_t triangle_count() const;
};

/// How primitives become faces.
struct MeshOptions {
  double tube_radius = 0;  ///< radius of polyline tubes (0: 0.3% of the scene's diagonal)
  int tube_sides = 6;      ///< vertices per tube ring (>= 3)
  double min_side = 0;     ///< cuboid sides are at least this (0: 0.1% of the diagonal)
};

/// The mesh of scene. Faces are oriented counter-clockwise seen from outside (cuboids, tubes).
Mesh MeshFromScene(const Scene& scene, const MeshOptions& options = {});

}  // namespace cuik::plot
