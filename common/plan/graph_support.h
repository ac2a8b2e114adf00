// Pieces shared by the chart-graph planners (A*, greedy best-first) and the ambient baselines
// (cc-RRT, CBiRRT): the query check, the counted validity test, the time limit and the random
// stream. Kept apart from the AtlasRRT family's helpers so that both can evolve independently.
#pragma once

#include <Eigen/Dense>
#include <chrono>
#include <cstdint>
#include <random>

#include "atlas/chart.h"
#include "plan/constrained_space.h"
#include "plan/planner.h"
#include "plan/query_check.h"

namespace cuik::plan {

/// Residual ||F(x)|| of x.
double ResidualOf(const ConstrainedSpace& space, const Eigen::Ref<const Eigen::VectorXd>& x);

/// ConstrainedSpace::IsValid that counts the calls of the validity filter into stats.
class CountedValidity {
 public:
  /// Refers to space and stats (both must outlive it).
  CountedValidity(const ConstrainedSpace& space, PlanStatistics& stats)
      : space_(space), stats_(stats) {}
  /// True when x is in the domain and passes the filter.
  bool operator()(const Eigen::Ref<const Eigen::VectorXd>& x) const {
    if (!space_.equations->InDomain(x, space_.chart.epsilon)) return false;
    if (!space_.valid) return true;
    ++stats_.collision_checks;
    return space_.valid(x);
  }
  /// The filter alone (counted), for ExpandChart (which tests the domain itself).
  atlas::PointFilter Filter() const;

 private:
  const ConstrainedSpace& space_;
  PlanStatistics& stats_;
};

/// Wall-clock limit of one run.
class Deadline {
 public:
  /// Starts the clock; seconds is the allowed duration.
  explicit Deadline(double seconds) : begin_(std::chrono::steady_clock::now()), seconds_(seconds) {}
  /// Seconds since construction.
  double Elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count();
  }
  /// True once the allowed duration has passed.
  bool Expired() const { return Elapsed() >= seconds_; }

 private:
  std::chrono::steady_clock::time_point begin_;
  double seconds_;
};

/// The random stream of one run: every draw derives from PlannerLimits::seed. mt19937_64 and
/// hand-written transforms (not std distributions, whose output differs between standard
/// libraries) keep paths identical across platforms for a given seed.
class PlanRandom {
 public:
  /// Seeds the stream.
  explicit PlanRandom(uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1).
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Standard normal (Box-Muller).
  double Normal();
  /// Uniform direction on the unit sphere of dimension k.
  Eigen::VectorXd Direction(int k);

 private:
  std::mt19937_64 engine_;
};

/// A uniform point in the box of the variables' ranges (infinite ranges clamped to [-10, 10]).
Eigen::VectorXd SampleAmbient(const ConstrainedSpace& space, PlanRandom& random);

}  // namespace cuik::plan
