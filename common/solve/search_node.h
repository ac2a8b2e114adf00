// A box of the branch-and-prune tree, named by its path from the root.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "interval/box.h"

namespace cuik {

/// A pending box. The path ('0' = lower half, '1' = upper half at each bisection) identifies the
/// node uniquely in its job's tree: it seeds the node's random choices (so results do not depend
/// on which thread or worker processes it) and orders solutions canonically.
struct SearchNode {
  Box box;           ///< current (unreduced) box over the prepared system's variables
  std::string path;  ///< bisection choices from the root; depth = path.size()
  /// Where the box's first LP starts: the parent's last LP basis (prune/lp_basis.h bytes,
  /// empty for the standard basis). It makes the LP path, and so the result, the same whichever
  /// process solves the node.
  std::string lp_start;

  /// Bisection level.
  int depth() const { return static_cast<int>(path.size()); }
  /// The share 2^-depth of the initial volume the node covers.
  double volume_share() const { return std::ldexp(1.0, -depth()); }
};

/// A deterministic 64-bit random stream for one node: splitmix64 over (seed, path).
class NodeRandom {
 public:
  NodeRandom(uint64_t seed, const std::string& path);
  /// Next 64 random bits.
  uint64_t Next();
  /// Uniform in [0, 1).
  double Uniform();

 private:
  uint64_t state_;
};

}  // namespace cuik
