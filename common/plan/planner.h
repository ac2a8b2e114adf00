// The interface every planner implements (AtlasRRT and its variants, A*, greedy best-first, the
// ambient cc-RRT and CBiRRT), the query and limits they take, and what they return. Planners are
// created by name through planner_registry.h, so `cuik plan --planner NAME`, the service's plan
// jobs and the benchmark need no list of their own.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "atlas/atlas.h"
#include "plan/constrained_space.h"
#include "plan/path.h"
#include "plan/search_tree.h"

namespace cuik::plan {

/// Start and goal, both on the manifold and valid.
struct PlanQuery {
  Eigen::VectorXd start;  ///< first configuration
  Eigen::VectorXd goal;   ///< last configuration
};

/// A cost over configurations (T-RRT): the `[SEARCH] MIN` expression or the avoid-limits terms.
using CostFunction = std::function<double(const Eigen::VectorXd&)>;

/// When to stop, and the random stream. Defaults are the parameters' defaults.
struct PlannerLimits {
  double max_seconds = 600;        ///< MAX_PLANNING_TIME
  int max_nodes = 250000;          ///< MAX_NODES_RRT
  int max_iterations = 10001;      ///< MAX_PLANNING_ITERATIONS (RRT* variants)
  uint64_t seed = 1;               ///< every random choice derives from it: same seed, same path
};

/// Options only some planners read (each ignores the others).
struct PlannerOptions {
  bool bidirectional = true;  ///< BI_RRT (AtlasRRT, AtlasRRT*)
  bool ambient_sampling = false;  ///< SAMPLING = AMBIENT_SAMPLING (AtlasRRT): uniform box samples
  double gamma = 4;           ///< GAMMA: RRT* neighbour radius constant (<= 0: stop at first path)
  double beta = 1.1;          ///< BETA: GBF penalty factor
  double coef_temp = 1.1;     ///< COEF_TEMP: T-RRT temperature factor
  int nfail_max = 10;         ///< NFAIL_MAX: T-RRT failures before heating
  CostFunction cost;          ///< T-RRT cost (required by atlastrrt)
};

/// Counters of one planning run.
struct PlanStatistics {
  int iterations = 0;      ///< main-loop iterations
  int nodes = 0;           ///< tree nodes created
  int charts = 0;          ///< charts created (atlas planners)
  int collision_checks = 0;  ///< calls of the validity filter
  double seconds = 0;      ///< wall time
};

/// What a planner returns. solved = false means a limit was reached first; path is then empty.
struct PlanResult {
  bool solved = false;             ///< a path from start to goal was found
  Path path;                       ///< start ... goal, steps of at most ~2 DELTA
  SearchTree tree;                 ///< the trees (or chart graph) grown
  std::optional<atlas::Atlas> atlas;  ///< the charts built (atlas planners only)
  PlanStatistics stats;            ///< counters
};

/// A planning algorithm. Stateless between calls: Plan may be called many times, from several
/// threads on distinct instances.
class Planner {
 public:
  virtual ~Planner() = default;
  /// Plans from query.start to query.goal in space. Throws std::invalid_argument when the query
  /// is not on the manifold or not valid.
  virtual PlanResult Plan(const ConstrainedSpace& space, const PlanQuery& query,
                          const PlannerLimits& limits, const PlannerOptions& options) const = 0;
};

}  // namespace cuik::plan
