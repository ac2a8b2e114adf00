#include "singular/singular_equations.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "kinematics/polynomial.h"

namespace cuik::singular {

using Eigen::Vector3d;
using kinematics::ConstantVector;
using kinematics::Polynomial;
using kinematics::ScalarFormulation;
using kinematics::Vec3Poly;
using kinematics::VariableVector;
using world::JointKind;

namespace {

const char* const kAxis[3] = {"x", "y", "z"};

int AddVariable(System& system, const std::string& name, Interval range, bool circular = false) {
  Variable v;
  v.name = name;
  v.range = range;
  v.circular = circular;
  v.where = SourceLocation{system.source_file, 0, 0};
  system.variables.push_back(std::move(v));
  return static_cast<int>(system.variables.size()) - 1;
}

void AddEquation(System& system, const Polynomial& p, EquationRole role = EquationRole::kSystem) {
  Equation eq = p.ToEquation(role);
  if (eq.terms.empty()) return;
  eq.where = SourceLocation{system.source_file, 0, 0};
  system.equations.push_back(std::move(eq));
}

// Positions of link points as polynomials in the formulation's variables (the same expressions
// the generator uses for loop closures).
class PointBuilder {
 public:
  PointBuilder(const kinematics::Mechanism& m, const ScalarFormulation& f) : m_(m), f_(f) {}

  Vec3Poly Rotate(int link, const Vector3d& p, bool scaled = false) const {
    if (link == 0) return ConstantVector(p.x(), p.y(), p.z());
    const kinematics::LinkVariables& lv = f_.links[link];
    if (lv.frame[0][0] < 0)
      throw std::invalid_argument("link '" + m_.world().links[link].name + "' has no frame variables");
    const Vec3Poly u = VariableVector(lv.frame[0]);
    if (scaled) {
      const Polynomial l = Polynomial::Variable(lv.length);
      return {l * u[0], l * u[1], l * u[2]};
    }
    if (lv.frame[1][0] < 0) {  // a bar: only its direction
      if (std::abs(p.y()) > 1e-12 || std::abs(p.z()) > 1e-12)
        throw std::invalid_argument("a point of bar link '" + m_.world().links[link].name +
                                    "' must lie on its X axis");
      return u * p.x();
    }
    Vec3Poly r = u * p.x() + VariableVector(lv.frame[1]) * p.y();
    if (p.z() != 0.0) {
      if (lv.frame[2][0] < 0) throw std::invalid_argument("third axis missing (use FLINKS)");
      r = r + VariableVector(lv.frame[2]) * p.z();
    }
    return r;
  }

  // World position of the origin of link.
  Vec3Poly Origin(int link) const {
    const kinematics::LinkVariables& lv = f_.links[link];
    if (lv.origin[0] >= 0) return VariableVector(lv.origin);
    Vec3Poly sum = ConstantVector(0, 0, 0);
    for (const kinematics::TreeStep& s : m_.tree().Branch(link)) sum = sum + Step(s);
    return sum;
  }

 private:
  Vec3Poly Step(const kinematics::TreeStep& step) const {
    const world::Joint& joint = m_.world().joints[step.joint];
    const kinematics::JointGeometry& g = m_.geometry(step.joint);
    const kinematics::JointVariables& jv = f_.joints[step.joint];
    if (joint.kind == JointKind::kInPatch)
      throw std::invalid_argument("link positions beyond in_patch joints are not supported");
    Vec3Poly delta = ConstantVector(0, 0, 0);
    if (joint.kind == JointKind::kPrismatic) {
      const Vec3Poly axis = Rotate(joint.link_a, g.axis_a);
      const Polynomial d = Polynomial::Variable(jv.displacement);
      delta = {d * axis[0], d * axis[1], d * axis[2]};
    } else if (joint.kind == JointKind::kFree) {
      delta = VariableVector(joint.link_a == 0 ? f_.links[joint.link_b].origin : jv.translation);
    }
    const Vec3Poly forward = Rotate(joint.link_a, g.anchor_a, g.a_length_scaled) + delta -
                             Rotate(joint.link_b, g.anchor_b, g.b_length_scaled);
    return step.forward ? forward : forward * -1.0;
  }

  const kinematics::Mechanism& m_;
  const ScalarFormulation& f_;
};

int LinkIndex(const kinematics::Mechanism& m, const std::string& name) {
  const auto& links = m.world().links;
  for (size_t l = 0; l < links.size(); ++l)
    if (links[l].name == name) return static_cast<int>(l);
  throw std::invalid_argument("unknown link '" + name + "'");
}

// t in [0,1], t^2 - cos = -cos(h): the old lower bound of cos becomes the fold t = 0.
// A cosine range reaching -1 (a half range of pi: a full turn or a cone of pi) is no limit: the
// fold t = 0 would sit at the opposite configuration, which is not one.
void ReencodeAngle(int cos_var, SingularSystem& s) {
  System& sys = s.system();
  if (sys.variables[cos_var].range.lo <= -1.0) return;
  const int t = AddVariable(sys, sys.variables[cos_var].name + "_sing", Interval(0.0, 1.0));
  const double lower = sys.variables[cos_var].range.lo;
  AddEquation(sys, Polynomial::Variable(t) * Polynomial::Variable(t) - Polynomial::Variable(cos_var) +
                       Polynomial::Constant(lower));
  s.limit_variables.push_back(t);
}

// x = m + r*s, s^2 + c^2 = 1 with c >= 0: both ends of [a,b] become folds c = 0.
void ReencodeLinear(int var, Interval range, SingularSystem& s) {
  if (!(range.Width() > 0.0) || !std::isfinite(range.Width())) return;
  System& sys = s.system();
  const std::string name = sys.variables[var].name;  // a copy: AddVariable may reallocate
  const int sv = AddVariable(sys, name + "_sing_sin", Interval(-1.0, 1.0));
  const int cv = AddVariable(sys, name + "_sing_cos", Interval(0.0, 1.0));
  AddEquation(sys, Polynomial::Variable(var) - Polynomial::Variable(sv, range.Width() / 2) -
                       Polynomial::Constant(range.Mid()));
  AddEquation(sys, Polynomial::Variable(sv) * Polynomial::Variable(sv) +
                       Polynomial::Variable(cv) * Polynomial::Variable(cv) - Polynomial::Constant(1));
  s.limit_variables.push_back(cv);
}

int FindOrAdd(System& sys, const std::string& name, Interval range, bool circular = false) {
  const int v = sys.FindVariable(name);
  return v >= 0 ? v : AddVariable(sys, name, range, circular);
}

}  // namespace

CoordinateSpec ParseCoordinate(const std::string& text) {
  CoordinateSpec spec;
  spec.text = text;
  const size_t dot = text.rfind('.');
  if (dot == std::string::npos) {
    if (text.empty()) throw std::invalid_argument("empty coordinate");
    spec.component = -1;  // a variable name
    return spec;
  }
  const std::string c = text.substr(dot + 1);
  if (c == "x" || c == "y" || c == "z") spec.component = c[0] - 'x';
  else if (c == "rz") spec.component = 3;
  else throw std::invalid_argument("coordinate '" + text + "': the component must be x, y, z or rz");
  std::string link = text.substr(0, dot);
  const size_t at = link.find('@');
  if (at != std::string::npos) {
    std::string p = link.substr(at + 1);
    for (char& ch : p) if (ch == ':') ch = ' ';
    std::istringstream in(p);
    if (!(in >> spec.point.x() >> spec.point.y() >> spec.point.z()) || !(in >> std::ws).eof())
      throw std::invalid_argument("coordinate '" + text + "': the point must be @px:py:pz");
    link = link.substr(0, at);
  }
  if (link.empty()) throw std::invalid_argument("coordinate '" + text + "' names no link");
  spec.link = link;
  return spec;
}

SingularSystem SingularEquations(const kinematics::Mechanism& mechanism, const Params& params) {
  SingularSystem s;
  s.generated = kinematics::GenerateSystem(mechanism, Representation::kFlinks, params);
  System& sys = s.system();
  sys.search = SearchOrder::kDepthFirst;
  sys.objective.clear();
  sys.objective_constant = 0.0;
  const ScalarFormulation& f = *s.generated.scalar;
  const auto& joints = mechanism.world().joints;
  for (size_t j = 0; j < joints.size(); ++j) {
    const kinematics::JointVariables& jv = f.joints[j];
    for (int c : jv.cosine)
      if (c >= 0) ReencodeAngle(c, s);
    if (jv.displacement >= 0) ReencodeLinear(jv.displacement, joints[j].range, s);
    if (joints[j].kind == JointKind::kInPatch) {
      ReencodeLinear(jv.patch[0], sys.variables[jv.patch[0]].range, s);
      ReencodeLinear(jv.patch[1], sys.variables[jv.patch[1]].range, s);
    }
  }
  return s;
}

std::array<int, 3> AddPointPosition(const kinematics::Mechanism& mechanism, const std::string& link,
                                    const Eigen::Vector3d& point, SingularSystem& s) {
  const int l = LinkIndex(mechanism, link);
  const ScalarFormulation& f = *s.generated.scalar;
  System& sys = s.system();
  const bool origin = point.isZero(0.0);
  if (origin && f.links[l].origin[0] >= 0) return f.links[l].origin;
  for (const SingularSystem::Point& added : s.points)
    if (added.link == l && added.point == point) return added.ids;
  const PointBuilder builder(mechanism, f);
  const Vec3Poly position = builder.Origin(l) + builder.Rotate(l, point);
  const double bound = kinematics::MaxCoordinate(mechanism) + point.norm();
  std::string prefix = link + (origin ? "_r_" : "_p_");
  if (!origin && sys.FindVariable(prefix + "x") >= 0) {
    std::ostringstream tag;
    tag << link << "_p" << sys.variables.size() << "_";
    prefix = tag.str();
  }
  std::array<int, 3> ids;
  for (int c = 0; c < 3; ++c) {
    const bool existed = sys.FindVariable(prefix + kAxis[c]) >= 0;
    ids[c] = FindOrAdd(sys, prefix + kAxis[c], Interval(-bound, bound));
    if (!existed) AddEquation(sys, position[c] - Polynomial::Variable(ids[c]), EquationRole::kCoord);
  }
  s.points.push_back({l, point, ids});
  return ids;
}

int AddCoordinate(const kinematics::Mechanism& mechanism, const CoordinateSpec& spec,
                  SingularSystem& s) {
  System& sys = s.system();
  if (spec.component < 0) {
    const int v = sys.FindVariable(spec.text);
    if (v < 0) throw std::invalid_argument("unknown variable '" + spec.text + "'");
    return v;
  }
  if (spec.component < 3) return AddPointPosition(mechanism, spec.link, spec.point, s)[spec.component];
  const int l = LinkIndex(mechanism, spec.link);
  if (l == 0) throw std::invalid_argument("the ground link does not rotate");
  const kinematics::LinkVariables& lv = s.generated.scalar->links[l];
  const std::string name = spec.link + "_rz";
  if (sys.FindVariable(name) >= 0) return sys.FindVariable(name);
  const int a = AddVariable(sys, name, Interval(-M_PI, M_PI), /*circular=*/true);
  Equation c, sn;
  c.terms = {Monomial{1.0, {Factor{a, FactorKind::kCos, 1}}}, Monomial{-1.0, {Factor{lv.frame[0][0]}}}};
  sn.terms = {Monomial{1.0, {Factor{a, FactorKind::kSin, 1}}}, Monomial{-1.0, {Factor{lv.frame[0][1]}}}};
  for (Equation* e : {&c, &sn}) {
    e->role = EquationRole::kCoord;
    e->where = SourceLocation{sys.source_file, 0, 0};
    e->Normalize();
    sys.equations.push_back(*e);
  }
  return a;
}

}  // namespace cuik::singular
