// The examples solve to their expected results (examples/expected.json): isolated solution counts,
// every reference point covered by a solution box, residuals small at box centres, the number of
// connected components of positive-dimensional sets, and identical output for 1 and 2 threads.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>

#include "expr/cuik_parser.h"
#include "io/sol_format.h"
#include "param/param_reader.h"
#include "prepare/prepare.h"
#include "solve/local_driver.h"

namespace cuik {
namespace {

const std::string kExamples = std::string(CUIK_SOURCE_DIR) + "/examples/";

nlohmann::json Expected() {
  std::ifstream in(kExamples + "expected.json");
  return nlohmann::json::parse(in);
}

struct Solved {
  Params params;
  System original;
  PreparedSystem prepared;
  SolveResult result;
  std::vector<ReportedBox> boxes;  // over ReportedVariables(original)
};

Solved Solve(const std::string& file, int threads) {
  Solved s;
  const std::string base = kExamples + file.substr(0, file.size() - 5);
  s.params = ReadParams(base + ".param");
  s.original = ReadCuikFile(base + ".cuik", s.params);
  s.prepared = Prepare(s.original, s.params);
  LocalDriverOptions options;
  options.threads = threads;
  options.seed = 1;
  s.result = SolveLocally(s.prepared.system, s.params, options);
  for (const SolutionBox& b : s.result.solutions) s.boxes.push_back(ReportBox(s.original, s.prepared, b));
  return s;
}

bool Touch(const Box& a, const Box& b, double tol) {
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].hi + tol < b[i].lo || b[i].hi + tol < a[i].lo) return false;
  return true;
}

// Connected components of the union of boxes (boxes that touch within tol are connected).
int Components(const std::vector<ReportedBox>& boxes, double tol) {
  std::vector<int> parent(boxes.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (size_t i = 0; i < boxes.size(); ++i)
    for (size_t j = i + 1; j < boxes.size(); ++j)
      if (Touch(boxes[i].box, boxes[j].box, tol)) parent[find(i)] = find(j);
  int n = 0;
  for (size_t i = 0; i < boxes.size(); ++i) n += find(i) == static_cast<int>(i);
  return n;
}

// True when the point lies in some box (inflated by tol).
bool Covered(const Solved& s, const nlohmann::json& point, double tol) {
  const std::vector<int> vars = ReportedVariables(s.original);
  for (const ReportedBox& b : s.boxes) {
    bool inside = true;
    for (size_t k = 0; k < vars.size() && inside; ++k) {
      const std::string& name = s.original.variables[vars[k]].name;
      if (!point.contains(name)) continue;
      const double v = point[name].get<double>();
      inside = b.box[k].lo - tol <= v && v <= b.box[k].hi + tol;
    }
    if (inside) return true;
  }
  return false;
}

void CheckExample(const std::string& name, bool expect_verified = false, int threads = 2) {
  const nlohmann::json e = Expected()[name];
  const Solved s = Solve(e["file"], threads);
  ASSERT_FALSE(s.boxes.empty()) << name;
  const int dim = e["dimension"];
  for (const auto& p : e["reference_points"]) EXPECT_TRUE(Covered(s, p, 1e-7)) << name << " misses " << p.dump();
  for (const ReportedBox& b : s.boxes)
    EXPECT_LT(b.error, dim == 0 ? 1e-3 : 10 * s.params.sigma) << name << ": residual at a box centre";
  const double tol = 10 * s.params.epsilon;
  if (expect_verified)
    for (const ReportedBox& b : s.boxes) EXPECT_TRUE(b.verified) << name << ": a square system's isolated root";
  if (dim == 0 && e.value("complete", false))
    EXPECT_EQ(Components(s.boxes, tol), e["solutions"].get<int>()) << name;
  if (e.contains("components")) {
    const int expected = e["components"].get<int>() + e.value("isolated_solutions", 0);
    EXPECT_EQ(Components(s.boxes, tol), expected) << name;
  }
}

TEST(ExamplesTest, Welding0DHasTwoSolutions) { CheckExample("welding0D", true); }
TEST(ExamplesTest, Planar2RWithInequalityHasOne) { CheckExample("planar2r", true); }
TEST(ExamplesTest, Planar2RBothBranches) { CheckExample("planar2r_both", true); }
TEST(ExamplesTest, ThreeRprHasSixSolutions) { CheckExample("rpr3", true); }
TEST(ExamplesTest, FourBarIsTwoClosedCurves) { CheckExample("fourbar"); }
TEST(ExamplesTest, Welding1DIsOneCurve) { CheckExample("welding1D"); }
TEST(ExamplesTest, CyclohexaneIsACurvePlusTwoChairs) { CheckExample("cyclohexane"); }

// The .sol text (without timings) is identical for 1 and 2 threads.
TEST(ExamplesTest, ThreadCountDoesNotChangeTheBoxes) {
  for (const char* name : {"fourbar", "rpr3"}) {
    const std::string file = Expected()[name]["file"];
    const Solved one = Solve(file, 1);
    const Solved two = Solve(file, 2);
    ASSERT_EQ(one.boxes.size(), two.boxes.size()) << name;
    for (size_t i = 0; i < one.boxes.size(); ++i) {
      EXPECT_EQ(one.boxes[i].box, two.boxes[i].box) << name << " box " << i;
      EXPECT_EQ(one.boxes[i].verified, two.boxes[i].verified);
    }
    EXPECT_EQ(one.result.statistics.boxes_processed, two.result.statistics.boxes_processed);
  }
}

// Writing a .sol and reading it back gives the same boxes (bounds rounded outwards only).
TEST(ExamplesTest, SolFileRoundTrip) {
  Solved s = Solve(Expected()["rpr3"]["file"], 1);
  SolReport report{&s.original, &s.prepared, &s.params, &s.result, 1, "rpr3.cuik"};
  std::ostringstream text;
  WriteSolFile(report, text);
  const std::vector<SolFileBox> back = ParseSolBoxes(text.str(), "rpr3.sol");
  ASSERT_EQ(back.size(), s.boxes.size());
  const std::vector<int> vars = ReportedVariables(s.original);
  for (size_t i = 0; i < back.size(); ++i) {
    ASSERT_EQ(back[i].box.size(), vars.size());
    EXPECT_EQ(back[i].verified, s.boxes[i].verified);
    for (size_t k = 0; k < vars.size(); ++k) {
      EXPECT_EQ(back[i].names[k], s.original.variables[vars[k]].name);
      EXPECT_TRUE(back[i].box[k].Contains(s.boxes[i].box[k]));
      EXPECT_LT(back[i].box[k].Width() - s.boxes[i].box[k].Width(), 1e-9);
    }
  }
}

}  // namespace
}  // namespace cuik
