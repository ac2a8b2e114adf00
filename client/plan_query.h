// What `cuik plan`, `cuik smooth` and `cuik check` need between an AtlasProblem and the
// planners: the space and the planner settings from the parameters, the query read from a
// samples file (two consecutive samples: start and goal, FORMATS.md §4.2), and the conversion of
// path points to and from the rows of a `_path.sol` file (the SYSTEM variables of the original
// system, like a `.links` sample, so that the original's tools read it).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "client/atlas_problem.h"
#include "plan/constrained_space.h"
#include "plan/planner.h"

namespace cuik {

/// The space of p for manifold dimension k (N_DOF when set, else k): equations, chart
/// settings, DELTA, SR and the collision test (when p has one).
plan::ConstrainedSpace PlanningSpace(const AtlasProblem& p, int k);
/// MAX_PLANNING_TIME, MAX_NODES_RRT, MAX_PLANNING_ITERATIONS and seed.
plan::PlannerLimits PlanningLimits(const Params& params, uint64_t seed);
/// BI_RRT, GAMMA, BETA, COEF_TEMP, NFAIL_MAX, and the cost of p's search criterion (`[SEARCH]
/// MIN`, or a world's avoid-limits terms) when it has one.
plan::PlannerOptions PlanningOptions(const AtlasProblem& p);

/// Start and goal from the first two samples of file (a `.joints` or `.links` file for a
/// world; for a `.cuik`, values of its SYSTEM variables), in p's simplified coordinates, moved
/// onto the manifold by Newton when they are off it by rounding only. Throws InputError located
/// at the sample (file:line:column) when a sample is missing or malformed, is off the manifold,
/// or is not valid for space (outside the ranges, or in collision).
plan::PlanQuery ReadPlanQuery(const AtlasProblem& p, const plan::ConstrainedSpace& space,
                              const std::string& file);

/// A point of prepared's system as a path-file row: the SYSTEM variables of original.
std::vector<double> PathRowOf(const PreparedSystem& prepared, const System& original, const Eigen::VectorXd& x);
/// A point of the simplified system as a path-file row.
std::vector<double> PathRow(const AtlasProblem& p, const Eigen::VectorXd& x);
/// The columns of a path-file row that are angles of period 2 pi (circular SYSTEM variables).
std::vector<int> CircularPathColumns(const AtlasProblem& p);
/// The rows of a path.
std::vector<std::vector<double>> PathRows(const AtlasProblem& p, const plan::Path& path);
/// The simplified point of a path-file row (scalar worlds: rebuilt from the link variables as a
/// `.links` sample; `.cuik` and JOINTS worlds: the other variables are completed by Newton).
Eigen::VectorXd PointOfPathRow(const AtlasProblem& p, const std::vector<double>& row);
/// The path in a path file, as simplified points. InputError when a row has the wrong size.
plan::Path ReadPath(const AtlasProblem& p, const std::string& file);

/// The original system's point of a path-file row: for scalar worlds, every variable rebuilt
/// from the link variables; for `.cuik`, the original of PointOfPathRow.
std::vector<double> OriginalPointOfPathRow(const AtlasProblem& p, const std::vector<double>& row);

}  // namespace cuik
