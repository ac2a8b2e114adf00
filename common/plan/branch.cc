#include "plan/branch.h"

#include <algorithm>

namespace cuik::plan {
namespace {

// A branch longer than this many steps is a bug (every step must bring it nearer the target).
constexpr int kMaxSteps = 1000000;

class BranchGrower {
 public:
  BranchGrower(PlannerAtlas& atlas, const BranchRequest& request)
      : atlas_(atlas), rq_(request), s_(atlas.space()), x_(request.from) {}

  BranchResult Run() {
    int c = rq_.chart >= 0 ? rq_.chart : atlas_.Find(x_);
    if (c < 0) {
      c = atlas_.ChartAt(x_, -1, rq_.tree);
      fresh_ = true;
    }
    if (c < 0) return End(BranchEnd::kNoChart);
    out_.start_chart = c;
    Enter(c);
    d_ = s_.Distance(x_, rq_.target);
    if (rq_.target_on_manifold && d_ <= Reach()) return End(BranchEnd::kReached);
    for (int steps = 0; steps < kMaxSteps; ++steps) {
      const Eigen::VectorXd dir = tr_ - t_;
      const double dt = dir.norm();
      if (dt <= 1e-12 * (1 + t_.norm())) return End(BranchEnd::kNoProgress);
      const double h = std::min(s_.delta, dt);
      tn_ = t_ + dir * (h / dt);
      if (!ChartStep(h)) {
        // Leave this chart for one centred at the last accepted point, once per point.
        if (fresh_) return End(BranchEnd::kNoChart);
        const int next = atlas_.ChartAt(x_, c_, rq_.tree);
        if (next < 0 || next == c_) return End(BranchEnd::kNoChart);
        Enter(next);
        fresh_ = true;
        continue;
      }
      const double dn = s_.Distance(xn_, rq_.target);
      if (!(dn < d_)) return End(BranchEnd::kNoProgress);
      if (!atlas_.Valid(xn_)) return End(BranchEnd::kInvalid);
      const double step = s_.Distance(xn_, x_);
      if (rq_.transition && !rq_.transition(x_, xn_, step)) return End(BranchEnd::kTransition);
      Accept(step, dn);
      if (rq_.target_on_manifold && d_ <= Reach()) {
        BranchPoint& last = out_.points.back();
        const Eigen::VectorXd& prev = out_.points.size() > 1 ? out_.points[out_.points.size() - 2].x : rq_.from;
        out_.length += s_.Distance(rq_.target, prev) - last.step;
        last.step = s_.Distance(rq_.target, prev);
        last.x = rq_.target;
        return End(BranchEnd::kReached);
      }
      if (out_.length >= rq_.max_length) return End(BranchEnd::kMaxLength);
    }
    return End(BranchEnd::kNoProgress);
  }

 private:
  // Two manifold points this close are the same point (Newton's accuracy is far better).
  double Reach() const { return 1e-3 * s_.delta; }

  void Enter(int chart) {
    c_ = chart;
    const atlas::ChartFrame& f = atlas_.frame(c_);
    t_ = atlas::ManifoldToChart(s_.topology(), f, x_);
    tr_ = atlas::ManifoldToChart(s_.topology(), f, rq_.target);
  }

  // Maps tn_ to the manifold from x_ (warm start: stays on x_'s sheet) and applies the chart
  // tests: inside the ball, converged, projection error <= E, curvature.
  bool ChartStep(double h) {
    const atlas::ChartSettings& cs = s_.chart;
    if (tn_.norm() > cs.radius) return false;
    const atlas::ChartFrame& f = atlas_.frame(c_);
    xn_ = x_;
    const double residual = atlas::ChartToManifold(*s_.equations, f, tn_, xn_, cs, atlas_.workspace());
    if (!(residual < cs.epsilon)) return false;
    if (atlas::ProjectionError(s_.topology(), f, xn_, tn_) > cs.error) return false;
    return h >= (1 - cs.curvature) * s_.Distance(xn_, x_);
  }

  void Accept(double step, double dn) {
    x_ = xn_;
    t_ = tn_;
    d_ = dn;
    fresh_ = false;
    out_.length += step;
    // Past a neighbour's cut, the chart covering the point continues the branch.
    if (!atlas_.atlas().chart(c_).polytope.Contains(t_)) {
      const int j = atlas_.Find(x_);
      if (j >= 0 && j != c_) Enter(j);
    }
    out_.points.push_back({x_, c_, step});
  }

  BranchResult End(BranchEnd end) {
    out_.end = end;
    return std::move(out_);
  }

  PlannerAtlas& atlas_;
  const BranchRequest& rq_;
  const ConstrainedSpace& s_;
  BranchResult out_;
  Eigen::VectorXd x_, xn_, t_, tn_, tr_;
  int c_ = -1;
  double d_ = 0;
  bool fresh_ = false;  // the current chart was entered at x_ and no step was taken in it yet
};

}  // namespace

BranchResult GrowBranch(PlannerAtlas& atlas, const BranchRequest& request) {
  return BranchGrower(atlas, request).Run();
}

}  // namespace cuik::plan
