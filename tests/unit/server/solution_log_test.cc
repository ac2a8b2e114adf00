// SolutionLog: solutions appended run by run read back one by one and as encoded ranges, equal to
// encoding the same solutions afresh, also across the log's chunks; SolutionRun checks what it
// adopts and restamps seconds in place.
#include "server/solution_log.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace cuik {
namespace {

SolutionBox Solution(size_t i) {
  SolutionBox s;
  s.path = std::string(1 + i % 40, '0' + static_cast<char>(i % 2));
  s.box = {Interval(i, i + 0.25), Interval(-1.0 / (i + 1), 0)};
  s.verified = i % 3 == 0;
  s.lp_error = i % 5 == 0;
  s.seconds = 0.001 * i;
  return s;
}

// Solutions [from, to).
std::vector<SolutionBox> Solutions(size_t from, size_t to) {
  std::vector<SolutionBox> out;
  for (size_t i = from; i < to; ++i) out.push_back(Solution(i));
  return out;
}

void ExpectSame(const SolutionBox& a, const SolutionBox& b) {
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.box, b.box);
  EXPECT_EQ(a.verified, b.verified);
  EXPECT_EQ(a.lp_error, b.lp_error);
  EXPECT_EQ(a.seconds, b.seconds);
}

TEST(SolutionLog, ReadsBackWhatWasAppendedAcrossChunks) {
  SolutionLog log;
  // Runs of 1, then thousands (past the 1 MB chunk size twice), a run of 100 (about 6 KB: taken
  // as a chunk of its own) and single solutions after it (appended to that chunk).
  const std::vector<size_t> ends = {1, 2, 9000, 9001, 30000, 30100, 30101, 30102, 45000};
  size_t begin = 0;
  for (size_t end : ends) {
    log.Append(Solutions(begin, end));
    begin = end;
  }
  log.Append(SolutionRun());  // an empty run changes nothing
  ASSERT_EQ(log.size(), ends.back());
  for (size_t i : {0, 1, 2, 8999, 9000, 9001, 20000, 29999, 30000, 30099, 30100, 30101, 30102, 44999})
    ExpectSame(log.at(i), Solution(i));
  EXPECT_THROW(log.at(ends.back()), std::out_of_range);
  for (auto [from, to] : std::vector<std::pair<size_t, size_t>>{{0, 0}, {0, 1}, {1, 9001}, {8000, 31000}, {30050, 30102}, {30100, 30102}, {0, 45000}, {44999, 45000}}) {
    std::string bytes;
    log.CopyEncoded(from, to, &bytes);
    EXPECT_EQ(bytes, SolutionRun(Solutions(from, to)).data()) << from << " " << to;
  }
}

TEST(SolutionRun, AdoptsOnlyWholeRunsAndRestampsSeconds) {
  const std::string data = SolutionRun(Solutions(0, 10)).data();
  EXPECT_THROW(SolutionRun(data, 11), std::runtime_error);
  EXPECT_THROW(SolutionRun(data, 9), std::runtime_error);
  EXPECT_THROW(SolutionRun(data.substr(0, data.size() - 1), 10), std::runtime_error);
  SolutionRun run(data, 10);
  run.SetSeconds(7.5);
  const std::vector<SolutionBox> back = SolutionRun::Decode(run.data(), 10);
  for (size_t i = 0; i < back.size(); ++i) {
    SolutionBox want = Solution(i);
    want.seconds = 7.5;
    ExpectSame(back[i], want);
  }
}

}  // namespace
}  // namespace cuik
