// The arithmetic of circular coordinates (atlas/topology.h): wrapping into (-pi, pi], the short
// way round, and a Euclidean topology that is the plain vector arithmetic.
#include <gtest/gtest.h>

#include <cmath>

#include "atlas/topology.h"

namespace cuik::atlas {
namespace {

TEST(TopologyTest, WrapAngleLandsInTheHalfOpenInterval) {
  for (double a = -20; a <= 20; a += 0.0137) {
    const double w = WrapAngle(a);
    EXPECT_GT(w, -M_PI);
    EXPECT_LE(w, M_PI);
    const double turns = (a - w) / (2 * M_PI);
    EXPECT_NEAR(turns, std::round(turns), 1e-9) << a;
  }
  EXPECT_EQ(WrapAngle(-M_PI), M_PI);
  EXPECT_EQ(WrapAngle(M_PI), M_PI);
  EXPECT_EQ(WrapAngle(0.5), 0.5);  // already there: untouched, bit for bit
  EXPECT_NEAR(WrapAngle(3 * M_PI), M_PI, 1e-12);
}

TEST(TopologyTest, DifferencesTakeTheShortWayOnCircularCoordinatesOnly) {
  const Topology t(std::vector<bool>{true, false});
  EXPECT_TRUE(t.any());
  EXPECT_TRUE(t.circular(0));
  EXPECT_FALSE(t.circular(1));
  const Eigen::Vector2d a(3.0, 3.0), b(-3.0, -3.0);
  const Eigen::VectorXd d = t.Difference(a, b);
  EXPECT_NEAR(d(0), 6.0 - 2 * M_PI, 1e-12);  // across +-pi
  EXPECT_DOUBLE_EQ(d(1), 6.0);               // a real coordinate: the plain difference
  EXPECT_NEAR(t.Distance(a, b), std::hypot(6.0 - 2 * M_PI, 6.0), 1e-12);
  // Halfway between 3 and -3 the short way is pi, not 0.
  const Eigen::VectorXd m = t.Interpolate(a, b, 0.5);
  EXPECT_NEAR(std::fabs(m(0)), M_PI, 1e-12);
  EXPECT_LE(m(0), M_PI);
  EXPECT_DOUBLE_EQ(m(1), 0.0);
}

TEST(TopologyTest, UnwrapMovesByWholeTurnsTowardTheReference) {
  const Topology t(std::vector<bool>{true, true});
  Eigen::VectorXd x(2);
  x << -3.0, 0.5;
  const Eigen::Vector2d c(3.0, 0.4);
  t.Unwrap(x, c);
  EXPECT_NEAR(x(0), -3.0 + 2 * M_PI, 1e-12);
  EXPECT_EQ(x(1), 0.5);  // already within pi
  t.Normalise(x);
  EXPECT_NEAR(x(0), -3.0, 1e-12);
}

TEST(TopologyTest, EuclideanTopologyIsPlainArithmetic) {
  const Topology t(std::vector<bool>{false, false, false});
  EXPECT_FALSE(t.any());
  const Eigen::Vector3d a(4.0, -7.0, 0.25), b(-4.0, 7.0, 1.0);
  EXPECT_EQ(t.Distance(a, b), (a - b).norm());
  EXPECT_EQ(t.Difference(a, b), Eigen::VectorXd(a - b));
  Eigen::VectorXd x = a;
  t.Normalise(x);
  EXPECT_EQ(x, Eigen::VectorXd(a));
}

}  // namespace
}  // namespace cuik::atlas
