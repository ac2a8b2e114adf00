// The 3-RRR robot's singularity surfaces (examples/rrr3_sing) over a slice of platform
// orientations: at every box centre the right Jacobian block is nearly rank-deficient (exactly
// so after Newton on the extended system), and the geometry holds: forward singularities have
// the three distal links' lines concurrent or parallel, inverse ones a leg stretched or folded.
// The forward set is also complete: forward-singular configurations sampled from the geometry
// alone all lie in a box.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "client/singular_solve.h"
#include "client/world_problem.h"
#include "numeric/jacobian.h"
#include "numeric/newton.h"
#include "singular/regular_rows.h"
#include "singular/singular_problem.h"
#include "singular_support.h"

namespace cuik::singular {
namespace {

const std::string kWorld = std::string(CUIK_SOURCE_DIR) + "/examples/rrr3_sing/rrr3_sing.world";

// examples/rrr3_sing/rrr3_sing.world's constants: elbows E_i at the locked actuator angles,
// base pivots O_i = E_i - lp (cos act_i, sin act_i), platform anchors B_i (platform frame),
// distal lengths rho_i.
constexpr double kLp = 1.5;
constexpr std::array<double, 3> kRho = {4.1879, 3.529, 1.5759};
constexpr std::array<std::array<double, 2>, 3> kElbow = {{{0.0, 0.0}, {3.71, 0.0}, {2.27, 3.48}}};
constexpr std::array<std::array<double, 2>, 3> kAnchor = {{{0.0, 0.0}, {3.42, 0.0}, {2.13, 1.26}}};
constexpr std::array<double, 3> kAct = {M_PI / 4, 3 * M_PI / 4, -M_PI / 2};

Eigen::Vector2d Pivot(int i) {
  return Eigen::Vector2d(kElbow[i][0] - kLp * std::cos(kAct[i]), kElbow[i][1] - kLp * std::sin(kAct[i]));
}

// A reported box centre: prox angles, then platform x, y, theta.
struct Pose {
  std::array<double, 3> prox;
  double x, y, theta;
  Eigen::Vector2d Anchor(int i) const {
    return Eigen::Vector2d(x + std::cos(theta) * kAnchor[i][0] - std::sin(theta) * kAnchor[i][1],
                           y + std::sin(theta) * kAnchor[i][0] + std::cos(theta) * kAnchor[i][1]);
  }
  Eigen::Vector2d Elbow(int i) const {
    return Pivot(i) + kLp * Eigen::Vector2d(std::cos(prox[i]), std::sin(prox[i]));
  }
};

Pose PoseOf(const Box& b) { return Pose{{b[0].Mid(), b[1].Mid(), b[2].Mid()}, b[3].Mid(), b[4].Mid(), b[5].Mid()}; }

// The determinant of the three distal lines n_i . p = n_i . E_i (unit normals): zero when they
// meet in a point or are parallel, the 3-RRR's forward singularity (the platform can turn about
// the common point, or translate, with the actuators locked).
double LinesDeterminant(const Pose& p) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d d = (p.Anchor(i) - p.Elbow(i)).normalized();
    const Eigen::Vector2d n(-d.y(), d.x());
    m.row(i) << n.x(), n.y(), n.dot(p.Elbow(i));
  }
  return m.determinant();
}

// How far some leg is from stretched or folded: | |B_i - O_i| - (lp +- rho_i) |, smallest.
double LegAlignment(const Pose& p) {
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const double d = (p.Anchor(i) - Pivot(i)).norm();
    best = std::min({best, std::abs(d - (kLp + kRho[i])), std::abs(d - std::abs(kLp - kRho[i]))});
  }
  return best;
}

// Leg i's proximal angle reaching the platform anchor of (x, y, theta) in assembly mode +-1;
// NaN when the anchor is out of the leg's reach.
double ProximalAngle(int i, double x, double y, double theta, int mode) {
  const Pose p{{0, 0, 0}, x, y, theta};
  const Eigen::Vector2d to = p.Anchor(i) - Pivot(i);
  const double d = to.norm();
  const double c = (kLp * kLp + d * d - kRho[i] * kRho[i]) / (2 * kLp * d);
  if (!(std::abs(c) <= 1)) return std::nan("");
  return std::atan2(to.y(), to.x()) + mode * std::acos(c);
}

// Forward-singular configurations of the slice, from the geometry alone: at a random theta in
// the slice, y and assembly modes, the x where the distal lines' determinant changes sign
// (scanned in steps of 0.01, then bisected).
std::vector<Pose> SampleForwardSingular(Interval theta, int count) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Pose> out;
  for (int tries = 0; tries < 200 * count && static_cast<int>(out.size()) < count; ++tries) {
    const double t = theta.lo + unit(rng) * theta.Width(), y = -2 + 7 * unit(rng);
    std::array<int, 3> mode;
    for (int& m : mode) m = unit(rng) < 0.5 ? -1 : 1;
    auto pose = [&](double x) {
      Pose p{{}, x, y, t};
      for (int i = 0; i < 3; ++i) p.prox[i] = ProximalAngle(i, x, y, t, mode[i]);
      return p;
    };
    auto det = [&](double x) { return LinesDeterminant(pose(x)); };  // NaN out of reach
    double x0 = -2 + 7 * unit(rng), f0 = det(x0);
    for (int k = 1; k <= 100; ++k) {
      const double x1 = x0 + 0.01, f1 = det(x1);
      if (std::isfinite(f0) && std::isfinite(f1) && (f0 < 0) != (f1 < 0)) {
        double lo = x0, hi = x1, flo = f0;
        for (int it = 0; it < 60; ++it) {
          const double mid = (lo + hi) / 2, fm = det(mid);
          if ((fm < 0) == (flo < 0)) lo = mid, flo = fm; else hi = mid;
        }
        out.push_back(pose((lo + hi) / 2));
        break;
      }
      x0 = x1, f0 = f1;
    }
  }
  return out;
}

// a in [lo, hi] modulo 2 pi, within tol.
bool AngleIn(double a, const Interval& r, double tol) {
  if (r.Width() >= 2 * M_PI) return true;
  a -= 2 * M_PI * std::floor((a - r.lo + tol) / (2 * M_PI));
  return a >= r.lo - tol && a <= r.hi + tol;
}

bool InSomeBox(const Pose& p, const std::vector<Box>& boxes) {
  constexpr double kTol = 1e-7;
  for (const Box& b : boxes)
    if (AngleIn(p.prox[0], b[0], kTol) && AngleIn(p.prox[1], b[1], kTol) && AngleIn(p.prox[2], b[2], kTol) &&
        b[3].lo - kTol <= p.x && p.x <= b[3].hi + kTol && b[4].lo - kTol <= p.y && p.y <= b[4].hi + kTol &&
        AngleIn(p.theta, b[5], kTol))
      return true;
  return false;
}

struct Solved {
  SingularProblem problem;
  SingularRun run;
};

// The singularity set with the platform orientation limited to theta (a slice of the full run).
Solved Solve(SingularityKind kind, double sigma, Interval theta) {
  ProblemRequest request;
  request.problem = kWorld;
  request.overrides = {"SIGMA=" + std::to_string(sigma)};
  std::string base;
  const ProblemTexts texts = WorldParamTexts(request, &base);
  const Params params = ParamsFromTexts(texts);
  auto world = LoadWorldProblem(kWorld, params, Representation::kFlinks);
  Solved s;
  s.problem = SingularityProblem(*world->mechanism, params, {"prox1.rz", "prox2.rz", "prox3.rz"},
                                 {"platform.x", "platform.y", "platform.rz"}, kind);
  const int rz = s.problem.extension.system.FindVariable("platform_rz");
  EXPECT_GE(rz, 0);
  if (rz >= 0) {
    // A circular variable is written with the whole [-pi, pi]: the slice makes it an interval.
    s.problem.extension.system.variables[rz].range = theta;
    s.problem.extension.system.variables[rz].circular = false;
  }
  SingularSolveOptions options;
  options.threads = 1;
  s.run = SolveSingular(s.problem, texts, "rrr3_sing_test.cuik", "singularities", options);
  return s;
}

std::vector<double> CentreOf(const Solved& s, const SolutionBox& box) {
  const ReadyProblem& ready = s.run.problem.ready;
  const std::vector<double> centre = ready.prepared.map.ToOriginal(Center(box.box));
  std::vector<double> point(s.problem.extension.system.variables.size());
  for (size_t v = 0; v < point.size(); ++v)
    point[v] = centre[ready.original.FindVariable(s.problem.extension.system.variables[v].name)];
  return point;
}

// Median of the same singular value at random regular configurations of the slice, for scale.
// theta is pinned at the slice's middle by an equation: with only its narrow range, Newton's
// steps from random starts leave the slice and no sample is found.
double RegularScale(const JacobianExtension& ext) {
  System kinematic = ext.system;
  kinematic.equations.resize(ext.base_equations);
  const int rz = kinematic.FindVariable("platform_rz");
  EXPECT_GE(rz, 0);
  if (rz >= 0) {
    Equation fix;
    fix.terms = {Monomial{1.0, {Factor{rz}}}};
    fix.rhs = kinematic.variables[rz].range.Mid();
    kinematic.equations.push_back(fix);
  }
  const auto samples = SampleSolutions(kinematic, 15, 11);
  EXPECT_GE(samples.size(), 9u);
  if (samples.empty()) return 0.0;
  std::vector<double> values;
  for (auto p : samples) values.push_back(SmallestSingularValue(ext, p));
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

void CheckRankDeficiency(const Solved& s, double sigma) {
  const JacobianExtension& ext = s.problem.extension;
  const double regular = RegularScale(ext);
  Box domain;
  for (const Variable& v : ext.system.variables) domain.push_back(v.range);
  double worst_centre = 0, worst_refined = 0;
  int refined = 0;
  for (const SolutionBox& box : s.run.result.solutions) {
    const std::vector<double> centre = CentreOf(s, box);
    worst_centre = std::max(worst_centre, SmallestSingularValue(ext, centre));
    const NewtonResult r = RefineWithNewton(ext.system, centre, domain, 1e-12, 40);
    if (r.status != NewtonStatus::kConvergedInBox) continue;
    ++refined;
    worst_refined = std::max(worst_refined, SmallestSingularValue(ext, r.point));
  }
  std::cerr << "smallest singular value: worst box centre " << worst_centre << ", after Newton "
            << worst_refined << " (" << refined << " refined), median regular configuration "
            << regular << "\n";
  const double bound = sigma / 5;  // a singular value bound (sigma is a box size, not one)
  EXPECT_LT(worst_centre, bound);
  EXPECT_GT(refined, 0);
  EXPECT_LT(worst_refined, 1e-8);
  EXPECT_GT(regular, bound) << "the bound does not separate singular from regular configurations";
}

constexpr double kSigma = 0.3;
const Interval kSlice(0.30, 0.31);

TEST(Rrr3SingularityTest, ForwardSingularitiesHaveConcurrentDistalLines) {
  const Solved s = Solve(SingularityKind::kForward, kSigma, kSlice);
  ASSERT_GT(s.run.projected.size(), 20u);
  double worst = 0;
  for (const Box& b : s.run.projected) {
    EXPECT_GE(b[5].hi, kSlice.lo);
    EXPECT_LE(b[5].lo, kSlice.hi);
    worst = std::max(worst, std::abs(LinesDeterminant(PoseOf(b))));
  }
  std::cerr << s.run.projected.size() << " boxes, worst |det| " << worst << "\n";
  EXPECT_LT(worst, 0.15);
  CheckRankDeficiency(s, kSigma);

  // Complete: every forward-singular configuration of the slice lies in a box, and the same
  // configurations moved off the set (0.3 along x, legs re-solved) mostly do not.
  const std::vector<Pose> singular = SampleForwardSingular(kSlice, 300);
  ASSERT_GE(singular.size(), 250u);
  int missed = 0, shifted_inside = 0, shifted = 0;
  for (const Pose& p : singular) {
    missed += !InSomeBox(p, s.run.projected);
    Pose q = p;
    q.x += 0.3;
    bool reachable = true;
    for (int i = 0; i < 3; ++i) {
      q.prox[i] = ProximalAngle(i, q.x, q.y, q.theta, 1);
      reachable = reachable && std::isfinite(q.prox[i]);
    }
    if (!reachable || std::abs(LinesDeterminant(q)) < 0.2) continue;
    ++shifted;
    shifted_inside += InSomeBox(q, s.run.projected);
  }
  std::cerr << singular.size() << " sampled forward-singular configurations, " << missed << " in no box; "
            << shifted_inside << " of " << shifted << " moved off the set in a box\n";
  EXPECT_EQ(missed, 0) << "of " << singular.size() << " sampled forward-singular configurations";
  ASSERT_GT(shifted, 50);
  EXPECT_LT(shifted_inside, shifted / 10) << "boxes cover regular configurations too";
}

// DISABLED: passes but takes 78 s (measured 2026-12-14, load ~2.8: the solve gives 2687 boxes
// in 69 s, then Newton on 807 box centres; a slice of 0.002 instead of 0.01 still takes 76 s);
// too slow for the unit binary's 60 s budget.
TEST(Rrr3SingularityTest, DISABLED_InverseSingularitiesHaveALegStretchedOrFolded) {
  const Solved s = Solve(SingularityKind::kInverse, kSigma, kSlice);
  ASSERT_GT(s.run.projected.size(), 20u);
  double worst = 0;
  for (const Box& b : s.run.projected) worst = std::max(worst, LegAlignment(PoseOf(b)));
  std::cerr << s.run.projected.size() << " boxes, worst leg alignment " << worst << "\n";
  EXPECT_LT(worst, 0.15);
  CheckRankDeficiency(s, kSigma);
}

}  // namespace
}  // namespace cuik::singular
