// WalCheckpointer: commits alone never checkpoint (the log grows past SQLite's automatic
// threshold while writes go on), a pause in the writes checkpoints the log into the database
// file, a log past max_frames is checkpointed while writes go on, and the job store that uses it
// keeps every commit across reopening.
#include "server/wal_checkpointer.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "server/job_store.h"

namespace cuik {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

class WalCheckpointerTest : public ::testing::Test {
 protected:
  WalCheckpointerTest() {
    std::string pattern = (fs::temp_directory_path() / "cuik_wal_XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
    path_ = dir_ + "/db.sqlite";
    EXPECT_EQ(sqlite3_open(path_.c_str(), &db_), SQLITE_OK);
    Exec("PRAGMA journal_mode=WAL");
    Exec("PRAGMA synchronous=NORMAL");
    Exec("CREATE TABLE t(k INTEGER PRIMARY KEY, v BLOB)");
  }
  ~WalCheckpointerTest() override {
    sqlite3_wal_hook(db_, nullptr, nullptr);
    checkpointer_.reset();
    sqlite3_close(db_);
    fs::remove_all(dir_);
  }
  void Exec(const std::string& sql) { ASSERT_EQ(sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sql; }
  void Start(CheckpointPolicy policy) {
    checkpointer_ = std::make_unique<WalCheckpointer>(path_, policy);
    checkpointer_->AttachTo(db_);
  }
  // One commit of about `pages` new 4 KB pages.
  void Commit(int pages) {
    Exec("INSERT INTO t(v) VALUES(zeroblob(" + std::to_string(pages * 4000) + "))");
  }
  uintmax_t DatabaseBytes() const { return fs::file_size(path_); }

  std::string dir_, path_;
  sqlite3* db_ = nullptr;
  std::unique_ptr<WalCheckpointer> checkpointer_;
};

TEST_F(WalCheckpointerTest, CommitsDoNotCheckpointButAPauseDoes) {
  Start({.quiet_frames = 16, .quiet = milliseconds(500), .max_frames = 100000});
  const uintmax_t empty = DatabaseBytes();
  for (int i = 0; i < 300; ++i) Commit(5);  // 1500 pages: past SQLite's own 1000-page threshold
  EXPECT_EQ(checkpointer_->checkpoints(), 0u);
  EXPECT_EQ(DatabaseBytes(), empty);  // everything is still in the log
  for (int i = 0; i < 100 && checkpointer_->checkpoints() == 0; ++i) std::this_thread::sleep_for(milliseconds(20));
  EXPECT_EQ(checkpointer_->checkpoints(), 1u);
  EXPECT_GT(DatabaseBytes(), empty + 1500 * 4000u);
}

TEST_F(WalCheckpointerTest, LongLogIsCheckpointedWhileWritesGoOn) {
  Start({.quiet_frames = 16, .quiet = milliseconds(10000), .max_frames = 200});
  const uintmax_t empty = DatabaseBytes();
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (checkpointer_->checkpoints() < 2 && std::chrono::steady_clock::now() < give_up) Commit(5);
  EXPECT_GE(checkpointer_->checkpoints(), 2u);  // the log was reset and grew past max again
  EXPECT_GT(DatabaseBytes(), empty + 200 * 4000u);
}

TEST_F(WalCheckpointerTest, JobStoreKeepsEveryCommitAcrossCheckpointsAndReopening) {
  const std::string store = dir_ + "/store";
  std::vector<SolutionBox> many(2000);
  for (size_t i = 0; i < many.size(); ++i) {
    many[i].path = std::to_string(i);
    many[i].box = {Interval(i, i + 0.5), Interval(-1, 1)};
  }
  {
    JobStore s(store);
    StoredJob job;
    job.id = "j1";
    s.CreateJob(job, SearchNode{Box{Interval(0, 1e6), Interval(-1, 1)}, ""});
    for (int k = 0; k < 20; ++k) {
      StoredCompletion c;
      c.job_id = "j1";
      c.solutions = many;
      c.first_sequence = k * many.size();
      s.ApplyCompletions({c});
    }
    for (int i = 0; i < 100 && s.checkpoints() == 0; ++i) std::this_thread::sleep_for(milliseconds(20));
    EXPECT_GE(s.checkpoints(), 1u);
    EXPECT_GT(fs::file_size(store + "/jobs.sqlite"), 20 * 2000 * 40u);  // the runs left the log
  }
  JobStore reopened(store);
  const std::vector<StoredJobContents> all = reopened.LoadAll();
  ASSERT_EQ(all.size(), 1u);
  ASSERT_EQ(all[0].solutions.size(), 20 * many.size());
  EXPECT_EQ(all[0].solutions.back().path, many.back().path);
  EXPECT_TRUE(all[0].pending.empty());  // the completions removed the root
}

}  // namespace
}  // namespace cuik
