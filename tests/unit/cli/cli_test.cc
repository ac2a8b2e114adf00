// The `cuik` command as users run it: exit codes, located errors, the files it writes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_support.h"
#include "expr/cuik_parser.h"
#include "io/sol_format.h"

namespace cuik {
namespace {

TEST_F(CliTest, MalformedInputGivesLocatedErrorAndExitCode2) {
  const std::string f = Write("bad.cuik", "[SYSTEM VARS]\n x : [0, 1]\n[SYSTEM EQS]\n x^2 + = 1;\n");
  const CommandRun r = Cuik("solve " + f);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.cuik:4:"), std::string::npos) << r.output;
}

TEST_F(CliTest, MissingFileAndBadParameterAreUserErrors) {
  EXPECT_EQ(Cuik("solve " + (dir_ / "nothing").string()).exit_code, 2);
  const std::string base = CopyExample("welding0D");
  const CommandRun r = Cuik("solve " + base + " --set RHO=7");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("RHO"), std::string::npos) << r.output;
  EXPECT_EQ(Cuik("solve").exit_code, 2);  // missing argument
}

TEST_F(CliTest, HelpTellsTheSubcommands) {
  const CommandRun r = Cuik("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* sub : {"solve", "simplify", "newton", "submit", "watch", "result", "jobs", "cancel"})
    EXPECT_NE(r.output.find(sub), std::string::npos) << sub;
}

TEST_F(CliTest, SolveWritesSolAndJson) {
  const std::string base = CopyExample("welding0D");
  const CommandRun r = Cuik("solve " + base + " --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["solutions"].size(), 2u);
  EXPECT_EQ(j["variables"].size(), 6u);
  const auto boxes = ReadSolFile(base + ".sol");
  EXPECT_EQ(boxes.size(), 2u);
}

TEST_F(CliTest, SimplifiedSystemIsAValidCuikFileWithTheSameSolutions) {
  const std::string base = CopyExample("welding0D");
  ASSERT_EQ(Cuik("simplify " + base).exit_code, 0);
  std::ifstream in(base + "_simp.cuik");
  std::stringstream text;
  text << in.rdbuf();
  const System simplified = ParseCuik(text.str(), "welding0D_simp.cuik", Params{});
  EXPECT_LT(simplified.variables.size(), 6u);  // u3 and u1 are substituted away
  fs::copy_file(base + ".param", base + "_simp.param");
  const CommandRun r = Cuik("solve " + base + "_simp --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output)["solutions"].size(), 2u);
}

TEST_F(CliTest, NewtonRefinesBoxCentresOntoTheSolutions) {
  const std::string base = CopyExample("fourbar");
  ASSERT_EQ(Cuik("solve " + base + " -q").exit_code, 0);
  const CommandRun r = Cuik("newton " + base);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto boxes = ReadSolFile(base + "_newton.sol");
  const auto original = ReadSolFile(base + ".sol");
  ASSERT_EQ(boxes.size(), original.size());
  const System s = ReadCuikFile(base + ".cuik", Params{});
  int converged = 0;
  for (const SolFileBox& b : boxes) {
    std::vector<double> point(b.box.size());
    for (size_t i = 0; i < point.size(); ++i) point[i] = b.box[i].lo;
    double worst = 0;
    for (const Equation& e : s.equations) worst = std::max(worst, std::fabs(Residual(e, point)));
    converged += worst < 1e-6;
  }
  EXPECT_EQ(converged, static_cast<int>(boxes.size()));
}

TEST_F(CliTest, RemoteCommandsReportAnUnreachableServer) {
  const CommandRun r = Cuik("jobs --server 127.0.0.1:1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("cannot reach the coordinator"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace cuik
