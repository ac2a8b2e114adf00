#include "client/world_problem.h"

#include <filesystem>
#include <stdexcept>

#include "diag/diagnostic.h"
#include "world/world_reader.h"

namespace cuik {

namespace {
bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

bool IsWorldProblem(const std::string& path) {
  if (EndsWith(path, ".world")) return true;
  if (EndsWith(path, ".cuik")) return false;
  return !std::filesystem::exists(path + ".cuik") && std::filesystem::exists(path + ".world");
}

std::vector<double> WorldProblem::JointsOfPoint(const std::vector<double>& point) const {
  if (!generated.scalar) throw std::logic_error("joint values need a scalar formulation");
  std::vector<double> lengths;
  const kinematics::Poses poses =
      kinematics::PosesFromScalarPoint(*generated.scalar, *mechanism, point, &lengths);
  return mechanism->JointsFromPoses(poses, lengths);
}

std::shared_ptr<const WorldProblem> LoadWorldProblem(const std::string& path, const Params& params,
                                                     Representation representation) {
  const std::string file = EndsWith(path, ".world") ? path : path + ".world";
  auto problem = std::make_shared<WorldProblem>();
  problem->world = world::ReadWorldFile(file, params);
  try {
    problem->mechanism = std::make_unique<kinematics::Mechanism>(problem->world);
    problem->generated = kinematics::GenerateSystem(*problem->mechanism, representation, params);
  } catch (const std::invalid_argument& e) {
    throw InputError({file, 0, 0}, e.what());
  }
  return problem;
}

}  // namespace cuik
