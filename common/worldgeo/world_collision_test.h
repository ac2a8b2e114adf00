// A world's collision test rebuilt from the files the world reads (shipped with a service job):
// the coordinator and workers parse the same `.world`, generate the same equations and build the
// same FCL model (common/collide) as the client's `cuik plan` and `cuik atlas`, so they reject
// exactly the configurations the local commands reject.
#pragma once

#include <Eigen/Dense>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "atlas/chart_expansion.h"
#include "collide/collision_model.h"
#include "kinematics/mechanism.h"
#include "kinematics/world_system.h"
#include "param/params.h"
#include "prepare/variable_map.h"
#include "world/world.h"

namespace cuik::worldgeo {

/// Resolved path -> bytes of every file a world reads.
using WorldFiles = std::map<std::string, std::string>;

/// Hex SHA-256 of bytes (the content hash files are shipped and cached by).
std::string Sha256Hex(std::string_view bytes);

/// The representation a world's equations are generated in: REPRESENTATION = JOINTS as asked
/// when keep_joints (what the atlas and planners read), else the solvable one of params.
Representation GeneratedRepresentation(const Params& params, bool keep_joints);

/// Reads the world at world_path from the disk, as LoadWorldProblem does, and returns every file
/// it read (the world, included worlds, the equations file, meshes), generating its equations as
/// GeneratedRepresentation(params, keep_joints). Throws InputError.
WorldFiles ReadWorldFiles(const std::string& world_path, const Params& params, bool keep_joints = false);

/// A world read from shipped files only, with its collision model. Immutable and thread-safe
/// after construction (as CollisionModel).
class WorldCollisionTest {
 public:
  /// Parses world_path from files (never the disk), generates its equations in
  /// GeneratedRepresentation(params, keep_joints) and builds the model. When expected_cuik_text
  /// is not empty, the generated `.cuik` text must equal it (the world is the one the job's
  /// equations came from). Throws InputError on bad input or a mismatch.
  WorldCollisionTest(const std::string& world_path, const WorldFiles& files, const Params& params,
                     const std::string& expected_cuik_text, bool keep_joints = false);
  WorldCollisionTest(const WorldCollisionTest&) = delete;
  WorldCollisionTest& operator=(const WorldCollisionTest&) = delete;

  /// True when the world has pairs to check (else every configuration is collision free).
  bool active() const { return model_ && model_->active_pair_count() > 0; }
  /// True when the point x of the system prepared from the generated one (map: prepared ->
  /// original variables) is collision free. The links are posed from the link variables
  /// (scalar representations) or by forward kinematics from the joint values, the first
  /// variables of a JOINTS system, as the client's LoadAtlasProblem does.
  bool CollisionFree(const VariableMap& map, const Eigen::VectorXd& x) const;
  /// CollisionFree as a filter for the atlas and planners; empty when !active(). Borrows this
  /// and map, which must outlive it.
  atlas::PointFilter Filter(const VariableMap& map) const;

 private:
  std::unique_ptr<world::World> world_;
  std::unique_ptr<kinematics::Mechanism> mechanism_;  // borrows *world_
  kinematics::GeneratedSystem generated_;
  std::unique_ptr<collide::CollisionModel> model_;    // borrows *world_
};

}  // namespace cuik::worldgeo
