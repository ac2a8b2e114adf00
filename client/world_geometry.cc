#include "client/world_geometry.h"

#include "proto/world_convert.h"

namespace cuik {

std::optional<v1::WorldGeometry> ShippedGeometry(const AtlasProblem& p) {
  if (!p.collisions || !p.loaded.world) return std::nullopt;
  // The path and parameters ReadProblemTexts read the world with, so that the coordinator
  // regenerates the same `.cuik` text from the same files.
  const std::string world_path = p.loaded.base + ".world";
  // A JOINTS world keeps its representation (LoadAtlasProblem asks for it): the coordinator
  // regenerates the matrix equations and poses the links from the joint values.
  v1::WorldGeometry g =
      ToProto(world_path, worldgeo::ReadWorldFiles(world_path, ParamsFromTexts(p.loaded.texts), p.joints_world()));
  g.set_keep_joints(p.joints_world());
  return g;
}

}  // namespace cuik
