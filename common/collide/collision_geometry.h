// One body part in FCL form, in its own frame (FCL's conventions: spheres, boxes and cylinders are
// centred on the origin, cylinders along Z). Built once per world and never modified afterwards,
// so any number of threads may query it at once; shape_geometry.h places it in a link.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "collide/aabb.h"
#include "collide/solid_mesh.h"

namespace fcl {
template <typename S>
class CollisionGeometry;
}  // namespace fcl

namespace cuik::collide {

/// An immutable FCL geometry with what the broad and narrow phases need around it.
class CollisionGeometry {
 public:
  /// A sphere of radius > 0 centred on the origin.
  static CollisionGeometry Sphere(double radius);
  /// A box of the given full sizes (each >= 0) centred on the origin.
  static CollisionGeometry Box(const Eigen::Vector3d& size);
  /// A cylinder of radius > 0 and length > 0 along Z, centred on the origin.
  static CollisionGeometry Cylinder(double radius, double length);
  /// The convex hull of vertices, given with its faces (each a list of vertex indices).
  static CollisionGeometry Convex(std::vector<Eigen::Vector3d> vertices,
                                  const std::vector<std::vector<int>>& faces);
  /// A triangle mesh (indices must be valid). Only its surface is known to FCL; when closed, its
  /// inside is added by the narrow phase.
  static CollisionGeometry Mesh(std::vector<Eigen::Vector3d> vertices,
                                std::vector<std::array<int, 3>> triangles);

  /// The FCL geometry (shared ownership; immutable).
  const fcl::CollisionGeometry<double>& fcl() const { return *fcl_; }
  /// The mesh as a solid for triangle meshes; nullptr for primitives, whose insides FCL handles.
  const SolidMesh* solid() const { return solid_.get(); }
  /// Points of the body such that, if it overlaps another body without the surfaces meeting,
  /// one of them is inside the other body (centre of a primitive, one vertex per mesh piece).
  const std::vector<Eigen::Vector3d>& inner_points() const { return inner_points_; }
  /// Bounding box in the geometry's own frame.
  const Aabb& box() const { return box_; }
  /// Number of triangles FCL tests (0 for primitives).
  int triangle_count() const { return triangle_count_; }

 private:
  CollisionGeometry() = default;

  std::shared_ptr<const fcl::CollisionGeometry<double>> fcl_;
  std::shared_ptr<const SolidMesh> solid_;
  std::vector<Eigen::Vector3d> inner_points_;
  Aabb box_;
  int triangle_count_ = 0;
};

}  // namespace cuik::collide
