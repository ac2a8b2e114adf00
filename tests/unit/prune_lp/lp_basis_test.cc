// The LP basis that travels with a search node (prune/lp_basis.h): its encoding, and the warm
// start it gives the LP contractor (sound, deterministic, and cheaper).
#include "prune/lp_basis.h"

#include <gtest/gtest.h>

#include <random>

#include "prune/lp_relaxation.h"
// After the contractor's header, which brings the types it uses.
#include "lp_test_systems.h"

namespace cuik {
namespace {

LpBasis RandomBasis(std::mt19937& rng, size_t rows, size_t cols) {
  std::uniform_int_distribution<int> status(0, 2);
  LpBasis b;
  for (size_t i = 0; i < rows; ++i) b.rows.push_back(static_cast<BasisStatus>(status(rng)));
  for (size_t i = 0; i < cols; ++i) b.cols.push_back(static_cast<BasisStatus>(status(rng)));
  b.objective_col = static_cast<int>(cols / 2);
  b.minimise = false;
  return b;
}

TEST(LpBasis, EncodeDecodeRoundTrip) {
  std::mt19937 rng(3);
  for (size_t rows : {0, 1, 5, 37, 300}) {
    const LpBasis b = RandomBasis(rng, rows, 11);
    LpBasis d;
    ASSERT_TRUE(d.Decode(b.Encode(), rows, 11)) << rows;
    EXPECT_EQ(d.rows, b.rows);
    EXPECT_EQ(d.cols, b.cols);
    EXPECT_EQ(d.objective_col, b.objective_col);
    EXPECT_EQ(d.minimise, b.minimise);
  }
}

TEST(LpBasis, RejectsMalformedBytesAndOtherSizes) {
  std::mt19937 rng(4);
  const LpBasis b = RandomBasis(rng, 37, 11);
  const std::string bytes = b.Encode();
  LpBasis d;
  EXPECT_FALSE(d.Decode(bytes, 36, 11));  // another problem's rows
  EXPECT_FALSE(d.Decode(bytes, 37, 12));
  EXPECT_FALSE(d.Decode(bytes.substr(0, bytes.size() - 1), 37, 11));  // truncated
  EXPECT_FALSE(d.Decode(bytes + "x", 37, 11));                        // trailing bytes
  EXPECT_FALSE(d.Decode("", 37, 11));
  std::string bad_status = bytes;
  bad_status.back() = static_cast<char>(0xff);  // status 3 does not exist
  EXPECT_FALSE(d.Decode(bad_status, 37, 11));
  EXPECT_TRUE(d.rows.empty()) << "a failed decode leaves the basis as it was";
}

// The half of box (split at its widest side) that holds point.
Box HalfHolding(const Box& box, const std::vector<double>& point) {
  size_t widest = 0;
  for (size_t i = 1; i < box.size(); ++i)
    if (box[i].Width() > box[widest].Width()) widest = i;
  Box half = box;
  const double mid = box[widest].Mid();
  half[widest] = point[widest] <= mid ? Interval(box[widest].lo, mid) : Interval(mid, box[widest].hi);
  return half;
}

struct ChildRun {
  Box box;
  uint64_t pivots = 0;
};

// Contracts a child box from a fresh contractor, started from lp_start.
ChildRun ContractChild(const System& system, const LpRelaxationOptions& options, const Box& child,
                       const std::string& lp_start) {
  LpRelaxationContractor ctc(system, options);
  ChildRun run{child};
  ctc.StartFrom(lp_start);
  for (int pass = 0; pass < 4 && ctc.Contract(run.box) == ContractResult::kReduced; ++pass) {
  }
  run.pivots = ctc.stats().simplex_pivots;
  return run;
}

LpRelaxationOptions SolverLikeOptions() {
  LpRelaxationOptions options;
  options.min_width = 0.01;
  options.attained_fraction = 0.05;
  options.propagate_between = true;
  return options;
}

// Children started from their parent's basis, and from the basis of an unrelated box (so that
// rows and columns differ and the basis needs repairs), keep the planted solution; from the
// parent's basis they take fewer simplex pivots in all than from the standard basis.
TEST(LpWarmStart, KeepsPlantedSolutionsAndSavesPivots) {
  std::mt19937 rng(17);
  const LpRelaxationOptions options = SolverLikeOptions();
  uint64_t cold = 0, warm = 0;
  int children = 0;
  std::string unrelated;
  for (int sys = 0; sys < 40; ++sys) {
    const testing::PlantedSystem ps = testing::RandomPlantedSystem(rng, sys % 3 == 0, sys % 4 == 1);
    for (int b = 0; b < 20; ++b) {
      LpRelaxationContractor parent_ctc(ps.system, options);
      Box parent = testing::RandomBoxAround(rng, ps.solution);
      parent_ctc.StartFrom("");
      if (parent_ctc.Contract(parent) == ContractResult::kEmpty) FAIL() << "parent emptied";
      const std::string basis = parent_ctc.FinalBasis();
      const Box child = HalfHolding(parent, ps.solution);
      const ChildRun from_standard = ContractChild(ps.system, options, child, "");
      const ChildRun from_parent = ContractChild(ps.system, options, child, basis);
      const ChildRun from_unrelated = ContractChild(ps.system, options, child, unrelated);
      for (const ChildRun* run : {&from_standard, &from_parent, &from_unrelated})
        for (size_t i = 0; i < child.size(); ++i)
          ASSERT_TRUE(run->box[i].Contains(ps.solution[i]))
              << "system " << sys << " box " << b << " var " << i;
      if (!basis.empty()) {
        ++children;
        cold += from_standard.pivots;
        warm += from_parent.pivots;
      }
      unrelated = basis;
    }
  }
  std::cout << "[ warm start ] " << children << " children: " << cold << " pivots from the standard basis, "
            << warm << " from the parent's\n";
  EXPECT_GT(children, 200);
  EXPECT_LT(warm, cold);
}

// What a contractor did before does not leak into a node: after StartFrom, the same node gives
// the same box whether the contractor is fresh or has contracted other boxes (the property that
// keeps results equal across threads and workers).
TEST(LpWarmStart, ANodeGivesTheSameBoxWhateverCameBefore) {
  std::mt19937 rng(23);
  const LpRelaxationOptions options = SolverLikeOptions();
  for (int sys = 0; sys < 20; ++sys) {
    const testing::PlantedSystem ps = testing::RandomPlantedSystem(rng, sys % 3 == 0, false);
    LpRelaxationContractor used(ps.system, options);
    std::string basis;
    for (int b = 0; b < 10; ++b) {
      Box other = testing::RandomBoxAround(rng, ps.solution);
      used.StartFrom(basis);
      used.Contract(other);
      Box node = testing::RandomBoxAround(rng, ps.solution);
      const ChildRun fresh = ContractChild(ps.system, options, node, basis);
      used.StartFrom(basis);
      for (int pass = 0; pass < 4 && used.Contract(node) == ContractResult::kReduced; ++pass) {
      }
      ASSERT_EQ(node, fresh.box) << "system " << sys << " box " << b;
      basis = used.FinalBasis();
    }
  }
}

}  // namespace
}  // namespace cuik
