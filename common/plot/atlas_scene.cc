#include "plot/atlas_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plot/variable_choice.h"

namespace cuik::plot {
namespace {

constexpr int kDiscSides = 48;

// Sutherland-Hodgman: the part of the convex polygon p on the inner side of the edge a->b
// (counter-clockwise clip polygon).
std::vector<Eigen::Vector2d> ClipByEdge(const std::vector<Eigen::Vector2d>& p,
                                        const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const auto side = [&](const Eigen::Vector2d& q) {
    const Eigen::Vector2d e = b - a, d = q - a;
    return e.x() * d.y() - e.y() * d.x();
  };
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d& cur = p[i];
    const Eigen::Vector2d& next = p[(i + 1) % p.size()];
    const double sc = side(cur), sn = side(next);
    if (sc >= 0) out.push_back(cur);
    if ((sc >= 0) != (sn >= 0)) out.push_back(cur + (next - cur) * (sc / (sc - sn)));
  }
  return out;
}

Eigen::Vector3d Project(const Eigen::VectorXd& x, const std::array<int, 3>& v) {
  return {x[v[0]], x[v[1]], x[v[2]]};
}

}  // namespace

std::vector<Eigen::Vector2d> ChartPolygon(const atlas::ChartPolytope& polytope, double radius) {
  std::vector<Eigen::Vector2d> p;
  for (const auto& vertex : polytope.vertices()) p.push_back(vertex.t.head<2>());
  if (p.size() < 3) return {};
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& q : p) centroid += q;
  centroid /= p.size();
  std::sort(p.begin(), p.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::atan2(a.y() - centroid.y(), a.x() - centroid.x()) <
           std::atan2(b.y() - centroid.y(), b.x() - centroid.x());
  });
  for (int i = 0; i < kDiscSides && p.size() >= 3; ++i) {
    const double a0 = 2 * M_PI * i / kDiscSides, a1 = 2 * M_PI * (i + 1) / kDiscSides;
    p = ClipByEdge(p, radius * Eigen::Vector2d(std::cos(a0), std::sin(a0)),
                   radius * Eigen::Vector2d(std::cos(a1), std::sin(a1)));
  }
  return p.size() >= 3 ? p : std::vector<Eigen::Vector2d>{};
}

Scene AtlasScene(const atlas::Atlas& atlas, const std::vector<std::string>& names,
                 const std::array<int, 3>& v) {
  const int k = atlas.dim();
  if (k != 1 && k != 2)
    throw std::invalid_argument(
        "plot-atlas draws atlases of 1- and 2-dimensional manifolds; this one has dimension " +
        std::to_string(k));
  Scene s;
  for (int a = 0; a < 3; ++a) s.axes[a] = VariableLabel(names, v[a]);
  const int closed = s.AddPart("closed", kClosedChart, 0.8);
  const int open = s.AddPart("open", kOpenChart, 0.8);
  const int frontier = s.AddPart("frontier", kFrontierChart, 0.8);
  const int singular = s.AddPart("singular", kSingularChart, 1.0);
  const double r = atlas.settings().radius;
  for (const atlas::Chart& c : atlas.charts()) {
    const Eigen::VectorXd& centre = c.frame.centre;
    const Eigen::MatrixXd& t = c.frame.tangent;
    if (c.singular) {
      for (int j = 0; j < t.cols(); ++j)
        s.polylines.push_back(
            {{Project(centre - 0.5 * r * t.col(j), v), Project(centre + 0.5 * r * t.col(j), v)},
             singular});
      continue;
    }
    const int part = c.polytope.open() ? open : c.frontier ? frontier : closed;
    if (k == 2) {
      Scene::Polygon p;
      p.part = part;
      for (const Eigen::Vector2d& q : ChartPolygon(c.polytope, r))
        p.points.push_back(Project(centre + t * q, v));
      if (p.points.size() >= 3) s.polygons.push_back(std::move(p));
    } else {
      double lo = -r, hi = r;
      if (!c.polytope.vertices().empty()) {
        lo = hi = c.polytope.vertices()[0].t[0];
        for (const auto& vertex : c.polytope.vertices())
          lo = std::min(lo, vertex.t[0]), hi = std::max(hi, vertex.t[0]);
        lo = std::max(lo, -r), hi = std::min(hi, r);
      }
      s.polylines.push_back(
          {{Project(centre + lo * t.col(0), v), Project(centre + hi * t.col(0), v)}, part});
    }
  }
  return s;
}

}  // namespace cuik::plot
