// Group commit for the job store. Every store write of the coordinator is appended here, in the
// order the in-memory state changed (callers append under the JobManager lock), and a waiting
// caller commits every write appended so far in one SQLite transaction. Concurrent completions
// thus share one commit, the commit runs outside the JobManager lock, and the store always holds
// a prefix of the writes: a restart resumes from a state memory really went through.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <mutex>

#include "server/job_store.h"

namespace cuik {

/// Counters of a commit log.
struct CommitCounters {
  uint64_t writes = 0;        ///< writes committed
  uint64_t transactions = 0;  ///< transactions that committed them
};

/// Orders and group-commits writes to one JobStore. Thread-safe.
class CommitLog {
 public:
  /// One store write; runs inside the group's transaction and must be atomic (JobStore's writes
  /// are): one that throws leaves no trace, its exception goes to whoever waits for its ticket,
  /// and the rest of the group commits.
  using Write = std::function<void(JobStore&)>;

  /// store must outlive the log; nothing else may write to it while the log exists.
  /// on_commit runs after each group is durable (no lock of the log held), e.g. to wake readers.
  explicit CommitLog(JobStore& store, std::function<void()> on_commit = nullptr);
  /// Commits what is still pending.
  ~CommitLog();
  CommitLog(const CommitLog&) = delete;
  CommitLog& operator=(const CommitLog&) = delete;

  /// Appends a write; its ticket (tickets increase from 1). Never blocks on the store.
  uint64_t Append(Write write);
  /// Blocks until the writes up to ticket are committed, committing a group itself when no
  /// other thread is; rethrows the exception of the write with that very ticket, if it failed.
  /// A failed COMMIT is rethrown to every waiter of the group. Do not call it while holding a
  /// lock that on_commit takes.
  void WaitDurable(uint64_t ticket);
  /// Commits everything appended so far.
  void Flush() { WaitDurable(last_ticket()); }
  /// The last ticket handed out.
  uint64_t last_ticket();
  /// Every write up to this ticket is committed.
  uint64_t durable_ticket();
  /// Writes and transactions so far.
  CommitCounters counters();

 private:
  // Commits pending_ (taken by the caller as leader); returns the errors by ticket.
  std::map<uint64_t, std::exception_ptr> CommitGroup(std::deque<Write>& group, uint64_t first);

  JobStore& store_;
  std::function<void()> on_commit_;
  std::mutex mutex_;
  std::condition_variable committed_;
  std::deque<Write> pending_;   // writes not taken by a leader yet; ticket durable_ + taken + 1...
  uint64_t next_ticket_ = 1;    // ticket of the next Append
  uint64_t first_pending_ = 1;  // ticket of pending_.front()
  uint64_t durable_ = 0;        // committed up to here
  bool leader_active_ = false;  // a thread is committing a group
  std::map<uint64_t, std::exception_ptr> errors_;  // failed writes not yet collected
  CommitCounters counters_;
};

}  // namespace cuik
