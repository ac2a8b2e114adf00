// Substitution of variables fixed by their range or by simple equalities (ALGORITHMS.md §6.1
// step 2, SIMPLIFICATION_LEVEL in FORMATS.md §3):
//   level >= 1: x in [c,c];  a*x = b;  a*x^n = 0
//   level >= 2: a*x + b*y = c when x = c/a - (b/a)*y is exact in doubles (x + a*y = b after an
//               exact scaling)
//   level 3:    any a*x + b*y = c
// Non-polynomial systems (sin/cos/tan/exp/pwp factors or matrix equations) are capped at level 2,
// and a variable inside a function is only replaced by a constant or by +-y (tan/sin/cos) or y.
// Variables of matrix equations are never eliminated: their factors keep variable indices only, and
// folding constants into Tr/Tv arguments is the parser's job. Circular variables are only
// replaced by constants (their wrap-around would not survive an affine change).
#pragma once

#include "prepare/workspace.h"

namespace cuik {

/// Substitutes until no allowed substitution is left (or the system is found inconsistent).
/// Sources are polynomial equalities of role SYSTEM, COORD or DUMMY; every other equation (and
/// the objective) is rewritten. Non-system variables are eliminated first.
void Simplify(Workspace& ws, int level);

/// The level actually applied: level capped at 2 for non-polynomial systems, within 0..3.
int EffectiveLevel(const System& system, int level);

}  // namespace cuik
