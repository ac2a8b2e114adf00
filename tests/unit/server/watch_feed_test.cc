// The watchers' feed: a solution becomes visible only once the transaction that stores it has
// committed (so a watcher never sees a solution a coordinator crash could lose), and the batched
// form of the feed (messages or packed) carries exactly the solutions of the single-event form,
// in the same order.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "manager_test_support.h"

namespace cuik {
namespace {

using namespace cuik::test;  // NOLINT: the shared helpers

class WatchFeedTest : public ManagerFixture {};

// Holds the job store's write lock from a second connection, as another process could.
class StoreWriteLock {
 public:
  explicit StoreWriteLock(const std::string& dir) {
    const std::string path = (std::filesystem::path(dir) / "jobs.sqlite").string();
    EXPECT_EQ(sqlite3_open(path.c_str(), &db_), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db_, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK);
  }
  ~StoreWriteLock() {
    Release();
    sqlite3_close(db_);
  }
  /// Ends the lock (the coordinator's waiting commit then goes through).
  void Release() {
    if (db_ && !sqlite3_get_autocommit(db_)) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  /// Number of solution rows the store holds (read inside the lock's own transaction).
  int StoredSolutions() {
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db_,
                       "SELECT (SELECT COUNT(*) FROM solutions) + "
                       "(SELECT COALESCE(SUM(count), 0) FROM solution_runs)",
                       -1, &s, nullptr);
    const int n = sqlite3_step(s) == SQLITE_ROW ? sqlite3_column_int(s, 0) : -1;
    sqlite3_finalize(s);
    return n;
  }

 private:
  sqlite3* db_ = nullptr;
};

// Solution events among events, single or batched.
size_t SolutionsIn(const std::vector<v1::JobEvent>& events) {
  size_t n = 0;
  for (const v1::JobEvent& e : events) n += e.has_solution() + e.solutions().solutions_size();
  return n;
}

// Solutions a task result carries, as messages or packed.
size_t SolutionsIn(const v1::TaskResult& r) { return r.solutions_size() + r.packed_count(); }

TEST_F(WatchFeedTest, SolutionIsInvisibleUntilItsCommitIsDurable) {
  options_.lease_seconds = 30;
  JobManager m(options_);
  const std::string id = m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice").job_id();
  HandWorker worker(m);
  WatchCursor cursor;
  std::vector<v1::JobEvent> events;
  m.NextEvents(id, cursor, 0.01, &events);

  // Work until a task result carries a solution; complete the others normally.
  v1::TaskResult with_solution;
  for (int round = 0; SolutionsIn(with_solution) == 0; ++round) {
    ASSERT_LT(round, 10000) << "no task found a solution";
    for (const v1::Task& t : m.Lease("hand", 1, 20)) {
      v1::TaskResult r = worker.Explore(t);
      if (SolutionsIn(r) > 0) with_solution = r;
      else worker.Complete({r});
    }
  }
  events.clear();
  m.NextEvents(id, cursor, 0.01, &events);
  const uint64_t seen_before = cursor.next_solution;

  StoreWriteLock lock(dir_);
  const int stored_before = lock.StoredSolutions();
  std::thread completer([&] { EXPECT_EQ(worker.Complete({with_solution}), 1); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the completion is in memory
  events.clear();
  m.NextEvents(id, cursor, 0.05, &events);
  EXPECT_EQ(SolutionsIn(events), 0u) << "a watcher saw a solution that is not durable";
  EXPECT_EQ(cursor.next_solution, seen_before);
  EXPECT_EQ(lock.StoredSolutions(), stored_before);

  lock.Release();
  completer.join();
  events.clear();
  m.NextEvents(id, cursor, 0.05, &events);
  EXPECT_EQ(SolutionsIn(events), SolutionsIn(with_solution));
  EXPECT_EQ(cursor.next_solution, seen_before + SolutionsIn(with_solution));
}

TEST_F(WatchFeedTest, BatchedFeedEqualsSingleEventFeed) {
  JobManager m(options_);
  const std::string id = m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice").job_id();
  HandWorker(m).Finish(id);
  v1::JobInfo single_done, batch_done;
  const std::vector<SolutionBox> single = FeedSolutions(m, id, 0, &single_done, false);
  const std::vector<SolutionBox> batched = FeedSolutions(m, id, 0, &batch_done, true);
  ASSERT_FALSE(single.empty());
  ASSERT_EQ(batched.size(), single.size());
  for (size_t i = 0; i < single.size(); ++i) {
    EXPECT_EQ(batched[i].path, single[i].path) << i;
    EXPECT_EQ(batched[i].box, single[i].box) << i;
  }
  // Resuming a batched feed from k gives the tail.
  const uint64_t k = single.size() / 2;
  const std::vector<SolutionBox> tail = FeedSolutions(m, id, k, nullptr, true);
  ASSERT_EQ(tail.size(), single.size() - k);
  EXPECT_EQ(tail.front().path, single[k].path);
  ExpectSameBoxes(batched, LocalSolutions("fourbar/fourbar"),
                  ReadyFromTexts(ExampleTexts("fourbar/fourbar")));
}

TEST_F(WatchFeedTest, PackedFeedEqualsSingleEventFeed) {
  JobManager m(options_);
  const std::string id = m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice").job_id();
  HandWorker(m).Finish(id);
  const std::vector<SolutionBox> single = FeedSolutions(m, id, 0, nullptr, false);
  const std::vector<SolutionBox> packed = FeedSolutions(m, id, 0, nullptr, true, true);
  ASSERT_FALSE(single.empty());
  ASSERT_EQ(packed.size(), single.size());
  for (size_t i = 0; i < single.size(); ++i) {
    EXPECT_EQ(packed[i].path, single[i].path) << i;
    EXPECT_EQ(packed[i].box, single[i].box) << i;
    EXPECT_EQ(packed[i].verified, single[i].verified) << i;
    EXPECT_EQ(packed[i].lp_error, single[i].lp_error) << i;
    EXPECT_EQ(packed[i].seconds, single[i].seconds) << i;
  }
  // Resuming from k: the packed batches start at k and number the tail from there.
  for (uint64_t k : {uint64_t{1}, single.size() / 2, single.size() - 1}) {
    const std::vector<SolutionBox> tail = FeedSolutions(m, id, k, nullptr, true, true);
    ASSERT_EQ(tail.size(), single.size() - k) << k;
    EXPECT_EQ(tail.front().path, single[k].path) << k;
    EXPECT_EQ(tail.back().path, single.back().path) << k;
  }
}

TEST_F(WatchFeedTest, BatchedFeedSendsFewMessages) {
  JobManager m(options_);
  const std::string id = m.Submit(Request(ExampleTexts("fourbar/fourbar")), "alice").job_id();
  HandWorker(m).Finish(id);
  WatchCursor cursor;
  cursor.batch_solutions = true;
  std::vector<v1::JobEvent> events;
  while (!cursor.finished_sent) m.NextEvents(id, cursor, 0.05, &events);
  // accepted, one batch with every solution (fewer than the per-call cap), finished.
  ASSERT_EQ(events.size(), 3u);
  EXPECT_TRUE(events[1].has_solutions());
  EXPECT_EQ(static_cast<size_t>(events[1].solutions().solutions_size()),
            LocalSolutions("fourbar/fourbar").size());
}

}  // namespace
}  // namespace cuik
