#include "view/view_mechanism.h"

#include <fmt/format.h>

#include <map>

#include "diag/diagnostic.h"

namespace cuik::view {
namespace {

using nlohmann::json;

json Vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

const char* KindName(world::ShapeKind kind) {
  switch (kind) {
    case world::ShapeKind::kMesh:
      return "mesh";
    case world::ShapeKind::kBox:
      return "box";
    case world::ShapeKind::kPrism:
      return "prism";
    case world::ShapeKind::kSphere:
      return "sphere";
    case world::ShapeKind::kCylinder:
      return "cylinder";
    case world::ShapeKind::kLine:
      return "line";
    case world::ShapeKind::kSegments:
      return "segments";
  }
  return "unknown";
}

json ShapeJson(const world::Shape& s) {
  json points = json::array();
  for (const Eigen::Vector3d& p : s.points) points.push_back(Vec(p));
  json out = {
      {"kind", KindName(s.kind)},     {"color", json::array({s.color.r, s.color.g, s.color.b})},
      {"granularity", s.granularity}, {"points", points},
      {"radius", s.radius},           {"height", s.height}};
  if (s.kind == world::ShapeKind::kMesh && s.mesh) {
    json vertices = json::array();
    for (const Eigen::Vector3d& v : s.mesh->vertices) vertices.push_back(Vec(v));
    out["vertices"] = vertices;
    out["faces"] = s.mesh->faces;
  }
  return out;
}

bool Drawn(const world::Shape& s) {
  return s.status != world::ShapeStatus::kHidden &&
         (s.kind != world::ShapeKind::kMesh || (s.mesh && !s.mesh->faces.empty()));
}

bool LengthScaled(const world::Link& link) {
  return link.kind == world::LinkKind::kDeformX || link.kind == world::LinkKind::kConnection;
}

}  // namespace

json MechanismShapes(const world::World& world) {
  json links = json::array();
  for (const world::Link& link : world.links) {
    json shapes = json::array();
    for (const world::Shape& s : link.shapes)
      if (Drawn(s)) shapes.push_back(ShapeJson(s));
    links.push_back({{"name", link.name}, {"shapes", shapes}});
  }
  json obstacles = json::array();
  for (const world::Obstacle& o : world.obstacles)
    if (Drawn(o.shape)) obstacles.push_back(ShapeJson(o.shape));
  return {{"links", links}, {"obstacles", obstacles}};
}

json FramePoses(const world::World& world, const kinematics::Poses& poses,
                const std::vector<double>& lengths) {
  json frame = json::array();
  for (size_t l = 0; l < world.links.size(); ++l) {
    Eigen::Matrix3d r = poses[l].linear();
    const world::Link& link = world.links[l];
    if (link.kind == world::LinkKind::kConnection) {
      // Its length is the distance between the points it joins, which PlaceConnectionLinks used.
      const Eigen::Vector3d from = poses[link.connected[0]] * link.connection_points[0];
      const Eigen::Vector3d to = poses[link.connected[1]] * link.connection_points[1];
      r.col(0) *= (to - from).norm();
    } else if (LengthScaled(link)) {
      r.col(0) *= lengths[l];
    }
    json m = json::array();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m.push_back(r(i, j));
      m.push_back(poses[l].translation()[i]);
    }
    frame.push_back(std::move(m));
  }
  return frame;
}

std::vector<std::string> SystemVariableNames(const kinematics::ScalarFormulation& f) {
  std::vector<std::string> names;
  for (const Variable& v : f.system.variables)
    if (v.kind == VariableKind::kSystem) names.push_back(v.name);
  return names;
}

std::vector<double> PointFromNamedValues(const kinematics::ScalarFormulation& f,
                                         const std::vector<std::string>& names,
                                         const std::vector<double>& values,
                                         const std::string& file) {
  std::map<std::string, double> given;
  for (size_t i = 0; i < names.size() && i < values.size(); ++i) given[names[i]] = values[i];
  std::vector<double> x(f.system.variables.size(), 0.0);
  for (size_t v = 0; v < x.size(); ++v) {
    const Variable& var = f.system.variables[v];
    const auto it = given.find(var.name);
    if (it != given.end())
      x[v] = it->second;
    else if (var.kind == VariableKind::kSystem)
      throw InputError({file, 0, 0}, fmt::format("the boxes lack the world's system variable '{}' "
                                                 "(solved with another REPRESENTATION?)",
                                                 var.name));
  }
  return x;
}

std::vector<double> PointFromLinksSample(const kinematics::ScalarFormulation& f,
                                         const std::vector<double>& sample,
                                         const std::string& file) {
  std::vector<double> x(f.system.variables.size(), 0.0);
  size_t next = 0;
  for (size_t v = 0; v < x.size(); ++v)
    if (f.system.variables[v].kind == VariableKind::kSystem) {
      if (next < sample.size()) x[v] = sample[next];
      ++next;
    }
  if (next != sample.size())
    throw InputError({file, 0, 0}, fmt::format("a step has {} values but the world has {} system "
                                               "variables (solved with another REPRESENTATION?)",
                                               sample.size(), next));
  return x;
}

json FrameOfPoint(const kinematics::ScalarFormulation& f, const kinematics::Mechanism& m,
                  const std::vector<double>& point) {
  std::vector<double> lengths;
  const kinematics::Poses poses = kinematics::PosesFromScalarPoint(f, m, point, &lengths);
  return FramePoses(m.world(), poses, lengths);
}

}  // namespace cuik::view
