// Checkpoints the job store's write-ahead log from a thread and connection of its own, once the
// writes pause, instead of inside the commit that crosses SQLite's threshold (wal_autocheckpoint,
// 1000 pages). That commit's caller waited for the copy of every page back into the database and
// for two fsyncs, and so did every completion grouped with it and the workers waiting for their
// acknowledgements and next tasks. A checkpoint never affects durability: a committed transaction
// is in the log, and a restart (also after SIGKILL) reads it from there.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

struct sqlite3;

namespace cuik {

/// When to checkpoint.
struct CheckpointPolicy {
  int quiet_frames = 256;     ///< at least this many frames in the log, and...
  std::chrono::milliseconds quiet{100};  ///< ...no commit for this long
  int max_frames = 16384;     ///< this many frames (64 MB of 4 KB pages): at once, writes or not
};

/// Background checkpoints of one database in WAL mode. Thread-safe.
class WalCheckpointer {
 public:
  /// Opens its own connection to the database file at path and starts its thread; throws
  /// std::runtime_error when it cannot open it. Call Committed after the writer's commits.
  WalCheckpointer(const std::string& path, CheckpointPolicy policy = {});
  /// Stops the thread and closes its connection.
  ~WalCheckpointer();
  WalCheckpointer(const WalCheckpointer&) = delete;
  WalCheckpointer& operator=(const WalCheckpointer&) = delete;

  /// Makes writer's commits report to Committed (sqlite3_wal_hook, which also turns SQLite's
  /// automatic checkpoint off). writer must be detached (sqlite3_wal_hook(writer, nullptr,
  /// nullptr)) or closed before this object is destroyed.
  void AttachTo(sqlite3* writer);
  /// A commit left wal_frames frames in the log (what sqlite3_wal_hook reports).
  void Committed(int wal_frames);
  /// Checkpoints done so far (for tests).
  uint64_t checkpoints();

 private:
  void Loop();

  const CheckpointPolicy policy_;
  sqlite3* db_ = nullptr;
  std::mutex mutex_;
  std::condition_variable wake_;
  int frames_ = 0;  // in the log after the last commit (0: checkpointed since)
  std::chrono::steady_clock::time_point last_commit_{};
  uint64_t checkpoints_ = 0;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace cuik
