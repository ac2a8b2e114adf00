// From a world::Shape (FORMATS.md §2 conventions: corner boxes, two-point cylinders, extruded
// prisms, polygon meshes) to a CollisionGeometry and where it sits in its link's frame.
#pragma once

#include <map>
#include <memory>

#include <Eigen/Geometry>

#include "collide/aabb.h"
#include "collide/collision_geometry.h"
#include "world/world.h"

namespace cuik::collide {

/// A geometry placed in the frame of its link (or of the world, for an obstacle).
struct PlacedGeometry {
  std::shared_ptr<const CollisionGeometry> geometry;            ///< shared, immutable
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();     ///< geometry frame -> link frame
  Aabb box;                                                     ///< bounding box, link frame
  int shape = 0;  ///< index into Link::shapes (0 for an obstacle's single shape)
};

/// Geometries already built for meshes, so that shapes sharing a Mesh share one BVH.
using MeshGeometryCache = std::map<const world::Mesh*, std::shared_ptr<const CollisionGeometry>>;

/// The geometry of a shape for which Shape::Collides() holds. Polygon faces are split into
/// triangles by a fan from their first vertex (exact for convex faces, as in the original CUIK).
/// Throws InputError at shape.where for shapes that bound nothing sensible: non-positive radius,
/// a cylinder of zero length, a prism on collinear points or of zero height, a mesh without faces,
/// a face with fewer than 3 vertices or an index out of range, non-finite numbers.
PlacedGeometry MakeShapeGeometry(const world::Shape& shape, int shape_index,
                                 MeshGeometryCache* cache);

}  // namespace cuik::collide
