// FileParser: points, colours, transforms and shapes.
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "world/world_parser.h"
#include "world/world_reader.h"

namespace cuik::world {

namespace {

bool IsIntegerLiteral(const Token& t) {
  return t.kind == TokenKind::kNumber &&
         std::all_of(t.text.begin(), t.text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

struct NamedColor {
  const char* name;
  Color color;
};
constexpr NamedColor kColors[] = {
    {"RED", {1, 0, 0}},    {"GREEN", {0, 1, 0}},      {"BLUE", {0, 0, 1}},
    {"BLACK", {0, 0, 0}},  {"GREY", {0.7, 0.7, 0.7}}, {"WHITE", {1, 1, 1}},
    {"YELLOW", {1, 1, 0}}, {"PURPLE", {1, 0, 1}},     {"CYAN", {0, 1, 1}},
};
constexpr int kMaxColorDepth = 50;

const NamedColor* FindColor(const Token& t) {
  for (const NamedColor& c : kColors)
    if (t.IsWord(c.name)) return &c;
  return nullptr;
}

double Clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

}  // namespace

// --- points

Eigen::Vector3d FileParser::OffsetPoint(const Eigen::Vector3d& anchor) {
  tokens_.Expect("+", "before an offset '+(dx,dy,dz)'");
  tokens_.Expect("(", "after '+'");
  Eigen::Vector3d d;
  for (int k = 0; k < 3; ++k) {
    d[k] = Expr();
    tokens_.Expect(k < 2 ? "," : ")", "in an offset '+(dx,dy,dz)'");
  }
  return anchor + d;
}

Eigen::Vector3d FileParser::Point(const Eigen::Vector3d* previous, int link) {
  const Token& t = tokens_.Peek();
  if (t.Is("+") && tokens_.Peek(1).Is("(")) {
    if (previous == nullptr)
      Fail(t, "an offset '+(dx,dy,dz)' needs a previous point on the same link");
    return OffsetPoint(*previous);
  }
  if (IsIntegerLiteral(t)) return VertexReference(link);
  if (!t.Is("("))
    Fail(t, "expected a point '(x,y,z)'" +
                std::string(previous ? ", an offset '+(dx,dy,dz)'" : "") +
                (link >= 0 ? " or a vertex number" : "") + ", found " + Describe(t));
  tokens_.Next();
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k) {
    p[k] = Expr();
    tokens_.Expect(k < 2 ? "," : ")", "in a point '(x,y,z)'");
  }
  return p;
}

Eigen::Vector3d FileParser::VertexReference(int link) {
  const Token first = tokens_.Next();
  if (link < 0) Fail(first, "vertex references can only be used in joints");
  int body = 0;
  Token vertex = first;
  if (tokens_.Peek().Is(":") && IsIntegerLiteral(tokens_.Peek(1))) {
    tokens_.Next();
    vertex = tokens_.Next();
    body = first.number > 1e9 ? -1 : static_cast<int>(first.number);
  }
  const Link& l = build_.world.links[link];
  if (body < 0 || body >= static_cast<int>(l.shapes.size()))
    Fail(first, "link '" + l.name + "' has no body " + std::string(first.text) + " (it has " +
                    std::to_string(l.shapes.size()) + ")");
  const std::vector<Eigen::Vector3d> points = DefiningPoints(l.shapes[body]);
  if (vertex.number >= static_cast<double>(points.size()))
    Fail(vertex, "body " + std::to_string(body) + " of link '" + l.name + "' has no vertex " +
                     std::string(vertex.text) + " (it has " + std::to_string(points.size()) + ")");
  return points[static_cast<size_t>(vertex.number)];
}

// --- colours

bool FileParser::StartsColor() {
  const Token& t = tokens_.Peek();
  if (t.IsWord("COLOR") || FindColor(t) != nullptr) return true;
  return t.kind == TokenKind::kNumber && tokens_.Peek(1).Is("*");
}

Color FileParser::ParseColor() {
  Color c = ParseColorSum(0);
  return {Clamp01(c.r), Clamp01(c.g), Clamp01(c.b)};
}

// `k*color` scales everything to its right and `a+b` adds, as the original grammar resolves
// them: 0.5*red+blue is 0.5*(red+blue).
Color FileParser::ParseColorSum(int depth) {
  const Token t = tokens_.Next();
  if (depth > kMaxColorDepth) Fail(t, "colour expression nested too deeply");
  Color c;
  if (t.kind == TokenKind::kNumber) {
    tokens_.Expect("*", "after a colour factor");
    const Color inner = ParseColorSum(depth + 1);
    return {t.number * inner.r, t.number * inner.g, t.number * inner.b};
  }
  if (t.IsWord("COLOR")) {
    tokens_.Expect("(", "after COLOR");
    c.r = Expr();
    tokens_.Expect(",", "between colour components");
    c.g = Expr();
    tokens_.Expect(",", "between colour components");
    c.b = Expr();
    tokens_.Expect(")", "to close COLOR(r,g,b)");
  } else if (const NamedColor* named = FindColor(t)) {
    c = named->color;
  } else {
    Fail(t, "expected a colour, found " + Describe(t));
  }
  if (tokens_.Peek().Is("+")) {
    const Token& next = tokens_.Peek(1);
    const bool color_follows = next.IsWord("COLOR") || FindColor(next) != nullptr ||
                               (next.kind == TokenKind::kNumber && tokens_.Peek(2).Is("*"));
    if (color_follows) {
      tokens_.Next();
      const Color rest = ParseColorSum(depth + 1);
      c = {c.r + rest.r, c.g + rest.g, c.b + rest.b};
    }
  }
  return c;
}

// --- transforms

Eigen::Isometry3d FileParser::Transforms() {
  Eigen::Isometry3d t = TransformFactor();
  while (tokens_.Accept("*")) t = t * TransformFactor();
  return t;
}

Eigen::Isometry3d FileParser::TransformFactor() {
  const Token name = tokens_.Next();
  const std::string word = name.kind == TokenKind::kIdentifier ? ToUpper(name.text) : "";
  const auto argument = [&]() {
    tokens_.Expect("(", "after " + word);
    const double v = Expr();
    tokens_.Expect(")", "after the argument of " + word);
    return v;
  };
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (word == "ID") {
  } else if (word == "TX" || word == "TY" || word == "TZ") {
    t.translation()[word[1] - 'X'] = argument();
  } else if (word == "RX" || word == "RY" || word == "RZ") {
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(word[1] - 'X');
    t.linear() = Eigen::AngleAxisd(argument(), axis).toRotationMatrix();
  } else if (word == "TXYZ") {
    tokens_.Expect("(", "after TXYZ");
    for (int k = 0; k < 3; ++k) {
      t.translation()[k] = Expr();
      tokens_.Expect(k < 2 ? "," : ")", "in TXYZ(x,y,z)");
    }
  } else if (word == "TR") {
    tokens_.Expect("(", "after TR");
    Eigen::Matrix<double, 3, 4> m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) {
        m(r, c) = Expr();
        tokens_.Expect(c < 3 ? "," : (r < 2 ? ";" : ")"), "in TR(a11,a12,a13,a14; ...)");
      }
    const Eigen::Matrix3d rot = m.leftCols<3>();
    const double error =
        (rot.transpose() * rot - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (!(error <= 1e-3) || rot.determinant() < 0)
      Fail(name, "TR(...) must be a rigid transform: its 3x3 part is not a rotation");
    // Round-off in the written digits is removed by taking the nearest rotation.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(rot, Eigen::ComputeFullU | Eigen::ComputeFullV);
    t.linear() = svd.matrixU() * svd.matrixV().transpose();
    t.translation() = m.col(3);
  } else {
    Fail(name,
         "expected a transform (Id, Tx, Ty, Tz, Txyz, Rx, Ry, Rz or Tr), found " + Describe(name));
  }
  if (tokens_.Accept("^-1")) t = t.inverse();
  return t;
}

// --- shapes

bool FileParser::StartsShape() {
  const Token& t = tokens_.Peek();
  return t.IsWord("BODY") || t.IsWord("BOX") || t.IsWord("PRISM") || t.IsWord("SPHERE") ||
         t.IsWord("CYLINDER") || t.IsWord("LINE") || t.IsWord("SEGMENTS");
}

Shape FileParser::ParseShape(const Color& color) {
  const Token kind = tokens_.Next();
  if (++build_.shapes > kMaxShapes)
    Fail(kind, "too many shapes (at most " + std::to_string(kMaxShapes) + ")");
  Shape shape;
  shape.color = color;
  shape.where = Where(kind);
  ParseShapeGeometry(kind, shape);
  ParseShapeOptions(shape);
  return shape;
}

void FileParser::ParseShapeGeometry(const Token& kind, Shape& shape) {
  auto& p = shape.points;
  const auto positive = [&](double v, const char* what) {
    if (!(v >= 0.0)) Fail(kind, std::string(what) + " must not be negative");
    return v;
  };
  if (kind.IsWord("BODY")) {
    LoadMesh(kind, shape);
  } else if (kind.IsWord("BOX")) {
    shape.kind = ShapeKind::kBox;
    p.push_back(Point(nullptr, -1));
    p.push_back(Point(&p[0], -1));
    if ((p[1] - p[0]).minCoeff() < 0.0)
      Fail(kind, "the box corners must be ordered: (x1,y1,z1) <= (x2,y2,z2) componentwise");
  } else if (kind.IsWord("PRISM")) {
    shape.kind = ShapeKind::kPrism;
    for (int i = 0; i < 3; ++i) p.push_back(Point(nullptr, -1));
    shape.height = Expr();
    if ((p[1] - p[0]).cross(p[2] - p[0]).norm() < 1e-12)
      Fail(kind, "the prism base triangle is degenerate");
  } else if (kind.IsWord("SPHERE")) {
    shape.kind = ShapeKind::kSphere;
    shape.radius = positive(Expr(), "the sphere radius");
    p.push_back(Point(nullptr, -1));
  } else if (kind.IsWord("CYLINDER") || kind.IsWord("LINE")) {
    const bool cylinder = kind.IsWord("CYLINDER");
    shape.kind = cylinder ? ShapeKind::kCylinder : ShapeKind::kLine;
    if (cylinder) shape.radius = positive(Expr(), "the cylinder radius");
    p.push_back(Point(nullptr, -1));
    p.push_back(Point(&p[0], -1));
    if (cylinder && (p[1] - p[0]).norm() < 1e-12) Fail(kind, "the cylinder axis has zero length");
  } else {  // SEGMENTS
    shape.kind = ShapeKind::kSegments;
    tokens_.Expect("(", "to open the list of segment points");
    do {
      if (p.size() >= static_cast<size_t>(kMaxSegmentPoints))
        Fail(kind, "too many segment points (at most " + std::to_string(kMaxSegmentPoints) + ")");
      Eigen::Vector3d q;
      q[0] = Expr();
      tokens_.Expect(",", "between coordinates of a segment point");
      q[1] = Expr();
      tokens_.Expect(",", "between coordinates of a segment point");
      q[2] = Expr();
      p.push_back(q);
    } while (tokens_.Accept(";"));
    tokens_.Expect(")", "to close the list of segment points");
    if (p.size() < 2) Fail(kind, "segments need at least two points");
  }
}

void FileParser::LoadMesh(const Token& body, Shape& shape) {
  const Token file = ExpectString("after BODY");
  const std::string path = Resolved(std::string(file.text));
  auto it = build_.meshes.find(path);
  if (it == build_.meshes.end())
    it = build_.meshes.emplace(path, ReadMeshFile(path, Where(body))).first;
  const MeshFile& m = it->second;
  shape.kind = m.kind;
  shape.mesh = m.mesh;
  shape.points = m.points;
  shape.radius = m.radius;
  shape.mesh_file = path;
}

int FileParser::GranularityValue() {
  const Token n = tokens_.Next();
  const bool integer = n.kind == TokenKind::kNumber && n.number == std::floor(n.number);
  if (!integer || n.number > 1000)
    Fail(n, "expected a granularity (an integer from 0 to 1000), found " + Describe(n));
  return static_cast<int>(n.number);
}

void FileParser::ParseShapeOptions(Shape& shape) {
  bool color = false, granularity = false, status = false;
  for (;;) {
    const Token& t = tokens_.Peek();
    bool* seen = nullptr;
    if (StartsColor()) {
      seen = &color;
    } else if (t.IsWord("GRANULARITY")) {
      seen = &granularity;
    } else if (t.IsWord("HIDDEN") || t.IsWord("DECORATION")) {
      seen = &status;
    } else {
      return;
    }
    if (*seen) Fail(t, "shape option " + Describe(t) + " repeated or conflicting");
    *seen = true;
    if (seen == &color) {
      shape.color = ParseColor();
    } else if (seen == &granularity) {
      tokens_.Next();
      shape.granularity = GranularityValue();
    } else {
      shape.status =
          tokens_.Next().IsWord("HIDDEN") ? ShapeStatus::kHidden : ShapeStatus::kDecoration;
    }
  }
}

}  // namespace cuik::world
