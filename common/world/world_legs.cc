// FileParser: the joints that create a bar link (FORMATS.md §2.3): sph_sph, sph_prs_sph, spring,
// xyspring, and the connection links c_cable, c_spring, c_leg. The bar lies along +X of its own
// frame (see Link in world.h for the length convention of each LinkKind).
#include <cmath>
#include <set>

#include "world/world_parser.h"
#include "world/world_reader.h"

namespace cuik::world {

namespace {

enum class Leg { kSphSph, kSphPrsSph, kSpring, kXySpring, kCable, kCSpring, kCLeg };

Leg LegOf(const Token& t) {
  const std::string w = ToUpper(t.text);
  if (w == "SPH_SPH") return Leg::kSphSph;
  if (w == "SPH_PRS_SPH") return Leg::kSphPrsSph;
  if (w == "SPRING") return Leg::kSpring;
  if (w == "XYSPRING") return Leg::kXySpring;
  if (w == "C_CABLE") return Leg::kCable;
  if (w == "C_SPRING") return Leg::kCSpring;
  return Leg::kCLeg;
}

bool IsConnection(Leg leg) {
  return leg == Leg::kCable || leg == Leg::kCSpring || leg == Leg::kCLeg;
}
bool IsDeformable(Leg leg) {
  return leg == Leg::kSphPrsSph || leg == Leg::kSpring || leg == Leg::kXySpring;
}
bool IsSpring(Leg leg) { return leg == Leg::kSpring || leg == Leg::kXySpring; }

// Which options each kind of leg takes.
bool Allowed(Leg leg, const std::string& option) {
  if (option == "LENGTH") return leg == Leg::kSphSph;
  if (option == "RANGE") return IsDeformable(leg);
  if (option == "REST" || option == "STIFFNESS") return IsSpring(leg) || IsConnection(leg);
  if (option == "MASS" || option == "DYNAMICS") return !IsConnection(leg);
  return true;  // radius, granularity, colour, hidden/decoration
}

Shape Primitive(ShapeKind kind, double radius, std::vector<Eigen::Vector3d> points) {
  Shape s;
  s.kind = kind;
  s.radius = radius;
  s.points = std::move(points);
  return s;
}

}  // namespace

void FileParser::ParseLeg(const Token& keyword) {
  const Leg leg = LegOf(keyword);
  const std::string kind_name = ToUpper(keyword.text);
  const Token name = tokens_.Next();
  Link bar;
  bar.name = ReadDeclaredName(name, "a leg link");
  tokens_.Expect(":", "after the name of the " + kind_name + " link");
  int ends[2];
  Eigen::Vector3d points[2];
  Token point_at[2];
  for (int side = 0; side < 2; ++side) {
    const Token link = tokens_.Next();
    if (link.kind != TokenKind::kIdentifier)
      Fail(link, "expected a link name, found " + Describe(link));
    ends[side] =
        FindLinkOrFail(link, ReadReference(link), side == 0 ? "(first link)" : "(second link)");
    point_at[side] = tokens_.Peek();
    points[side] = Point(nullptr, ends[side]);
  }
  if (ends[0] == ends[1]) Fail(keyword, "a " + kind_name + " must join two different links");

  // Options, in any order, each at most once.
  std::set<std::string> seen;
  Shape style;  // colour, granularity and status of the bar's shapes
  double radius = -1.0;
  JointDynamics dynamics;
  for (;;) {
    const Token t = tokens_.Peek();
    std::string option = t.kind == TokenKind::kIdentifier ? ToUpper(t.text) : "";
    if (StartsColor()) option = "COLOR";
    if (option == "HIDDEN" || option == "DECORATION") option = "STATUS";
    if (option == "INERTIA" || option == "INERTIAL") option = "MASS";
    if (option == "TORQUE" || option == "FORCE") option = "EFFORT";
    const bool dynamic = option == "VELOCITY" || option == "ACCELERATION" || option == "EFFORT" ||
                         option == "COST" || option == "FRICTION" || option == "DAMPING";
    static const std::set<std::string> kOptions = {
        "LENGTH", "RANGE", "RADIUS", "GRANULARITY", "COLOR", "STATUS", "MASS", "REST", "STIFFNESS"};
    if (!dynamic && kOptions.count(option) == 0) break;
    if (!Allowed(leg, dynamic ? "DYNAMICS" : option))
      Fail(t, "'" + std::string(t.text) + "' is not an option of " + kind_name);
    if (!seen.insert(option).second) Fail(t, "option '" + std::string(t.text) + "' repeated");
    if (dynamic) {
      ParseDynamicsOption(dynamics);
    } else if (option == "COLOR") {
      bar.color = ParseColor();
    } else if (option == "STATUS") {
      style.status =
          tokens_.Next().IsWord("HIDDEN") ? ShapeStatus::kHidden : ShapeStatus::kDecoration;
    } else if (option == "MASS") {
      ParseLinkDynamics(bar);
    } else if (option == "RANGE") {
      tokens_.Next();
      bar.length_range = Range("the leg length");
      if (!(bar.length_range.lo >= 0.0)) Fail(t, "leg lengths must not be negative");
      if (!(bar.length_range.hi > 0.0)) Fail(t, "the leg length range must include lengths > 0");
    } else if (option == "GRANULARITY") {
      tokens_.Next();
      style.granularity = GranularityValue();
    } else {
      tokens_.Next();
      const double v = Expr();
      if (option == "LENGTH" && !(v > 0.0)) Fail(t, "the leg length must be positive");
      if (option == "RADIUS" && !(v > 0.0)) Fail(t, "the leg radius must be positive");
      if ((option == "REST" || option == "STIFFNESS") && !(v >= 0.0))
        Fail(t, "the " + ToUpper(option) + " value must not be negative");
      if (option == "LENGTH") bar.length = v;
      if (option == "RADIUS") radius = v;
      if (option == "REST") bar.rest_length = v;
      if (option == "STIFFNESS") bar.stiffness = v;
    }
  }
  const auto require = [&](const char* option, const char* syntax) {
    if (!seen.count(option))
      Fail(tokens_.Peek(),
           kind_name + " needs '" + syntax + "', found " + Describe(tokens_.Peek()));
  };
  require("RADIUS", "radius r");
  if (leg == Leg::kSphSph) require("LENGTH", "length L");
  if (IsDeformable(leg)) require("RANGE", "range [lmin,lmax]");

  // The bar's geometry: on kDeformX/kConnection links X runs over [0, 1] of the current length.
  const double end = leg == Leg::kSphSph ? bar.length : 1.0;
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero(), tip(end, 0, 0);
  if (leg == Leg::kSphSph || leg == Leg::kSphPrsSph) {
    bar.kind = leg == Leg::kSphSph ? LinkKind::kAxisX : LinkKind::kDeformX;
    bar.shapes = {Primitive(ShapeKind::kSphere, 1.5 * radius, {origin}),
                  Primitive(ShapeKind::kCylinder, radius, {origin, tip}),
                  Primitive(ShapeKind::kSphere, 1.5 * radius, {tip})};
  } else {
    // Springs and cables leave a gap at both ends so they do not touch what they hang from.
    bar.kind = IsConnection(leg) ? LinkKind::kConnection : LinkKind::kDeformX;
    bar.shapes = {Primitive(ShapeKind::kCylinder, radius, {{0.1, 0, 0}, {0.9, 0, 0}})};
  }
  for (Shape& s : bar.shapes) {
    s.color = bar.color;
    s.status = style.status;
    s.granularity = style.granularity;
    s.where = Where(keyword);
    if (++build_.shapes > kMaxShapes)
      Fail(keyword, "too many shapes (at most " + std::to_string(kMaxShapes) + ")");
  }
  if (IsConnection(leg)) {
    bar.connection = leg == Leg::kCable     ? ConnectionKind::kCable
                     : leg == Leg::kCSpring ? ConnectionKind::kSpring
                                            : ConnectionKind::kLeg;
    bar.connected = {ends[0], ends[1]};
    bar.connection_points = {points[0], points[1]};
  }
  const int id = AddLink(std::move(bar), name);
  if (IsConnection(leg)) return;  // drawn and checked for collisions, imposes nothing

  Joint lower, upper;
  lower.link_a = ends[0];
  lower.link_b = id;
  upper.link_a = id;
  upper.link_b = ends[1];
  lower.dynamics = upper.dynamics = dynamics;
  if (leg == Leg::kXySpring) {
    // Planar: revolute end joints about +Z, attached in the XY planes of both links.
    for (int side = 0; side < 2; ++side)
      if (std::fabs(points[side].z()) > 1e-10)
        Fail(point_at[side], "xyspring points must lie in the XY plane (z = 0)");
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    lower.kind = upper.kind = JointKind::kRevolute;
    lower.points = {points[0], points[0] + z, origin, z};
    upper.points = {tip, tip + z, points[1], points[1] + z};
  } else {
    lower.kind = upper.kind = JointKind::kSpherical;
    lower.points = {points[0], origin};
    upper.points = {tip, points[1]};
  }
  AddJoint(std::move(lower), keyword);
  AddJoint(std::move(upper), keyword);
}

}  // namespace cuik::world
