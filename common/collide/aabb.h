// Axis-aligned bounding boxes for the broad phase of collide/: cheap to move into the world frame
// and to test against each other, so most pairs are rejected before FCL is called.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cuik::collide {

/// An axis-aligned box as centre and half extents (both in the frame it is expressed in).
struct Aabb {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< box centre
  Eigen::Vector3d half = Eigen::Vector3d::Zero();    ///< half extents, all >= 0

  /// The smallest box holding all of points (at least one point).
  template <typename Points>
  static Aabb Around(const Points& points) {
    Eigen::Vector3d lo = points.front(), hi = points.front();
    for (const Eigen::Vector3d& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    return FromCorners(lo, hi);
  }

  /// The box between the corners lo <= hi.
  static Aabb FromCorners(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    return {(lo + hi) / 2, (hi - lo) / 2};
  }

  /// Lowest corner.
  Eigen::Vector3d Min() const { return center - half; }
  /// Highest corner.
  Eigen::Vector3d Max() const { return center + half; }

  /// The axis-aligned box, in the target frame, around this box moved by pose (conservative: a
  /// rotated box's box, so up to sqrt(3) times wider).
  Aabb Transformed(const Eigen::Isometry3d& pose) const {
    return {pose * center, pose.linear().cwiseAbs() * half};
  }

  /// The smallest box holding this one and other.
  Aabb Union(const Aabb& other) const {
    return FromCorners(Min().cwiseMin(other.Min()), Max().cwiseMax(other.Max()));
  }

  /// True when the two closed boxes share a point.
  bool Overlaps(const Aabb& other) const {
    return ((center - other.center).cwiseAbs().array() <= (half + other.half).array()).all();
  }

  /// Euclidean distance between the two boxes (0 when they overlap): a lower bound on the distance
  /// between anything they hold.
  double DistanceTo(const Aabb& other) const {
    const Eigen::Vector3d gap =
        ((center - other.center).cwiseAbs() - half - other.half).cwiseMax(0.0);
    return gap.norm();
  }

  /// True when p lies in the closed box.
  bool Contains(const Eigen::Vector3d& p) const {
    return ((p - center).cwiseAbs().array() <= half.array()).all();
  }
};

}  // namespace cuik::collide
