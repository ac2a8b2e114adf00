// The coordinator's durable job store: SQLite in WAL mode under the data directory. Every change
// of a job's search (boxes added and removed, solutions, counters) is written in a transaction
// before the coordinator acknowledges it, so a restarted coordinator resumes every job exactly.
// The solutions of one completion are one row of `solution_runs` (a run: their sequence numbers
// follow the first), not a row each: a task of a curve-like problem finds hundreds, and a row per
// solution made their B-tree inserts the largest part of the coordinator's CPU. Stores written
// before runs keep their `solutions` rows, which are still read; the runs' table of new stores
// keeps its rows out of the key's B-tree (see kSchema).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "proto/solution_run.h"
#include "server/wal_checkpointer.h"
#include "solve/search_node.h"
#include "solve/solve_result.h"

struct sqlite3;
struct sqlite3_stmt;

namespace cuik {

/// A job's row: its identity, serialized problem and state.
struct StoredJob {
  std::string id;           ///< job id
  int kind = 0;             ///< cuik.v1.JobKind
  int state = 0;            ///< cuik.v1.JobState
  std::string owner;        ///< token subject
  int priority = 0;         ///< scheduling priority
  std::string problem;      ///< serialized cuik.v1.Problem
  double submitted = 0;     ///< unix time
  std::string message;      ///< failure reason or note
  std::string statistics;   ///< serialized cuik.v1.JobStatistics
};

/// Everything stored for one job, as loaded at start-up.
struct StoredJobContents {
  StoredJob job;                        ///< the row
  std::vector<SearchNode> pending;      ///< boxes pending or leased when it stopped
  std::vector<SolutionBox> solutions;   ///< committed solutions in sequence order
  std::vector<std::string> records;     ///< the job's records in sequence order (atlas jobs)
  std::map<std::string, std::string> files;  ///< its world's files: SHA-256 -> bytes
};

/// One task completion to apply: remove root, add unfinished boxes and solutions, store counters.
struct StoredCompletion {
  std::string job_id;                       ///< job
  std::string root_path;                    ///< the leased box, now done
  std::vector<SearchNode> unfinished;       ///< boxes to add
  SolutionRun solutions;                    ///< solutions to add
  uint64_t first_sequence = 0;              ///< sequence number of the first solution
  std::optional<std::string> statistics;  ///< serialized counters after it (none: unchanged)
};

/// SQLite-backed store. Thread-compatible: callers serialise access (the coordinator writes only
/// through a CommitLog). Each write is atomic: one that throws leaves no trace, also inside an
/// open transaction; between Begin() and Commit() many writes form one transaction.
class JobStore {
 public:
  /// Opens (creating if needed) `dir/jobs.sqlite`; dir "" keeps everything in memory (embedded
  /// mode). Throws std::runtime_error when the database cannot be opened.
  explicit JobStore(const std::string& dir);
  ~JobStore();
  JobStore(const JobStore&) = delete;
  JobStore& operator=(const JobStore&) = delete;

  /// Opens a transaction that the following writes join, until Commit() or Rollback().
  void Begin();
  /// Commits the open transaction.
  void Commit();
  /// Abandons the open transaction (never throws).
  void Rollback();

  /// Inserts a new job with its root box.
  void CreateJob(const StoredJob& job, const SearchNode& root);
  /// Inserts a new job without boxes, with its record 0 (an atlas job's AtlasSpec).
  void CreateJob(const StoredJob& job, const std::string& first_record);
  /// Appends record seq of a job (an atlas job's applied round) and stores its counters,
  /// atomically. Jobs whose state is a sequence of records resume by replaying them.
  void AppendRecord(const std::string& job, uint64_t seq, const std::string& data, const std::string& statistics);
  /// Stores the files of a job's world (SHA-256 -> bytes), atomically; they go with the job.
  void PutFiles(const std::string& job, const std::map<std::string, std::string>& files);
  /// Applies completions atomically.
  void ApplyCompletions(const std::vector<StoredCompletion>& completions);
  /// Updates a job's state, message and counters.
  void UpdateJobState(const std::string& id, int state, const std::string& message, const std::string& statistics);
  /// Removes every pending box of a job (cancellation, or the search finished early).
  void DropPending(const std::string& id);
  /// Removes a job and all its rows.
  void DeleteJob(const std::string& id);
  /// Every job with its pending boxes and solutions.
  std::vector<StoredJobContents> LoadAll();
  /// True when the store is on disk (not in memory).
  bool durable() const { return durable_; }
  /// Background checkpoints of the log so far (0 in memory).
  uint64_t checkpoints() const { return checkpointer_ ? checkpointer_->checkpoints() : 0; }

 private:
  void Exec(const char* sql);
  void AddNodesLpStart();
  void Step(sqlite3_stmt* statement);
  sqlite3_stmt* Prepare(const char* sql);
  void Savepoint();
  void Release();
  void RollbackToSavepoint();
  // Runs body atomically: inside a savepoint of its own (nested in an open transaction, or a
  // transaction of its own when none is open).
  template <typename Body>
  void Atomically(Body body);
  void InsertNode(const std::string& job, const SearchNode& node);
  void InsertJob(const StoredJob& job);
  void InsertRecord(const std::string& job, uint64_t seq, const std::string& data);
  void InsertRun(const std::string& job, uint64_t first_sequence, uint32_t count, const std::string& run);

  sqlite3* db_ = nullptr;
  bool durable_ = false;
  std::unique_ptr<WalCheckpointer> checkpointer_;  // durable stores only
  sqlite3_stmt* insert_node_ = nullptr;
  sqlite3_stmt* delete_node_ = nullptr;
  sqlite3_stmt* insert_run_ = nullptr;
  sqlite3_stmt* update_stats_ = nullptr;
  sqlite3_stmt* insert_record_ = nullptr;
  sqlite3_stmt* begin_ = nullptr;
  sqlite3_stmt* commit_ = nullptr;
  sqlite3_stmt* savepoint_ = nullptr;
  sqlite3_stmt* release_ = nullptr;
  sqlite3_stmt* rollback_to_ = nullptr;
};

/// Bounds as a flat little-endian blob of (lo, hi) doubles.
std::string EncodeBox(const Box& box);
/// Inverse of EncodeBox.
Box DecodeBox(const std::string& blob);

}  // namespace cuik
