// JobManager's world geometry: a world's files arrive with an atlas or planning job
// (Problem.world, with their bytes), are checked, rebuilt into the world's collision test and
// kept by hash for workers to fetch once (GetWorldFile). The problem the job keeps, stores and
// serves lists the files by hash without their bytes; the bytes are stored beside the job
// (JobStore::PutFiles) in the transaction that creates it, so a restarted coordinator has them.
#include <spdlog/spdlog.h>

#include "diag/diagnostic.h"
#include "proto/convert.h"
#include "proto/world_convert.h"
#include "server/job_manager.h"
#include "server/managed_job.h"

namespace cuik {
namespace {

using Code = ServiceError::Code;

std::unique_ptr<worldgeo::WorldCollisionTest> BuildTest(const v1::Problem& problem, const worldgeo::WorldFiles& files) {
  return std::make_unique<worldgeo::WorldCollisionTest>(problem.world().world_path(), files,
                                                        ParamsFromTexts(TextsFromProto(problem)), problem.cuik_text(),
                                                        problem.world().keep_joints());
}

}  // namespace

void JobManager::AttachWorld(Job& job) {
  if (!job.problem.has_world()) return;
  const v1::WorldGeometry& g = job.problem.world();
  worldgeo::WorldFiles files;
  try {
    CheckSubmittedGeometry(g);
    for (const v1::WorldFile& f : g.files()) files[f.path()] = f.content();
    job.collisions = BuildTest(job.problem, files);
  } catch (const std::exception& e) {  // bad files (invalid_argument), or a world that does not read (InputError)
    throw ServiceError(Code::kInvalidArgument, std::string("world geometry: ") + e.what());
  }
  for (const v1::WorldFile& f : g.files()) job.world_files[f.sha256()] = f.content();
  *job.problem.mutable_world() = WithoutContent(g);
}

void JobManager::RestoreWorld(Job& job, const std::map<std::string, std::string>& files) {
  const worldgeo::WorldFiles by_path = FilesOf(job.problem.world(), [&](const std::string& sha256) {
    auto it = files.find(sha256);
    if (it == files.end()) throw std::runtime_error("world file " + sha256 + " is not in the store");
    return it->second;
  });
  job.collisions = BuildTest(job.problem, by_path);
  job.world_files = files;
}

std::string JobManager::WorldFileByHash(const std::string& sha256) {
  std::lock_guard lock(mutex_);
  for (const auto& [id, job] : jobs_) {
    auto it = job->world_files.find(sha256);
    if (it != job->world_files.end()) return it->second;
  }
  throw ServiceError(Code::kNotFound, "no world file with hash " + sha256);
}

}  // namespace cuik
