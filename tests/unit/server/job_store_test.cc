// JobStore: what is written survives closing and reopening the database (the coordinator's
// restart), completions are applied as one transaction, deletes remove every row of one job only,
// boxes round-trip bit for bit (infinities and signed zeros included), and solutions stored one
// row each by earlier coordinators load together with the runs written now.
#include "server/job_store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace cuik {
namespace {

namespace fs = std::filesystem;

// A fresh directory removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "cuik_store_XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() { fs::remove_all(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

StoredJob Job(const std::string& id, double submitted) {
  StoredJob j;
  j.id = id;
  j.kind = 1;
  j.state = 1;
  j.owner = "alice";
  j.priority = 3;
  j.problem = std::string("problem\0bytes", 13);  // blobs may hold NULs
  j.submitted = submitted;
  j.statistics = "stats-0";
  return j;
}

SearchNode Node(const std::string& path, double lo, double hi) {
  return {Box{Interval(lo, hi), Interval(-1, 1)}, path};
}

SolutionBox Solution(const std::string& path, double x, bool verified) {
  SolutionBox s;
  s.box = {Interval(x, x + 1e-3), Interval(0, 0)};
  s.path = path;
  s.verified = verified;
  s.lp_error = !verified;
  s.seconds = 1.5;
  return s;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(JobStore, CompletionsAndStateSurviveReopening) {
  TempDir dir;
  std::vector<SearchNode> children = {Node("0", 0, 0.5), Node("1", 0.5, 1)};
  children[1].lp_start = std::string("basis\0bytes\xff", 12);
  const std::vector<SolutionBox> first = {Solution("00", 0.1, true), Solution("01", 0.2, false)};
  const std::vector<SearchNode> none;
  const std::vector<SolutionBox> second = {Solution("0", 0.3, true)};
  {
    JobStore store(dir.path());
    EXPECT_TRUE(store.durable());
    store.CreateJob(Job("j1", 10), Node("", 0, 1));
    // The root is split into two children and yields two solutions; then "0" is done with one.
    store.ApplyCompletions({{"j1", "", children, first, 0, "stats-1"}});
    store.ApplyCompletions({{"j1", "0", none, second, 2, "stats-2"}});
    store.UpdateJobState("j1", 2, "note", "stats-3");
  }
  JobStore reopened(dir.path());
  const std::vector<StoredJobContents> all = reopened.LoadAll();
  ASSERT_EQ(all.size(), 1u);
  const StoredJobContents& c = all[0];
  EXPECT_EQ(c.job.id, "j1");
  EXPECT_EQ(c.job.kind, 1);
  EXPECT_EQ(c.job.state, 2);
  EXPECT_EQ(c.job.owner, "alice");
  EXPECT_EQ(c.job.priority, 3);
  EXPECT_EQ(c.job.problem, std::string("problem\0bytes", 13));
  EXPECT_EQ(c.job.submitted, 10);
  EXPECT_EQ(c.job.message, "note");
  EXPECT_EQ(c.job.statistics, "stats-3");
  ASSERT_EQ(c.pending.size(), 1u);
  EXPECT_EQ(c.pending[0].path, "1");
  EXPECT_EQ(c.pending[0].box, children[1].box);
  EXPECT_EQ(c.pending[0].lp_start, children[1].lp_start) << "the LP basis is resumed with the box";
  ASSERT_EQ(c.solutions.size(), 3u);
  const std::vector<SolutionBox> expected = {first[0], first[1], second[0]};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(c.solutions[i].path, expected[i].path);
    EXPECT_EQ(c.solutions[i].box, expected[i].box);
    EXPECT_EQ(c.solutions[i].verified, expected[i].verified);
    EXPECT_EQ(c.solutions[i].lp_error, expected[i].lp_error);
    EXPECT_EQ(c.solutions[i].seconds, expected[i].seconds);
  }
}

TEST(JobStore, GroupCommitTouchesSeveralJobs) {
  TempDir dir;
  const std::vector<SearchNode> kids_a = {Node("0", 0, 0.5)};
  const std::vector<SearchNode> none;
  const std::vector<SolutionBox> sols_b = {Solution("", 0.5, true)};
  const std::vector<SolutionBox> no_sols;
  {
    JobStore store(dir.path());
    store.CreateJob(Job("a", 1), Node("", 0, 1));
    store.CreateJob(Job("b", 2), Node("", 0, 1));
    store.ApplyCompletions({{"a", "", kids_a, no_sols, 0, "sa"}, {"b", "", none, sols_b, 0, "sb"}});
  }
  JobStore reopened(dir.path());
  const auto all = reopened.LoadAll();
  ASSERT_EQ(all.size(), 2u);  // in submission order
  EXPECT_EQ(all[0].job.id, "a");
  EXPECT_EQ(all[0].job.statistics, "sa");
  ASSERT_EQ(all[0].pending.size(), 1u);
  EXPECT_EQ(all[0].pending[0].path, "0");
  EXPECT_TRUE(all[0].solutions.empty());
  EXPECT_EQ(all[1].job.id, "b");
  EXPECT_EQ(all[1].job.statistics, "sb");
  EXPECT_TRUE(all[1].pending.empty());
  ASSERT_EQ(all[1].solutions.size(), 1u);
}

TEST(JobStore, DeleteAndDropPendingTouchOneJobOnly) {
  TempDir dir;
  const std::vector<SearchNode> kids = {Node("0", 0, 0.5), Node("1", 0.5, 1)};
  const std::vector<SolutionBox> sols = {Solution("x", 0.5, true)};
  {
    JobStore store(dir.path());
    for (const char* id : {"a", "b", "c"}) {
      store.CreateJob(Job(id, id[0]), Node("", 0, 1));
      store.ApplyCompletions({{id, "", kids, sols, 0, "s"}});
    }
    store.DeleteJob("b");
    store.DropPending("c");
  }
  JobStore reopened(dir.path());
  const auto all = reopened.LoadAll();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].job.id, "a");
  EXPECT_EQ(all[0].pending.size(), 2u);
  EXPECT_EQ(all[0].solutions.size(), 1u);
  EXPECT_EQ(all[1].job.id, "c");
  EXPECT_TRUE(all[1].pending.empty());
  EXPECT_EQ(all[1].solutions.size(), 1u);  // results stay; only the frontier goes
  // A deleted id can be reused without clashing with leftover rows.
  reopened.CreateJob(Job("b", 200), Node("", 0, 1));
  const auto again = reopened.LoadAll();
  ASSERT_EQ(again.size(), 3u);
  EXPECT_EQ(again[2].job.id, "b");
  EXPECT_EQ(again[2].pending.size(), 1u);
  EXPECT_TRUE(again[2].solutions.empty());
}

TEST(JobStore, DuplicateJobIdIsRefusedAndLeavesNoTrace) {
  JobStore store("");
  EXPECT_FALSE(store.durable());
  store.CreateJob(Job("a", 1), Node("", 0, 1));
  EXPECT_THROW(store.CreateJob(Job("a", 2), Node("", 5, 6)), std::runtime_error);
  const auto all = store.LoadAll();
  ASSERT_EQ(all.size(), 1u);
  ASSERT_EQ(all[0].pending.size(), 1u);
  EXPECT_EQ(all[0].pending[0].box[0], Interval(0, 1));
  // The store is still usable (no transaction left open).
  store.CreateJob(Job("b", 3), Node("", 0, 1));
  EXPECT_EQ(store.LoadAll().size(), 2u);
}

TEST(JobStore, BoxesRoundTripBitForBit) {
  const double inf = std::numeric_limits<double>::infinity();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const Box box = {Interval(-inf, inf), Interval(-0.0, 0.0), Interval(tiny, 1e308),
                   Interval(-inf, -1), Interval(0.1, std::nextafter(0.1, 1.0))};
  const std::string blob = EncodeBox(box);
  EXPECT_EQ(blob.size(), box.size() * 2 * sizeof(double));
  const Box back = DecodeBox(blob);
  ASSERT_EQ(back.size(), box.size());
  for (size_t i = 0; i < box.size(); ++i) {
    EXPECT_TRUE(SameBits(back[i].lo, box[i].lo)) << i;
    EXPECT_TRUE(SameBits(back[i].hi, box[i].hi)) << i;
  }
  EXPECT_TRUE(DecodeBox(EncodeBox(Box{})).empty());
}

TEST(JobStore, InfiniteBoundsSurviveTheDatabase) {
  TempDir dir;
  const double inf = std::numeric_limits<double>::infinity();
  {
    JobStore store(dir.path());
    store.CreateJob(Job("a", 1), {Box{Interval(-inf, inf), Interval(-0.0, 2)}, ""});
  }
  JobStore reopened(dir.path());
  const auto all = reopened.LoadAll();
  ASSERT_EQ(all.size(), 1u);
  ASSERT_EQ(all[0].pending.size(), 1u);
  EXPECT_EQ(all[0].pending[0].box[0].lo, -inf);
  EXPECT_EQ(all[0].pending[0].box[0].hi, inf);
  EXPECT_TRUE(std::signbit(all[0].pending[0].box[1].lo));
}

TEST(JobStore, SolutionRunsRoundTripAndRefuseTruncation) {
  std::vector<SolutionBox> sols = {Solution("0101", 0.25, true), Solution("", -3, false)};
  sols[1].box.push_back(Interval(-std::numeric_limits<double>::infinity(), -0.0));
  const SolutionRun run(sols);
  EXPECT_EQ(run.size(), sols.size());
  const std::vector<SolutionBox> back = SolutionRun::Decode(run.data(), sols.size());
  ASSERT_EQ(back.size(), sols.size());
  for (size_t i = 0; i < sols.size(); ++i) {
    EXPECT_EQ(back[i].path, sols[i].path);
    ASSERT_EQ(back[i].box.size(), sols[i].box.size());
    for (size_t k = 0; k < sols[i].box.size(); ++k) {
      EXPECT_TRUE(SameBits(back[i].box[k].lo, sols[i].box[k].lo));
      EXPECT_TRUE(SameBits(back[i].box[k].hi, sols[i].box[k].hi));
    }
    EXPECT_EQ(back[i].verified, sols[i].verified);
    EXPECT_EQ(back[i].lp_error, sols[i].lp_error);
    EXPECT_EQ(back[i].seconds, sols[i].seconds);
  }
  const std::string& data = run.data();
  EXPECT_THROW(SolutionRun::Decode(data.substr(0, data.size() - 1), sols.size()), std::runtime_error);
  EXPECT_THROW(SolutionRun::Decode(data, sols.size() + 1), std::runtime_error);
  EXPECT_THROW(SolutionRun::Decode(data, sols.size() - 1), std::runtime_error);
}

TEST(JobStore, SolutionRowsOfEarlierStoresLoadWithRuns) {
  TempDir dir;
  const std::vector<SearchNode> none;
  const std::vector<SolutionBox> later = {Solution("10", 0.7, true), Solution("11", 0.8, false)};
  {
    JobStore store(dir.path());
    store.CreateJob(Job("j", 1), Node("", 0, 1));
  }
  {
    // Solutions 0 and 1 as a coordinator before runs wrote them: one row each.
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((fs::path(dir.path()) / "jobs.sqlite").c_str(), &db), SQLITE_OK);
    for (int seq = 0; seq < 2; ++seq) {
      const std::string bounds = EncodeBox(Solution("", 0.1 * seq, true).box);
      sqlite3_stmt* s = nullptr;
      ASSERT_EQ(sqlite3_prepare_v2(db,
                                   "INSERT INTO solutions(job, seq, path, bounds, verified, lp_error, seconds) "
                                   "VALUES('j', ?1, ?2, ?3, 1, 0, 2.5)",
                                   -1, &s, nullptr),
                SQLITE_OK);
      sqlite3_bind_int(s, 1, seq);
      const std::string path = "0" + std::to_string(seq);
      sqlite3_bind_text(s, 2, path.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_blob(s, 3, bounds.data(), static_cast<int>(bounds.size()), SQLITE_TRANSIENT);
      EXPECT_EQ(sqlite3_step(s), SQLITE_DONE);
      sqlite3_finalize(s);
    }
    sqlite3_close(db);
  }
  {
    JobStore store(dir.path());
    store.ApplyCompletions({{"j", "", none, later, 2, "s"}});
  }
  JobStore reopened(dir.path());
  const auto all = reopened.LoadAll();
  ASSERT_EQ(all.size(), 1u);
  ASSERT_EQ(all[0].solutions.size(), 4u);
  const char* paths[] = {"00", "01", "10", "11"};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(all[0].solutions[i].path, paths[i]) << i;
  EXPECT_EQ(all[0].solutions[1].box, Solution("", 0.1, true).box);
  EXPECT_EQ(all[0].solutions[1].seconds, 2.5);
  EXPECT_FALSE(all[0].solutions[3].verified);
  reopened.DeleteJob("j");
  EXPECT_TRUE(reopened.LoadAll().empty());
}

// The schema SQL of a table of the store in dir ("" when it has none).
std::string TableSql(const std::string& dir, const std::string& table) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open((fs::path(dir) / "jobs.sqlite").c_str(), &db), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "SELECT sql FROM sqlite_master WHERE type = 'table' AND name = ?1", -1, &s, nullptr);
  sqlite3_bind_text(s, 1, table.c_str(), -1, SQLITE_TRANSIENT);
  std::string sql;
  if (sqlite3_step(s) == SQLITE_ROW) sql = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
  sqlite3_finalize(s);
  sqlite3_close(db);
  return sql;
}

// A completion of job j adding n solutions from sequence first (paths p<first+i>).
StoredCompletion RunCompletion(uint64_t first, int n) {
  std::vector<SolutionBox> sols;
  for (int i = 0; i < n; ++i) sols.push_back(Solution("p" + std::to_string(first + i), 0.01 * (first + i), true));
  return {"j", "", {}, sols, first, "s"};
}

TEST(JobStore, NewStoresKeepRunsOutOfTheKeyBTree) {
  TempDir dir;
  {
    JobStore store(dir.path());
    store.CreateJob(Job("j", 1), Node("", 0, 1));
    // Runs large enough to overflow a page, written again under the same key (a replayed
    // write replaces its row: no duplicates).
    store.ApplyCompletions({RunCompletion(0, 300)});
    store.ApplyCompletions({RunCompletion(300, 300)});
    store.ApplyCompletions({RunCompletion(300, 300)});
  }
  const std::string sql = TableSql(dir.path(), "solution_runs");
  ASSERT_FALSE(sql.empty());
  EXPECT_EQ(sql.find("WITHOUT ROWID"), std::string::npos) << sql;
  JobStore reopened(dir.path());
  const auto all = reopened.LoadAll();
  ASSERT_EQ(all.size(), 1u);
  ASSERT_EQ(all[0].solutions.size(), 600u);
  for (int i = 0; i < 600; ++i) ASSERT_EQ(all[0].solutions[i].path, "p" + std::to_string(i)) << i;
}

// Creates the store file of dir with one table as an earlier coordinator laid it out.
void CreateEarlierTable(const std::string& dir, const char* create_sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((fs::path(dir) / "jobs.sqlite").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, create_sql, nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
}

TEST(JobStore, RunsTableOfEarlierStoresKeepsWorking) {
  TempDir dir;
  // The layout coordinators created before: solution_runs WITHOUT ROWID.
  CreateEarlierTable(dir.path(),
                     "CREATE TABLE solution_runs(job TEXT, seq INTEGER, count INTEGER, data BLOB, "
                     "PRIMARY KEY(job, seq)) WITHOUT ROWID");
  {
    JobStore store(dir.path());
    store.CreateJob(Job("j", 1), Node("", 0, 1));
    store.ApplyCompletions({RunCompletion(0, 300)});
    store.ApplyCompletions({RunCompletion(300, 5)});
  }
  EXPECT_NE(TableSql(dir.path(), "solution_runs").find("WITHOUT ROWID"), std::string::npos);
  JobStore reopened(dir.path());
  const auto all = reopened.LoadAll();
  ASSERT_EQ(all.size(), 1u);
  ASSERT_EQ(all[0].solutions.size(), 305u);
  EXPECT_EQ(all[0].solutions[304].path, "p304");
  reopened.DeleteJob("j");
  EXPECT_TRUE(reopened.LoadAll().empty());
}

// A store whose nodes table predates LP bases gets the column; its boxes resume from the
// standard basis (an empty lp_start).
TEST(JobStore, NodesOfEarlierStoresGainAnLpStartColumn) {
  TempDir dir;
  CreateEarlierTable(dir.path(),
                     "CREATE TABLE nodes(job TEXT, path TEXT, bounds BLOB, PRIMARY KEY(job, path)) "
                     "WITHOUT ROWID");
  {
    JobStore store(dir.path());
    store.CreateJob(Job("j", 1), Node("", 0, 1));
  }
  EXPECT_NE(TableSql(dir.path(), "nodes").find("lp_start"), std::string::npos);
  JobStore reopened(dir.path());
  const auto all = reopened.LoadAll();
  ASSERT_EQ(all.size(), 1u);
  ASSERT_EQ(all[0].pending.size(), 1u);
  EXPECT_EQ(all[0].pending[0].box, Node("", 0, 1).box);
  EXPECT_TRUE(all[0].pending[0].lp_start.empty());
}

}  // namespace
}  // namespace cuik
