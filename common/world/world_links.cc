// FileParser: [LINKS] (shapes, mass, inertia, inertial frame) and [OBSTACLES].
#include "world/world_keywords.h"
#include "world/world_parser.h"
#include "world/world_reader.h"

namespace cuik::world {

namespace {

// Inertia of the shortcut shapes of FORMATS.md §2.2 about the principal axes, for a mass m.
Eigen::Matrix3d Diagonal(double x, double y, double z) {
  return Eigen::Vector3d(x, y, z).asDiagonal();
}

int AxisOf(const Token& t) {  // the X/Y/Z suffix of rod_x, cylinder_y, ...
  return std::toupper(static_cast<unsigned char>(t.text.back())) - 'X';
}

}  // namespace

int FileParser::AddLink(Link link, const Token& at) {
  World& w = build_.world;
  if (static_cast<int>(w.links.size()) >= kMaxLinks)
    Fail(at, "too many links (at most " + std::to_string(kMaxLinks) + ")");
  link.where = Where(at);
  w.links.push_back(std::move(link));
  build_.collisions.AddLink();
  return static_cast<int>(w.links.size()) - 1;
}

void FileParser::ParseLinks() {
  while (!AtStatementEnd()) ParseLink();
}

void FileParser::ParseLink() {
  const Token name = tokens_.Next();
  if (name.kind == TokenKind::kIdentifier && IsWorldKeyword(name.text))
    Fail(name, "expected a link name, found the keyword '" + std::string(name.text) +
                   "' (is a ':' missing after the link name before it?)");
  Link link;
  link.name = ReadDeclaredName(name, "a link");
  if (tokens_.Peek().Is(":") || tokens_.Peek().Is("-")) {
    link.end_effector = tokens_.Next().Is("-");
    if (StartsColor()) link.color = ParseColor();
    while (StartsShape()) link.shapes.push_back(ParseShape(link.color));
    ParseLinkDynamics(link);
    if (StartsShape())
      Fail(tokens_.Peek(), "the shapes of a link must come before its mass and inertia");
  }
  AddLink(std::move(link), name);
}

void FileParser::ParseLinkDynamics(Link& link) {
  std::function<Eigen::Matrix3d(double)> inertia;
  bool mass = false, frame = false;
  for (;;) {
    const Token t = tokens_.Peek();
    if (t.IsWord("MASS")) {
      if (mass) Fail(t, "the mass is given twice");
      tokens_.Next();
      link.mass = Expr();
      if (!(link.mass >= 0.0)) Fail(t, "the mass must not be negative");
      mass = true;
    } else if (t.IsWord("INERTIA")) {
      if (inertia) Fail(t, "the inertia matrix is given twice");
      tokens_.Next();
      ExpectWord("MATRIX", "after INERTIA");
      inertia = ParseInertia();
    } else if (t.IsWord("INERTIAL")) {
      if (frame) Fail(t, "the inertial frame is given twice");
      tokens_.Next();
      ExpectWord("FRAME", "after INERTIAL");
      link.inertial_frame = Transforms();
      frame = true;
    } else {
      break;
    }
  }
  if (inertia) link.inertia = inertia(link.mass);  // shortcuts use the declared mass
}

std::function<Eigen::Matrix3d(double)> FileParser::ParseInertia() {
  const Token t = tokens_.Peek();
  const auto args = [&](int n) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) {
      if (i > 0) tokens_.Expect(",", "between inertia parameters");
      v.push_back(Expr());
    }
    return v;
  };
  const std::string word = t.kind == TokenKind::kIdentifier ? ToUpper(t.text) : "";
  if (word == "SOLID") {
    tokens_.Next();
    const Token shape = tokens_.Next();
    if (shape.IsWord("SPHERE")) {
      const double r = args(1)[0];
      return [r](double m) -> Eigen::Matrix3d { return Diagonal(1, 1, 1) * (0.4 * m * r * r); };
    }
    const std::string s = ToUpper(shape.text);
    if (s != "CYLINDER_X" && s != "CYLINDER_Y" && s != "CYLINDER_Z")
      Fail(shape, "expected SPHERE or CYLINDER_X/Y/Z after SOLID, found " + Describe(shape));
    const std::vector<double> v = args(2);  // r, L
    const int axis = AxisOf(shape);
    return [v, axis](double m) -> Eigen::Matrix3d {
      Eigen::Vector3d d = Eigen::Vector3d::Constant(m * (3 * v[0] * v[0] + v[1] * v[1]) / 12);
      d[axis] = m * v[0] * v[0] / 2;
      return Eigen::Matrix3d(d.asDiagonal());
    };
  }
  if (word == "ROD_X" || word == "ROD_Y" || word == "ROD_Z") {
    tokens_.Next();
    const double l = args(1)[0];
    const int axis = AxisOf(t);
    return [l, axis](double m) -> Eigen::Matrix3d {
      Eigen::Vector3d d = Eigen::Vector3d::Constant(m * l * l / 12);
      d[axis] = 0;
      return Eigen::Matrix3d(d.asDiagonal());
    };
  }
  if (word == "CYLINDER_X" || word == "CYLINDER_Y" || word == "CYLINDER_Z") {
    tokens_.Next();
    const std::vector<double> v = args(3);  // inner radius, outer radius, length
    if (v[0] >= v[1]) Fail(t, "the inner radius of a hollow cylinder must be below the outer one");
    const int axis = AxisOf(t);
    return [v, axis](double m) -> Eigen::Matrix3d {
      const double rr = v[0] * v[0] + v[1] * v[1];
      Eigen::Vector3d d = Eigen::Vector3d::Constant(m * (3 * rr + v[2] * v[2]) / 12);
      d[axis] = m * rr / 2;
      return Eigen::Matrix3d(d.asDiagonal());
    };
  }
  if (word == "SPHERE") {
    tokens_.Next();
    const double r = args(1)[0];
    return [r](double m) -> Eigen::Matrix3d { return Diagonal(1, 1, 1) * (2.0 / 3.0 * m * r * r); };
  }
  if (word == "BOX" || word == "ELLIPSOID") {
    tokens_.Next();
    const std::vector<double> v = args(3);
    const double k = word == "BOX" ? 1.0 / 12 : 1.0 / 5;
    return [v, k](double m) -> Eigen::Matrix3d {
      return Diagonal(k * m * (v[1] * v[1] + v[2] * v[2]), k * m * (v[0] * v[0] + v[2] * v[2]),
                      k * m * (v[0] * v[0] + v[1] * v[1]));
    };
  }
  const std::vector<double> v = args(6);  // Ixx, Ixy, Ixz, Iyy, Iyz, Izz
  Eigen::Matrix3d i;
  i << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  return [i](double) -> Eigen::Matrix3d { return i; };
}

void FileParser::ParseObstacles() {
  World& w = build_.world;
  while (!AtStatementEnd()) {
    const Token name = tokens_.Next();
    Obstacle obstacle;
    obstacle.name = ReadDeclaredName(name, "an obstacle");
    obstacle.where = Where(name);
    tokens_.Expect(":", "after the obstacle name");
    if (!StartsShape())
      Fail(tokens_.Peek(),
           "expected a shape (body, box, prism, sphere, cylinder, line or "
           "segments), found " +
               Describe(tokens_.Peek()));
    obstacle.shape = ParseShape(Color{});
    if (static_cast<int>(w.obstacles.size()) >= kMaxObstacles)
      Fail(name, "too many obstacles (at most " + std::to_string(kMaxObstacles) + ")");
    build_.collisions.AddObstacle(obstacle.shape.status == ShapeStatus::kDecoration);
    w.obstacles.push_back(std::move(obstacle));
  }
}

}  // namespace cuik::world
