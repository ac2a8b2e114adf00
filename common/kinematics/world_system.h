// The equation system of a world in the representation its parameters ask for, with the user's
// `[EQUATIONS]` file merged in: what `cuik equations` writes and `cuik solve robot.world` solves.
#pragma once

#include <optional>
#include <string>

#include "kinematics/mechanism.h"
#include "kinematics/scalar_formulation.h"
#include "param/params.h"
#include "system/system.h"

namespace cuik::kinematics {

/// A generated system and, for scalar representations, the map back to configurations.
struct GeneratedSystem {
  Representation representation = Representation::kLinks;  ///< used to generate
  std::optional<ScalarFormulation> scalar;  ///< LINKS/FLINKS: variable layout
  System system;  ///< the whole system (generated + `[EQUATIONS]` file)
};

/// The representation `solve` uses: the parameter's unless it is JOINTS or QLINKS, which the
/// branch-and-prune solver cannot use (matrix equations) or Cuik does not generate: then FLINKS,
/// which solves far faster than LINKS (docs/design-notes.md).
Representation SolvableRepresentation(Representation requested);

/// Generates the system of mechanism in representation (QLINKS is refused with
/// std::invalid_argument) and merges the world's `[EQUATIONS]` file, whose errors are InputErrors
/// located in that file.
GeneratedSystem GenerateSystem(const Mechanism& mechanism, Representation representation,
                               const Params& params);

/// The system as `.cuik` text, with a comment saying where it came from.
std::string GeneratedCuikText(const GeneratedSystem& generated);

}  // namespace cuik::kinematics
