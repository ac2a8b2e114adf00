#include "worker/problem_cache.h"

#include "proto/convert.h"

namespace cuik {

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
  auto ready = std::make_shared<const CachedProblem>(CachedProblem{ReadyFromTexts(TextsFromProto(problem)), problem.seed()});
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
