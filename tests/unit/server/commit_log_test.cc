// CommitLog: writes are committed in ticket order; callers that arrive while a group is being
// committed share the next transaction (group commit); a write that fails is rolled back alone
// and its error reaches the caller waiting for it; what a waiter was told is durable is on disk
// for a second connection.
#include "server/commit_log.h"

#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <future>
#include <stdexcept>
#include <thread>

namespace cuik {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "cuik_log_XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() { fs::remove_all(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

StoredJob Job(const std::string& id, double submitted) {
  return {id, 1, 0, "alice", 0, "problem", submitted, "", "stats"};
}

SearchNode Root() { return {Box(1, Interval(0, 1)), ""}; }

CommitLog::Write Create(const std::string& id, double submitted) {
  return [id, submitted](JobStore& s) { s.CreateJob(Job(id, submitted), Root()); };
}

std::vector<std::string> JobIds(const std::string& dir) {
  JobStore other(dir);  // a second connection: sees committed data only
  std::vector<std::string> ids;
  for (const StoredJobContents& c : other.LoadAll()) ids.push_back(c.job.id);
  return ids;
}

TEST(CommitLog, WritesApplyInTicketOrderAndOneWaitCommitsThemAll) {
  TempDir dir;
  JobStore store(dir.path());
  CommitLog log(store);
  EXPECT_EQ(log.Append(Create("a", 1)), 1u);
  EXPECT_EQ(log.Append([](JobStore& s) { s.UpdateJobState("a", 2, "first", "s1"); }), 2u);
  EXPECT_EQ(log.Append([](JobStore& s) { s.UpdateJobState("a", 3, "second", "s2"); }), 3u);
  EXPECT_EQ(log.durable_ticket(), 0u) << "appending never writes";
  log.WaitDurable(3);
  EXPECT_EQ(log.durable_ticket(), 3u);
  EXPECT_EQ(log.counters().transactions, 1u);
  EXPECT_EQ(log.counters().writes, 3u);
  JobStore other(dir.path());
  const std::vector<StoredJobContents> all = other.LoadAll();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].job.state, 3) << "the later update wins";
  EXPECT_EQ(all[0].job.message, "second");
  log.WaitDurable(2);  // already durable: returns at once
  EXPECT_EQ(log.counters().transactions, 1u);
  EXPECT_THROW(log.WaitDurable(4), std::logic_error);
}

TEST(CommitLog, CallersArrivingDuringACommitShareTheNextTransaction) {
  TempDir dir;
  JobStore store(dir.path());
  std::atomic<int> commits_seen{0};
  CommitLog log(store, [&] { ++commits_seen; });
  // The first write holds its transaction open until released.
  std::mutex m;
  std::condition_variable cv;
  bool release = false, entered = false;
  const uint64_t first = log.Append([&](JobStore& s) {
    {
      std::unique_lock lock(m);
      entered = true;
      cv.notify_all();
      cv.wait(lock, [&] { return release; });
    }
    s.CreateJob(Job("first", 1), Root());
  });
  std::thread leader([&] { log.WaitDurable(first); });
  {
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return entered; });
  }
  // Four callers append and wait while the first group is being committed.
  std::vector<std::thread> followers;
  for (int i = 0; i < 4; ++i) {
    const uint64_t ticket = log.Append(Create("f" + std::to_string(i), 2 + i));
    followers.emplace_back([&log, ticket] { log.WaitDurable(ticket); });
  }
  std::this_thread::sleep_for(milliseconds(50));
  EXPECT_EQ(log.durable_ticket(), 0u);
  {
    std::lock_guard lock(m);
    release = true;
  }
  cv.notify_all();
  leader.join();
  for (auto& t : followers) t.join();
  EXPECT_EQ(log.durable_ticket(), 5u);
  EXPECT_EQ(log.counters().writes, 5u);
  EXPECT_EQ(log.counters().transactions, 2u) << "the four waiting writes were committed together";
  EXPECT_EQ(commits_seen.load(), 2);
  EXPECT_EQ(JobIds(dir.path()), (std::vector<std::string>{"first", "f0", "f1", "f2", "f3"}));
}

TEST(CommitLog, FailedWriteIsRolledBackAloneAndReportedToItsWaiter) {
  TempDir dir;
  JobStore store(dir.path());
  CommitLog log(store);
  const uint64_t a = log.Append(Create("a", 1));
  const uint64_t dup = log.Append(Create("a", 2));  // duplicate id: refused
  const uint64_t b = log.Append(Create("b", 3));
  const uint64_t boom = log.Append([](JobStore&) { throw std::runtime_error("boom"); });
  log.WaitDurable(a);
  EXPECT_EQ(log.durable_ticket(), boom) << "one group";
  EXPECT_THROW(log.WaitDurable(dup), std::runtime_error);
  log.WaitDurable(b);
  try {
    log.WaitDurable(boom);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "boom");
  }
  log.WaitDurable(boom);  // the error is reported once
  const std::vector<std::string> ids = JobIds(dir.path());
  EXPECT_EQ(ids, (std::vector<std::string>{"a", "b"}));
  JobStore other(dir.path());
  EXPECT_EQ(other.LoadAll()[0].job.submitted, 1) << "the refused duplicate left no trace";
}

TEST(CommitLog, ManyConcurrentWritersLoseNothing) {
  TempDir dir;
  JobStore store(dir.path());
  CommitLog log(store);
  constexpr int kThreads = 8, kEach = 50;
  std::mutex order;  // callers append under their own lock, as JobManager does
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < kEach; ++i) {
        uint64_t ticket;
        {
          std::lock_guard lock(order);
          ticket =
              log.Append(Create("t" + std::to_string(t) + "-" + std::to_string(i), t * kEach + i));
        }
        log.WaitDurable(ticket);
        EXPECT_GE(log.durable_ticket(), ticket);
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(log.counters().writes, static_cast<uint64_t>(kThreads * kEach));
  EXPECT_LE(log.counters().transactions, log.counters().writes);
  EXPECT_EQ(JobIds(dir.path()).size(), static_cast<size_t>(kThreads * kEach));
}

TEST(CommitLog, DestructionCommitsWhatIsPending) {
  TempDir dir;
  {
    JobStore store(dir.path());
    CommitLog log(store);
    log.Append(Create("late", 1));
  }
  EXPECT_EQ(JobIds(dir.path()), std::vector<std::string>{"late"});
}

}  // namespace
}  // namespace cuik
