// A problem given as a `.world` file: the world read, its mechanism and the equations generated
// from it, kept beside the `.cuik` texts so that solutions can be turned back into joint values.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "kinematics/mechanism.h"
#include "kinematics/world_system.h"
#include "param/params.h"
#include "world/world.h"

namespace cuik {

/// A world and what was derived from it. Not copyable (the mechanism borrows the world).
struct WorldProblem {
  world::World world;                                ///< as read
  std::unique_ptr<kinematics::Mechanism> mechanism;  ///< borrows world
  kinematics::GeneratedSystem generated;             ///< equations in `representation`

  /// `.joints` values of a point of the generated system (a solution's box centre).
  std::vector<double> JointsOfPoint(const std::vector<double>& point) const;
};

/// True when path names a `.world` file, or names `base` with no `base.cuik` but a `base.world`.
bool IsWorldProblem(const std::string& path);
/// Reads the world at path and generates its equations in representation. Throws InputError
/// on bad input (located in the world file or its `[EQUATIONS]` file).
std::shared_ptr<const WorldProblem> LoadWorldProblem(const std::string& path, const Params& params,
                                                     Representation representation);

}  // namespace cuik
