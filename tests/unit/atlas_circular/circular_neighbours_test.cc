// The planners' nearest-neighbour index on a torus: with circular coordinates its answers are
// those of a brute-force scan of the short-way-round distances (points and queries given
// anywhere, not only in (-pi, pi]), which differ from the plain ones near +-pi.
#include <gtest/gtest.h>

#include "atlas/topology.h"
#include "plan/nearest_neighbours.h"
#include "plan/random_stream.h"

namespace cuik::plan {
namespace {

TEST(CircularNeighboursTest, AgreesWithBruteForceOnTheTorus) {
  RandomStream rng(5);
  int differs_from_plain = 0;
  for (int m : {1, 3, 6}) {
    std::vector<bool> circular(m, true);
    if (m > 1) circular[1] = false;  // one real coordinate among the angles
    const atlas::Topology topology(circular);
    NearestNeighbours index(m, topology);
    std::vector<Eigen::VectorXd> points;
    auto draw = [&](double spread) {
      Eigen::VectorXd x(m);
      for (int j = 0; j < m; ++j) x(j) = circular[j] ? (rng.Uniform() * 2 - 1) * spread : rng.Uniform();
      return x;
    };
    for (int i = 0; i < 1500; ++i) {
      points.push_back(draw(i % 5 == 0 ? 9.0 : M_PI));  // some beyond a turn
      index.Add(points.back());
      if (i % 97 != 0) continue;
      for (int q = 0; q < 20; ++q) {
        const Eigen::VectorXd y = draw(4.0);
        int best = 0, plain = 0;
        for (int p = 1; p <= i; ++p) {
          if (topology.SquaredDistance(points[p], y) < topology.SquaredDistance(points[best], y)) best = p;
          if ((points[p] - y).squaredNorm() < (points[plain] - y).squaredNorm()) plain = p;
        }
        ASSERT_EQ(index.Nearest(y), best) << "m " << m << " size " << i + 1;
        differs_from_plain += best != plain;
        std::vector<int> within;
        for (int p = 0; p <= i; ++p)
          if (topology.Distance(points[p], y) <= 0.5) within.push_back(p);
        ASSERT_EQ(index.WithinRadius(y, 0.5), within);
      }
    }
  }
  EXPECT_GT(differs_from_plain, 0) << "the queries never needed the short way round";
}

}  // namespace
}  // namespace cuik::plan
