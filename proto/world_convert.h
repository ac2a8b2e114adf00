// The world geometry of cuik/v1/jobs.proto (WorldGeometry) and the files common/worldgeo reads a
// world from. A submitted geometry is untrusted input: every reader checks hashes and sizes.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "cuik/v1/jobs.pb.h"
#include "worldgeo/world_collision_test.h"

namespace cuik {

/// The geometry of a world's files, with their bytes (what a client submits).
v1::WorldGeometry ToProto(const std::string& world_path, const worldgeo::WorldFiles& files);
/// Bytes of the files, as their sizes say.
uint64_t GeometryBytes(const v1::WorldGeometry& geometry);
/// Checks a submitted geometry: the world is one of the files, no path twice, every file's bytes
/// present with its size and SHA-256. Throws std::invalid_argument naming the bad file.
void CheckSubmittedGeometry(const v1::WorldGeometry& geometry);
/// The geometry without the bytes (what is stored in the job's Problem and sent to workers).
v1::WorldGeometry WithoutContent(const v1::WorldGeometry& geometry);
/// The files of geometry, each file's bytes from bytes_of(sha256) (which may throw). Throws
/// std::runtime_error when bytes do not have the file's hash or size.
worldgeo::WorldFiles FilesOf(const v1::WorldGeometry& geometry,
                             const std::function<std::string(const std::string& sha256)>& bytes_of);

}  // namespace cuik
