#include "plan/smoothing.h"

#include <chrono>
#include <optional>
#include <utility>
#include <vector>

#include "plan/branch.h"
#include "plan/planner_atlas.h"
#include "plan/random_stream.h"

namespace cuik::plan {
namespace {

// Relative length a connection must save to replace a segment.
constexpr double kMinGain = 1e-3;

class Smoother {
 public:
  Smoother(const ConstrainedSpace& space, const Path& path, SmoothingStats& stats)
      : atlas_(space), points_(path.points), stats_(stats) {}

  // Replaces points (i, j) by a shorter connection from i to j; true when it did.
  bool TryShortcut(int i, int j) {
    if (j - i < 2) return false;
    ++stats_.attempts;
    double old_length = 0;
    const ConstrainedSpace& space = atlas_.space();
    for (int p = i; p < j; ++p) old_length += space.Distance(points_[p + 1], points_[p]);
    // A connection cannot be shorter than the straight segment: skip hopeless pairs.
    if (space.Distance(points_[j], points_[i]) >= old_length * (1 - kMinGain)) return false;
    BranchRequest rq;
    rq.from = points_[i];
    rq.target = points_[j];
    rq.target_on_manifold = true;
    rq.max_length = old_length;
    const BranchResult b = GrowBranch(atlas_, rq);
    // Only clear gains: re-chording a segment with steps of another length changes it by a
    // hair, and chasing those would take many passes for nothing.
    if (!b.reached() || b.length >= old_length * (1 - kMinGain)) return false;
    std::vector<Eigen::VectorXd> replaced(points_.begin(), points_.begin() + i + 1);
    for (size_t p = 0; p + 1 < b.points.size(); ++p) replaced.push_back(b.points[p].x);
    replaced.insert(replaced.end(), points_.begin() + j, points_.end());
    points_ = std::move(replaced);
    ++stats_.replaced;
    return true;
  }

  // One SHORTCUT pass; true when it shortened the path.
  bool ShortcutPass() {
    bool changed = false;
    for (int i = 0; i + 2 < static_cast<int>(points_.size()); ++i) {
      const int last = static_cast<int>(points_.size()) - 1;
      for (int span = last - i; span >= 2; span /= 2)
        if (TryShortcut(i, i + span)) {
          changed = true;
          break;
        }
    }
    return changed;
  }

  void RandomPairs(int tries, uint64_t seed) {
    RandomStream rng(seed);
    for (int t = 0; t < tries; ++t) {
      const int n = static_cast<int>(points_.size());
      if (n < 3) return;
      int i = rng.Index(n), j = rng.Index(n);
      if (i > j) std::swap(i, j);
      TryShortcut(i, j);
    }
  }

  Path Result() {
    stats_.charts = atlas_.atlas().size();
    return Path{std::move(points_)};
  }

 private:
  PlannerAtlas atlas_;
  std::vector<Eigen::VectorXd> points_;
  SmoothingStats& stats_;
};

}  // namespace

bool ParseSmoothingMethod(const std::string& name, SmoothingMethod* method) {
  if (name == "shortcut") *method = SmoothingMethod::kShortcut;
  else if (name == "random") *method = SmoothingMethod::kRandom;
  else return false;
  return true;
}

Path SmoothPath(const ConstrainedSpace& space, const Path& path, const SmoothingOptions& options,
                SmoothingStats* stats) {
  const auto begin = std::chrono::steady_clock::now();
  SmoothingStats local;
  SmoothingStats& s = stats ? *stats : local;
  s = SmoothingStats{};
  Smoother smoother(space, path, s);
  if (options.method == SmoothingMethod::kShortcut) {
    for (int pass = 0; pass < options.iterations && smoother.ShortcutPass(); ++pass) {
    }
  } else {
    smoother.RandomPairs(options.iterations, options.seed);
  }
  Path out = smoother.Result();
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return out;
}

}  // namespace cuik::plan
