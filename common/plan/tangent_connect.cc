#include "plan/tangent_connect.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "plan/graph_support.h"
#include "plan/manifold_stepper.h"

namespace cuik::plan {
namespace {

// One tree: points, parents, costs, and the nodes extensions may start from (every
// kIndexStride-th point of an extension and its last one) stored contiguously for the nearest
// query: intermediate points only carry the path, and leaving them out of the scan makes it
// several times cheaper.
class ConnectTree {
 public:
  ConnectTree(int m, int tree, const atlas::Topology& topology) : m_(m), tree_(tree), topology_(topology) {}

  // Adds x; indexed = false keeps it out of the nearest-node scan.
  int Add(const Eigen::VectorXd& x, int parent, double step, bool indexed) {
    points_.push_back(x);
    parents_.push_back(parent);
    costs_.push_back(parent < 0 ? 0 : costs_[parent] + step);
    if (indexed) Index(size() - 1);
    return size() - 1;
  }
  // Makes node i a possible start of extensions.
  void Index(int i) {
    indexed_.push_back(i);
    scan_.insert(scan_.end(), points_[i].data(), points_[i].data() + m_);
  }
  // True when node i is the last one indexed.
  bool LastIndexed(int i) const { return !indexed_.empty() && indexed_.back() == i; }
  // The indexed node nearest to q (ties: the earlier one).
  int Nearest(const Eigen::Ref<const Eigen::VectorXd>& q) const {
    int best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    const int n = static_cast<int>(indexed_.size());
    const double* p = scan_.data();
    for (int i = 0; i < n; ++i, p += m_) {
      double d2 = 0;
      if (!topology_.any()) {
        for (int k = 0; k < m_ && d2 < best_d2; ++k) d2 += (p[k] - q(k)) * (p[k] - q(k));
      } else {
        d2 = topology_.SquaredDistance(Eigen::Map<const Eigen::VectorXd>(p, m_), q);
      }
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    return indexed_[best];
  }
  const Eigen::VectorXd& point(int i) const { return points_[i]; }
  int size() const { return static_cast<int>(parents_.size()); }
  // Root ... node i.
  std::vector<Eigen::VectorXd> Branch(int i) const {
    std::vector<Eigen::VectorXd> out;
    for (int n = i; n >= 0; n = parents_[n]) out.push_back(points_[n]);
    std::reverse(out.begin(), out.end());
    return out;
  }
  void AppendTo(SearchTree& out) const {
    const int offset = static_cast<int>(out.nodes.size());
    for (int i = 0; i < size(); ++i) {
      TreeNode n;
      n.x = points_[i];
      n.parent = parents_[i] < 0 ? -1 : parents_[i] + offset;
      n.tree = tree_;
      n.cost = costs_[i];
      out.nodes.push_back(std::move(n));
    }
  }

 private:
  int m_;
  int tree_;
  const atlas::Topology& topology_;  // the space's (outlives the tree)
  std::vector<Eigen::VectorXd> points_;
  std::vector<int> parents_;
  std::vector<double> costs_;
  std::vector<int> indexed_;
  std::vector<double> scan_;  // points of indexed_, m values each
};

// The state of one Plan call.
struct Run {
  const ConstrainedSpace& space;
  const PlannerLimits& limits;
  const Deadline& deadline;
  const CountedValidity& valid;
  ManifoldStepper& stepper;
  ConnectTree* trees;

  int nodes() const { return trees[0].size() + trees[1].size(); }
  bool OutOfBudget() const { return nodes() >= limits.max_nodes || deadline.Expired(); }
};

struct Extension {
  int last = -1;         // last node added (the start node when none was)
  bool reached = false;  // last is within DELTA of the target
};

// Grows tree from node from toward target, at most max_length (ambient length).
Extension ExtendSteps(Run& run, ConnectTree& tree, int from, const Eigen::VectorXd& target,
                 double max_length) {
  const double delta = run.space.delta;
  Extension out;
  out.last = from;
  const atlas::Topology& topology = run.space.topology();
  Eigen::VectorXd x = tree.point(from);  // a copy: Add may reallocate
  double distance = topology.Distance(target, x);
  double length = 0;
  if (!run.stepper.Anchor(x)) return out;
  int anchored_steps = 0;
  int added = 0;
  Eigen::VectorXd d, xn;
  while (true) {
    if (distance <= delta) {
      out.reached = true;
      return out;
    }
    if (length >= max_length || run.OutOfBudget()) return out;
    d = topology.Difference(target, x);
    run.stepper.ToTangent(d);
    const double dn = d.norm();
    if (!(dn > 1e-12)) return out;
    xn = x + d * (std::min(delta, distance) / dn);
    int iterations = 0;
    bool ok = run.stepper.Project(xn, &iterations);
    if (!ok && anchored_steps > 0) {  // a stale anchor: retry from a fresh one at x
      if (!run.stepper.Anchor(x)) return out;
      anchored_steps = 0;
      d = topology.Difference(target, x);
      run.stepper.ToTangent(d);
      const double dr = d.norm();
      if (!(dr > 1e-12)) return out;
      xn = x + d * (std::min(delta, distance) / dr);
      ok = run.stepper.Project(xn, &iterations);
    }
    if (!ok) return out;
    topology.Normalise(xn);
    const double step = topology.Distance(xn, x);
    if (step > 2 * delta || step < delta / 50) return out;
    const double dnext = topology.Distance(target, xn);
    if (!(dnext < distance)) return out;
    if (!run.valid(xn)) return out;
    out.last = tree.Add(xn, out.last, step, ++added % TangentRrtConnect::kIndexStride == 0);
    x = xn;
    distance = dnext;
    length += step;
    // Chord Newton slows down as the anchor's Jacobian drifts from the current one.
    if (++anchored_steps >= TangentRrtConnect::kMaxAnchorSteps ||
        iterations > TangentRrtConnect::kSlowProjection) {
      if (!run.stepper.Anchor(x)) return out;
      anchored_steps = 0;
    }
  }
}

Extension Extend(Run& run, ConnectTree& tree, int from, const Eigen::VectorXd& target,
                 double max_length) {
  const int before = tree.size();
  Extension e = ExtendSteps(run, tree, from, target, max_length);
  if (e.last >= before && !tree.LastIndexed(e.last)) tree.Index(e.last);
  return e;
}

Path JoinedPath(const ConnectTree& t0, int n0, const ConnectTree& t1, int n1) {
  Path path{t0.Branch(n0)};
  std::vector<Eigen::VectorXd> back = t1.Branch(n1);
  if (!back.empty() && back.back() == path.points.back()) back.pop_back();
  path.points.insert(path.points.end(), back.rbegin(), back.rend());
  return path;
}

}  // namespace

PlanResult TangentRrtConnect::Plan(const ConstrainedSpace& space, const PlanQuery& query,
                                   const PlannerLimits& limits, const PlannerOptions& /*options*/) const {
  CheckQuery(space, query);
  const Deadline deadline(limits.max_seconds);
  PlanResult result;
  const CountedValidity valid(space, result.stats);
  PlanRandom random(limits.seed);
  ManifoldStepper stepper(space, query.start);
  const int m = space.ambient_dim();
  ConnectTree trees[2] = {ConnectTree(m, 0, space.topology()), ConnectTree(m, 1, space.topology())};
  trees[0].Add(query.start, -1, 0, true);
  trees[1].Add(query.goal, -1, 0, true);
  Run run{space, limits, deadline, valid, stepper, trees};
  const double extend_length = kExtendLength * space.chart.radius;
  const double inf = std::numeric_limits<double>::infinity();
  int meet[2] = {-1, -1};
  if (space.Distance(query.start, query.goal) <= space.delta) meet[0] = meet[1] = 0;
  for (int a = 0; meet[0] < 0 && !run.OutOfBudget(); a = 1 - a) {
    const int b = 1 - a;
    Extension ea;
    if (result.stats.iterations++ == 0) {
      ea = Extend(run, trees[a], 0, query.goal, inf);  // the straight way, first
    } else {
      const Eigen::VectorXd sample = SampleAmbient(space, random);
      const int near = trees[a].Nearest(sample);
      ea = Extend(run, trees[a], near, sample, extend_length);
      if (ea.last == near) continue;
    }
    const Eigen::VectorXd reached = trees[a].point(ea.last);  // a copy, as above
    const Extension eb = Extend(run, trees[b], trees[b].Nearest(reached), reached, inf);
    if (eb.reached) {
      meet[a] = ea.last;
      meet[b] = eb.last;
    }
  }
  if (meet[0] >= 0) {
    result.solved = true;
    result.path = JoinedPath(trees[0], meet[0], trees[1], meet[1]);
  }
  trees[0].AppendTo(result.tree);
  trees[1].AppendTo(result.tree);
  result.stats.nodes = run.nodes();
  result.stats.seconds = deadline.Elapsed();
  return result;
}

}  // namespace cuik::plan
