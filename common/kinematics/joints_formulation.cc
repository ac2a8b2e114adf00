#include "kinematics/joints_formulation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "diag/diagnostic.h"
#include "kinematics/scalar_formulation.h"

namespace cuik::kinematics {

using Eigen::Isometry3d;
using world::JointKind;

namespace {

MatrixFactor Constant(const Isometry3d& t, bool inverse = false) {
  MatrixFactor f;
  f.function = "tr";
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) f.constants.push_back(t.matrix()(r, c));
  f.inverse = inverse;
  return f;
}

MatrixFactor Elementary(const char* function, int var, bool inverse = false) {
  MatrixFactor f;
  f.function = function;
  f.constants = {0.0};
  f.vars = {var};
  f.inverse = inverse;
  return f;
}

std::vector<MatrixFactor> MotionFactors(JointKind kind, int v) {
  switch (kind) {
    case JointKind::kRevolute:
    case JointKind::kCRevolute:
      return {Elementary("rx", v)};
    case JointKind::kPrismatic:
      return {Elementary("tx", v)};
    case JointKind::kSpherical:
      return {Elementary("rz", v), Elementary("ry", v + 1), Elementary("rx", v + 2)};
    case JointKind::kUniversal: {
      Isometry3d quarter = Isometry3d::Identity();
      quarter.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      return {Elementary("rx", v), Constant(quarter), Elementary("rx", v + 1)};
    }
    case JointKind::kFree:
      return {Elementary("tx", v),     Elementary("ty", v + 1), Elementary("tz", v + 2),
              Elementary("rz", v + 3), Elementary("ry", v + 4), Elementary("rx", v + 5)};
    default:
      return {};
  }
}

std::vector<MatrixFactor> Inverted(std::vector<MatrixFactor> factors) {
  std::reverse(factors.begin(), factors.end());
  for (MatrixFactor& f : factors) f.inverse = !f.inverse;
  return factors;
}

Interval DofRange(const world::Joint& joint, int i, double max_coord, bool* circular) {
  *circular = false;
  switch (joint.kind) {
    case JointKind::kPrismatic:
      return joint.range;
    case JointKind::kRevolute:
      if (joint.has_range) return joint.range;
      break;
    case JointKind::kUniversal:
      if (joint.has_range) return i == 0 ? joint.range : joint.range2;
      break;
    case JointKind::kFree:
      if (i < 3) return Interval(-max_coord, max_coord);
      break;
    default:
      break;
  }
  *circular = true;
  return Interval(-M_PI, M_PI);
}

void AddObjectiveTerm(System& s, double coefficient, std::vector<Factor> factors) {
  if (coefficient == 0.0) return;
  if (factors.empty()) {
    s.objective_constant += coefficient;
    return;
  }
  Monomial m{coefficient, std::move(factors)};
  m.Canonicalize();
  s.objective.push_back(std::move(m));
}

// The `avoid limits` cost of the scalar formulation, in joint values: w ((d - mid) / r)^2 for a
// prismatic joint, w ((1 - cos(q - mid)) / (1 - cos h))^2 for a revolute one with a range (h its
// half-width), expanded into monomials of sin(q) and cos(q). Other joint kinds have no term here.
void AddAvoidLimitTerms(const Mechanism& m, System& s) {
  const world::World& w = m.world();
  for (size_t j = 0; j < w.joints.size(); ++j) {
    const world::Joint& joint = w.joints[j];
    const int v = m.dofs().joint_offset[j];
    if (!joint.avoid_limits || v < 0) continue;
    const double mid = joint.range.Mid(), h = joint.range.Width() / 2;
    if (joint.kind == JointKind::kPrismatic && h > 0) {
      const double a = joint.avoid_weight / (h * h);
      AddObjectiveTerm(s, a, {Factor{v, FactorKind::kPower, 2}});
      AddObjectiveTerm(s, -2 * a * mid, {Factor{v, FactorKind::kPower, 1}});
      AddObjectiveTerm(s, a * mid * mid, {});
    } else if (joint.kind == JointKind::kRevolute && joint.has_range && joint.has_reference &&
               joint.range.Width() < 2 * M_PI) {  // the scalar formulation's limited revolutes
      const double span = 1.0 - std::cos(std::min(M_PI, h));
      if (span <= 0) continue;
      // (1 - c cos q - d sin q)^2 with c = cos(mid), d = sin(mid).
      const double a = joint.avoid_weight / (span * span), c = std::cos(mid), d = std::sin(mid);
      const Factor cos1{v, FactorKind::kCos, 1}, sin1{v, FactorKind::kSin, 1};
      AddObjectiveTerm(s, a, {});
      AddObjectiveTerm(s, a * c * c, {Factor{v, FactorKind::kCos, 2}});
      AddObjectiveTerm(s, a * d * d, {Factor{v, FactorKind::kSin, 2}});
      AddObjectiveTerm(s, -2 * a * c, {cos1});
      AddObjectiveTerm(s, -2 * a * d, {sin1});
      AddObjectiveTerm(s, 2 * a * c * d, {sin1, cos1});
    } else {
      continue;
    }
    s.search = SearchOrder::kMinimize;
  }
}

}  // namespace

std::vector<MatrixFactor> JointTransformFactors(const Mechanism& m, int j, int first_var,
                                                int length_var_a, int length_var_b) {
  const world::Joint& joint = m.world().joints[j];
  if (joint.kind == JointKind::kFix) return {Constant(joint.transform)};
  if (joint.kind == JointKind::kInPatch)
    throw std::invalid_argument("in_patch joints are not supported by the equation generator yet");
  const JointGeometry& g = m.geometry(j);
  std::vector<MatrixFactor> out;
  if (g.a_length_scaled) {
    // frame_a = Tx(l) * rotation.
    Isometry3d rotation = g.frame_a;
    rotation.translation().setZero();
    out.push_back(Elementary("tx", length_var_a));
    out.push_back(Constant(rotation));
  } else {
    out.push_back(Constant(g.frame_a));
  }
  for (MatrixFactor& f : MotionFactors(joint.kind, first_var)) out.push_back(std::move(f));
  if (g.b_length_scaled) {
    // frame_b = Tx(l) * rotation, so its inverse is rotation^-1 * Tx(l)^-1.
    Isometry3d rotation = g.frame_b;
    rotation.translation().setZero();
    out.push_back(Constant(rotation, true));
    out.push_back(Elementary("tx", length_var_b, true));
  } else {
    out.push_back(Constant(g.frame_b, true));
  }
  return out;
}

System FormulateJoints(const Mechanism& m) {
  const world::World& w = m.world();
  System s;
  const double max_coord = MaxCoordinate(m);
  std::vector<int> length_var(w.links.size(), -1);
  for (size_t l = 0; l < w.links.size(); ++l) {
    if (m.dofs().link_offset[l] < 0) continue;
    length_var[l] = static_cast<int>(s.variables.size());
    s.variables.push_back(Variable{"l_" + w.links[l].name, VariableKind::kSystem,
                                   w.links[l].length_range, false, false, {w.source_file, 0, 0}});
  }
  for (size_t j = 0; j < w.joints.size(); ++j) {
    const world::Joint& joint = w.joints[j];
    const std::string tag = "d_" + w.links[joint.link_a].name + "_" + w.links[joint.link_b].name;
    for (int i = 0; i < joint.Dof(); ++i) {
      Variable v;
      v.name = tag + "_" + std::to_string(i) + "_" + std::to_string(j);
      v.range = DofRange(joint, i, max_coord, &v.circular);
      v.where = {w.source_file, 0, 0};
      s.variables.push_back(std::move(v));
    }
  }
  auto factors_of = [&](const TreeStep& step) {
    const world::Joint& joint = w.joints[step.joint];
    const int owner = joint.kind == JointKind::kCRevolute ? joint.coupled_to : step.joint;
    try {
      auto f = JointTransformFactors(m, step.joint, m.dofs().joint_offset[owner],
                                     length_var[joint.link_a], length_var[joint.link_b]);
      return step.forward ? f : Inverted(std::move(f));
    } catch (const std::invalid_argument& e) {
      throw InputError(joint.where, e.what());
    }
  };
  for (int j : m.tree().loop_joints) {
    std::vector<TreeStep> to_a, to_b;
    m.tree().BranchesFromCommonAncestor(w.joints[j].link_a, w.joints[j].link_b, &to_a, &to_b);
    std::vector<MatrixFactor> product;
    for (const TreeStep& s1 : to_a)
      for (MatrixFactor& f : factors_of(s1)) product.push_back(std::move(f));
    for (MatrixFactor& f : factors_of(TreeStep{j, true})) product.push_back(std::move(f));
    for (auto it = to_b.rbegin(); it != to_b.rend(); ++it)
      for (MatrixFactor& f : Inverted(factors_of(*it))) product.push_back(std::move(f));
    MatrixEquation eq;
    eq.products.push_back(std::move(product));
    eq.where = {w.source_file, 0, 0};
    s.matrix_equations.push_back(std::move(eq));
  }
  AddAvoidLimitTerms(m, s);
  return s;
}

}  // namespace cuik::kinematics
