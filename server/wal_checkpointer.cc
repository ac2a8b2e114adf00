#include "server/wal_checkpointer.h"

#include <spdlog/spdlog.h>
#include <sqlite3.h>

#include <stdexcept>

namespace cuik {

WalCheckpointer::WalCheckpointer(const std::string& path, CheckpointPolicy policy) : policy_(policy) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error("cannot open job store " + path + " for checkpoints: " + why);
  }
  sqlite3_busy_timeout(db_, 5000);
  // A connection learns that the database is in WAL mode when it first reads it; until then a
  // checkpoint does nothing (and reports -1 frames).
  if (sqlite3_exec(db_, "PRAGMA journal_mode=WAL", nullptr, nullptr, nullptr) != SQLITE_OK) {
    const std::string why = sqlite3_errmsg(db_);
    sqlite3_close(db_);
    throw std::runtime_error("cannot open job store " + path + " for checkpoints: " + why);
  }
  thread_ = std::thread([this] { Loop(); });
}

WalCheckpointer::~WalCheckpointer() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
  sqlite3_close(db_);
}

void WalCheckpointer::AttachTo(sqlite3* writer) {
  sqlite3_wal_hook(
      writer,
      [](void* checkpointer, sqlite3*, const char*, int frames) {
        static_cast<WalCheckpointer*>(checkpointer)->Committed(frames);
        return SQLITE_OK;
      },
      this);
}

void WalCheckpointer::Committed(int wal_frames) {
  bool wake = false;
  {
    std::lock_guard lock(mutex_);
    // Each commit only needs noting; the thread is woken when a threshold is crossed, so that a
    // commit costs no wake-up.
    wake = frames_ < policy_.quiet_frames && wal_frames >= policy_.quiet_frames;
    wake = wake || (frames_ < policy_.max_frames && wal_frames >= policy_.max_frames);
    frames_ = wal_frames;
    last_commit_ = std::chrono::steady_clock::now();
  }
  if (wake) wake_.notify_all();
}

uint64_t WalCheckpointer::checkpoints() {
  std::lock_guard lock(mutex_);
  return checkpoints_;
}

void WalCheckpointer::Loop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    if (frames_ < policy_.quiet_frames) {
      wake_.wait(lock, [&] { return stopping_ || frames_ >= policy_.quiet_frames; });
      continue;
    }
    const auto due = last_commit_ + policy_.quiet;
    if (frames_ < policy_.max_frames && std::chrono::steady_clock::now() < due) {
      wake_.wait_until(lock, due, [&] { return stopping_ || frames_ >= policy_.max_frames; });
      continue;  // a commit meanwhile moved last_commit_: look again
    }
    frames_ = 0;  // commits from here on count again
    lock.unlock();
    // PASSIVE: copies what it can without waiting for the writer, which goes on committing.
    int log = 0, copied = 0;
    const int rc = sqlite3_wal_checkpoint_v2(db_, nullptr, SQLITE_CHECKPOINT_PASSIVE, &log, &copied);
    if (rc != SQLITE_OK && rc != SQLITE_BUSY)
      spdlog::warn("job store checkpoint failed: {} (the log keeps the commits)", sqlite3_errmsg(db_));
    spdlog::debug("job store checkpoint: {} of {} frames copied", copied, log);
    lock.lock();
    ++checkpoints_;
  }
}

}  // namespace cuik
