// Atlas construction by higher-dimensional continuation (ALGORITHMS.md §6.6): from a chart at
// the start point, repeatedly take an open chart (the one whose centre is nearest the start;
// for curves the newest), expand it from an external vertex of its polytope and add the new
// chart, until no chart is open or MAX_CHARTS charts exist. With DETECT_BIFURCATIONS the degree
// of each new chart is compared with its parent's (1) or all its neighbours' (2); a change
// locates a singular point, adds a singular chart there and starts charts on the other branch.
// Sequential and deterministic: the only random choice (which external vertex) is drawn from a
// hash of (seed, chart id, attempt).
#pragma once

#include <Eigen/Dense>
#include <cstdint>

#include "atlas/atlas.h"
#include "atlas/chart_expansion.h"
#include "atlas/manifold.h"
#include "param/params.h"

namespace cuik::atlas {

/// What the continuation needs besides the equations.
struct AtlasOptions {
  ChartSettings chart;           ///< k, EPSILON, Newton cap, R, E, CE
  int detect_bifurcations = 0;   ///< DETECT_BIFURCATIONS: 0, 1 (parent-child), 2 (all neighbours)
  int max_charts = 150000;       ///< MAX_CHARTS
  uint64_t seed = 1;             ///< chooses among external vertices
  PointFilter valid;             ///< optional extra validity test (collisions)
  int batch = 1;                 ///< expansions per round (atlas_continuation.h); 1: sequential
};

/// Options from parameters: R, E, CE, EPSILON, MAX_NEWTON_ITERATIONS (30 when 0), N_DOF as k,
/// DETECT_BIFURCATIONS and MAX_CHARTS.
AtlasOptions AtlasOptionsFromParams(const Params& params);

/// Counters of a construction.
struct AtlasStatistics {
  int expansions = 0;         ///< ExpandChart calls
  int projections = 0;        ///< chart-to-manifold maps tried by them
  int out_of_domain = 0;      ///< expansions that left the domain
  int failed = 0;             ///< expansions that found no valid chart
  int bifurcations = 0;       ///< singular points located
  int branch_charts = 0;      ///< charts started on other branches
  int duplicates = 0;         ///< new charts dropped: one of the same round was there first
  double seconds = 0;         ///< wall time of the construction
  double cpu_seconds = 0;     ///< CPU time of the constructing thread (less sensitive to load)
};

/// An atlas and how it was built.
struct AtlasBuild {
  Atlas atlas;            ///< the charts
  AtlasStatistics stats;  ///< counters
};

/// Dimension of the manifold at x: m minus the numerical rank of J(x).
int ManifoldDimensionAt(const ManifoldEquations& equations, const Eigen::VectorXd& x, double epsilon);

/// Builds the atlas of the component through start. options.chart.k must be set (> 0). Throws
/// std::invalid_argument when no chart can be built at start (off the manifold, singular, wrong
/// dimension or outside the domain).
AtlasBuild BuildAtlas(const ManifoldEquations& equations, const Eigen::VectorXd& start,
                      const AtlasOptions& options);

}  // namespace cuik::atlas
