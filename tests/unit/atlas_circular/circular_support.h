// Shared by the circular-coordinate tests: loading a world in a representation, building its
// atlas from joint values, and closed-form configurations of the five-bar and the four-bar
// examples (joint values in (-pi, pi], for any input angles).
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "atlas/atlas_builder.h"
#include "atlas/topology.h"
#include "client/atlas_problem.h"

namespace cuik::circular {

inline const std::string kExamples = std::string(CUIK_SOURCE_DIR) + "/examples/";

inline ProblemRequest Request(const std::string& world, const std::string& representation) {
  ProblemRequest r;
  r.problem = kExamples + world;
  r.overrides = {"REPRESENTATION=" + representation};
  return r;
}

inline std::unique_ptr<AtlasProblem> Load(const std::string& world, const std::string& representation) {
  return LoadAtlasProblem(Request(world, representation), /*with_collisions=*/false);
}

inline std::vector<double> Std(const Eigen::VectorXd& x) { return {x.data(), x.data() + x.size()}; }

/// An atlas and the problem it was built for.
struct Built {
  std::unique_ptr<AtlasProblem> p;  ///< owns the equations the atlas refers to
  int k = 0;                        ///< manifold dimension
  atlas::AtlasBuild build;          ///< the charts
};

/// The simplified point of p for joint values q.
inline Eigen::VectorXd PointOf(const AtlasProblem& p, const std::vector<double>& q) {
  return p.SimplifiedStart(p.PointOfJoints(q), "joints");
}

/// The atlas of p from the configuration of joint values q.
inline Built BuildFrom(std::unique_ptr<AtlasProblem> p, const std::vector<double>& q) {
  const Eigen::VectorXd start = PointOf(*p, q);
  atlas::AtlasOptions o = p->options;
  o.chart.k = atlas::ManifoldDimensionAt(*p->equations, start, o.chart.epsilon);
  atlas::AtlasBuild build = atlas::BuildAtlas(*p->equations, start, o);
  return Built{std::move(p), o.chart.k, std::move(build)};
}

/// The joint values (.joints order) of a simplified point of either formulation.
inline std::vector<double> JointsOf(const AtlasProblem& p, const Eigen::VectorXd& x) {
  std::vector<double> original = p.prepared.map.ToOriginal(Std(x));
  if (!p.joints_world()) return p.loaded.world->JointsOfPoint(original);
  original.resize(static_cast<size_t>(p.loaded.world->mechanism->dofs().size));
  return original;
}

inline double Angle(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

// The point at distance r1 from p1 and r2 from p2 on the side `side` (+1: left of p1 -> p2).
inline Eigen::Vector2d Apex(const Eigen::Vector2d& p1, double r1, const Eigen::Vector2d& p2, double r2,
                            double side) {
  const Eigen::Vector2d u = p2 - p1;
  const double d = u.norm();
  const double a = (r1 * r1 - r2 * r2 + d * d) / (2 * d);
  const double h = std::sqrt(std::max(0.0, r1 * r1 - a * a));
  const Eigen::Vector2d e = u / d;
  return p1 + a * e + side * h * Eigen::Vector2d(-e.y(), e.x());
}

/// examples/fivebar: hip1, hip2, knee1, knee2, foot for hip angles a1, a2 (side: which way the
/// foot is off the knee-knee line).
inline std::vector<double> FiveBarJoints(double a1, double a2, double side) {
  const double h = 0.2, lt = 1, ls = 1.6;
  const Eigen::Vector2d k1 = Eigen::Vector2d(-h, 0) + lt * Eigen::Vector2d(std::cos(a1), std::sin(a1));
  const Eigen::Vector2d k2 = Eigen::Vector2d(h, 0) + lt * Eigen::Vector2d(std::cos(a2), std::sin(a2));
  const Eigen::Vector2d f = Apex(k1, ls, k2, ls, side);
  const double p1 = Angle(f - k1), p2 = Angle(f - k2);
  using atlas::WrapAngle;
  return {WrapAngle(a1), WrapAngle(a2), WrapAngle(p1 - a1), WrapAngle(p2 - a2), WrapAngle(p2 - p1)};
}

/// examples/fourbar (a crank-rocker): crank, coupler, rocker, ground joint values for crank angle
/// theta (side: the assembly mode).
inline std::vector<double> FourBarJoints(double theta, double side) {
  const double a = 1, b = 3.2, c = 2.4, d = 3;
  const Eigen::Vector2d tip = a * Eigen::Vector2d(std::cos(theta), std::sin(theta));
  const Eigen::Vector2d pivot(d, 0);
  const Eigen::Vector2d joint = Apex(tip, b, pivot, c, side);
  const double coupler = Angle(joint - tip), rocker = Angle(joint - pivot);
  using atlas::WrapAngle;
  return {WrapAngle(theta), WrapAngle(coupler - theta), WrapAngle(rocker - coupler), WrapAngle(-rocker)};
}

}  // namespace cuik::circular
