// A problem made ready for the atlas: loaded like any other (`.cuik` or `.world`), simplified
// without dummification (dummies only add ambient dimensions), compiled into ManifoldEquations,
// with the start configuration mapped into the simplified variables and, for worlds, the
// collision test of the [COLLISIONS] pairs. Shared by `cuik atlas`, its tests and benchmark.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "atlas/atlas_builder.h"
#include "atlas/manifold.h"
#include "client/problem_loader.h"
#include "collide/collision_model.h"
#include "prepare/prepare.h"

namespace cuik {

/// Everything the continuation needs from a problem. Not movable (options.valid points into it).
struct AtlasProblem {
  LoadedProblem loaded;                                 ///< texts, parameters, original system
  PreparedSystem prepared;                              ///< simplified, not dummified
  std::unique_ptr<atlas::ManifoldEquations> equations;  ///< of prepared.system
  std::unique_ptr<collide::CollisionModel> collisions;  ///< worlds with checked pairs, else null
  atlas::AtlasOptions options;  ///< from the parameters; valid = collision-free (if any)

  AtlasProblem() = default;
  AtlasProblem(const AtlasProblem&) = delete;
  AtlasProblem& operator=(const AtlasProblem&) = delete;

  /// True for a world generated in the JOINTS representation (REPRESENTATION = JOINTS): the
  /// variables are the `.joints` values and the loops are matrix equations.
  bool joints_world() const { return loaded.world && !loaded.world->generated.scalar; }
  /// Names of the simplified variables (the atlas's coordinates).
  std::vector<std::string> VariableNames() const;
  /// A point of the original system in simplified coordinates, projected to the manifold with
  /// Newton; throws InputError (located at where) when Newton does not converge. *residual gets
  /// the residual before the projection.
  Eigen::VectorXd SimplifiedStart(const std::vector<double>& original, const std::string& where,
                                  double* residual = nullptr) const;
  /// The original-system point of `.joints` values q (worlds only; for a JOINTS world, q itself,
  /// the variables of an [EQUATIONS] file beyond it at their range centres).
  std::vector<double> PointOfJoints(const std::vector<double>& q) const;
  /// The original-system point of the first sample of a start file: `.joints`/`.links` for
  /// worlds (`.joints` only for JOINTS worlds); for `.cuik` problems the values of the SYSTEM variables in declaration order (or of
  /// all variables), the others at their range centres.
  std::vector<double> StartFromFile(const std::string& file) const;
  /// The default start file: NAME.joints (worlds), then NAME.links; InputError when none exists.
  std::string DefaultStartFile() const;
};

/// Loads request for the atlas (a world whose REPRESENTATION is JOINTS keeps it); with_collisions
/// = false ignores the world's [COLLISIONS].
std::unique_ptr<AtlasProblem> LoadAtlasProblem(const ProblemRequest& request, bool with_collisions = true);

}  // namespace cuik
