// The only state a worker keeps: prepared problems by content hash, fetched from the coordinator
// once and shared by the worker's threads, and the files of their worlds by content hash.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "cuik/v1/work.grpc.pb.h"
#include "atlas/chart_expansion.h"
#include "problem/problem_texts.h"
#include "worldgeo/world_collision_test.h"

namespace cuik {

/// A problem as a worker needs it. Not movable once valid is set (it borrows ready).
struct CachedProblem {
  ReadyProblem ready;  ///< parsed and prepared
  uint64_t seed = 0;   ///< the job's random seed
  /// The world's collision test when the problem ships a world (Problem.world), else null.
  std::shared_ptr<const worldgeo::WorldCollisionTest> collisions;
  /// collisions as a filter of ready's prepared points (empty: none).
  atlas::PointFilter valid;
};

/// Builds the cached form of problem: prepares it and, when it ships a world, rebuilds the
/// world's collision test from the files bytes_of returns by SHA-256 (hashes checked). Throws on
/// bad input.
std::shared_ptr<const CachedProblem> MakeCachedProblem(
    const v1::Problem& problem, const std::function<std::string(const std::string& sha256)>& bytes_of);

/// Thread-safe cache of prepared problems.
class ProblemCache {
 public:
  /// fetch is called (outside the lock) for a hash not yet cached; it may throw.
  using Fetch = std::function<v1::Problem(const std::string& hash)>;
  /// fetch_file is called (outside the lock) for a world file's SHA-256 not yet cached; it may throw.
  using FetchFile = std::function<std::string(const std::string& sha256)>;
  /// capacity: problems kept at most (least recently used ones are dropped).
  ProblemCache(Fetch fetch, FetchFile fetch_file = {}, size_t capacity = 32)
      : fetch_(std::move(fetch)), fetch_file_(std::move(fetch_file)), capacity_(capacity) {}
  /// The prepared problem with that hash (fetching and preparing it when missing). Throws when
  /// the fetch fails or the problem does not prepare.
  std::shared_ptr<const CachedProblem> Get(const std::string& hash);
  /// World files fetched so far (each once per hash while cached).
  uint64_t files_fetched() const { return files_fetched_; }

 private:
  // A world file's bytes, from the cache or fetched once.
  std::string File(const std::string& sha256);

  Fetch fetch_;
  FetchFile fetch_file_;
  std::map<std::string, std::string> files_;  // SHA-256 -> bytes (guarded by mutex_)
  uint64_t file_bytes_ = 0;
  std::atomic<uint64_t> files_fetched_{0};
  size_t capacity_;
  std::mutex mutex_;
  uint64_t tick_ = 0;
  std::map<std::string, std::pair<std::shared_ptr<const CachedProblem>, uint64_t>> entries_;
};

}  // namespace cuik
