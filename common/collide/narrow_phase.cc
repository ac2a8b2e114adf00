#include "collide/narrow_phase.h"

#include <algorithm>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

namespace cuik::collide {
namespace {

// True when a point of inner (at pose_inner) lies inside the closed mesh outer (at pose_outer).
// Only needed once FCL has found the surfaces apart: then either the solids are disjoint or one
// holds a whole piece of the other, and that piece's point decides.
bool HoldsPointOf(const CollisionGeometry& outer, const Eigen::Isometry3d& pose_outer,
                  const CollisionGeometry& inner, const Eigen::Isometry3d& pose_inner) {
  const SolidMesh* solid = outer.solid();
  if (solid == nullptr || !solid->closed()) return false;
  const Eigen::Isometry3d inner_to_outer = pose_outer.inverse() * pose_inner;
  for (const Eigen::Vector3d& p : inner.inner_points())
    if (solid->Contains(inner_to_outer * p)) return true;
  return false;
}

}  // namespace

bool GeometriesCollide(const CollisionGeometry& a, const Eigen::Isometry3d& pose_a,
                       const CollisionGeometry& b, const Eigen::Isometry3d& pose_b) {
  // One contact is enough for a yes/no answer; FCL stops at the first.
  const fcl::CollisionRequestd request(1, false);
  fcl::CollisionResultd result;
  if (fcl::collide(&a.fcl(), pose_a, &b.fcl(), pose_b, request, result) > 0) return true;
  return HoldsPointOf(a, pose_a, b, pose_b) || HoldsPointOf(b, pose_b, a, pose_a);
}

double GeometryDistance(const CollisionGeometry& a, const Eigen::Isometry3d& pose_a,
                        const CollisionGeometry& b, const Eigen::Isometry3d& pose_b) {
  const fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  const double distance = fcl::distance(&a.fcl(), pose_a, &b.fcl(), pose_b, request, result);
  return std::max(distance, 0.0);
}

}  // namespace cuik::collide
