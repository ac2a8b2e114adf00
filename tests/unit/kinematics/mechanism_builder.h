// Hand-built worlds for the kinematics tests (the `.world` reader is tested on its own).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "numeric/jacobian.h"
#include "system/system.h"
#include "world/world.h"

namespace cuik::testing {

/// Builds a World link by link and joint by joint.
class MechanismBuilder {
 public:
  MechanismBuilder() { Link("ground"); }

  /// Adds a rigid link; returns its index.
  int Link(const std::string& name, world::LinkKind kind = world::LinkKind::kRigid) {
    world::Link l;
    l.name = name;
    l.kind = kind;
    w_.links.push_back(l);
    return static_cast<int>(w_.links.size()) - 1;
  }

  /// Adds a joint with points (layout as in world.h); returns it for further settings.
  world::Joint& Joint(world::JointKind kind, int a, int b, std::vector<Eigen::Vector3d> points) {
    world::Joint j;
    j.kind = kind;
    j.link_a = a;
    j.link_b = b;
    j.points = std::move(points);
    w_.joints.push_back(j);
    return w_.joints.back();
  }

  /// Adds a revolute joint about z through pa on A and pb on B.
  world::Joint& RevoluteZ(int a, const Eigen::Vector3d& pa, int b, const Eigen::Vector3d& pb) {
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    return Joint(world::JointKind::kRevolute, a, b, {pa, pa + z, pb, pb + z});
  }

  /// The world built so far.
  world::World& world() { return w_; }

 private:
  world::World w_;
};

/// Dimension of the kernel of the Jacobian of system's Newton equations at x (numerical rank
/// with a relative threshold of 1e-8).
inline int Nullity(const System& s, const std::vector<double>& x) {
  Jacobian jacobian(s, NewtonEquations(s));
  Eigen::MatrixXd j;
  jacobian.EvaluateAt(x, j);
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(j).singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i) rank += sv[i] > 1e-8 * std::max(1.0, sv[0]);
  return static_cast<int>(s.variables.size()) - rank;
}

}  // namespace cuik::testing
