#include "world/mesh_reader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <unordered_map>

#include "expr/lexer.h"
#include "world/file_access.h"

namespace cuik::world {

namespace {

// Whitespace-separated words of an OFF-like file, with `#` comments and line numbers.
class OffScanner {
 public:
  OffScanner(std::string_view text, const std::string& name, const SourceLocation& where)
      : text_(text), name_(name), where_(where) {}

  // The next word ("" at the end of the text).
  std::string_view Word() {
    SkipBlanks();
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
           text_[pos_] != '#')
      ++pos_;
    return text_.substr(start, pos_ - start);
  }
  double Real(const char* what) {
    const std::string_view w = Word();
    double v = 0.0;
    auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (w.empty() || ec != std::errc() || end != w.data() + w.size() || !std::isfinite(v))
      Fail(std::string("expected ") + what + ", found " + Shown(w));
    return v;
  }
  long Integer(const char* what, long lo, long hi) {
    const std::string_view w = Word();
    long v = 0;
    auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (w.empty() || ec != std::errc() || end != w.data() + w.size())
      Fail(std::string("expected ") + what + ", found " + Shown(w));
    if (v < lo || v > hi) {
      std::string noun = what;  // "a vertex index" -> "vertex index"
      noun = noun.substr(noun.find(' ') + 1);
      Fail(noun + " " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]");
    }
    return v;
  }
  Eigen::Vector3d Point(const char* what) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) p[k] = Real(what);
    return p;
  }
  // Drops what is left of the current line (colours after a vertex or a face).
  void SkipRestOfLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  [[noreturn]] void Fail(const std::string& message) const {
    throw InputError(where_,
                     "mesh file '" + name_ + "', line " + std::to_string(Line()) + ": " + message);
  }

 private:
  void SkipBlanks() {
    while (pos_ < text_.size()) {
      if (std::isspace(static_cast<unsigned char>(text_[pos_]))) {
        ++pos_;
      } else if (text_[pos_] == '#') {
        SkipRestOfLine();
      } else {
        return;
      }
    }
  }
  int Line() const {
    int line = 1;
    for (size_t i = 0; i < pos_ && i < text_.size(); ++i) line += text_[i] == '\n';
    return line;
  }
  static std::string Shown(std::string_view w) {
    return w.empty() ? "end of file" : "'" + std::string(w.substr(0, 40)) + "'";
  }

  std::string_view text_;
  const std::string& name_;
  const SourceLocation& where_;
  size_t pos_ = 0;
};

MeshFile ReadPolygons(OffScanner& in, bool colored, size_t text_size) {
  const int nv = static_cast<int>(in.Integer("a vertex count", 1, kMaxMeshElements));
  const int nf = static_cast<int>(in.Integer("a face count", 1, kMaxMeshElements));
  in.Integer("an edge count", 0, std::numeric_limits<long>::max());
  // Counts are only trusted as far as the text can hold them (a vertex takes 6 bytes or more).
  const size_t room = text_size / 6;
  auto mesh = std::make_shared<Mesh>();
  mesh->vertices.reserve(std::min<size_t>(nv, room));
  for (int i = 0; i < nv; ++i) {
    mesh->vertices.push_back(in.Point("a vertex coordinate"));
    if (colored) in.SkipRestOfLine();
  }
  mesh->faces.reserve(std::min<size_t>(nf, room));
  for (int f = 0; f < nf; ++f) {
    const int n = static_cast<int>(in.Integer("a face size", 1, kMaxMeshElements));
    std::vector<int> face;
    face.reserve(std::min<size_t>(n, room));
    for (int k = 0; k < n; ++k)
      face.push_back(static_cast<int>(in.Integer("a vertex index", 0, nv - 1)));
    in.SkipRestOfLine();
    if (n >= 3) mesh->faces.push_back(std::move(face));
  }
  MeshFile out;
  out.kind = ShapeKind::kMesh;
  out.mesh = std::move(mesh);
  return out;
}

MeshFile ReadPrimitive(OffScanner& in, const std::string& header) {
  MeshFile out;
  if (header == "SPHERE") {
    out.kind = ShapeKind::kSphere;
    out.radius = in.Real("a radius");
    out.points = {in.Point("a centre coordinate")};
  } else if (header == "CYLINDER") {
    out.kind = ShapeKind::kCylinder;
    out.radius = in.Real("a radius");
    out.points = {in.Point("an end point coordinate"), in.Point("an end point coordinate")};
  } else if (header == "LINE") {
    out.kind = ShapeKind::kLine;
    out.points = {in.Point("an end point coordinate"), in.Point("an end point coordinate")};
  } else {
    out.kind = ShapeKind::kSegments;
    const int n = static_cast<int>(in.Integer("a point count", 1, kMaxMeshElements));
    for (int i = 0; i < n; ++i) out.points.push_back(in.Point("a point coordinate"));
  }
  if (out.radius < 0.0) in.Fail("negative radius");
  return out;
}

// Index of the first vertex within kStlMergeDistance of p, adding p when there is none. A hash
// grid of cell kStlMergeDistance keeps this linear; the lowest index wins, as in a linear scan.
class VertexMerger {
 public:
  explicit VertexMerger(std::vector<Eigen::Vector3d>& vertices) : vertices_(vertices) {}
  int Add(const Eigen::Vector3d& p) {
    const std::array<int64_t, 3> c = Cell(p);
    int best = -1;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid_.find(Key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == grid_.end()) continue;
          for (int i : it->second)
            if ((vertices_[i] - p).norm() < kStlMergeDistance && (best < 0 || i < best)) best = i;
        }
    if (best >= 0) return best;
    vertices_.push_back(p);
    const int index = static_cast<int>(vertices_.size()) - 1;
    grid_[Key(c)].push_back(index);
    return index;
  }

 private:
  static std::array<int64_t, 3> Cell(const Eigen::Vector3d& p) {
    std::array<int64_t, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = static_cast<int64_t>(std::floor(p[k] / kStlMergeDistance));
    return c;
  }
  static uint64_t Key(const std::array<int64_t, 3>& c) {
    uint64_t h = 1469598103934665603ull;
    for (int64_t v : c) h = (h ^ static_cast<uint64_t>(v)) * 1099511628211ull;
    return h;
  }
  std::vector<Eigen::Vector3d>& vertices_;
  std::unordered_map<uint64_t, std::vector<int>> grid_;  // hash collisions only cost a check
};

std::string Extension(const std::string& path) {
  return ToUpper(std::filesystem::path(path).extension().string());
}

}  // namespace

MeshFile ParseOffText(std::string_view text, const std::string& name, const SourceLocation& where) {
  OffScanner in(text, name, where);
  const std::string header = ToUpper(in.Word());
  MeshFile out;
  if (header == "OFF" || header == "COFF") {
    out = ReadPolygons(in, header == "COFF", text.size());
  } else if (header == "SPHERE" || header == "CYLINDER" || header == "LINE" ||
             header == "SEGMENTS") {
    out = ReadPrimitive(in, header);
  } else {
    in.Fail("unknown shape type '" + header.substr(0, 40) +
            "' (expected OFF, COFF, CYLINDER, SPHERE, LINE or SEGMENTS)");
  }
  return out;  // like the original, text after the declared elements is ignored
}

MeshFile ParseBinaryStl(std::string_view bytes, const std::string& name,
                        const SourceLocation& where) {
  const auto fail = [&](const std::string& message) {
    throw InputError(where, "mesh file '" + name + "': " + message);
  };
  constexpr size_t kHeader = 84, kTriangle = 50;
  if (bytes.size() < kHeader) fail("too short for a binary STL file");
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, sizeof(count));  // little-endian, as STL is
  if (bytes.size() != kHeader + kTriangle * static_cast<uint64_t>(count)) {
    if (bytes.substr(0, 5) == "solid") fail("ASCII STL files are not supported (use binary STL)");
    fail("size does not match its triangle count " + std::to_string(count));
  }
  if (count == 0) fail("no triangles");
  if (count > static_cast<uint32_t>(kMaxMeshElements)) fail("too many triangles");
  auto mesh = std::make_shared<Mesh>();
  VertexMerger merger(mesh->vertices);
  mesh->faces.reserve(count);
  for (uint32_t t = 0; t < count; ++t) {
    const char* record = bytes.data() + kHeader + kTriangle * t + 12;  // skip the normal
    std::vector<int> face(3);
    for (int v = 0; v < 3; ++v) {
      float xyz[3];
      std::memcpy(xyz, record + 12 * v, sizeof(xyz));
      const Eigen::Vector3d p(xyz[0], xyz[1], xyz[2]);
      if (!p.allFinite()) fail("non-finite coordinate in triangle " + std::to_string(t));
      face[v] = merger.Add(p);
    }
    mesh->faces.push_back(std::move(face));
  }
  MeshFile out;
  out.mesh = std::move(mesh);
  return out;
}

MeshFile ReadMeshFile(const std::string& path, const SourceLocation& where) {
  const std::string ext = Extension(path);
  if (!ext.empty() && ext != ".OFF" && ext != ".COFF" && ext != ".STL")
    throw InputError(where, "mesh file '" + path + "': unsupported format '" + ext +
                                "' (Cuik reads extended OFF files and binary STL)");
  const std::string bytes = ReadFileLimited(path, kMaxMeshFileBytes, "mesh", where);
  if (ext == ".STL") return ParseBinaryStl(bytes, path, where);
  return ParseOffText(bytes, path, where);
}

std::vector<Eigen::Vector3d> DefiningPoints(const Shape& shape) {
  switch (shape.kind) {
    case ShapeKind::kMesh:
      return shape.mesh ? shape.mesh->vertices : std::vector<Eigen::Vector3d>{};
    case ShapeKind::kBox: {
      const Eigen::Vector3d& l = shape.points[0];
      const Eigen::Vector3d& u = shape.points[1];
      return {{l.x(), l.y(), l.z()}, {l.x(), u.y(), l.z()}, {u.x(), u.y(), l.z()},
              {u.x(), l.y(), l.z()}, {l.x(), l.y(), u.z()}, {l.x(), u.y(), u.z()},
              {u.x(), u.y(), u.z()}, {u.x(), l.y(), u.z()}};
    }
    case ShapeKind::kPrism: {
      const Eigen::Vector3d n = (shape.points[1] - shape.points[0])
                                    .cross(shape.points[2] - shape.points[0])
                                    .normalized() *
                                shape.height;
      return {shape.points[0],     shape.points[1],     shape.points[2],
              shape.points[0] + n, shape.points[1] + n, shape.points[2] + n};
    }
    case ShapeKind::kSphere:
    case ShapeKind::kCylinder:
    case ShapeKind::kLine:
    case ShapeKind::kSegments:
      return shape.points;
  }
  return {};
}

}  // namespace cuik::world
