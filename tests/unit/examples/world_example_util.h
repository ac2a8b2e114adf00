// Shared helpers of the `.world` example tests: the entries of examples/expected.json whose file
// is a world, their reference `.joints` configurations, and residuals of generated systems.
#pragma once

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinematics/mechanism.h"
#include "numeric/matrix_equation.h"
#include "param/param_reader.h"
#include "system/system.h"
#include "world/world_reader.h"

namespace cuik::testing {

inline const std::string kExamplesDir = std::string(CUIK_SOURCE_DIR) + "/examples/";

/// Every entry of examples/expected.json.
inline const nlohmann::json& ExpectedEntries() {
  static const nlohmann::json all = [] {
    std::ifstream in(kExamplesDir + "expected.json");
    return nlohmann::json::parse(in);
  }();
  return all;
}

/// Names of the entries whose file is a `.world`, in file order.
inline std::vector<std::string> WorldEntryNames() {
  std::vector<std::string> names;
  for (const auto& [name, entry] : ExpectedEntries().items()) {
    const std::string file = entry["file"];
    if (file.size() > 6 && file.compare(file.size() - 6, 6, ".world") == 0) names.push_back(name);
  }
  return names;
}

/// A world example: its entry, parameters, world and mechanism (which borrows the world, so a
/// LoadedWorld is not copyable).
struct LoadedWorld {
  std::string name;
  nlohmann::json entry;
  std::string path;  ///< the `.world` file
  Params params;     ///< from the `.param` beside it
  world::World world;
  std::unique_ptr<kinematics::Mechanism> mechanism;

  /// The reference configurations (`.joints` values).
  std::vector<std::vector<double>> References() const {
    return entry["reference_joints"].get<std::vector<std::vector<double>>>();
  }
};

inline std::unique_ptr<LoadedWorld> LoadWorldExample(const std::string& name) {
  auto w = std::make_unique<LoadedWorld>();
  w->name = name;
  w->entry = ExpectedEntries()[name];
  w->path = kExamplesDir + w->entry["file"].get<std::string>();
  w->params = ReadParams(w->path.substr(0, w->path.size() - 6) + ".param");
  w->world = world::ReadWorldFile(w->path, w->params);
  w->mechanism = std::make_unique<kinematics::Mechanism>(w->world);
  return w;
}

/// Largest |residual| of the equations (scalar and matrix) of s at x.
inline double AllResiduals(const System& s, const std::vector<double>& x) {
  double worst = 0.0;
  worst = cuik::MaxResidual(s, x);
  for (const MatrixEquation& eq : s.matrix_equations)
    worst = std::max(worst, MatrixResidual(eq, x));
  return worst;
}

/// Largest distance of x's values outside their variables' ranges (0 when all inside).
inline double RangeExcess(const System& s, const std::vector<double>& x) {
  double worst = 0.0;
  for (size_t i = 0; i < s.variables.size(); ++i) {
    const Interval& r = s.variables[i].range;
    worst = std::max({worst, r.lo - x[i], x[i] - r.hi});
  }
  return worst;
}

/// Per `.joints` value: true when it is an angle (not a length or a prismatic displacement).
inline std::vector<bool> AngularDofs(const kinematics::Mechanism& m) {
  std::vector<bool> angular(m.dofs().size, true);
  const world::World& w = m.world();
  for (size_t l = 0; l < w.links.size(); ++l)
    if (m.dofs().link_offset[l] >= 0) angular[m.dofs().link_offset[l]] = false;
  for (size_t j = 0; j < w.joints.size(); ++j)
    if (w.joints[j].kind == world::JointKind::kPrismatic) angular[m.dofs().joint_offset[j]] = false;
  return angular;
}

/// Largest difference of two `.joints` vectors, angles compared modulo 2 pi.
inline double JointsDistance(const std::vector<bool>& angular, const std::vector<double>& a,
                             const std::vector<double>& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double d = angular[i] ? std::remainder(a[i] - b[i], 2 * M_PI) : a[i] - b[i];
    worst = std::max(worst, std::abs(d));
  }
  return worst;
}

}  // namespace cuik::testing
