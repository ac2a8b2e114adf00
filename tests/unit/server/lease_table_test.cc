// LeaseTable: expiry by deadline heap must give exactly what a scan of every lease gives.
#include "server/lease_table.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace cuik {
namespace {

struct Record {
  LeaseClock::time_point deadline;
  int work = 0;
};

LeaseClock::time_point At(int ms) { return LeaseClock::time_point(std::chrono::milliseconds(ms)); }

TEST(LeaseTableTest, ExpiresOnlyPastDeadlinesInIdOrder) {
  LeaseTable<Record> table;
  table.Add(5, {At(100), 5});
  table.Add(2, {At(50), 2});
  table.Add(9, {At(50), 9});
  table.Add(7, {At(300), 7});
  std::vector<int> given_back;
  EXPECT_EQ(table.Expire(At(49), [&](Record& r) { given_back.push_back(r.work); }), std::vector<uint64_t>{});
  EXPECT_EQ(table.Expire(At(100), [&](Record& r) { given_back.push_back(r.work); }),
            (std::vector<uint64_t>{2, 5, 9}));
  EXPECT_EQ(given_back, (std::vector<int>{2, 5, 9}));
  EXPECT_EQ(table.size(), 1u);
  EXPECT_NE(table.find(7), table.end());
}

TEST(LeaseTableTest, ExtendedAndCompletedLeasesDoNotExpire) {
  LeaseTable<Record> table;
  table.Add(1, {At(100)});
  table.Add(2, {At(100)});
  EXPECT_TRUE(table.Extend(1, At(500)));
  EXPECT_TRUE(table.Extend(1, At(200)));  // earlier than the current deadline: kept at 500
  table.erase(table.find(2));
  EXPECT_FALSE(table.Extend(2, At(900)));
  auto none = [](Record&) {};
  EXPECT_TRUE(table.Expire(At(499), none).empty());
  EXPECT_EQ(table.Expire(At(500), none), std::vector<uint64_t>{1});
  EXPECT_TRUE(table.empty());
}

TEST(LeaseTableTest, ClearDropsEverythingInIdOrder) {
  LeaseTable<Record> table;
  for (uint64_t id : {4, 1, 3}) table.Add(id, {At(10)});
  EXPECT_EQ(table.Clear(), (std::vector<uint64_t>{1, 3, 4}));
  EXPECT_TRUE(table.Expire(At(1000), [](Record&) {}).empty());
}

// Random adds, extensions, completions and expiries against a plain map scanned in full; enough
// completions to make the heap rebuild itself many times.
TEST(LeaseTableTest, MatchesAFullScanUnderRandomTraffic) {
  std::mt19937 rng(7);
  LeaseTable<Record> table;
  std::map<uint64_t, LeaseClock::time_point> reference;
  uint64_t next_id = 1;
  int now = 0;
  for (int step = 0; step < 200000; ++step) {
    const int op = std::uniform_int_distribution<int>(0, 9)(rng);
    if (op < 4) {
      const auto deadline = At(now + std::uniform_int_distribution<int>(1, 500)(rng));
      table.Add(next_id, {deadline});
      reference[next_id++] = deadline;
    } else if (op < 7 && !reference.empty()) {
      auto it = reference.lower_bound(std::uniform_int_distribution<uint64_t>(1, next_id)(rng));
      if (it == reference.end()) continue;
      table.erase(table.find(it->first));
      reference.erase(it);
    } else if (op < 8 && !reference.empty()) {
      auto it = reference.lower_bound(std::uniform_int_distribution<uint64_t>(1, next_id)(rng));
      if (it == reference.end()) continue;
      const auto deadline = At(now + std::uniform_int_distribution<int>(1, 500)(rng));
      ASSERT_TRUE(table.Extend(it->first, deadline));
      it->second = std::max(it->second, deadline);
    } else {
      now += std::uniform_int_distribution<int>(0, 20)(rng);
      std::vector<uint64_t> expected;
      for (auto it = reference.begin(); it != reference.end();) {
        if (it->second <= At(now)) {
          expected.push_back(it->first);
          it = reference.erase(it);
        } else {
          ++it;
        }
      }
      ASSERT_EQ(table.Expire(At(now), [](Record&) {}), expected) << "step " << step;
    }
    ASSERT_EQ(table.size(), reference.size());
  }
}

}  // namespace
}  // namespace cuik
