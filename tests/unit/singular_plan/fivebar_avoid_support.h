// The fivebar_avoid example loaded as `cuik plan` loads it, its geometry (hips at (+-h, 0),
// thighs lt, shins ls) for independent checks, and configurations built from hip angles.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "client/atlas_problem.h"
#include "client/plan_query.h"
#include "client/singular_margin.h"

namespace cuik::testing {

inline const std::string kAvoidBase = std::string(CUIK_SOURCE_DIR) + "/examples/fivebar_avoid/fivebar_avoid";
inline constexpr double kHip = 0.2, kThigh = 1.0, kShin = 1.6;
inline const std::vector<std::string> kHipInputs = {"thigh1.rz", "thigh2.rz"};

/// The example with its query and the forward-singularity measure for the hips.
struct AvoidQuery {
  std::unique_ptr<AtlasProblem> problem;
  plan::ConstrainedSpace space;
  plan::PlanQuery query;
  std::shared_ptr<const singular::ForwardSingularityMeasure> measure;
};

inline std::unique_ptr<AvoidQuery> LoadAvoid() {
  auto q = std::make_unique<AvoidQuery>();
  ProblemRequest r;
  r.problem = kAvoidBase + ".world";
  q->problem = LoadAtlasProblem(r);
  q->space = PlanningSpace(*q->problem, 2);
  q->query = ReadPlanQuery(*q->problem, q->space, kAvoidBase + ".joints");
  q->measure = MakeForwardMeasure(*q->problem, kHipInputs);
  return q;
}

/// The index of a simplified variable (ASSERTs in the caller are on its result).
inline int Var(const AtlasProblem& p, const std::string& name) { return p.prepared.system.FindVariable(name); }

/// A link's +X axis from its +Y axis v (the planner keeps v; +X = (v_y, -v_x) in the plane).
inline Eigen::Vector2d XAxis(const AtlasProblem& p, const Eigen::VectorXd& x, const std::string& link) {
  return Eigen::Vector2d(x(Var(p, link + "_v_y")), -x(Var(p, link + "_v_x")));
}

/// World knee positions of a planner point.
inline void Knees(const AtlasProblem& p, const Eigen::VectorXd& x, Eigen::Vector2d* k1, Eigen::Vector2d* k2) {
  *k1 = Eigen::Vector2d(-kHip, 0) + kThigh * XAxis(p, x, "thigh1");
  *k2 = Eigen::Vector2d(kHip, 0) + kThigh * XAxis(p, x, "thigh2");
}

/// An independent description of the hip angles: cos from v_y, sin from -v_x.
inline std::vector<singular::MeasureInput> HipAngleInputs(const AtlasProblem& p) {
  std::vector<singular::MeasureInput> inputs(2);
  inputs[0] = {"t1", -1, Var(p, "thigh1_v_y"), Var(p, "thigh1_v_x"), 1.0, -1.0};
  inputs[1] = {"t2", -1, Var(p, "thigh2_v_y"), Var(p, "thigh2_v_x"), 1.0, -1.0};
  return inputs;
}

/// Distance between the knees: zero exactly on the forward-singularity locus of this leg (the
/// shins can only align folded, the knees never being 2 ls apart).
inline double KneeDistance(const AtlasProblem& p, const Eigen::VectorXd& x) {
  Eigen::Vector2d k1, k2;
  Knees(p, x, &k1, &k2);
  return (k2 - k1).norm();
}

/// The planner point with hip angles t1, t2 and the foot at `foot` (which must be ls from both
/// knees).
inline Eigen::VectorXd PointOf(const AtlasProblem& p, double t1, double t2, const Eigen::Vector2d& foot) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.prepared.system.variables.size());
  const Eigen::Vector2d k1(-kHip + kThigh * std::cos(t1), kThigh * std::sin(t1));
  const Eigen::Vector2d k2(kHip + kThigh * std::cos(t2), kThigh * std::sin(t2));
  const Eigen::Vector2d s1 = (foot - k1) / kShin, s2 = (foot - k2) / kShin;
  x(Var(p, "thigh1_v_x")) = -std::sin(t1), x(Var(p, "thigh1_v_y")) = std::cos(t1);
  x(Var(p, "thigh2_v_x")) = -std::sin(t2), x(Var(p, "thigh2_v_y")) = std::cos(t2);
  x(Var(p, "shin1_v_x")) = -s1.y(), x(Var(p, "shin1_v_y")) = s1.x();
  x(Var(p, "shin2_v_x")) = -s2.y(), x(Var(p, "shin2_v_y")) = s2.x();
  return x;
}

/// The hip angles where the knees coincide (above the hips).
inline double BranchT1() { return std::atan2(std::sqrt(kThigh * kThigh - kHip * kHip), kHip); }
inline double BranchT2() { return M_PI - BranchT1(); }

}  // namespace cuik::testing
