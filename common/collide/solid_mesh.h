// A triangle mesh seen as a solid. FCL's mesh narrow phase only intersects triangles, so a body
// wholly inside a closed mesh touches none of them and FCL calls the pair free; collide/ fills
// that gap with the inside test here (narrow_phase.h says when it runs).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "collide/aabb.h"

namespace cuik::collide {

/// Topology and inside test of a triangle mesh. Immutable once built; safe to share between
/// threads.
class SolidMesh {
 public:
  /// Analyses the mesh (indices must be valid). Vertices with equal coordinates count as one point,
  /// so triangle soups (STL) that repeat vertices are still recognised as closed.
  SolidMesh(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles);

  /// True when every edge is crossed once in each direction: the mesh bounds a volume and is
  /// consistently oriented (the inside test is meaningful).
  bool closed() const { return closed_; }

  /// True when p lies inside the closed mesh: winding number > 1/2 with faces counter-clockwise
  /// seen from outside (world::Mesh's convention). An inward-facing mesh (winding -1 inside) and
  /// an open mesh hold nothing, so a hollow enclosure can be written with its faces turned
  /// inwards. Points on the surface may go either way. Cost: one solid angle per triangle.
  bool Contains(const Eigen::Vector3d& p) const;

  /// One vertex of each connected piece of the surface: if this mesh overlaps a solid and no
  /// triangle meets the solid's surface, a piece lies wholly inside it, and so does its point.
  const std::vector<Eigen::Vector3d>& piece_points() const { return piece_points_; }

  /// Bounding box of the vertices.
  const Aabb& box() const { return box_; }

 private:
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  bool closed_ = false;
  std::vector<Eigen::Vector3d> piece_points_;
  Aabb box_;
};

}  // namespace cuik::collide
