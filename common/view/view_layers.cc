#include "view/view_layers.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "diag/diagnostic.h"

namespace cuik::view {
namespace {

using nlohmann::json;

json Point(const Eigen::VectorXd& x) { return std::vector<double>(x.data(), x.data() + x.size()); }

// The polygon of a 2-D chart: its polytope's vertices sorted by angle about the centre (the
// polytope is convex and holds the origin, so the angle order is the boundary order).
json Polygon(const atlas::Chart& chart) {
  std::vector<const atlas::ChartPolytope::Vertex*> vs;
  for (const auto& v : chart.polytope.vertices()) vs.push_back(&v);
  std::ranges::sort(vs, {}, [](const auto* v) { return std::atan2(v->t[1], v->t[0]); });
  json polygon = json::array();
  for (const auto* v : vs)
    polygon.push_back(Point(chart.frame.centre + chart.frame.tangent * v->t));
  return polygon;
}

// The segment of a 1-D chart between its two extreme vertices.
json Segment(const atlas::Chart& chart) {
  const auto& vs = chart.polytope.vertices();
  const auto [lo, hi] = std::ranges::minmax_element(vs, {}, [](const auto& v) { return v.t[0]; });
  return json::array({Point(chart.frame.centre + chart.frame.tangent * lo->t),
                      Point(chart.frame.centre + chart.frame.tangent * hi->t)});
}

}  // namespace

json BoxesLayer(const std::vector<SolFileBox>& boxes, const std::string& file) {
  json variables = json::array();
  if (!boxes.empty())
    for (size_t i = 0; i < boxes[0].box.size(); ++i) {
      const std::string& name = i < boxes[0].names.size() ? boxes[0].names[i] : std::string();
      variables.push_back(name.empty() ? fmt::format("x{}", i + 1) : name);
    }
  json lo = json::array(), hi = json::array();
  for (size_t b = 0; b < boxes.size(); ++b) {
    if (boxes[b].box.size() != variables.size())
      throw InputError({file, 0, 0}, fmt::format("box {} has {} intervals, the first box {}", b + 1,
                                                 boxes[b].box.size(), variables.size()));
    json l = json::array(), h = json::array();
    for (const Interval& x : boxes[b].box) l.push_back(x.lo), h.push_back(x.hi);
    lo.push_back(std::move(l));
    hi.push_back(std::move(h));
  }
  return {{"variables", variables}, {"lo", lo}, {"hi", hi}};
}

json AtlasLayer(const atlas::AtlasFile& file) {
  const atlas::Atlas& a = file.atlas;
  json polygons = json::array(), segments = json::array(), points = json::array();
  for (const atlas::Chart& chart : a.charts()) {
    const bool drawable = !chart.singular && !chart.polytope.vertices().empty();
    if (drawable && a.dim() == 2)
      polygons.push_back(Polygon(chart));
    else if (drawable && a.dim() == 1)
      segments.push_back(Segment(chart));
    else
      points.push_back(Point(chart.frame.centre));
  }
  return {{"variables", file.variables}, {"k", a.dim()},         {"charts", a.size()},
          {"polygons", polygons},        {"segments", segments}, {"points", points}};
}

json TreeLayer(const plan::TreeFile& file) {
  json nodes = json::array(), parents = json::array(), trees = json::array();
  for (const plan::TreeNode& n : file.tree.nodes) {
    nodes.push_back(Point(n.x));
    parents.push_back(n.parent);
    trees.push_back(n.tree);
  }
  return {{"variables", file.variables}, {"nodes", nodes}, {"parents", parents}, {"trees", trees}};
}

json PathLayer(const std::vector<std::vector<double>>& points,
               const std::vector<std::string>& variables, const std::string& file) {
  for (size_t s = 0; s < points.size(); ++s)
    if (points[s].size() != variables.size())
      throw InputError({file, 0, 0}, fmt::format("step {} has {} values, expected {}", s + 1,
                                                 points[s].size(), variables.size()));
  return {{"variables", variables}, {"points", points}};
}

}  // namespace cuik::view
