// Reader of `.world` files (FORMATS.md §2.1-2.4) into a World: sections in any order and
// repeated, constants and PARAMETER(NAME), links with their shapes, every joint type (legs add
// their bar link and end joints), obstacles, collision directives, includes with prefixes, and
// the extra equations file. Links that no joint reaches from the ground get a free joint.
//
// Files named by a world (includes, meshes, the equations file) are looked up relative to the
// world file that names them, then relative to the top-level world (the original's rule).
// Every error is a cuik::InputError at file:line:column.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "param/params.h"
#include "world/world.h"

namespace cuik::world {

/// Largest `.world` file read (bytes).
inline constexpr uint64_t kMaxWorldFileBytes = 16ull << 20;
/// Deepest nesting of `[INCLUDE]`s.
inline constexpr int kMaxIncludeDepth = 16;
/// Most files included in one world, counting repeats.
inline constexpr int kMaxIncludes = 1000;
/// Most links (including leg links), obstacles and joints in one world.
inline constexpr int kMaxLinks = 2000;
inline constexpr int kMaxObstacles = 2000;
inline constexpr int kMaxJoints = 10000;
/// Most shapes in one world, and most points in one `segments` shape.
inline constexpr int kMaxShapes = 100000;
inline constexpr int kMaxSegmentPoints = 100000;
/// Tolerance on the cosine between a reference vector and its rotation axis.
inline constexpr double kPerpendicularTolerance = 1e-6;

/// Parses world text; `file` names it in error locations and anchors relative paths.
World ParseWorld(std::string_view text, const std::string& file, const Params& params);

/// Reads the `.world` file at path (a missing or oversized file is an InputError).
World ReadWorldFile(const std::string& path, const Params& params);

}  // namespace cuik::world
