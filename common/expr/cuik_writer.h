// Writer of Systems as `.cuik` text (FORMATS.md §1), the inverse of ParseCuik.
#pragma once

#include <ostream>

#include "system/system.h"

namespace cuik {

/// Writes a System as valid `.cuik` text that ParseCuik reads back to an equal System
/// (numbers printed with %.17g so they round-trip exactly; sections by variable kind/role; matrix
/// equations; [SEARCH]).
///
/// Variable order is kept except that `[NON DYNAMIC VARS]` must follow every other block, so
/// non-dynamic variables (written there, read back as kSystem) move after the others when they
/// are interleaved. Equations are grouped by role in section order, keeping their order within a
/// role. Throws std::invalid_argument for what `.cuik` cannot express: names that are not
/// identifiers or are keywords, empty ranges, NaN numbers, matrix equations in COORD/DUMMY roles,
/// trigonometric factors of velocity variables.
void WriteCuik(const System& system, std::ostream& out);

}  // namespace cuik
