// Atlases of the examples: the welding robot's 2-D C-space (the .cuik and the world, whose
// reference configurations must all be covered), the five-bar leg, and the `cuik atlas` command
// writing a readable `.atlas` file.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../cli/cli_support.h"
#include "atlas/atlas_format.h"
#include "client/atlas_problem.h"
#include "io/file_text.h"

namespace cuik::atlas {
namespace {

const std::string kExamples = std::string(CUIK_SOURCE_DIR) + "/examples/";

nlohmann::json Expected(const std::string& key) {
  std::ifstream in(kExamples + "expected.json");
  return nlohmann::json::parse(in).at(key);
}

std::vector<double> PointOf(const AtlasProblem& p, const nlohmann::json& ref) {
  const System& s = p.loaded.ready.original;
  std::vector<double> x(s.variables.size());
  for (size_t v = 0; v < s.variables.size(); ++v) x[v] = ref.at(s.variables[v].name).get<double>();
  return x;
}

// The atlas from starts[0]; every start must then lie in a chart of it.
void ExpectClosedAtlasCovering(const AtlasProblem& p, const std::vector<std::vector<double>>& starts,
                               int k, int min_charts) {
  const Eigen::VectorXd start = p.SimplifiedStart(starts[0], "start");
  AtlasOptions o = p.options;
  o.chart.k = ManifoldDimensionAt(*p.equations, start, o.chart.epsilon);
  ASSERT_EQ(o.chart.k, k);
  ASSERT_FALSE(starts.empty());
  const AtlasBuild b = BuildAtlas(*p.equations, start, o);
  const Atlas& a = b.atlas;
  EXPECT_EQ(a.CountOpen(), 0);
  EXPECT_GE(a.size(), min_charts);
  Eigen::VectorXd f(p.equations->rows());
  for (const Chart& c : a.charts()) {
    p.equations->Residuals(c.frame.centre, f);
    EXPECT_LE(f.norm(), o.chart.epsilon);
    // Back in the original variables, every equation holds too.
    const std::vector<double> x(c.frame.centre.data(), c.frame.centre.data() + c.frame.centre.size());
    EXPECT_LE(MaxResidual(p.loaded.ready.original, p.prepared.map.ToOriginal(x)), 10 * o.chart.epsilon);
  }
  int uncovered = 0;
  for (const std::vector<double>& s : starts) {
    const std::vector<double> y = p.prepared.map.ToSimplified(s);
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
    if (o.valid && !o.valid(x)) continue;  // colliding configurations are not in the atlas
    uncovered += a.FindChart(x) < 0;
  }
  EXPECT_EQ(uncovered, 0) << "of " << starts.size() << " reference configurations";
}

TEST(ExampleAtlasTest, Welding2DCuikCoversEveryReferencePoint) {
  ProblemRequest r;
  r.problem = kExamples + "welding2D/welding2D.cuik";
  const auto p = LoadAtlasProblem(r);
  std::vector<std::vector<double>> points;
  const nlohmann::json expected = Expected("welding2D");
  for (const auto& ref : expected["reference_points"]) points.push_back(PointOf(*p, ref));
  ExpectClosedAtlasCovering(*p, points, 2, 30);
}

TEST(ExampleAtlasTest, Welding2DWorldCoversEveryReferenceConfiguration) {
  ProblemRequest r;
  r.problem = kExamples + "welding2D/welding2D.world";
  const auto p = LoadAtlasProblem(r, /*with_collisions=*/false);
  std::vector<std::vector<double>> points;
  const nlohmann::json expected = Expected("welding2D_world");
  for (const auto& q : expected["reference_joints"])
    points.push_back(p->PointOfJoints(q.get<std::vector<double>>()));
  ExpectClosedAtlasCovering(*p, points, 2, 30);
}

TEST(ExampleAtlasTest, FivebarCoversEveryReferenceConfiguration) {
  ProblemRequest r;
  r.problem = kExamples + "fivebar/fivebar.world";
  const auto p = LoadAtlasProblem(r);
  std::vector<std::vector<double>> points;
  const nlohmann::json expected = Expected("fivebar");
  for (const auto& q : expected["reference_joints"])
    points.push_back(p->PointOfJoints(q.get<std::vector<double>>()));
  ExpectClosedAtlasCovering(*p, points, 2, 30);
}

class AtlasCliTest : public CliTest {};

TEST_F(AtlasCliTest, WritesAReadableAtlas) {
  const std::string cuik = ReadTextFile(kExamples + "welding2D/welding2D.cuik", 1 << 20);
  Write("w.cuik", cuik);
  const nlohmann::json expected = Expected("welding2D");
  const nlohmann::json& ref = expected["reference_points"][3];
  std::string links;
  for (const char* v : {"u1_x", "u1_y", "u2_x", "u2_y", "u3_x", "u3_y", "x"})
    links += fmt::format("{:.3f} ", ref.at(v).get<double>());  // 3 digits: Newton finishes the job
  Write("w.links", links + "\n");
  const CommandRun run = Cuik("atlas " + (dir_ / "w").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("open: 0"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("projected with Newton"), std::string::npos) << run.output;
  const AtlasFile file = ParseAtlasText(ReadTextFile((dir_ / "w.atlas").string(), 64 << 20), "w.atlas");
  EXPECT_EQ(file.atlas.dim(), 2);
  EXPECT_GT(file.atlas.size(), 30);
  EXPECT_EQ(file.atlas.CountOpen(), 0);
  EXPECT_NE(run.output.find("charts: " + std::to_string(file.atlas.size())), std::string::npos);
}

TEST_F(AtlasCliTest, ReportsAMissingOrBadStart) {
  Write("w.cuik", ReadTextFile(kExamples + "welding2D/welding2D.cuik", 1 << 20));
  CommandRun run = Cuik("atlas " + (dir_ / "w").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("w.links"), std::string::npos) << run.output;
  Write("w.links", "0 0 0 0 0 0 zero\n");
  run = Cuik("atlas " + (dir_ / "w").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("w.links:1:13"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace cuik::atlas
