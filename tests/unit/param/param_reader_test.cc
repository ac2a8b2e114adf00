// The .param reader: defaults, every key type and symbolic value, expressions, errors, checks.
#include "param/param_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "diag/diagnostic.h"

namespace cuik {
namespace {

Params Parse(std::string_view text, const Params& base = {}) {
  return ParseParams(text, "t.param", base);
}

double Lookup(const Params& p, std::string_view key) {
  double v = std::nan("");
  EXPECT_TRUE(LookupParameter(p, key, &v)) << key;
  return v;
}

TEST(ParamReader, EmptyTextKeepsTheDefaults) {
  const Params p = Parse("% nothing here\n");
  const Params d;
  EXPECT_EQ(p.epsilon, d.epsilon);
  EXPECT_EQ(p.representation, Representation::kFlinks);
  EXPECT_EQ(p.sigma, 0.1);
  EXPECT_EQ(p.g_axis, -3);
  EXPECT_EQ(Lookup(p, "G_AXIS"), 6.0);
  EXPECT_EQ(Lookup(p, "REPRESENTATION"), 1.0);
  EXPECT_EQ(Lookup(p, "BI_RRT"), 1.0);
  EXPECT_EQ(Lookup(p, "MAX_CHARTS"), 150000.0);
  double v = 0;
  EXPECT_FALSE(LookupParameter(p, "NOT_A_KEY", &v));
}

TEST(ParamReader, NumbersIntegersBooleansAndComments) {
  const Params p = Parse(R"(
EPSILON = 1e-8   % comment
SIGMA = 0.2      # comment
SMALL_SIGMA = 1e-5 // comment
/* a block
   comment */ N_SOLUTIONS = 12
BI_RRT = FALSE
RRT_GRAPH = off
G_COMPENSATION = ON
NEG_LM = TRUE
state_period = 0
)");
  EXPECT_EQ(p.epsilon, 1e-8);
  EXPECT_EQ(p.sigma, 0.2);
  EXPECT_EQ(p.small_sigma, 1e-5);
  EXPECT_EQ(p.n_solutions, 12);
  EXPECT_FALSE(p.bi_rrt);
  EXPECT_FALSE(p.rrt_graph);
  EXPECT_TRUE(p.g_compensation);
  EXPECT_TRUE(p.neg_lm);
  EXPECT_EQ(p.state_period, 0);
}

TEST(ParamReader, ExpressionsUseKeysSetEarlierInTheSameFile) {
  const Params p = Parse(R"(
DELTA = 0.05
R = 4*DELTA + 0.1*2^2
DYNAMIC_GOAL_ERROR = 10*DELTA
CUT_X = (DELTA < 1 ? PI : -PI)
CUT_Y = sqrt(4) + log(1) + exp(0) + sin(0) + cos(0) + tan(0)
CUT_Z = (1 < 2) AND NOT (2 <= 1) OR FALSE
MAX_PLANNING_TIME = INF
)");
  EXPECT_EQ(p.delta, 0.05);
  EXPECT_DOUBLE_EQ(p.r, 0.6);
  EXPECT_DOUBLE_EQ(p.dynamic_goal_error, 0.5);
  EXPECT_EQ(p.cut_x, std::numbers::pi);
  EXPECT_EQ(p.cut_y, 4.0);
  EXPECT_EQ(p.cut_z, 1.0);
  EXPECT_TRUE(std::isinf(p.max_planning_time));
}

TEST(ParamReader, EverySymbolicValue) {
  const std::pair<const char*, Representation> reps[] = {{"LINKS", Representation::kLinks},
                                                         {"FLINKS", Representation::kFlinks},
                                                         {"QLINKS", Representation::kQlinks},
                                                         {"joints", Representation::kJoints}};
  for (const auto& [name, value] : reps)
    EXPECT_EQ(Parse(std::string("REPRESENTATION = ") + name).representation, value) << name;
  const char* engines[] = {"SOLID",  "VCOLLIDE", "PQP",      "FCL", "C_FCL",
                           "BULLET", "C_BULLET", "RIGIDCLL", "NONE"};
  for (int i = 0; i < 9; ++i) {
    const Params p = Parse(std::string("CD_ENGINE = ") + engines[i]);
    EXPECT_EQ(static_cast<int>(p.cd_engine), i) << engines[i];
  }
  const char* samplings[] = {"AMBIENT_SAMPLING", "KDTREE_SAMPLING", "TANGENT_SAMPLING"};
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(static_cast<int>(Parse(std::string("SAMPLING = ") + samplings[i]).sampling), i);
  const char* dynamics[] = {"NONE", "LOCAL_TRAPEZOID", "LOCAL_EULER", "LOCAL_RK4", "EULER", "RK4"};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(Parse(std::string("DYNAMICS = ") + dynamics[i]).dynamics, i);
    EXPECT_EQ(Parse("DYNAMICS = " + std::to_string(i)).dynamics, i);
  }
  const std::pair<const char*, int> axes[] = {{"X", 1},   {"+Y", 2},  {"Z", 3}, {"-X", -1},
                                              {"-Y", -2}, {"-z", -3}, {"0", 0}, {"4", -1},
                                              {"6", -3},  {"2", 2}};
  for (const auto& [text, value] : axes)
    EXPECT_EQ(Parse(std::string("G_AXIS = ") + text).g_axis, value) << text;
}

TEST(ParamReader, AliasesAndRedefinitionWarning) {
  testing::internal::CaptureStderr();
  const Params p = Parse("ERROR_SPLIT = 2\nSAVE_SIMPLEX = 3\nSAFE_SIMPLEX = 4\n");
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(p.split_type, 2);
  EXPECT_EQ(p.safe_simplex, 4);
  EXPECT_NE(err.find("t.param:3:1: warning"), std::string::npos) << err;
  EXPECT_EQ(Lookup(p, "ERROR_SPLIT"), 2.0);
  EXPECT_EQ(Lookup(p, "SAVE_SIMPLEX"), 4.0);
}

TEST(ParamReader, BaseValuesKeptAndNotReferenceable) {
  Params base;
  base.sigma = 0.3;
  base.delta = 0.01;
  const Params p = Parse("RHO = 0.5", base);
  EXPECT_EQ(p.sigma, 0.3);
  EXPECT_EQ(p.delta, 0.01);
  EXPECT_EQ(p.rho, 0.5);
  // DELTA comes from the base, not from this file, so it cannot be used here.
  EXPECT_THROW(Parse("R = 2*DELTA", base), InputError);
}

struct BadParam {
  std::string text;
  int line;
  int column;
  std::string fragment;
};

TEST(ParamReader, ErrorsAreLocated) {
  const BadParam table[] = {
      {"NOPE = 1", 1, 1, "unknown parameter"},
      {"RHO = 1", 1, 7, "outside (0, 1)"},
      {"RHO = 0", 1, 7, "outside (0, 1)"},
      {"SIGMA = -0.1", 1, 9, "outside [0"},
      {"N_SOLUTIONS = 1.5", 1, 15, "integer"},
      {"SPLIT_TYPE = 3", 1, 14, "outside [0, 2]"},
      {"BI_RRT = 2", 1, 10, "boolean"},
      {"REPRESENTATION = LINKZ", 1, 18, "must be LINKS|FLINKS|QLINKS|JOINTS"},
      {"SIGMA = nope", 1, 9, "unknown name"},
      {"G_AXIS = -W", 1, 11, "G_AXIS must be"},
      {"G_AXIS = 7", 1, 10, "outside [0, 6]"},
      {"SIGMA 0.1", 1, 7, "expected '='"},
      {"SIGMA = 0.1 0.2", 1, 13, "after the value of SIGMA"},
      {"\n  R = 2*DELTA", 2, 9, "has not been set earlier"},
      {"SIGMA = 1/0", 1, 10, "division by zero"},
      {"SIGMA = sqrt(-1)", 1, 9, "negative"},
      {"CUT_X = 2 AND 1", 1, 11, "must be 0/1"},
      {"CUT_X = (1", 1, 11, "expected ')'"},
      {"CUT_X = 1 /* open", 1, 11, "unterminated comment"},
      {"= 3", 1, 1, "expected a parameter name"},
      {"MAX_CHARTS = 2e6", 1, 14, "outside"},
      {"DYNAMICS = 6", 1, 12, "outside [0, 5]"},
  };
  for (const BadParam& b : table) {
    try {
      Parse(b.text);
      ADD_FAILURE() << "no error for " << b.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().line, b.line) << b.text << ": " << e.what();
      EXPECT_EQ(e.where().column, b.column) << b.text << ": " << e.what();
      EXPECT_NE(e.message().find(b.fragment), std::string::npos) << e.what();
      EXPECT_EQ(e.where().file, "t.param");
    }
  }
}

TEST(ParamReader, CrossChecksNameTheFile) {
  const char* bad[] = {"SIGMA = 0.01\nSMALL_SIGMA = 0.02",
                       "SIGMA = 1e-5 SMALL_SIGMA = 1e-6 EPSILON = 1e-4", "DELTA = 0.4", "R = 0.01"};
  const char* fragments[] = {"SMALL_SIGMA", "EPSILON", "DELTA", "DELTA"};
  for (int i = 0; i < 4; ++i) {
    try {
      Parse(bad[i]);
      ADD_FAILURE() << bad[i];
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("t.param: ", 0), 0u) << e.what();
      EXPECT_NE(e.message().find(fragments[i]), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(Parse("SIGMA = 1e-4\nSMALL_SIGMA = 1e-4\nEPSILON = 1e-4"));
}

TEST(ParamReader, FormatParamsReadsBackAndListsEveryKey) {
  Params p;
  p.representation = Representation::kQlinks;
  p.cd_engine = CollisionEngine::kCBullet;
  p.sampling = Sampling::kKdtree;
  p.dynamics = 4;
  p.g_axis = 2;
  p.bi_rrt = false;
  p.epsilon = 1.0 / 3.0 * 1e-7;
  p.max_planning_time = std::numeric_limits<double>::infinity();
  p.cut_z = -0.1;
  const std::string text = FormatParams(p);
  EXPECT_NE(text.find("SAFE_SIMPLEX = 6\n"), std::string::npos);
  EXPECT_EQ(text.find("SAVE_SIMPLEX"), std::string::npos);
  EXPECT_NE(text.find("REPRESENTATION = QLINKS\n"), std::string::npos);
  EXPECT_NE(text.find("G_AXIS = Y\n"), std::string::npos);
  EXPECT_EQ(text.rfind("EPSILON = ", 0), 0u);  // documented order starts with EPSILON
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 49);
  testing::internal::CaptureStderr();
  const Params back = ParseParams(text, "formatted.param");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");  // no key twice
  EXPECT_EQ(FormatParams(back), text);
  EXPECT_EQ(back.epsilon, p.epsilon);
  EXPECT_EQ(back.cd_engine, p.cd_engine);
  EXPECT_EQ(back.g_axis, 2);
  EXPECT_FALSE(back.bi_rrt);
  EXPECT_TRUE(std::isinf(back.max_planning_time));
  p.g_axis = 0;
  EXPECT_EQ(ParseParams(FormatParams(p), "f").g_axis, 0);
}

TEST(ParamReader, ReadParamsFromAFile) {
  const std::string path = std::string(CUIK_BINARY_DIR) + "/param_reader_test.param";
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("SIGMA = 0.5\nREPRESENTATION = LINKS\n", f);
  std::fclose(f);
  const Params p = ReadParams(path);
  EXPECT_EQ(p.sigma, 0.5);
  EXPECT_EQ(p.representation, Representation::kLinks);
  std::remove(path.c_str());
  EXPECT_THROW(ReadParams(path), InputError);
}

}  // namespace
}  // namespace cuik
