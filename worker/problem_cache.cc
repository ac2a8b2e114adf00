#include "worker/problem_cache.h"

#include "proto/convert.h"
#include "proto/world_convert.h"

namespace cuik {
namespace {

// World files kept at most (bytes); beyond it the file cache starts over.
constexpr uint64_t kMaxFileBytes = uint64_t{256} << 20;

}  // namespace

std::shared_ptr<const CachedProblem> MakeCachedProblem(
    const v1::Problem& problem, const std::function<std::string(const std::string& sha256)>& bytes_of) {
  auto cached = std::make_shared<CachedProblem>();
  cached->ready = ReadyFromTexts(TextsFromProto(problem));
  cached->seed = problem.seed();
  if (problem.has_world()) {
    if (!bytes_of) throw std::runtime_error("the problem ships a world but this worker cannot fetch its files");
    const worldgeo::WorldFiles files = FilesOf(problem.world(), bytes_of);
    cached->collisions = std::make_shared<const worldgeo::WorldCollisionTest>(
        problem.world().world_path(), files, ParamsFromTexts(TextsFromProto(problem)), problem.cuik_text(),
        problem.world().keep_joints());
    cached->valid = cached->collisions->Filter(cached->ready.prepared.map);
  }
  return cached;
}

std::string ProblemCache::File(const std::string& sha256) {
  {
    std::lock_guard lock(mutex_);
    auto it = files_.find(sha256);
    if (it != files_.end()) return it->second;
  }
  if (!fetch_file_) throw std::runtime_error("no way to fetch world file " + sha256);
  std::string bytes = fetch_file_(sha256);
  ++files_fetched_;
  std::lock_guard lock(mutex_);
  if (file_bytes_ + bytes.size() > kMaxFileBytes) {
    files_.clear();
    file_bytes_ = 0;
  }
  // Kept only when it has its hash, so that a corrupted transfer is fetched again.
  if (worldgeo::Sha256Hex(bytes) == sha256 && files_.emplace(sha256, bytes).second) file_bytes_ += bytes.size();
  return bytes;
}

std::shared_ptr<const CachedProblem> ProblemCache::Get(const std::string& hash) {
  {
    std::lock_guard lock(mutex_);
    auto it = entries_.find(hash);
    if (it != entries_.end()) {
      it->second.second = ++tick_;
      return it->second.first;
    }
  }
  const v1::Problem problem = fetch_(hash);
  std::shared_ptr<const CachedProblem> ready =
      MakeCachedProblem(problem, [this](const std::string& sha256) { return File(sha256); });
  std::lock_guard lock(mutex_);
  if (entries_.size() >= capacity_) {
    auto oldest = entries_.begin();
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (it->second.second < oldest->second.second) oldest = it;
    entries_.erase(oldest);
  }
  entries_[hash] = {ready, ++tick_};
  return ready;
}

}  // namespace cuik
