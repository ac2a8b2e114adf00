#include "collide/collision_geometry.h"

#include <utility>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

namespace cuik::collide {
namespace {

// FCL's [count, i0, i1, ...] face list.
std::vector<int> FlattenFaces(const std::vector<std::vector<int>>& faces) {
  std::vector<int> flat;
  for (const auto& face : faces) {
    flat.push_back(static_cast<int>(face.size()));
    flat.insert(flat.end(), face.begin(), face.end());
  }
  return flat;
}

// OBBRSS: oriented boxes test overlap quickly and swept spheres bound distance, and FCL uses
// both without copying the model per query (it would for plain AABB trees).
std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> BuildBvh(
    const std::vector<Eigen::Vector3d>& vertices,
    const std::vector<std::array<int, 3>>& triangles) {
  std::vector<fcl::Triangle> fcl_triangles;
  fcl_triangles.reserve(triangles.size());
  for (const auto& t : triangles) fcl_triangles.emplace_back(t[0], t[1], t[2]);
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  model->beginModel(static_cast<int>(fcl_triangles.size()), static_cast<int>(vertices.size()));
  model->addSubModel(vertices, fcl_triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

}  // namespace

CollisionGeometry CollisionGeometry::Sphere(double radius) {
  CollisionGeometry g;
  g.fcl_ = std::make_shared<fcl::Sphered>(radius);
  g.inner_points_ = {Eigen::Vector3d::Zero()};
  g.box_ = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(radius)};
  return g;
}

CollisionGeometry CollisionGeometry::Box(const Eigen::Vector3d& size) {
  CollisionGeometry g;
  g.fcl_ = std::make_shared<fcl::Boxd>(size);
  g.inner_points_ = {Eigen::Vector3d::Zero()};
  g.box_ = {Eigen::Vector3d::Zero(), size / 2};
  return g;
}

CollisionGeometry CollisionGeometry::Cylinder(double radius, double length) {
  CollisionGeometry g;
  g.fcl_ = std::make_shared<fcl::Cylinderd>(radius, length);
  g.inner_points_ = {Eigen::Vector3d::Zero()};
  g.box_ = {Eigen::Vector3d::Zero(), Eigen::Vector3d(radius, radius, length / 2)};
  return g;
}

CollisionGeometry CollisionGeometry::Convex(std::vector<Eigen::Vector3d> vertices,
                                            const std::vector<std::vector<int>>& faces) {
  CollisionGeometry g;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : vertices) mean += v;
  g.inner_points_ = {mean / static_cast<double>(vertices.size())};
  g.box_ = Aabb::Around(vertices);
  g.fcl_ = std::make_shared<fcl::Convexd>(
      std::make_shared<const std::vector<Eigen::Vector3d>>(std::move(vertices)),
      static_cast<int>(faces.size()), std::make_shared<const std::vector<int>>(FlattenFaces(faces)));
  return g;
}

CollisionGeometry CollisionGeometry::Mesh(std::vector<Eigen::Vector3d> vertices,
                                          std::vector<std::array<int, 3>> triangles) {
  CollisionGeometry g;
  g.fcl_ = BuildBvh(vertices, triangles);
  g.triangle_count_ = static_cast<int>(triangles.size());
  auto solid = std::make_shared<const SolidMesh>(std::move(vertices), std::move(triangles));
  g.inner_points_ = solid->piece_points();
  g.box_ = solid->box();
  g.solid_ = std::move(solid);
  return g;
}

}  // namespace cuik::collide
