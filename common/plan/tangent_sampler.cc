#include "plan/tangent_sampler.h"

#include <cmath>

namespace cuik::plan {

TangentSample SampleTangent(PlannerAtlas& atlas, int tree, RandomStream& rng) {
  constexpr int kTries = 100;  // then the last draw is used as it is
  // A tree whose root reused the other tree's chart has none of its own yet.
  const std::vector<int>& charts = atlas.charts_of(atlas.charts_of(tree).empty() ? 1 - tree : tree);
  const int k = atlas.space().chart.k;
  int c = 0;
  Eigen::VectorXd t;
  for (int attempt = 0; attempt < kTries; ++attempt) {
    c = charts[rng.Index(static_cast<int>(charts.size()))];
    t = rng.InBall(k, atlas.sampling_radius(c));
    if (atlas.InNeighbourCuts(c, t)) break;
  }
  const atlas::ChartFrame& f = atlas.frame(c);
  const atlas::ChartSettings& cs = atlas.space().chart;
  TangentSample s;
  s.chart = c;
  s.x = f.centre + f.tangent * t;
  if (t.norm() <= cs.radius) {
    Eigen::VectorXd x = s.x;
    const double residual = atlas::ChartToManifold(*atlas.space().equations, f, t, x, cs, atlas.workspace());
    if (residual < cs.epsilon && atlas.space().Distance(x, s.x) <= cs.error) {
      s.x = x;
      return s;
    }
  }
  atlas.space().topology().Normalise(s.x);
  s.exploration = true;
  return s;
}

TangentSample SampleAmbientBox(const PlannerAtlas& atlas, RandomStream& rng) {
  const atlas::ManifoldEquations& eq = *atlas.space().equations;
  TangentSample s;
  s.x.resize(eq.ambient_dim());
  for (int i = 0; i < eq.ambient_dim(); ++i) {
    auto [lo, hi] = eq.range(i);
    lo = std::isfinite(lo) ? lo : -10;
    hi = std::isfinite(hi) ? hi : 10;
    s.x(i) = lo + (hi - lo) * rng.Uniform();
  }
  s.exploration = true;
  return s;
}

TangentSample SampleTarget(PlannerAtlas& atlas, int tree, bool ambient, RandomStream& rng) {
  return ambient ? SampleAmbientBox(atlas, rng) : SampleTangent(atlas, tree, rng);
}

}  // namespace cuik::plan
