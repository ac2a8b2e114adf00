// The collision geometry a client ships with an atlas or planning job of a world whose
// collisions are checked: the `.world` and every file it reads, content-addressed
// (proto/world_convert.h), so that the coordinator and workers check the same collisions.
#pragma once

#include <optional>

#include "client/atlas_problem.h"
#include "cuik/v1/jobs.pb.h"

namespace cuik {

/// The geometry of p's world when p checks collisions (p.collisions set); nullopt otherwise.
/// Throws InputError when a file cannot be read again.
std::optional<v1::WorldGeometry> ShippedGeometry(const AtlasProblem& p);

}  // namespace cuik
