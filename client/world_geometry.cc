#include "client/world_geometry.h"

#include "proto/world_convert.h"

namespace cuik {

std::optional<v1::WorldGeometry> ShippedGeometry(const AtlasProblem& p) {
  if (!p.collisions || !p.loaded.world) return std::nullopt;
  // The path and parameters ReadProblemTexts read the world with, so that the coordinator
  // regenerates the same `.cuik` text from the same files.
  const std::string world_path = p.loaded.base + ".world";
  return ToProto(world_path, worldgeo::ReadWorldFiles(world_path, ParamsFromTexts(p.loaded.texts)));
}

}  // namespace cuik
