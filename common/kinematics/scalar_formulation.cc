#include "kinematics/scalar_formulation.h"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "diag/diagnostic.h"
#include "kinematics/polynomial.h"

namespace cuik::kinematics {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using world::JointKind;
using world::LinkKind;

namespace {

const char* const kAxisName[3] = {"x", "y", "z"};
const char* const kFrameName[3] = {"u", "v", "w"};

// A bar whose joints are all spherical needs only its direction u: its spin about its own axis
// moves nothing. Bars with revolute ends (xyspring) keep a full frame.
std::vector<bool> DirectorOnlyLinks(const world::World& w) {
  std::vector<bool> director(w.links.size(), false);
  for (size_t l = 0; l < w.links.size(); ++l)
    director[l] = w.links[l].kind == LinkKind::kAxisX || w.links[l].kind == LinkKind::kDeformX;
  for (const world::Joint& j : w.joints)
    if (j.kind != JointKind::kSpherical) director[j.link_a] = director[j.link_b] = false;
  return director;
}

bool HasLimit(const world::Joint& j) {
  return j.has_range && j.has_reference && j.range.hi - j.range.lo < 2 * M_PI;
}

Vec3Poly Constant(const Vector3d& v) { return ConstantVector(v.x(), v.y(), v.z()); }

// Builds the system of one mechanism; the public functions wrap it.
class ScalarGenerator {
 public:
  ScalarGenerator(const Mechanism& m, Representation rep)
      : m_(m), w_(m.world()), director_only_(DirectorOnlyLinks(w_)) {
    out_.representation = rep;
    out_.links.resize(w_.links.size());
    out_.joints.resize(w_.joints.size());
    max_coord_ = MaxCoordinate(m);
  }

  ScalarFormulation Run() {
    for (size_t l = 1; l < w_.links.size(); ++l)
      if (!IsConnection(l)) AddLinkVariables(static_cast<int>(l));
    for (size_t j = 0; j < w_.joints.size(); ++j) AddJointVariables(static_cast<int>(j));
    AddOpenBranchOrigins();
    for (size_t l = 1; l < w_.links.size(); ++l)
      if (!IsConnection(l)) AddRotationEquations(static_cast<int>(l));
    for (size_t j = 0; j < w_.joints.size(); ++j)
      AtJoint(static_cast<int>(j), [&](int k) { AddJointEquations(k), AddLimitEquations(k); });
    for (int j : m_.tree().loop_joints) AtJoint(j, [&](int k) { AddLoopEquations(k); });
    AddOriginEquations();
    return std::move(out_);
  }

 private:
  // Runs f(j), reporting what the generator cannot model at the joint's declaration.
  template <typename F>
  void AtJoint(int j, F f) {
    try {
      f(j);
    } catch (const std::invalid_argument& e) {
      throw InputError(w_.joints[j].where, e.what());
    }
  }

  int AddVariable(const std::string& name, VariableKind kind, Interval range,
                  bool circular = false) {
    Variable v;
    v.name = name;
    v.kind = kind;
    v.range = range;
    v.circular = circular;
    v.where = SourceLocation{w_.source_file, 0, 0};
    out_.system.variables.push_back(std::move(v));
    return static_cast<int>(out_.system.variables.size()) - 1;
  }

  std::array<int, 3> AddVector(const std::string& prefix, const std::string& suffix,
                               VariableKind kind, Interval range) {
    std::array<int, 3> ids;
    for (int c = 0; c < 3; ++c) ids[c] = AddVariable(prefix + kAxisName[c] + suffix, kind, range);
    return ids;
  }

  void Add(const Polynomial& p, EquationRole role = EquationRole::kSystem,
           Comparison cmp = Comparison::kEqual) {
    Equation eq = p.ToEquation(role, cmp);
    if (eq.terms.empty()) {
      if (std::abs(eq.rhs) > 1e-9)
        throw std::invalid_argument("the mechanism cannot be assembled (a constant equation fails)");
      return;
    }
    eq.where = SourceLocation{w_.source_file, 0, 0};
    out_.system.equations.push_back(std::move(eq));
  }

  void AddVectorEquation(const Vec3Poly& v) {
    for (const Polynomial& p : v) Add(p);
  }

  void AddLinkVariables(int l) {
    const world::Link& link = w_.links[l];
    LinkVariables& lv = out_.links[l];
    const Interval unit(-1, 1);
    const int frames = IsBar(l) ? 1 : (out_.representation == Representation::kFlinks ? 3 : 2);
    for (int f = 0; f < frames; ++f)
      lv.frame[f] = AddVector(link.name + "_" + kFrameName[f] + "_", "", VariableKind::kSystem, unit);
    if (!IsBar(l) && out_.representation == Representation::kLinks) {
      lv.frame[2] = AddVector(link.name + "_w_", "", VariableKind::kDummy, unit);
      lv.wp = AddVector(link.name + "_wp_", "", VariableKind::kDummy, unit);
    }
    if (link.kind == LinkKind::kDeformX)
      lv.length = AddVariable("l_" + link.name, VariableKind::kSystem, link.length_range);
  }

  std::string JointTag(int j) const {
    const world::Joint& joint = w_.joints[j];
    return w_.links[joint.link_a].name + "_" + w_.links[joint.link_b].name;
  }

  void AddJointVariables(int j) {
    const world::Joint& joint = w_.joints[j];
    JointVariables& jv = out_.joints[j];
    const std::string tag = JointTag(j), id = "_" + std::to_string(j);
    const Interval unit(-1, 1);
    switch (joint.kind) {
      case JointKind::kPrismatic:
        jv.displacement = AddVariable("d_" + tag + id, VariableKind::kSystem, joint.range);
        break;
      case JointKind::kUniversal:
        jv.uni_u = AddVector("uni_u_" + tag + "_", id, VariableKind::kSecondary, unit);
        jv.uni_v = AddVector("uni_v_" + tag + "_", id, VariableKind::kSecondary, unit);
        break;
      case JointKind::kInPatch: {
        const std::string prefix = "in_patch_" + tag + "_";
        jv.patch[0] = AddVariable(prefix + "u" + id, VariableKind::kSystem, Interval(0, 1));
        jv.patch[1] = AddVariable(prefix + "v" + id, VariableKind::kSystem, Interval(0, 1));
        jv.patch[2] = AddVariable(prefix + "w" + id, VariableKind::kDummy, Interval(0, 1));
        const JointGeometry& g = m_.geometry(j);
        const double largest = g.patch[1].cross(g.patch[2]).norm() +
                               g.patch[1].cross(g.patch[3]).norm() +
                               g.patch[3].cross(g.patch[2]).norm();
        jv.patch[3] = AddVariable(prefix + "l" + id, VariableKind::kSecondary, Interval(0, largest));
        break;
      }
      case JointKind::kFree:
        if (joint.link_a == 0) {
          out_.links[joint.link_b].origin =
              AddVector(w_.links[joint.link_b].name + "_r_", "", VariableKind::kSystem,
                        Interval(-max_coord_, max_coord_));
        } else {
          jv.translation = AddVector(tag + "_", id, VariableKind::kSystem,
                                     Interval(-max_coord_, max_coord_));
        }
        break;
      default:
        break;
    }
    AddLimitVariables(j, tag, id);
  }

  void AddLimitVariables(int j, const std::string& tag, const std::string& id) {
    const world::Joint& joint = w_.joints[j];
    JointVariables& jv = out_.joints[j];
    const Interval unit(-1, 1);
    const bool angular = joint.kind == JointKind::kRevolute ||
                         joint.kind == JointKind::kCRevolute ||
                         joint.kind == JointKind::kSpherical;
    if (angular && LimitOf(j).has_value()) {
      jv.w1 = AddVector("w1_" + tag + "_", id, VariableKind::kSecondary, unit);
      jv.w2 = AddVector("w2_" + tag + "_", id, VariableKind::kSecondary, unit);
      const double h = *LimitOf(j);
      jv.cosine[0] = AddVariable("cos_" + tag + id, VariableKind::kSecondary,
                                 Interval(std::cos(h), 1.0));
    }
    if (joint.kind == JointKind::kUniversal && joint.has_range && joint.has_reference) {
      jv.w1 = AddVector("w1_" + tag + "_", id, VariableKind::kSecondary, unit);
      jv.w2 = AddVector("w2_" + tag + "_", id, VariableKind::kSecondary, unit);
      const Interval ranges[2] = {joint.range, joint.range2};
      for (int k = 0; k < 2; ++k) {
        const double h = std::min(M_PI, ranges[k].Width() / 2);
        jv.cosine[k] = AddVariable("cos_" + std::to_string(k) + "_" + tag + id,
                                   VariableKind::kSecondary, Interval(std::cos(h), 1.0));
      }
    }
  }

  // Half-width of an angular joint's limit, when it has one (a coupled revolute without a
  // range of its own takes its master's).
  std::optional<double> LimitOf(int j) const {
    const world::Joint& joint = w_.joints[j];
    if (joint.kind == JointKind::kSpherical)
      // A cone wider than pi is no limit (and cos would wrap to a narrower one).
      return joint.has_range && joint.has_reference ? std::optional<double>(std::min(M_PI, joint.range.hi))
                                                    : std::nullopt;
    if (HasLimit(joint)) return joint.range.Width() / 2;
    if (joint.kind == JointKind::kCRevolute && joint.coupled_to >= 0 && joint.has_reference &&
        HasLimit(w_.joints[joint.coupled_to]))
      return w_.joints[joint.coupled_to].range.Width() / 2;
    return std::nullopt;
  }

  double CentreOf(int j) const {
    const world::Joint& joint = w_.joints[j];
    if (joint.kind == JointKind::kSpherical) return 0.0;
    const world::Joint& ranged = HasLimit(joint) ? joint : w_.joints[joint.coupled_to];
    return ranged.range.Mid();
  }

  // R_link * p in world coordinates; `scaled` places p at the far end of a variable-length bar.
  Vec3Poly Rotate(int link, const Vector3d& p, bool scaled = false) const {
    if (link == 0) return Constant(p);
    const LinkVariables& lv = out_.links[link];
    if (scaled) return ScaledU(link);
    if (IsBar(link)) {
      if (std::abs(p.y()) > 1e-12 || std::abs(p.z()) > 1e-12)
        throw std::invalid_argument("a point of bar link '" + w_.links[link].name +
                                    "' is off its X axis");
      return VariableVector(lv.frame[0]) * p.x();
    }
    Vec3Poly r = VariableVector(lv.frame[0]) * p.x() + VariableVector(lv.frame[1]) * p.y();
    if (p.z() != 0.0) r = r + ThirdAxis(link) * p.z();
    return r;
  }

  // poly * (R_link * p): e.g. u * R_B * (p1 - p0) on a patch.
  Vec3Poly RotateScaled(int link, const Vector3d& p, const Polynomial& poly) const {
    const Vec3Poly r = Rotate(link, p);
    return {poly * r[0], poly * r[1], poly * r[2]};
  }

  // R_B * s(u,v) with the u*v term carried by the dummy w (keeps every monomial bilinear).
  Vec3Poly PatchPointOnB(int j) const {
    const world::Joint& joint = w_.joints[j];
    const JointGeometry& g = m_.geometry(j);
    const auto& pv = out_.joints[j].patch;
    return Rotate(joint.link_b, g.patch[0]) +
           RotateScaled(joint.link_b, g.patch[1], Polynomial::Variable(pv[0])) +
           RotateScaled(joint.link_b, g.patch[2], Polynomial::Variable(pv[1])) +
           RotateScaled(joint.link_b, g.patch[3], Polynomial::Variable(pv[2]));
  }

  // w = u v; l^2 = |n0 + u n1 + v n2|^2; l R_A n_A = R_B (n0 + u n1 + v n2).
  void AddInPatchEquations(int j) {
    const world::Joint& joint = w_.joints[j];
    const JointGeometry& g = m_.geometry(j);
    const auto& pv = out_.joints[j].patch;
    const Polynomial u = Polynomial::Variable(pv[0]), v = Polynomial::Variable(pv[1]);
    const Polynomial l = Polynomial::Variable(pv[3]);
    Add(u * v - Polynomial::Variable(pv[2]), EquationRole::kDummy);
    const Vector3d n0 = g.patch[1].cross(g.patch[2]), n1 = g.patch[1].cross(g.patch[3]),
                   n2 = g.patch[3].cross(g.patch[2]);
    const Vec3Poly normal_b = Constant(n0) + Vec3Poly{u * n1.x(), u * n1.y(), u * n1.z()} +
                              Vec3Poly{v * n2.x(), v * n2.y(), v * n2.z()};
    Add(l * l - Dot(normal_b, normal_b));
    const Vec3Poly normal_world = Rotate(joint.link_b, n0) + RotateScaled(joint.link_b, n1, u) +
                                  RotateScaled(joint.link_b, n2, v);
    AddVectorEquation(RotateScaled(joint.link_a, g.axis_a, l) - normal_world);
  }

  Vec3Poly ScaledU(int link) const {
    const LinkVariables& lv = out_.links[link];
    const Polynomial l = Polynomial::Variable(lv.length);
    const Vec3Poly u = VariableVector(lv.frame[0]);
    return {l * u[0], l * u[1], l * u[2]};
  }

  Vec3Poly ThirdAxis(int link) const {
    const LinkVariables& lv = out_.links[link];
    if (lv.wp[0] < 0) return VariableVector(lv.frame[2]);
    return VariableVector(lv.frame[2]) - VariableVector(lv.wp);
  }

  // The world position difference X_B(anchor_b) - X_A(anchor_a) that the joint forces to be
  // delta (as parent-to-child step contributions, see StepOffset).
  Vec3Poly Delta(int j) const {
    const world::Joint& joint = w_.joints[j];
    const JointVariables& jv = out_.joints[j];
    if (joint.kind == JointKind::kPrismatic) {
      const Vec3Poly axis = Rotate(joint.link_a, m_.geometry(j).axis_a);
      const Polynomial d = Polynomial::Variable(jv.displacement);
      return {d * axis[0], d * axis[1], d * axis[2]};
    }
    if (joint.kind == JointKind::kFree)
      return VariableVector(joint.link_a == 0 ? out_.links[joint.link_b].origin : jv.translation);
    return ConstantVector(0, 0, 0);
  }

  // r_child - r_parent for one tree step.
  Vec3Poly StepOffset(const TreeStep& step) const {
    const world::Joint& joint = w_.joints[step.joint];
    const JointGeometry& g = m_.geometry(step.joint);
    const Vec3Poly at_a = Rotate(joint.link_a, g.anchor_a, g.a_length_scaled);
    const Vec3Poly at_b = joint.kind == JointKind::kInPatch
                              ? PatchPointOnB(step.joint)
                              : Rotate(joint.link_b, g.anchor_b, g.b_length_scaled);
    const Vec3Poly forward = at_a + Delta(step.joint) - at_b;  // r_B - r_A
    return step.forward ? forward : forward * -1.0;
  }

  Vec3Poly SumOfSteps(const std::vector<TreeStep>& steps) const {
    Vec3Poly sum = ConstantVector(0, 0, 0);
    for (const TreeStep& s : steps) sum = sum + StepOffset(s);
    return sum;
  }

  void AddRotationEquations(int l) {
    const LinkVariables& lv = out_.links[l];
    const Vec3Poly u = VariableVector(lv.frame[0]);
    Add(Dot(u, u) - Polynomial::Constant(1));
    if (IsBar(l)) return;
    const Vec3Poly v = VariableVector(lv.frame[1]);
    Add(Dot(v, v) - Polynomial::Constant(1));
    if (out_.representation == Representation::kFlinks) {
      const Vec3Poly w = VariableVector(lv.frame[2]);
      Add(Dot(w, u));
      AddVectorEquation(Cross(w, u) - v);
      return;
    }
    Add(Dot(u, v));
    // w - wp = u x v with each product defined by one bilinear dummy equation.
    for (int c = 0; c < 3; ++c) {
      const int a = (c + 1) % 3, b = (c + 2) % 3;
      const Polynomial pu = Polynomial::Variable(lv.frame[0][a]);
      Add(pu * Polynomial::Variable(lv.frame[1][b]) - Polynomial::Variable(lv.frame[2][c]),
          EquationRole::kDummy);
      const Polynomial qu = Polynomial::Variable(lv.frame[0][b]);
      Add(qu * Polynomial::Variable(lv.frame[1][a]) - Polynomial::Variable(lv.wp[c]),
          EquationRole::kDummy);
    }
  }

  // Rotation of B fixed relative to A: R_B * e_i = R_A * C * e_i with C = B's axes seen in A.
  void AddFixedRotation(int j, const Matrix3d& c) {
    const world::Joint& joint = w_.joints[j];
    if (IsBar(joint.link_b) || IsBar(joint.link_a))
      throw std::invalid_argument("fix and prismatic joints cannot attach bar links");
    for (int i = 0; i < 3; ++i)
      AddVectorEquation(Rotate(joint.link_b, Vector3d::Unit(i)) - Rotate(joint.link_a, c.col(i)));
  }

  void AddJointEquations(int j) {
    const world::Joint& joint = w_.joints[j];
    const JointGeometry& g = m_.geometry(j);
    const JointVariables& jv = out_.joints[j];
    switch (joint.kind) {
      case JointKind::kRevolute:
      case JointKind::kCRevolute:
        AddVectorEquation(Rotate(joint.link_a, g.axis_a) - Rotate(joint.link_b, g.axis_b));
        break;
      case JointKind::kFix:
        AddFixedRotation(j, joint.transform.linear());
        break;
      case JointKind::kPrismatic:
        AddFixedRotation(j, g.frame_a.linear() * g.frame_b.linear().transpose());
        break;
      case JointKind::kUniversal:
        AddVectorEquation(VariableVector(jv.uni_u) - Rotate(joint.link_a, g.axis_a));
        AddVectorEquation(VariableVector(jv.uni_v) - Rotate(joint.link_b, g.axis_b));
        Add(Dot(VariableVector(jv.uni_u), VariableVector(jv.uni_v)));
        break;
      case JointKind::kInPatch:
        AddInPatchEquations(j);
        break;
      case JointKind::kSpherical:
      case JointKind::kFree:
        break;
    }
  }

  void AddLimitEquations(int j) {
    const world::Joint& joint = w_.joints[j];
    const JointGeometry& g = m_.geometry(j);
    JointVariables& jv = out_.joints[j];
    if (jv.cosine[0] < 0) return;
    const Polynomial cos0 = Polynomial::Variable(jv.cosine[0]);
    if (joint.kind == JointKind::kUniversal) {
      AddUniversalLimits(j);
      return;
    }
    if (joint.kind == JointKind::kSpherical) {
      AddVectorEquation(VariableVector(jv.w1) - Rotate(joint.link_a, g.axis_a));
      AddVectorEquation(VariableVector(jv.w2) - Rotate(joint.link_b, g.axis_b));
    } else {
      jv.centre[0] = CentreOf(j);
      const Vector3d ref_a =
          g.frame_a.linear() * Vector3d(0, std::cos(jv.centre[0]), std::sin(jv.centre[0]));
      AddVectorEquation(VariableVector(jv.w1) - Rotate(joint.link_a, ref_a));
      AddVectorEquation(VariableVector(jv.w2) - Rotate(joint.link_b, g.frame_b.linear().col(1)));
    }
    Add(Dot(VariableVector(jv.w1), VariableVector(jv.w2)) - cos0);
    if (joint.kind == JointKind::kCRevolute && joint.coupled_to >= 0 &&
        out_.joints[joint.coupled_to].cosine[0] >= 0)
      Add(cos0 - Polynomial::Variable(out_.joints[joint.coupled_to].cosine[0]));
    if (joint.avoid_limits) AddAvoidTerm(joint.avoid_weight, jv.cosine[0], *LimitOf(j));
  }

  // cos_0 = w1 . uni_v measures the first angle on A; cos_1 = w2 . uni_u the second on B
  // (see joint_geometry.h for the universal joint's motion).
  void AddUniversalLimits(int j) {
    const world::Joint& joint = w_.joints[j];
    const JointGeometry& g = m_.geometry(j);
    JointVariables& jv = out_.joints[j];
    jv.centre = {joint.range.Mid(), joint.range2.Mid()};
    const double c0 = jv.centre[0], c1 = jv.centre[1];
    const Vector3d ref_a = g.frame_a.linear() * Vector3d(0, std::cos(c0), std::sin(c0));
    const Vector3d ref_b = g.frame_b.linear() * Vector3d(0, -std::cos(c1), std::sin(c1));
    AddVectorEquation(VariableVector(jv.w1) - Rotate(joint.link_a, ref_a));
    AddVectorEquation(VariableVector(jv.w2) - Rotate(joint.link_b, ref_b));
    Add(Dot(VariableVector(jv.w1), VariableVector(jv.uni_v)) - Polynomial::Variable(jv.cosine[0]));
    Add(Dot(VariableVector(jv.w2), VariableVector(jv.uni_u)) - Polynomial::Variable(jv.cosine[1]));
    const Interval ranges[2] = {joint.range, joint.range2};
    if (joint.avoid_limits)
      for (int k = 0; k < 2; ++k)
        AddAvoidTerm(joint.avoid_weight, jv.cosine[k], std::min(M_PI, ranges[k].Width() / 2));
  }

  // w * ((1 - cos) / (1 - cos h))^2: 0 at the centre of the range, w at its limits.
  void AddAvoidTerm(double weight, int cos_var, double h) {
    const double span = 1.0 - std::cos(h);
    if (span <= 0.0) return;
    const Polynomial t = (Polynomial::Constant(1) - Polynomial::Variable(cos_var)) * (1.0 / span);
    AddObjective(t * t * weight);
  }

  void AddObjective(const Polynomial& p) {
    out_.system.search = SearchOrder::kMinimize;
    Equation e = p.ToEquation();
    out_.system.objective.insert(out_.system.objective.end(), e.terms.begin(), e.terms.end());
    out_.system.objective_constant -= e.rhs;
  }

  void AddPrismaticAvoidTerms() {
    for (size_t j = 0; j < w_.joints.size(); ++j) {
      const world::Joint& joint = w_.joints[j];
      if (joint.kind != JointKind::kPrismatic || !joint.avoid_limits) continue;
      const double r = joint.range.Width() / 2;
      if (r <= 0) continue;
      const Polynomial t = (Polynomial::Variable(out_.joints[j].displacement) -
                            Polynomial::Constant(joint.range.Mid())) * (1.0 / r);
      AddObjective(t * t * joint.avoid_weight);
    }
  }

  // The non-tree joint j closes a loop: r_A + R_A a_A + delta - r_B - R_B a_B = 0.
  void AddLoopEquations(int j) {
    const world::Joint& joint = w_.joints[j];
    std::vector<TreeStep> to_a, to_b;
    m_.tree().BranchesFromCommonAncestor(joint.link_a, joint.link_b, &to_a, &to_b);
    const Vec3Poly closure = SumOfSteps(to_a) + StepOffset(TreeStep{j, true}) - SumOfSteps(to_b);
    AddVectorEquation(closure);
  }

  // Leaves of the tree on no loop get origin variables so that their position is explicit
  // (FORMATS.md §2.5, open branches); links placed by a free joint already have them.
  void AddOpenBranchOrigins() {
    const KinematicTree& tree = m_.tree();
    for (size_t l = 1; l < w_.links.size(); ++l) {
      if (tree.in_loop[l] || tree.children[l] > 0 || out_.links[l].origin[0] >= 0 ||
          IsConnection(l))
        continue;
      out_.links[l].origin = AddVector(w_.links[l].name + "_r_", "", VariableKind::kSystem,
                                       Interval(-max_coord_, max_coord_));
      open_branch_.push_back(static_cast<int>(l));
    }
  }

  void AddOriginEquations() {
    for (int l : open_branch_)
      AddVectorEquation(SumOfSteps(m_.tree().Branch(l)) - VariableVector(out_.links[l].origin));
    AddPrismaticAvoidTerms();
  }

  bool IsBar(int link) const { return director_only_[link]; }
  bool IsConnection(size_t link) const { return w_.links[link].kind == LinkKind::kConnection; }

  const Mechanism& m_;
  const world::World& w_;
  std::vector<bool> director_only_;
  ScalarFormulation out_;
  double max_coord_ = 0.0;
  std::vector<int> open_branch_;
};

}  // namespace

double MaxCoordinate(const Mechanism& mechanism) {
  const world::World& w = mechanism.world();
  double sum = 0.0;
  for (size_t j = 0; j < w.joints.size(); ++j) {
    const JointGeometry& g = mechanism.geometry(static_cast<int>(j));
    sum += g.anchor_a.norm() + g.anchor_b.norm();
    if (w.joints[j].kind == JointKind::kPrismatic)
      sum += std::max(std::abs(w.joints[j].range.lo), std::abs(w.joints[j].range.hi));
    if (w.joints[j].kind == JointKind::kInPatch)  // the contact may be anywhere on the patch
      for (size_t p = 3; p < w.joints[j].points.size(); ++p) sum += w.joints[j].points[p].norm();
  }
  for (const world::Link& link : w.links)
    sum += link.kind == LinkKind::kDeformX ? link.length_range.hi : link.length;
  return std::max(1.0, sum);
}

ScalarFormulation FormulateScalar(const Mechanism& mechanism, Representation representation) {
  if (representation != Representation::kLinks && representation != Representation::kFlinks)
    throw std::invalid_argument("scalar equations are generated for LINKS and FLINKS only");
  return ScalarGenerator(mechanism, representation).Run();
}

}  // namespace cuik::kinematics
