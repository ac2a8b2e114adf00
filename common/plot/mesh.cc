#include "plot/mesh.h"

#include <algorithm>
#include <cmath>

namespace cuik::plot {
namespace {

// Corner i of a cuboid has x = hi when bit 0 is set, y when bit 1, z when bit 2; the faces are
// listed counter-clockwise seen from outside (-x, +x, -y, +y, -z, +z).
constexpr std::array<std::array<uint32_t, 4>, 6> kCuboidFaces{
    {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}}};

class MeshBuilder {
 public:
  MeshBuilder(const Scene& scene, const MeshOptions& o) : scene_(scene) {
    const double diagonal = scene.Diagonal();
    radius_ = o.tube_radius > 0 ? o.tube_radius : 0.003 * diagonal;
    sides_ = std::max(3, o.tube_sides);
    min_side_ = o.min_side > 0 ? o.min_side : 1e-3 * diagonal;
  }

  void Cuboid(const Scene::Cuboid& c) {
    Eigen::Vector3d lo = c.lo, hi = c.hi;
    for (int d = 0; d < 3; ++d) {
      if (hi[d] - lo[d] < min_side_) {  // flat or point boxes: keep a visible, valid solid
        const double mid = (lo[d] + hi[d]) / 2;
        lo[d] = mid - min_side_ / 2;
        hi[d] = mid + min_side_ / 2;
      }
    }
    const uint32_t base = Vertices();
    const auto colour = Colour(c.part, c.colour);
    for (int i = 0; i < 8; ++i)
      Vertex({i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()}, colour);
    for (const auto& f : kCuboidFaces) Face({base + f[0], base + f[1], base + f[2], base + f[3]});
  }

  void Polygon(const Scene::Polygon& p) {
    if (p.points.size() < 3) return;
    const auto colour = Colour(p.part, p.colour);
    std::vector<uint32_t> face;
    for (const Eigen::Vector3d& v : p.points) {
      face.push_back(Vertices());
      Vertex(v, colour);
    }
    Face(face);
  }

  // Rings around the points, oriented by parallel transport so that the tube does not twist.
  void Tube(const Scene::Polyline& l) {
    std::vector<Eigen::Vector3d> pts;
    for (const Eigen::Vector3d& p : l.points)
      if (pts.empty() || (p - pts.back()).norm() > 1e-9 * radius_) pts.push_back(p);
    if (pts.empty()) return;
    if (pts.size() == 1) pts.push_back(pts[0] + Eigen::Vector3d(radius_, 0, 0));
    const auto colour = Colour(l.part, std::nullopt);
    const uint32_t first_ring = Vertices();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector3d& a = pts[i > 0 ? i - 1 : i];
      const Eigen::Vector3d& b = pts[i + 1 < pts.size() ? i + 1 : i];
      const Eigen::Vector3d t = (b - a).normalized();
      normal -= normal.dot(t) * t;
      if (normal.norm() < 1e-6) normal = AnyPerpendicular(t);
      normal.normalize();
      const Eigen::Vector3d binormal = t.cross(normal);
      for (int j = 0; j < sides_; ++j) {
        const double angle = 2 * M_PI * j / sides_;
        Vertex(pts[i] + radius_ * (std::cos(angle) * normal + std::sin(angle) * binormal), colour);
      }
    }
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
      const uint32_t r0 = first_ring + i * sides_, r1 = r0 + sides_;
      for (int j = 0; j < sides_; ++j) {
        const uint32_t k = (j + 1) % sides_;
        Face({r0 + j, r0 + k, r1 + k, r1 + j});
      }
    }
  }

  Mesh Take() { return std::move(mesh_); }

 private:
  static Eigen::Vector3d AnyPerpendicular(const Eigen::Vector3d& t) {
    const Eigen::Vector3d axis =
        std::abs(t.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return t.cross(axis).normalized();
  }
  std::array<uint8_t, 4> Colour(int part, const std::optional<Rgb>& own) const {
    const Scene::Part& p = scene_.parts[part];
    const Rgb c = own ? *own : p.colour;
    return {Byte(c.r), Byte(c.g), Byte(c.b), Byte(p.alpha)};
  }
  uint32_t Vertices() const { return static_cast<uint32_t>(mesh_.positions.size()); }
  void Vertex(const Eigen::Vector3d& p, const std::array<uint8_t, 4>& colour) {
    mesh_.positions.push_back(p.cast<float>());
    mesh_.colours.push_back(colour);
  }
  void Face(const std::vector<uint32_t>& vertices) {
    mesh_.indices.insert(mesh_.indices.end(), vertices.begin(), vertices.end());
    mesh_.face_start.push_back(static_cast<uint32_t>(mesh_.indices.size()));
  }

  const Scene& scene_;
  Mesh mesh_;
  double radius_ = 0, min_side_ = 0;
  int sides_ = 6;
};

}  // namespace

size_t Mesh::triangle_count() const {
  size_t n = 0;
  for (size_t f = 0; f < face_count(); ++f) n += face_size(f) >= 3 ? face_size(f) - 2 : 0;
  return n;
}

Mesh MeshFromScene(const Scene& scene, const MeshOptions& options) {
  MeshBuilder b(scene, options);
  for (const Scene::Cuboid& c : scene.cuboids) b.Cuboid(c);
  for (const Scene::Polygon& p : scene.polygons) b.Polygon(p);
  for (const Scene::Polyline& l : scene.polylines) b.Tube(l);
  return b.Take();
}

}  // namespace cuik::plot
