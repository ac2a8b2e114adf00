// FileParser: [JOINTS] fix, revolute, crevolute, prismatic, spherical, universal, in_patch (legs
// are in world_legs.cc).
#include <cmath>

#include "world/world_parser.h"
#include "world/world_reader.h"

namespace cuik::world {

namespace {

constexpr double kMinLength = 1e-10;  // shorter axis or reference vectors are null

}  // namespace

int FileParser::AddJoint(Joint joint, const Token& at) {
  World& w = build_.world;
  if (static_cast<int>(w.joints.size()) >= kMaxJoints)
    Fail(at, "too many joints (at most " + std::to_string(kMaxJoints) + ")");
  joint.where = Where(at);
  w.joints.push_back(std::move(joint));
  return static_cast<int>(w.joints.size()) - 1;
}

void FileParser::ParseJoints() {
  while (!AtStatementEnd()) ParseJoint();
}

void FileParser::ParseJoint() {
  const Token keyword = tokens_.Next();
  const std::string word = keyword.kind == TokenKind::kIdentifier ? ToUpper(keyword.text) : "";
  bool revolute = false;
  if (word == "FIX") {
    ParseFix(keyword);
  } else if (word == "REVOLUTE" || word == "CREVOLUTE") {
    ParseAxisJoint(keyword, word == "REVOLUTE" ? JointKind::kRevolute : JointKind::kCRevolute);
    revolute = true;
  } else if (word == "PRISMATIC") {
    ParseAxisJoint(keyword, JointKind::kPrismatic);
  } else if (word == "SPHERICAL") {
    ParseSpherical(keyword);
  } else if (word == "UNIVERSAL") {
    ParseUniversal(keyword);
  } else if (word == "IN_PATCH") {
    ParseInPatch(keyword);
  } else if (word == "SPH_SPH" || word == "SPH_PRS_SPH" || word == "SPRING" || word == "XYSPRING" ||
             word == "C_CABLE" || word == "C_SPRING" || word == "C_LEG") {
    ParseLeg(keyword);
  } else {
    Fail(keyword,
         "expected a joint (fix, revolute, crevolute, prismatic, spherical, universal, "
         "in_patch, sph_sph, sph_prs_sph, spring, xyspring, c_cable, c_spring, c_leg), "
         "found " +
             Describe(keyword));
  }
  build_.previous_revolute = revolute;
}

// `A <points_a points> B <points_b points>` after `kind :`; `+()` offsets refer to the previous
// point on the same link, vertex numbers to the link's bodies.
std::vector<Token> FileParser::LinkPair(const Token& keyword, Joint& joint, int points_a,
                                        int points_b) {
  tokens_.Expect(":", "after " + ToUpper(keyword.text));
  std::vector<Token> starts;
  joint.points.reserve(points_a + points_b);
  for (int side = 0; side < 2; ++side) {
    const Token name = tokens_.Next();
    if (name.kind != TokenKind::kIdentifier)
      Fail(name, "expected a link name, found " + Describe(name));
    const int link =
        FindLinkOrFail(name, ReadReference(name), side == 0 ? "(first link)" : "(second link)");
    (side == 0 ? joint.link_a : joint.link_b) = link;
    const int n = side == 0 ? points_a : points_b;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d* previous = i > 0 ? &joint.points.back() : nullptr;
      starts.push_back(tokens_.Peek());
      const Eigen::Vector3d p = Point(previous, link);
      joint.points.push_back(p);
    }
  }
  if (joint.link_a == joint.link_b)
    Fail(keyword, "a joint must join two different links ('" +
                      build_.world.links[joint.link_a].name + "' twice)");
  return starts;
}

Eigen::Vector3d FileParser::Axis(const Token& at, const Eigen::Vector3d& from,
                                 const Eigen::Vector3d& to) {
  const Eigen::Vector3d axis = to - from;
  if (axis.norm() < kMinLength)
    Fail(at, "the joint axis has zero length (its two points coincide)");
  return axis;
}

void FileParser::CheckReference(const Token& at, const Eigen::Vector3d& reference,
                                const Eigen::Vector3d* axis) {
  if (reference.norm() < kMinLength)
    Fail(at, "null reference vector (the reference point coincides with the joint point)");
  if (axis == nullptr) return;
  const double cosine = reference.dot(*axis) / (reference.norm() * axis->norm());
  if (std::fabs(cosine) > kPerpendicularTolerance)
    Fail(at, "the reference vector is not perpendicular to the rotation axis (cosine " +
                 std::to_string(cosine) + ")");
}

void FileParser::ParseFix(const Token& keyword) {
  Joint joint;
  joint.kind = JointKind::kFix;
  LinkPair(keyword, joint, 0, 0);
  joint.transform = Transforms();
  AddJoint(std::move(joint), keyword);
}

void FileParser::ParseAxisJoint(const Token& keyword, JointKind kind) {
  Joint joint;
  joint.kind = kind;
  const std::vector<Token> at = LinkPair(keyword, joint, 2, 2);
  Axis(at[1], joint.points[0], joint.points[1]);
  Axis(at[3], joint.points[2], joint.points[3]);
  if (kind == JointKind::kPrismatic) {
    if (!tokens_.Peek().IsWord("RANGE"))
      Fail(tokens_.Peek(),
           "a prismatic joint needs 'range [lo,hi]', found " + Describe(tokens_.Peek()));
    tokens_.Next();
    joint.range = Range("the prismatic range");
    joint.has_range = true;
    ParseAvoidLimits(joint);
  } else {
    ParseRevoluteLimits(joint);
  }
  if (kind == JointKind::kCRevolute) {
    const std::vector<Joint>& joints = build_.world.joints;
    if (!build_.previous_revolute || joints.empty())
      Fail(keyword, "a crevolute joint must follow a revolute (or crevolute) joint");
    const int master = joints.back().kind == JointKind::kCRevolute
                           ? joints.back().coupled_to
                           : static_cast<int>(joints.size()) - 1;
    if (!joints[master].has_range)
      Fail(keyword, "a crevolute joint must follow a revolute joint with limits ('range')");
    joint.coupled_to = master;
  }
  ParseDynamics(joint);
  AddJoint(std::move(joint), keyword);
}

// `range [lo,hi] [reference] (R1) (R2) [avoid limits [w]] | reference (R1) (R2)`.
void FileParser::ParseRevoluteLimits(Joint& joint) {
  const bool range = tokens_.Peek().IsWord("RANGE");
  if (!range && !tokens_.Peek().IsWord("REFERENCE")) return;
  tokens_.Next();
  if (range) {
    joint.range = Range("the revolute range");
    joint.has_range = true;
    AcceptWord("REFERENCE");
  }
  joint.has_reference = true;
  for (int side = 0; side < 2; ++side) {
    const Token at = tokens_.Peek();
    const Eigen::Vector3d& anchor = joint.points[2 * side];
    const Eigen::Vector3d r = Point(&anchor, side == 0 ? joint.link_a : joint.link_b);
    const Eigen::Vector3d axis = joint.points[2 * side + 1] - anchor;
    joint.reference[side] = r - anchor;
    CheckReference(at, joint.reference[side], &axis);
  }
  if (range) ParseAvoidLimits(joint);
}

void FileParser::ParseSpherical(const Token& keyword) {
  Joint joint;
  joint.kind = JointKind::kSpherical;
  LinkPair(keyword, joint, 1, 1);
  if (AcceptWord("RANGE")) {
    const Token open = tokens_.Expect("[", "to open the cone angle '[alpha]'");
    const double alpha = Expr();
    tokens_.Expect("]", "to close the cone angle '[alpha]'");
    if (!(alpha >= 0.0)) Fail(open, "the cone angle of a spherical joint must not be negative");
    joint.range = Interval(0.0, alpha);
    joint.has_range = joint.has_reference = true;
    for (int side = 0; side < 2; ++side) {
      const Token at = tokens_.Peek();
      const Eigen::Vector3d& anchor = joint.points[side];
      joint.reference[side] = Point(&anchor, side == 0 ? joint.link_a : joint.link_b) - anchor;
      CheckReference(at, joint.reference[side], nullptr);
    }
    ParseAvoidLimits(joint);
  }
  ParseDynamics(joint);
  AddJoint(std::move(joint), keyword);
}

// `A (Q1) (P1) B (Q2) (R2) [range [a1,b1] (S1) [a2,b2] (T2) [avoid limits] | reference (S1) (T2)]`
void FileParser::ParseUniversal(const Token& keyword) {
  Joint joint;
  joint.kind = JointKind::kUniversal;
  const std::vector<Token> at = LinkPair(keyword, joint, 2, 2);
  const Eigen::Vector3d axis1 = Axis(at[1], joint.points[0], joint.points[1]);
  const Eigen::Vector3d axis2 = Axis(at[3], joint.points[2], joint.points[3]);
  const bool range = tokens_.Peek().IsWord("RANGE");
  if (range || tokens_.Peek().IsWord("REFERENCE")) {
    tokens_.Next();
    joint.has_range = range;
    joint.has_reference = true;
    for (int side = 0; side < 2; ++side) {
      if (range) (side == 0 ? joint.range : joint.range2) = Range("a universal joint range");
      const Token at = tokens_.Peek();
      const Eigen::Vector3d& anchor = joint.points[2 * side];
      joint.reference[side] = Point(&anchor, side == 0 ? joint.link_a : joint.link_b) - anchor;
      CheckReference(at, joint.reference[side], side == 0 ? &axis1 : &axis2);
    }
    if (range) ParseAvoidLimits(joint);
    if (joint.range2.Width() == 0.0) joint.avoid_limits = false;
  }
  ParseDynamics(joint);
  AddJoint(std::move(joint), keyword);
}

void FileParser::ParseInPatch(const Token& keyword) {
  Joint joint;
  joint.kind = JointKind::kInPatch;
  const std::vector<Token> at = LinkPair(keyword, joint, 2, 4);
  Axis(at[1], joint.points[0], joint.points[1]);
  ParseAvoidLimits(joint);
  ParseDynamics(joint);
  AddJoint(std::move(joint), keyword);
}

void FileParser::ParseAvoidLimits(Joint& joint) {
  if (!AcceptWord("AVOID")) return;
  ExpectWord("LIMITS", "after AVOID");
  joint.avoid_limits = true;
  if (StartsExpression(tokens_.Peek())) joint.avoid_weight = Expr();
  // As in the original: a zero-width range leaves nothing to stay away from.
  if (joint.has_range && joint.range.Width() == 0.0) joint.avoid_limits = false;
}

void FileParser::ParseDynamics(Joint& joint) {
  while (ParseDynamicsOption(joint.dynamics)) {
  }
}

bool FileParser::ParseDynamicsOption(JointDynamics& d) {
  const Token& t = tokens_.Peek();
  std::optional<double>* slot = nullptr;
  double* plain = nullptr;
  if (t.IsWord("VELOCITY")) slot = &d.velocity;
  if (t.IsWord("ACCELERATION")) slot = &d.acceleration;
  if (t.IsWord("EFFORT") || t.IsWord("TORQUE") || t.IsWord("FORCE")) slot = &d.effort;
  if (t.IsWord("COST")) slot = &d.cost;
  if (t.IsWord("FRICTION")) plain = &d.friction;
  if (t.IsWord("DAMPING")) plain = &d.damping;
  if (slot == nullptr && plain == nullptr) return false;
  tokens_.Next();
  const double value = std::fabs(Expr());  // the original keeps magnitudes
  if (slot != nullptr) *slot = value;
  if (plain != nullptr) *plain = value;
  return true;
}

}  // namespace cuik::world
