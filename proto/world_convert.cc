#include "proto/world_convert.h"

#include <set>
#include <stdexcept>

namespace cuik {

v1::WorldGeometry ToProto(const std::string& world_path, const worldgeo::WorldFiles& files) {
  v1::WorldGeometry g;
  g.set_world_path(world_path);
  for (const auto& [path, bytes] : files) {
    v1::WorldFile* f = g.add_files();
    f->set_path(path);
    f->set_sha256(worldgeo::Sha256Hex(bytes));
    f->set_size(bytes.size());
    f->set_content(bytes);
  }
  return g;
}

uint64_t GeometryBytes(const v1::WorldGeometry& geometry) {
  uint64_t total = 0;
  for (const v1::WorldFile& f : geometry.files()) total += f.size();
  return total;
}

void CheckSubmittedGeometry(const v1::WorldGeometry& geometry) {
  std::set<std::string> paths;
  for (const v1::WorldFile& f : geometry.files()) {
    if (!paths.insert(f.path()).second) throw std::invalid_argument("world file '" + f.path() + "' given twice");
    if (f.content().size() != f.size())
      throw std::invalid_argument("world file '" + f.path() + "' has " + std::to_string(f.content().size()) +
                                  " bytes, not the " + std::to_string(f.size()) + " its size says");
    if (worldgeo::Sha256Hex(f.content()) != f.sha256())
      throw std::invalid_argument("world file '" + f.path() + "': its bytes do not have the SHA-256 " + f.sha256());
  }
  if (!paths.count(geometry.world_path()))
    throw std::invalid_argument("the world file '" + geometry.world_path() + "' is not among the shipped files");
}

v1::WorldGeometry WithoutContent(const v1::WorldGeometry& geometry) {
  v1::WorldGeometry g = geometry;
  for (v1::WorldFile& f : *g.mutable_files()) f.clear_content();
  return g;
}

worldgeo::WorldFiles FilesOf(const v1::WorldGeometry& geometry,
                             const std::function<std::string(const std::string& sha256)>& bytes_of) {
  worldgeo::WorldFiles files;
  for (const v1::WorldFile& f : geometry.files()) {
    std::string bytes = bytes_of(f.sha256());
    if (bytes.size() != f.size() || worldgeo::Sha256Hex(bytes) != f.sha256())
      throw std::runtime_error("world file '" + f.path() + "': the bytes received do not have its hash " +
                               f.sha256());
    files[f.path()] = std::move(bytes);
  }
  return files;
}

}  // namespace cuik
