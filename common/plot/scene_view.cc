#include "plot/scene_view.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cuik::plot {
namespace {

// Each axis to [-1, 1] (flat axes to 0), so that variables of different scales fill the view.
struct Normaliser {
  Eigen::Vector3d centre, half;
  explicit Normaliser(const Scene& s) {
    const auto [lo, hi] = s.Bounds();
    centre = (lo + hi) / 2;
    half = ((hi - lo) / 2).cwiseMax(1e-300);
  }
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const {
    return (p - centre).cwiseQuotient(half);
  }
};

}  // namespace

Figure SceneView(const Scene& scene, const ViewAngles& angles, const MeshOptions& mesh_options,
                 const std::string& title) {
  const double az = angles.azimuth * M_PI / 180, el = angles.elevation * M_PI / 180;
  const Eigen::Vector3d right(-std::sin(az), std::cos(az), 0);
  const Eigen::Vector3d toward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                               std::sin(el));
  const Eigen::Vector3d up = toward.cross(right);
  const Normaliser normalise(scene);
  // Tubes and thin boxes are sized in the normalised space, where the picture is drawn.
  Scene unit = scene;
  for (auto& c : unit.cuboids) c.lo = normalise(c.lo), c.hi = normalise(c.hi);
  for (auto& p : unit.polygons)
    for (auto& v : p.points) v = normalise(v);
  for (auto& l : unit.polylines)
    for (auto& v : l.points) v = normalise(v);
  MeshOptions o = mesh_options;
  o.tube_radius = 0.006, o.min_side = 0.004;
  const Mesh mesh = MeshFromScene(unit, o);

  std::vector<double> depth(mesh.face_count());
  for (size_t f = 0; f < mesh.face_count(); ++f) {
    double d = 0;
    for (uint32_t k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k)
      d += mesh.positions[mesh.indices[k]].cast<double>().dot(toward);
    depth[f] = d / mesh.face_size(f);
  }
  std::vector<size_t> order(mesh.face_count());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return depth[a] < depth[b]; });

  Figure fig;
  fig.title = title;
  fig.axes = false;
  fig.fill_alpha = 0.85;
  fig.edge_width = 0.25;
  for (size_t f : order) {
    Figure::Polygon p;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // Newell's method: robust for any polygon
    for (uint32_t k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k) {
      const Eigen::Vector3d a = mesh.positions[mesh.indices[k]].cast<double>();
      const uint32_t next = k + 1 < mesh.face_start[f + 1] ? k + 1 : mesh.face_start[f];
      const Eigen::Vector3d b = mesh.positions[mesh.indices[next]].cast<double>();
      normal += a.cross(b);
      p.points.emplace_back(a.dot(right), a.dot(up));
    }
    const double light =
        normal.norm() > 0 ? std::abs(normal.normalized().dot((toward + 0.4 * up).normalized())) : 1;
    const auto& c = mesh.colours[mesh.indices[mesh.face_start[f]]];
    const double shade = 0.45 + 0.55 * light;
    p.fill = {c[0] / 255.0 * shade, c[1] / 255.0 * shade, c[2] / 255.0 * shade};
    fig.polygons.push_back(std::move(p));
  }
  // The axis triad in a corner: where each plotted variable grows.
  const Eigen::Vector2d origin(-1.25, -1.25);
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[a] = 0.35;
    const Eigen::Vector2d tip = origin + Eigen::Vector2d(e.dot(right), e.dot(up));
    fig.lines.push_back({{origin, tip}, Rgb{0.2, 0.2, 0.2}, 1.2});
    fig.labels.push_back({origin + 1.3 * (tip - origin), scene.axes[a]});
  }
  return fig;
}

}  // namespace cuik::plot
