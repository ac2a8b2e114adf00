#include "worldgeo/world_collision_test.h"

#include <openssl/sha.h>

#include <cstdio>
#include <stdexcept>

#include "diag/diagnostic.h"
#include "kinematics/scalar_formulation.h"
#include "world/file_access.h"
#include "world/world_reader.h"

namespace cuik::worldgeo {

std::string Sha256Hex(std::string_view bytes) {
  unsigned char digest[SHA256_DIGEST_LENGTH];
  SHA256(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), digest);
  std::string hex;
  char buf[3];
  for (unsigned char c : digest) {
    std::snprintf(buf, sizeof buf, "%02x", c);
    hex += buf;
  }
  return hex;
}

Representation GeneratedRepresentation(const Params& params, bool keep_joints) {
  if (keep_joints && params.representation == Representation::kJoints) return Representation::kJoints;
  return kinematics::SolvableRepresentation(params.representation);
}

WorldFiles ReadWorldFiles(const std::string& world_path, const Params& params, bool keep_joints) {
  WorldFiles files;
  world::ScopedFileRecorder recorder(&files);
  const world::World w = world::ReadWorldFile(world_path, params);
  try {
    // The equations file is read when the equations are generated.
    const kinematics::Mechanism mechanism(w);
    kinematics::GenerateSystem(mechanism, GeneratedRepresentation(params, keep_joints), params);
  } catch (const std::invalid_argument& e) {
    throw InputError({world_path, 0, 0}, e.what());
  }
  return files;
}

WorldCollisionTest::WorldCollisionTest(const std::string& world_path, const WorldFiles& files, const Params& params,
                                       const std::string& expected_cuik_text, bool keep_joints) {
  world::ScopedFileOverlay overlay(files);
  world_ = std::make_unique<world::World>(world::ReadWorldFile(world_path, params));
  try {
    mechanism_ = std::make_unique<kinematics::Mechanism>(*world_);
    generated_ = kinematics::GenerateSystem(*mechanism_, GeneratedRepresentation(params, keep_joints), params);
  } catch (const std::invalid_argument& e) {
    throw InputError({world_path, 0, 0}, e.what());
  }
  if (!expected_cuik_text.empty() && kinematics::GeneratedCuikText(generated_) != expected_cuik_text)
    throw InputError({world_path, 0, 0}, "the world does not generate the problem's equations (a different world, "
                                         "or different parameters)");
  if (world_->collisions.empty()) return;
  model_ = std::make_unique<collide::CollisionModel>(*world_);
}

bool WorldCollisionTest::CollisionFree(const VariableMap& map, const Eigen::VectorXd& x) const {
  if (!active()) return true;
  // As the client's LoadAtlasProblem: the original point, its link poses, the model's check.
  std::vector<double> point = map.ToOriginal(std::vector<double>(x.data(), x.data() + x.size()));
  if (!generated_.scalar) {  // JOINTS: the first variables are the joint values
    point.resize(static_cast<size_t>(mechanism_->dofs().size));
    return model_->Check(mechanism_->PosesFromJoints(point)).collision_free;
  }
  std::vector<double> lengths;
  return model_->Check(kinematics::PosesFromScalarPoint(*generated_.scalar, *mechanism_, point, &lengths))
      .collision_free;
}

atlas::PointFilter WorldCollisionTest::Filter(const VariableMap& map) const {
  if (!active()) return {};
  return [this, &map](const Eigen::VectorXd& x) { return CollisionFree(map, x); };
}

}  // namespace cuik::worldgeo
