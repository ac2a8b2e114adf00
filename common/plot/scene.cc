#include "plot/scene.h"

#include <cmath>
#include <limits>

namespace cuik::plot {

int Scene::AddPart(std::string name, Rgb colour, double alpha) {
  parts.push_back({std::move(name), colour, alpha});
  return static_cast<int>(parts.size()) - 1;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> Scene::Bounds() const {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(inf), hi = Eigen::Vector3d::Constant(-inf);
  auto add = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const Cuboid& c : cuboids) add(c.lo), add(c.hi);
  for (const Polygon& p : polygons)
    for (const Eigen::Vector3d& v : p.points) add(v);
  for (const Polyline& l : polylines)
    for (const Eigen::Vector3d& v : l.points) add(v);
  if (!(lo.x() <= hi.x())) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  return {lo, hi};
}

double Scene::Diagonal() const {
  const auto [lo, hi] = Bounds();
  const double d = (hi - lo).norm();
  return d > 0 && std::isfinite(d) ? d : 1.0;
}

Figure SceneFigure(const Scene& scene, const std::string& title) {
  Figure f;
  f.title = title;
  f.x_label = scene.axes[0];
  f.y_label = scene.axes[1];
  auto colour = [&](int part, const std::optional<Rgb>& own) {
    return own ? *own : scene.parts[part].colour;
  };
  for (const Scene::Cuboid& c : scene.cuboids)
    f.rects.push_back({c.lo.x(), c.hi.x(), c.lo.y(), c.hi.y(), colour(c.part, c.colour)});
  for (const Scene::Polygon& p : scene.polygons) {
    Figure::Polygon q;
    for (const Eigen::Vector3d& v : p.points) q.points.push_back(v.head<2>());
    q.fill = colour(p.part, p.colour);
    f.polygons.push_back(std::move(q));
  }
  for (const Scene::Polyline& l : scene.polylines) {
    Figure::Polyline q;
    for (const Eigen::Vector3d& v : l.points) q.points.push_back(v.head<2>());
    q.colour = scene.parts[l.part].colour;
    q.width = l.points.size() > 2 ? 2.5 : 0.8;  // a path stands out of a tree's edges
    f.lines.push_back(std::move(q));
  }
  return f;
}

}  // namespace cuik::plot
