// The singularity system of a world (ALGORITHMS.md §6.5, `cuiksingequations`): its FLINKS
// kinematic equations with every joint limit re-encoded so that reaching it is a singularity,
// plus coordinates (link-point positions, planar link angles) as explicit variables so that
// add-jacobian can keep them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kinematics/mechanism.h"
#include "kinematics/world_system.h"
#include "param/params.h"
#include "system/system.h"

namespace cuik::singular {

/// A coordinate of a mechanism, written `LINK[@px:py:pz].c` with c in x, y, z (the world
/// position of the point p of LINK, its origin by default) or rz (the angle of LINK's +X axis
/// about world +Z, for links that move in planes normal to Z); or the name of a variable of the
/// system.
struct CoordinateSpec {
  std::string text;                               ///< as written
  std::string link;                               ///< link name ("" for a variable name)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< point on the link (link frame)
  int component = 0;                              ///< 0..2 = x, y, z; 3 = rz
};

/// Parses one coordinate; throws std::invalid_argument with a message naming text.
CoordinateSpec ParseCoordinate(const std::string& text);

/// The singularity system and where its parts are.
struct SingularSystem {
  kinematics::GeneratedSystem generated;  ///< FLINKS formulation (limits re-encoded)
  System& system() { return generated.system; }  ///< the equations
  std::vector<int> limit_variables;       ///< the variables whose zero is a limit
  /// A link point whose position variables were added.
  struct Point {
    int link = 0;                 ///< link index
    Eigen::Vector3d point;        ///< link frame
    std::array<int, 3> ids;       ///< x, y, z variables
  };
  std::vector<Point> points;  ///< added positions (reused when asked again)
};

/// FLINKS equations of mechanism (with the world's `[EQUATIONS]` file) where every limited
/// revolute/spherical/universal angle gets t in [0,1] with t^2 - cos = -cos(h) (h the half
/// range), and every prismatic or in_patch range [a,b] gets s in [-1,1], c in [0,1] with
/// x - r s = m, s^2 + c^2 = 1 (m, r centre and radius). The MIN criterion is dropped.
SingularSystem SingularEquations(const kinematics::Mechanism& mechanism, const Params& params);

/// Adds (or finds) the variable of coordinate spec to s and returns its index. Throws
/// std::invalid_argument on an unknown link or variable or an unsupported joint on the way.
int AddCoordinate(const kinematics::Mechanism& mechanism, const CoordinateSpec& spec,
                  SingularSystem& s);

/// The three variables of a link point's position (AddCoordinate for x, y and z).
std::array<int, 3> AddPointPosition(const kinematics::Mechanism& mechanism, const std::string& link,
                                    const Eigen::Vector3d& point, SingularSystem& s);

}  // namespace cuik::singular
