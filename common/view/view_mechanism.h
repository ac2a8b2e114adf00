// The mechanism of `cuik view` as JSON for the page: the shapes of a world's links and obstacles
// (once) and the pose of every link in each frame (computed here with the kinematics library, so
// the page only multiplies matrices).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinematics/mechanism.h"
#include "kinematics/scalar_formulation.h"
#include "world/world.h"

namespace cuik::view {

/// `{links: [{name, shapes}], obstacles: [shape]}`: the drawn shapes (hidden ones are left out)
/// with their colours, in their link's (or the world's) frame. A shape is `{kind, color,
/// granularity, points, radius, height}`, meshes `{kind: "mesh", vertices, faces}`.
nlohmann::json MechanismShapes(const world::World& world);

/// One frame: per link, the 3x4 matrix [R t] row by row that maps the link's shape coordinates
/// to the world. For links whose X coordinates are fractions of their length (kDeformX,
/// kConnection; world.h) the first column is scaled by the current length, so their shapes
/// stretch with them (radii across X included: spheres on such links become ellipsoids).
nlohmann::json FramePoses(const world::World& world, const kinematics::Poses& poses,
                          const std::vector<double>& lengths);

/// The point of formulation's system (every variable) with the given named values; variables
/// not named are 0. Throws InputError (at file) when a system variable is not named.
std::vector<double> PointFromNamedValues(const kinematics::ScalarFormulation& formulation,
                                         const std::vector<std::string>& names,
                                         const std::vector<double>& values,
                                         const std::string& file);

/// The point of formulation's system whose system variables, in declaration order, are sample
/// (a `.links` sample, a step of a `_path.sol`). Throws InputError (at file) on a wrong size.
std::vector<double> PointFromLinksSample(const kinematics::ScalarFormulation& formulation,
                                         const std::vector<double>& sample,
                                         const std::string& file);

/// Names of formulation's system variables in declaration order (the `.links` coordinates).
std::vector<std::string> SystemVariableNames(const kinematics::ScalarFormulation& formulation);

/// The frame of a point of formulation's system (FramePoses of its poses and lengths).
nlohmann::json FrameOfPoint(const kinematics::ScalarFormulation& formulation,
                            const kinematics::Mechanism& mechanism,
                            const std::vector<double>& point);

}  // namespace cuik::view
