// The only state a worker keeps: prepared problems by content hash, fetched from the coordinator
// once and shared by the worker's threads.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "cuik/v1/work.grpc.pb.h"
#include "problem/problem_texts.h"

namespace cuik {

/// A problem as a worker needs it.
struct CachedProblem {
  ReadyProblem ready;  ///< parsed and prepared
  uint64_t seed = 0;   ///< the job's random seed
};

/// Thread-safe cache of prepared problems.
class ProblemCache {
 public:
  /// fetch is called (outside the lock) for a hash not yet cached; it may throw.
  using Fetch = std::function<v1::Problem(const std::string& hash)>;
  /// capacity: problems kept at most (least recently used ones are dropped).
  ProblemCache(Fetch fetch, size_t capacity = 32) : fetch_(std::move(fetch)), capacity_(capacity) {}
  /// The prepared problem with that hash (fetching and preparing it when missing). Throws when
  /// the fetch fails or the problem does not prepare.
  std::shared_ptr<const CachedProblem> Get(const std::string& hash);

 private:
  Fetch fetch_;
  size_t capacity_;
  std::mutex mutex_;
  uint64_t tick_ = 0;
  std::map<std::string, std::pair<std::shared_ptr<const CachedProblem>, uint64_t>> entries_;
};

}  // namespace cuik
