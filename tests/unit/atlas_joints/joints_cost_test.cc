// The `avoid limits` cost in the JOINTS formulation equals the scalar formulation's at the same
// configuration (a limited revolute crank and a prismatic carriage), so that Atlas T-RRT
// minimises the same thing in either representation.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <unistd.h>

#include "io/file_text.h"

#include "client/world_problem.h"
#include "kinematics/scalar_formulation.h"

namespace cuik {
namespace {

double Objective(const System& s, const std::vector<double>& x) {
  Equation criterion;
  criterion.terms = s.objective;
  return EvaluateLhs(criterion, x) + s.objective_constant;
}

void ExpectSameCost(const std::string& world, int samples) {
  const auto joints = LoadWorldProblem(world, Params{}, Representation::kJoints);
  const auto scalar = LoadWorldProblem(world, Params{}, Representation::kFlinks);
  ASSERT_EQ(joints->generated.system.search, SearchOrder::kMinimize);
  ASSERT_FALSE(joints->generated.system.objective.empty());
  const kinematics::Mechanism& m = *scalar->mechanism;
  std::mt19937 rng(5);
  int compared = 0;
  for (int i = 0; i < samples; ++i) {
    // Random joint values inside the ranges: the cost does not need the loops to close.
    std::vector<double> q;
    for (const Variable& v : joints->generated.system.variables) {
      const double lo = std::max(v.range.lo, -3.0), hi = std::min(v.range.hi, 3.0);
      q.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
    }
    q.resize(static_cast<size_t>(m.dofs().size));
    const std::vector<double> x =
        kinematics::ScalarPoint(*scalar->generated.scalar, m, m.PosesFromJoints(q), m.LinkLengths(q), q);
    EXPECT_NEAR(Objective(joints->generated.system, q), Objective(scalar->generated.system, x), 1e-9)
        << "sample " << i;
    ++compared;
  }
  EXPECT_EQ(compared, samples);
}

TEST(JointsCostTest, LimitedRevoluteAvoidLimitsMatchesTheScalarCost) {
  ExpectSameCost(std::string(CUIK_SOURCE_DIR) + "/tests/unit/world/data/fourbar.world", 50);
}

TEST(JointsCostTest, OffCentreRevoluteRangeMatchesTheScalarCost) {
  // The same four-bar with a range not centred on 0 (the sin(q) terms of the expansion count).
  const std::string data = std::string(CUIK_SOURCE_DIR) + "/tests/unit/world/data/";
  std::string text = ReadTextFile(data + "fourbar.world", 1 << 20);
  const auto replace = [&text](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("range [-pi/2,pi/2]", "range [-0.3,1.2]");
  replace("\"bodies/base.off\"", "\"" + data + "bodies/base.off\"");
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("cuik_cost_" + std::to_string(::getpid()) + ".world")).string();
  WriteTextFileAtomically(file, text);
  ExpectSameCost(file, 50);
  std::filesystem::remove(file);
}

TEST(JointsCostTest, PrismaticAvoidLimitsMatchesTheScalarCost) {
  ExpectSameCost(std::string(CUIK_SOURCE_DIR) + "/examples/welding_plan/welding_plan.world", 50);
}

}  // namespace
}  // namespace cuik
