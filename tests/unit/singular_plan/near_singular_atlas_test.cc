// Near-singular chart flags (`cuik atlas --inputs`): on the five-bar's atlas the flagged charts
// are exactly those whose centre has sigma_min below the margin (recomputed with a measure built
// independently), the `.atlas` line reads back, and files without it are unchanged.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "../cli/cli_support.h"
#include "atlas/atlas_builder.h"
#include "diag/diagnostic.h"
#include "fivebar_avoid_support.h"
#include "io/file_text.h"
#include "singular/forward_measure.h"

namespace cuik::testing {
namespace {

struct Built {
  std::unique_ptr<AvoidQuery> q;
  atlas::AtlasBuild build;
};

Built BuildAtlas() {
  auto q = LoadAvoid();
  atlas::AtlasOptions options = q->problem->options;
  options.chart.k = 2;
  atlas::AtlasBuild build = atlas::BuildAtlas(*q->problem->equations, q->query.start, options);
  return Built{std::move(q), std::move(build)};
}

TEST(NearSingularAtlasTest, FlagsAgreeWithSigmaAtTheCentres) {
  const Built b = BuildAtlas();
  const atlas::Atlas& a = b.build.atlas;
  ASSERT_GT(a.size(), 100);
  constexpr double kMargin = 0.1;
  const atlas::NearSingularFlags flags = NearSingularCharts(a, *b.q->measure, kMargin, kHipInputs);
  // An independent measure: the rows chosen from other Newton samples, the angles given by
  // their variables directly.
  const AtlasProblem& p = *b.q->problem;
  const std::vector<singular::MeasureInput> inputs = HipAngleInputs(p);
  const singular::ForwardSingularityMeasure other(p.prepared.system, inputs, /*seed=*/99);
  size_t next = 0;
  int near_knees = 0;
  for (int id = 0; id < a.size(); ++id) {
    const bool flagged = next < flags.charts.size() && flags.charts[next] == id;
    next += flagged;
    const Eigen::VectorXd& c = a.chart(id).frame.centre;
    EXPECT_EQ(flagged, other.SmallestSingularValue(c) < kMargin) << "chart " << id;
    if (KneeDistance(p, c) < 0.05) {
      ++near_knees;
      EXPECT_TRUE(flagged) << "chart " << id << " has the knees almost together";
    }
  }
  EXPECT_EQ(next, flags.charts.size());
  EXPECT_GT(near_knees, 0) << "the atlas should reach the locus (the knees coincide on this surface)";
  EXPECT_LT(flags.charts.size(), static_cast<size_t>(a.size()) / 4);
}

TEST(NearSingularAtlasTest, TheLineReadsBackAndIsAbsentWithoutFlags) {
  const Built b = BuildAtlas();
  const atlas::Atlas& a = b.build.atlas;
  const std::vector<std::string> names = b.q->problem->VariableNames();
  const std::string plain = atlas::AtlasText(a, names);
  EXPECT_EQ(plain.find("near_singular"), std::string::npos);
  const atlas::AtlasFile read_plain = atlas::ParseAtlasText(plain, "plain.atlas");
  EXPECT_FALSE(read_plain.near_singular.has_value());
  EXPECT_EQ(atlas::AtlasText(read_plain.atlas, read_plain.variables), plain);

  const atlas::NearSingularFlags flags = NearSingularCharts(a, *b.q->measure, 0.1, kHipInputs);
  ASSERT_FALSE(flags.charts.empty());
  const std::string flagged = atlas::AtlasText(a, names, &flags);
  EXPECT_EQ(flagged.substr(0, plain.size() - 4), plain.substr(0, plain.size() - 4)) << "only the line is added";
  const atlas::AtlasFile read = atlas::ParseAtlasText(flagged, "flagged.atlas");
  ASSERT_TRUE(read.near_singular.has_value());
  EXPECT_EQ(read.near_singular->charts, flags.charts);
  EXPECT_EQ(read.near_singular->inputs, kHipInputs);
  EXPECT_EQ(read.near_singular->margin, 0.1);
  EXPECT_EQ(atlas::AtlasText(read.atlas, read.variables, &*read.near_singular), flagged);

  // Malformed lines are located errors.
  std::string bad = flagged;
  const size_t at = bad.find(" charts ", bad.find("near_singular"));
  bad.replace(at, bad.find('\n', at) - at, " charts 2 5 3");
  EXPECT_THROW(atlas::ParseAtlasText(bad, "bad.atlas"), InputError);
}

class NearSingularCliTest : public CliTest {};

TEST_F(NearSingularCliTest, AtlasCommandCountsAndWritesTheFlags) {
  for (const char* ext : {".world", ".param", ".joints"})
    fs::copy_file(kAvoidBase + ext, dir_ / (std::string("fivebar_avoid") + ext));
  const std::string base = (dir_ / "fivebar_avoid").string();
  const CommandRun plain = Cuik("atlas " + base);
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const std::string plain_text = ReadTextFile(base + ".atlas", 1 << 30);
  EXPECT_EQ(plain_text.find("near_singular"), std::string::npos);
  const CommandRun flagged = Cuik("atlas " + base + " --inputs thigh1.rz,thigh2.rz --singular-margin 0.1");
  ASSERT_EQ(flagged.exit_code, 0) << flagged.output;
  const atlas::AtlasFile read = atlas::ParseAtlasText(ReadTextFile(base + ".atlas", 1 << 30), base + ".atlas");
  ASSERT_TRUE(read.near_singular.has_value());
  EXPECT_NE(flagged.output.find(fmt::format("near-singular charts: {} of {}", read.near_singular->charts.size(),
                                            read.atlas.size())),
            std::string::npos)
      << flagged.output;
  EXPECT_EQ(atlas::AtlasText(read.atlas, read.variables), plain_text) << "the same atlas, only flagged";
  const CommandRun no_inputs = Cuik("atlas " + base + " --singular-margin 0.1");
  EXPECT_NE(no_inputs.exit_code, 0);
  EXPECT_NE(no_inputs.output.find("--inputs"), std::string::npos) << no_inputs.output;
  const CommandRun bad = Cuik("atlas " + base + " --inputs thigh1.rz");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("independent equations"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace cuik::testing
