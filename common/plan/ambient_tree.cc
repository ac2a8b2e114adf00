#include "plan/ambient_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "atlas/bifurcation.h"

namespace cuik::plan {

int AmbientTree::Add(const Eigen::VectorXd& x, int parent) {
  points_.insert(points_.end(), x.data(), x.data() + m_);
  parents_.push_back(parent);
  return size() - 1;
}

int AmbientTree::Nearest(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  int best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < size(); ++i) {
    const double d2 = topology_.SquaredDistance(point(i), q);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

std::vector<Eigen::VectorXd> AmbientTree::Branch(int i) const {
  std::vector<Eigen::VectorXd> out;
  for (int n = i; n >= 0; n = parents_[n]) out.emplace_back(point(n));
  std::reverse(out.begin(), out.end());
  return out;
}

void AmbientTree::AppendTo(SearchTree& out) const {
  const int offset = static_cast<int>(out.nodes.size());
  for (int i = 0; i < size(); ++i) {
    TreeNode n;
    n.x = point(i);
    n.parent = parents_[i] < 0 ? -1 : parents_[i] + offset;
    n.tree = tree_;
    n.cost = parents_[i] < 0 ? 0 : out.nodes[n.parent].cost + topology_.Distance(n.x, out.nodes[n.parent].x);
    out.nodes.push_back(std::move(n));
  }
}

AmbientExtension ExtendAmbient(const ConstrainedSpace& space, AmbientTree& tree, int from,
                               const Eigen::VectorXd& target, AmbientStepRule rule,
                               const CountedValidity& valid, int max_nodes,
                               const Deadline& deadline, atlas::ChartWorkspace& ws) {
  const double delta = space.delta;
  AmbientExtension out;
  out.last = from;
  const atlas::Topology& topology = space.topology();
  const Eigen::VectorXd origin = tree.point(from);
  const double span = topology.Distance(target, origin);
  const Eigen::VectorXd v = span > 0 ? Eigen::VectorXd(topology.Difference(target, origin) / span)
                                     : Eigen::VectorXd::Zero(origin.size());
  Eigen::VectorXd previous = origin;
  double distance = span;
  // Each accepted step reduces the distance by a positive amount; the cap guards slow creep.
  const int max_steps = 4 * static_cast<int>(std::ceil(span / delta)) + 4;
  for (int i = 1; i <= max_steps; ++i) {
    if (distance <= delta) {
      out.reached = true;
      return out;
    }
    if (tree.size() >= max_nodes || deadline.Expired()) return out;
    Eigen::VectorXd x;
    if (rule == AmbientStepRule::kFixedDirection) {
      x = origin + std::min(i * delta, span) * v;
    } else {
      x = previous + topology.Difference(target, previous) * (std::min(delta, distance) / distance);
    }
    if (!atlas::ProjectToManifold(*space.equations, x, space.chart, ws)) return out;
    const double step = topology.Distance(x, previous);
    if (step > 2 * delta) return out;
    if (rule == AmbientStepRule::kRecomputed && step < delta / 50) return out;
    const double d = topology.Distance(target, x);
    if (!(d < distance)) return out;
    if (!valid(x)) return out;
    out.last = tree.Add(x, out.last);
    previous = x;
    distance = d;
  }
  out.reached = distance <= delta;
  return out;
}

}  // namespace cuik::plan
