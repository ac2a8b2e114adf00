#include "server/job_store.h"

#include <sqlite3.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace cuik {
namespace {

// solution_runs is a rowid table (its key in a separate index): a run's blob spans overflow
// pages, and in a WITHOUT ROWID table every key comparison of an insert's descent loads a whole
// overflowing row (tens of kilobytes) to compare its key, half the cost of storing a run. Stores
// created before keep their WITHOUT ROWID table; the statements are the same for both.
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS jobs(
  id TEXT PRIMARY KEY, kind INTEGER, state INTEGER, owner TEXT, priority INTEGER,
  problem BLOB, submitted REAL, message TEXT, statistics BLOB);
CREATE TABLE IF NOT EXISTS nodes(
  job TEXT, path TEXT, bounds BLOB, lp_start BLOB, PRIMARY KEY(job, path)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS solutions(
  job TEXT, seq INTEGER, path TEXT, bounds BLOB, verified INTEGER, lp_error INTEGER, seconds REAL,
  PRIMARY KEY(job, seq)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS solution_runs(
  job TEXT, seq INTEGER, count INTEGER, data BLOB, PRIMARY KEY(job, seq));
CREATE TABLE IF NOT EXISTS records(
  job TEXT, seq INTEGER, data BLOB, PRIMARY KEY(job, seq)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS files(
  job TEXT, hash TEXT, content BLOB, PRIMARY KEY(job, hash)) WITHOUT ROWID;
)sql";

// Finalizes a statement when it goes out of scope.
struct Statement {
  sqlite3_stmt* stmt = nullptr;
  ~Statement() { sqlite3_finalize(stmt); }
};

std::string ColumnText(sqlite3_stmt* s, int i) {
  const void* p = sqlite3_column_blob(s, i);
  const int n = sqlite3_column_bytes(s, i);
  return p ? std::string(static_cast<const char*>(p), n) : std::string();
}

void BindText(sqlite3_stmt* s, int i, const std::string& v) {
  sqlite3_bind_text(s, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
}
void BindBlob(sqlite3_stmt* s, int i, const std::string& v) {
  sqlite3_bind_blob(s, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
}

}  // namespace

std::string EncodeBox(const Box& box) {
  std::string blob(box.size() * 2 * sizeof(double), '\0');
  for (size_t i = 0; i < box.size(); ++i) {
    std::memcpy(&blob[(2 * i) * sizeof(double)], &box[i].lo, sizeof(double));
    std::memcpy(&blob[(2 * i + 1) * sizeof(double)], &box[i].hi, sizeof(double));
  }
  return blob;
}

Box DecodeBox(const std::string& blob) {
  Box box(blob.size() / (2 * sizeof(double)));
  for (size_t i = 0; i < box.size(); ++i) {
    std::memcpy(&box[i].lo, &blob[(2 * i) * sizeof(double)], sizeof(double));
    std::memcpy(&box[i].hi, &blob[(2 * i + 1) * sizeof(double)], sizeof(double));
  }
  return box;
}

JobStore::JobStore(const std::string& dir) {
  std::string path = ":memory:";
  if (!dir.empty()) {
    std::filesystem::create_directories(dir);
    path = (std::filesystem::path(dir) / "jobs.sqlite").string();
    durable_ = true;
  }
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK)
    throw std::runtime_error("cannot open job store " + path + ": " + sqlite3_errmsg(db_));
  sqlite3_busy_timeout(db_, 5000);
  if (durable_) {
    Exec("PRAGMA journal_mode=WAL");
    // NORMAL in WAL mode: a committed transaction survives a process crash (SIGKILL); only a
    // power loss may lose the last transactions, never corrupt the database.
    Exec("PRAGMA synchronous=NORMAL");
  }
  Exec(kSchema);
  AddNodesLpStart();
  if (durable_) {
    // Checkpoints leave the commit path (see wal_checkpointer.h): the hook replaces SQLite's
    // automatic checkpoint. The log file is truncated back to this size after a checkpoint.
    checkpointer_ = std::make_unique<WalCheckpointer>(path);
    checkpointer_->AttachTo(db_);
    Exec("PRAGMA journal_size_limit=67108864");
  }
  insert_node_ =
      Prepare("INSERT OR REPLACE INTO nodes(job, path, bounds, lp_start) VALUES(?1, ?2, ?3, ?4)");
  delete_node_ = Prepare("DELETE FROM nodes WHERE job = ?1 AND path = ?2");
  insert_run_ = Prepare("INSERT OR REPLACE INTO solution_runs(job, seq, count, data) VALUES(?1, ?2, ?3, ?4)");
  update_stats_ = Prepare("UPDATE jobs SET statistics = ?2 WHERE id = ?1");
  insert_record_ = Prepare("INSERT OR REPLACE INTO records(job, seq, data) VALUES(?1, ?2, ?3)");
  begin_ = Prepare("BEGIN");
  commit_ = Prepare("COMMIT");
  // Savepoints nest: a write's own savepoint inside the group's transaction.
  savepoint_ = Prepare("SAVEPOINT write");
  release_ = Prepare("RELEASE write");
  rollback_to_ = Prepare("ROLLBACK TO write");
}

JobStore::~JobStore() {
  for (sqlite3_stmt* s : {insert_node_, delete_node_, insert_run_, update_stats_, insert_record_, begin_,
                          commit_, savepoint_, release_, rollback_to_})
    sqlite3_finalize(s);
  // Its connection first: closing the last one checkpoints what is left and removes the log.
  sqlite3_wal_hook(db_, nullptr, nullptr);
  checkpointer_.reset();
  sqlite3_close(db_);
}

void JobStore::Exec(const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw std::runtime_error(std::string("job store: ") + message);
  }
}

// Stores written before pending boxes carried an LP basis get the column; their boxes resume from
// the standard basis.
void JobStore::AddNodesLpStart() {
  Statement columns{Prepare("SELECT 1 FROM pragma_table_info('nodes') WHERE name = 'lp_start'")};
  if (sqlite3_step(columns.stmt) != SQLITE_ROW) Exec("ALTER TABLE nodes ADD COLUMN lp_start BLOB");
}

void JobStore::Step(sqlite3_stmt* statement) {
  sqlite3_reset(statement);
  if (sqlite3_step(statement) != SQLITE_DONE) throw std::runtime_error(std::string("job store: ") + sqlite3_errmsg(db_));
  sqlite3_reset(statement);  // a finished statement holds no read lock
}

void JobStore::Begin() { Step(begin_); }
void JobStore::Commit() { Step(commit_); }
void JobStore::Rollback() {
  if (!sqlite3_get_autocommit(db_)) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
}
void JobStore::Savepoint() { Step(savepoint_); }
void JobStore::Release() { Step(release_); }
void JobStore::RollbackToSavepoint() {
  Step(rollback_to_);
  Step(release_);
}

template <typename Body>
void JobStore::Atomically(Body body) {
  Savepoint();
  try {
    body();
  } catch (...) {
    RollbackToSavepoint();
    throw;
  }
  Release();
}

sqlite3_stmt* JobStore::Prepare(const char* sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, sql, -1, &s, nullptr) != SQLITE_OK)
    throw std::runtime_error(std::string("job store: ") + sqlite3_errmsg(db_));
  return s;
}

void JobStore::InsertNode(const std::string& job, const SearchNode& node) {
  sqlite3_reset(insert_node_);
  BindText(insert_node_, 1, job);
  BindText(insert_node_, 2, node.path);
  BindBlob(insert_node_, 3, EncodeBox(node.box));
  BindBlob(insert_node_, 4, node.lp_start);
  if (sqlite3_step(insert_node_) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
}

void JobStore::InsertRun(const std::string& job, uint64_t first_sequence, uint32_t count, const std::string& run) {
  sqlite3_reset(insert_run_);
  BindText(insert_run_, 1, job);
  sqlite3_bind_int64(insert_run_, 2, static_cast<sqlite3_int64>(first_sequence));
  sqlite3_bind_int64(insert_run_, 3, count);
  // Bound without a copy: the statement is reset (and the binding dropped) before run goes.
  sqlite3_bind_blob(insert_run_, 4, run.data(), static_cast<int>(run.size()), SQLITE_STATIC);
  const int rc = sqlite3_step(insert_run_);
  sqlite3_reset(insert_run_);
  sqlite3_clear_bindings(insert_run_);
  if (rc != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
}

void JobStore::CreateJob(const StoredJob& job, const SearchNode& root) {
  Atomically([&] {
    InsertJob(job);
    InsertNode(job.id, root);
  });
}

void JobStore::CreateJob(const StoredJob& job, const std::string& first_record) {
  Atomically([&] {
    InsertJob(job);
    InsertRecord(job.id, 0, first_record);
  });
}

void JobStore::InsertRecord(const std::string& job, uint64_t seq, const std::string& data) {
  sqlite3_reset(insert_record_);
  BindText(insert_record_, 1, job);
  sqlite3_bind_int64(insert_record_, 2, static_cast<sqlite3_int64>(seq));
  BindBlob(insert_record_, 3, data);
  if (sqlite3_step(insert_record_) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
}

void JobStore::AppendRecord(const std::string& job, uint64_t seq, const std::string& data,
                            const std::string& statistics) {
  Atomically([&] {
    InsertRecord(job, seq, data);
    sqlite3_reset(update_stats_);
    BindText(update_stats_, 1, job);
    BindBlob(update_stats_, 2, statistics);
    if (sqlite3_step(update_stats_) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
  });
}

void JobStore::InsertJob(const StoredJob& job) {
  {
    Statement s{Prepare(
        "INSERT INTO jobs(id, kind, state, owner, priority, problem, submitted, message, statistics) "
        "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)")};
    BindText(s.stmt, 1, job.id);
    sqlite3_bind_int(s.stmt, 2, job.kind);
    sqlite3_bind_int(s.stmt, 3, job.state);
    BindText(s.stmt, 4, job.owner);
    sqlite3_bind_int(s.stmt, 5, job.priority);
    BindBlob(s.stmt, 6, job.problem);
    sqlite3_bind_double(s.stmt, 7, job.submitted);
    BindText(s.stmt, 8, job.message);
    BindBlob(s.stmt, 9, job.statistics);
    if (sqlite3_step(s.stmt) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
  }
}

void JobStore::ApplyCompletions(const std::vector<StoredCompletion>& completions) {
  if (completions.empty()) return;
  Atomically([&] {
    for (const StoredCompletion& c : completions) {
      sqlite3_reset(delete_node_);
      BindText(delete_node_, 1, c.job_id);
      BindText(delete_node_, 2, c.root_path);
      if (sqlite3_step(delete_node_) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
      for (const SearchNode& n : c.unfinished) InsertNode(c.job_id, n);
      if (!c.solutions.empty()) InsertRun(c.job_id, c.first_sequence, c.solutions.size(), c.solutions.data());
      if (!c.statistics) continue;  // a later completion of the job in this call stores them
      sqlite3_reset(update_stats_);
      BindText(update_stats_, 1, c.job_id);
      BindBlob(update_stats_, 2, *c.statistics);
      if (sqlite3_step(update_stats_) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
    }
  });
}

void JobStore::UpdateJobState(const std::string& id, int state, const std::string& message,
                              const std::string& statistics) {
  Statement s{Prepare("UPDATE jobs SET state = ?2, message = ?3, statistics = ?4 WHERE id = ?1")};
  BindText(s.stmt, 1, id);
  sqlite3_bind_int(s.stmt, 2, state);
  BindText(s.stmt, 3, message);
  BindBlob(s.stmt, 4, statistics);
  if (sqlite3_step(s.stmt) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
}

void JobStore::DropPending(const std::string& id) {
  Statement s{Prepare("DELETE FROM nodes WHERE job = ?1")};
  BindText(s.stmt, 1, id);
  if (sqlite3_step(s.stmt) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
}

void JobStore::DeleteJob(const std::string& id) {
  Atomically([&] {
    for (const char* sql : {"DELETE FROM nodes WHERE job = ?1", "DELETE FROM solutions WHERE job = ?1",
                            "DELETE FROM solution_runs WHERE job = ?1",
                            "DELETE FROM records WHERE job = ?1", "DELETE FROM files WHERE job = ?1",
                            "DELETE FROM jobs WHERE id = ?1"}) {
      Statement s{Prepare(sql)};
      BindText(s.stmt, 1, id);
      if (sqlite3_step(s.stmt) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
    }
  });
}

std::vector<StoredJobContents> JobStore::LoadAll() {
  std::vector<StoredJobContents> out;
  Statement jobs{Prepare(
      "SELECT id, kind, state, owner, priority, problem, submitted, message, statistics FROM jobs "
      "ORDER BY submitted, id")};
  while (sqlite3_step(jobs.stmt) == SQLITE_ROW) {
    StoredJobContents c;
    StoredJob& j = c.job;
    j.id = ColumnText(jobs.stmt, 0);
    j.kind = sqlite3_column_int(jobs.stmt, 1);
    j.state = sqlite3_column_int(jobs.stmt, 2);
    j.owner = ColumnText(jobs.stmt, 3);
    j.priority = sqlite3_column_int(jobs.stmt, 4);
    j.problem = ColumnText(jobs.stmt, 5);
    j.submitted = sqlite3_column_double(jobs.stmt, 6);
    j.message = ColumnText(jobs.stmt, 7);
    j.statistics = ColumnText(jobs.stmt, 8);
    out.push_back(std::move(c));
  }
  for (StoredJobContents& c : out) {
    Statement nodes{
        Prepare("SELECT path, bounds, lp_start FROM nodes WHERE job = ?1 ORDER BY path")};
    BindText(nodes.stmt, 1, c.job.id);
    while (sqlite3_step(nodes.stmt) == SQLITE_ROW)
      c.pending.push_back({DecodeBox(ColumnText(nodes.stmt, 1)), ColumnText(nodes.stmt, 0),
                           ColumnText(nodes.stmt, 2)});
    // By sequence number: rows of stores written before runs, then runs.
    std::map<uint64_t, SolutionBox> by_sequence;
    Statement sols{Prepare(
        "SELECT seq, path, bounds, verified, lp_error, seconds FROM solutions WHERE job = ?1 ORDER BY seq")};
    BindText(sols.stmt, 1, c.job.id);
    while (sqlite3_step(sols.stmt) == SQLITE_ROW) {
      SolutionBox& s = by_sequence[static_cast<uint64_t>(sqlite3_column_int64(sols.stmt, 0))];
      s.path = ColumnText(sols.stmt, 1);
      s.box = DecodeBox(ColumnText(sols.stmt, 2));
      s.verified = sqlite3_column_int(sols.stmt, 3) != 0;
      s.lp_error = sqlite3_column_int(sols.stmt, 4) != 0;
      s.seconds = sqlite3_column_double(sols.stmt, 5);
    }
    Statement runs{Prepare("SELECT seq, count, data FROM solution_runs WHERE job = ?1 ORDER BY seq")};
    BindText(runs.stmt, 1, c.job.id);
    while (sqlite3_step(runs.stmt) == SQLITE_ROW) {
      uint64_t seq = static_cast<uint64_t>(sqlite3_column_int64(runs.stmt, 0));
      const int64_t count = sqlite3_column_int64(runs.stmt, 1);
      if (count < 0) throw std::runtime_error("job store: negative solution run count");
      for (SolutionBox& s : SolutionRun::Decode(ColumnText(runs.stmt, 2), static_cast<size_t>(count)))
        by_sequence[seq++] = std::move(s);
    }
    c.solutions.reserve(by_sequence.size());
    for (auto& [seq, s] : by_sequence) c.solutions.push_back(std::move(s));
    Statement records{Prepare("SELECT data FROM records WHERE job = ?1 ORDER BY seq")};
    BindText(records.stmt, 1, c.job.id);
    while (sqlite3_step(records.stmt) == SQLITE_ROW) c.records.push_back(ColumnText(records.stmt, 0));
    Statement files{Prepare("SELECT hash, content FROM files WHERE job = ?1")};
    BindText(files.stmt, 1, c.job.id);
    while (sqlite3_step(files.stmt) == SQLITE_ROW) c.files[ColumnText(files.stmt, 0)] = ColumnText(files.stmt, 1);
  }
  return out;
}

void JobStore::PutFiles(const std::string& job, const std::map<std::string, std::string>& files) {
  Atomically([&] {
    for (const auto& [hash, content] : files) {
      Statement s{Prepare("INSERT OR REPLACE INTO files(job, hash, content) VALUES(?1, ?2, ?3)")};
      BindText(s.stmt, 1, job);
      BindText(s.stmt, 2, hash);
      BindBlob(s.stmt, 3, content);
      if (sqlite3_step(s.stmt) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
    }
  });
}

}  // namespace cuik
