// Dummification (ALGORITHMS.md §6.1 step 3, DUMMIFY in FORMATS.md §3): in the quadratic equations
// a level does not keep, every monomial x^2 / x*y becomes a DUMMY variable dummy_x_2 / dummy_x_y
// (shared by all equations) tied to it by one DUMMY equation x^2 - d = 0 / x*y - d = 0.
#pragma once

#include <vector>

#include "system/system.h"

namespace cuik {

/// True when DUMMIFY level `level` leaves eq as it is: level 0; dummy, non-polynomial,
/// single-monomial equations and those of degree other than 2; linear, parabola and saddle always;
/// circle, sphere and bilinear monomial at levels 1 and 3; inequalities at levels 3 and 4.
bool KeptByDummify(const Equation& eq, int level);

/// Rewrites system in place; new dummy variables are appended after the existing ones. Returns,
/// for each new dummy (in order), the power product it stands for.
std::vector<std::vector<Factor>> Dummify(System& system, int level);

}  // namespace cuik
