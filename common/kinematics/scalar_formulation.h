// Equations of a mechanism in the scalar representations LINKS and FLINKS (FORMATS.md §2.5):
// the columns of every link's rotation matrix are variables; joints, joint limits and loop
// closures become linear, bilinear and quadratic equations that branch-and-prune can solve.
// Also the map between such a system's points and the mechanism's configurations.
#pragma once

#include <array>
#include <vector>

#include "kinematics/mechanism.h"
#include "param/params.h"
#include "system/system.h"

namespace cuik::kinematics {

/// Indices of the variables describing one link (-1 where absent).
struct LinkVariables {
  std::array<std::array<int, 3>, 3> frame = {{{-1, -1, -1}, {-1, -1, -1}, {-1, -1, -1}}};
      ///< components of u, v, w (rows); w only in FLINKS, only u for bar links
  std::array<int, 3> wp = {-1, -1, -1};      ///< LINKS: dummies with third axis = w - wp
  int length = -1;                           ///< `l_<link>`: length of a variable-length link
  std::array<int, 3> origin = {-1, -1, -1};  ///< `<link>_r_*`: origin of a free or open-branch link
};

/// Indices of the variables a joint adds (-1 where absent).
struct JointVariables {
  int displacement = -1;                       ///< prismatic `d_<A>_<B>_<id>`
  std::array<int, 3> translation = {-1, -1, -1};  ///< free joint between two non-ground links
  std::array<int, 3> w1 = {-1, -1, -1};        ///< limit reference vector on A (world frame)
  std::array<int, 3> w2 = {-1, -1, -1};        ///< limit reference vector on B (world frame)
  std::array<int, 3> uni_u = {-1, -1, -1};     ///< universal: first axis (world frame)
  std::array<int, 3> uni_v = {-1, -1, -1};     ///< universal: second axis (world frame)
  std::array<int, 2> cosine = {-1, -1};        ///< limit cosines (two for universal joints)
  std::array<int, 4> patch = {-1, -1, -1, -1};  ///< in_patch: u, v, w = u*v, l = |normal|
  std::array<double, 2> centre = {0.0, 0.0};   ///< centres of the limited ranges
};

/// A generated scalar system and where each part of the mechanism lives in it.
struct ScalarFormulation {
  System system;                        ///< variables and equations
  Representation representation = Representation::kLinks;  ///< LINKS or FLINKS
  std::vector<LinkVariables> links;     ///< per link
  std::vector<JointVariables> joints;   ///< per joint
};

/// Generates the LINKS or FLINKS system of mechanism (other representations are refused with
/// std::invalid_argument). The system's MIN criterion holds the `avoid limits` terms.
ScalarFormulation FormulateScalar(const Mechanism& mechanism, Representation representation);

/// A bound on every link-origin coordinate of a configuration (the translation-variable range).
double MaxCoordinate(const Mechanism& mechanism);

/// The point of the formulation's system (every variable) that describes the configuration
/// with these poses and link lengths and `.joints` values q (for displacements).
std::vector<double> ScalarPoint(const ScalarFormulation& formulation, const Mechanism& mechanism,
                                const Poses& poses, const std::vector<double>& lengths,
                                const std::vector<double>& q);

/// Link poses and lengths of a point of the system (e.g. a solution box centre).
Poses PosesFromScalarPoint(const ScalarFormulation& formulation, const Mechanism& mechanism,
                           const std::vector<double>& point, std::vector<double>* lengths);

}  // namespace cuik::kinematics
