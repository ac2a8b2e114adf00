// The exact test between two placed geometries: FCL's free functions (geometry + transform, no
// CollisionObject, so nothing shared is written), plus the inside test FCL lacks for meshes.
//
// What counts as a collision: the two closed solids share a point. Touching surfaces (distance 0)
// collide; FCL decides them with its own arithmetic, exact up to rounding for sphere, box and
// triangle pairs and up to its GJK tolerance (1e-6 in the world's length unit) for pairs that
// go through GJK (cylinders, prisms). A body wholly inside a closed, outward-facing mesh
// collides with it; open and inward-facing meshes are surfaces only (solid_mesh.h).
#pragma once

#include <Eigen/Geometry>

#include "collide/collision_geometry.h"

namespace cuik::collide {

/// True when geometry a at pose_a and b at pose_b (world frame, geometry frames) collide.
/// Thread-safe: reads a and b only.
bool GeometriesCollide(const CollisionGeometry& a, const Eigen::Isometry3d& pose_a,
                       const CollisionGeometry& b, const Eigen::Isometry3d& pose_b);

/// Distance between the surfaces of two geometries that do not collide (>= 0; FCL's exact
/// distance for meshes, GJK to 1e-6 otherwise). Thread-safe.
double GeometryDistance(const CollisionGeometry& a, const Eigen::Isometry3d& pose_a,
                        const CollisionGeometry& b, const Eigen::Isometry3d& pose_b);

}  // namespace cuik::collide
