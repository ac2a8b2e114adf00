// The continuation of atlas_builder.h cut into rounds, so that the expansions of one round can run
// anywhere (threads, the service's workers) while the atlas itself changes in one place: a round
// takes up to `batch` open charts in priority order, with the external vertex each expands from;
// their ExpandChart results are then applied in that order. The atlas is a function of (equations,
// start, options, batch) only: not of who computed the expansions or when. batch = 1 is the
// sequential algorithm of ALGORITHMS.md §6.6.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

#include "atlas/atlas.h"
#include "atlas/atlas_builder.h"
#include "atlas/chart_expansion.h"

namespace cuik::atlas {

/// One expansion of a round: grow chart `chart` from tangent point t (on its ball's border).
struct ExpansionRequest {
  int chart = -1;          ///< the parent chart's id
  ChartFrame parent;       ///< its frame (a copy: what a worker needs)
  Eigen::VectorXd corner;  ///< the external vertex chosen (given up after the expansion)
  Eigen::VectorXd t;       ///< corner scaled to the ball's border: where to expand
};

/// The state of a continuation between rounds. Not thread-safe; references equations and
/// options, which must outlive it.
class AtlasContinuation {
 public:
  /// Starts the atlas with a chart at start. Throws std::invalid_argument when no chart can be
  /// built there (off the manifold, singular, wrong dimension, outside the domain or invalid).
  AtlasContinuation(const ManifoldEquations& equations, const Eigen::VectorXd& start,
                    const AtlasOptions& options);

  /// The expansions of the next round: up to batch open charts, best priority first (each at most
  /// once). Empty when the atlas is complete (no open chart, or MAX_CHARTS charts).
  std::vector<ExpansionRequest> NextRound(int batch);
  /// Applies the results of the round NextRound returned, in its order (results[i] belongs to
  /// round[i]). An expansion whose corner a chart added earlier in the round cut away, or whose new
  /// chart duplicates one added earlier in the round, is dropped.
  void ApplyRound(const std::vector<ExpansionRequest>& round, std::vector<ExpansionResult> results);
  /// True when no further round would do anything.
  bool Done() const;

  /// The atlas so far.
  const Atlas& atlas() const { return build_.atlas; }
  /// Counters so far (seconds are the caller's to fill).
  AtlasStatistics& stats() { return build_.stats; }
  /// Counters so far.
  const AtlasStatistics& stats() const { return build_.stats; }
  /// Gives up the state (the continuation is unusable afterwards).
  AtlasBuild Release() { return std::move(build_); }

 private:
  double Priority(int id) const;
  void Push(int id) { heap_.emplace(Priority(id), id); }
  int AddChart(ChartFrame frame, int parent);
  void Apply(const ExpansionRequest& request, ExpansionResult result, bool check_duplicate);
  void GiveUpCorner(int id, const Eigen::VectorXd& corner);
  bool HasCorner(int id, const Eigen::VectorXd& corner) const;
  void CheckBifurcations(int parent, int child);
  Atlas& mutable_atlas() { return build_.atlas; }

  const ManifoldEquations& equations_;
  Eigen::VectorXd start_;
  const AtlasOptions& options_;
  AtlasBuild build_;
  ChartWorkspace ws_;
  Eigen::VectorXd child_f_;  // F and J at the chart whose neighbours' degrees are checked
  Eigen::MatrixXd child_j_;
  // Min-heap on (priority, id): ties go to the older chart. May hold stale or repeated entries;
  // NextRound skips those.
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> heap_;
  std::unordered_map<int, int> attempts_;
};

/// Expands every request of a round here, in order (what a worker does with its share).
std::vector<ExpansionResult> ExpandRound(const ManifoldEquations& equations,
                                         const std::vector<ExpansionRequest>& round,
                                         const AtlasOptions& options, ChartWorkspace& ws);

}  // namespace cuik::atlas
