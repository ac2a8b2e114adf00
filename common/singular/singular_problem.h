// The systems behind `cuik workspace` and `cuik singularities`: a world's singularity equations
// with the coordinates of interest, reduced to independent rows and coordinates, extended with
// the Lagrange equations (add_jacobian.h).
#pragma once

#include <string>
#include <vector>

#include "singular/add_jacobian.h"
#include "singular/singular_equations.h"

namespace cuik::singular {

/// A singular-set problem ready to solve.
struct SingularProblem {
  SingularSystem base;             ///< singularity equations with the coordinate variables
  JacobianExtension extension;     ///< base plus multipliers and Lagrange equations
  std::vector<int> coordinates;    ///< variables the result is reported on (all asked ones)
  std::vector<std::string> notes;  ///< what was left out and why (for comments and messages)
};

/// Which singularity set: forward (inputs kept: the outputs and passive variables lose
/// determinacy) or inverse (outputs kept: the outputs lose a direction of motion).
enum class SingularityKind { kForward, kInverse };

/// The workspace boundary (and interior barriers) of the point `point` of link: keeps its
/// position coordinates that vary independently (z is left out for planar motions).
SingularProblem WorkspaceProblem(const kinematics::Mechanism& mechanism, const Params& params,
                                 const std::string& link, const Eigen::Vector3d& point,
                                 uint64_t seed = 1);

/// The forward or inverse singularity locus for inputs and outputs (CoordinateSpec texts),
/// reported on inputs then outputs.
SingularProblem SingularityProblem(const kinematics::Mechanism& mechanism, const Params& params,
                                   const std::vector<std::string>& inputs,
                                   const std::vector<std::string>& outputs, SingularityKind kind,
                                   uint64_t seed = 1);

/// The `%` comment lines of notes, for the head of a written `.cuik`.
std::string NotesAsComments(const std::vector<std::string>& notes);

}  // namespace cuik::singular
