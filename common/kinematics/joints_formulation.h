// Equations of a mechanism in the JOINTS representation (FORMATS.md §2.5): one variable per
// degree of freedom, in `.joints` order, and one matrix equation per loop — the product of the
// joint transforms around the loop equals the identity. Used by the atlas and planners; `solve`
// refuses matrix equations.
#pragma once

#include "kinematics/mechanism.h"
#include "system/system.h"

namespace cuik::kinematics {

/// Generates the JOINTS system of mechanism. Variable i is `.joints` value i.
System FormulateJoints(const Mechanism& mechanism);

/// The matrix factors of joint j's transform from A to B (see joint_geometry.h), with its
/// variables starting at first_var and the length variables of A and B (or -1).
std::vector<MatrixFactor> JointTransformFactors(const Mechanism& mechanism, int j, int first_var,
                                                int length_var_a, int length_var_b);

}  // namespace cuik::kinematics
