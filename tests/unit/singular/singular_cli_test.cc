// The singular-set commands through the `cuik` binary: written files re-parse and solve, and
// bad names and options are clear errors (exit code 2).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../cli/cli_support.h"

namespace cuik {
namespace {

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Solution lines of a `.sol`: `N (err:...`.
int SolutionLines(const std::string& sol) {
  std::istringstream in(sol);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.find(" (err:") != std::string::npos;
  return n;
}

using SingularCliTest = CliTest;

TEST_F(SingularCliTest, AddJacobianWritesASystemThatSolvesToTheFolds) {
  const std::string circle =
      Write("circle.cuik", "[SYSTEM VARS]\n x : [-3,3]\n y : [-3,3]\n[SYSTEM EQS]\n x^2 + y^2 = 4;\n");
  const CommandRun add = Cuik("add-jacobian " + circle + " --keep x");
  ASSERT_EQ(add.exit_code, 0) << add.output;
  ASSERT_TRUE(fs::exists(dir_ / "circle_jac.cuik"));
  const CommandRun solve = Cuik("solve " + (dir_ / "circle_jac.cuik").string() + " --set SIGMA=1e-3 -q");
  ASSERT_EQ(solve.exit_code, 0) << solve.output;
  const std::string sol = Read(dir_ / "circle_jac.sol");
  EXPECT_EQ(SolutionLines(sol), 2) << sol;  // x = -2 and x = 2
  EXPECT_NE(sol.find("x[-2.0000"), std::string::npos) << sol;
  EXPECT_NE(sol.find("x[1.9999"), std::string::npos) << sol;
}

TEST_F(SingularCliTest, SingularEquationsOfAWorldReparse) {
  const std::string world = std::string(CUIK_SOURCE_DIR) + "/examples/welding_ws/welding_ws.world";
  const CommandRun run = Cuik("singular-equations " + world + " --link link2 --point 2.3,0,0 -o " +
                              (dir_ / "ws_sing.cuik").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string text = Read(dir_ / "ws_sing.cuik");
  EXPECT_NE(text.find("link2_p_x"), std::string::npos);
  // The written file is a problem the solver reads: simplify parses and prepares it.
  const CommandRun simplify = Cuik("simplify " + (dir_ / "ws_sing.cuik").string());
  EXPECT_EQ(simplify.exit_code, 0) << simplify.output;
}

TEST_F(SingularCliTest, BadNamesAndOptionsAreClearErrors) {
  const std::string world = std::string(CUIK_SOURCE_DIR) + "/examples/welding_ws/welding_ws.world";
  const std::string circle = Write("c.cuik", "[SYSTEM VARS]\n x : [-3,3]\n[SYSTEM EQS]\n x^2 = 4;\n");
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"workspace " + world + " --link nolink", "unknown link 'nolink'"},
           {"workspace " + world + " --link link2 --point 1,2", "--point must be px,py,pz"},
           {"singularities " + world + " --inputs link1.rq --outputs link2.x", "must be x, y, z or rz"},
           {"singularities " + world + " --inputs link1.rz --outputs link1.rz", "both an input and an output"},
           {"singularities " + world + " --inputs link1.rz --outputs link2.x --kind sideways", "--kind must be"},
           {"add-jacobian " + circle + " --keep z", "unknown variable 'z'"},
           {"workspace " + circle + " --link a", "expected a .world file"}}) {
    const CommandRun r = Cuik(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
}

}  // namespace
}  // namespace cuik
