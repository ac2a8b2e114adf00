#include "server/commit_log.h"

#include <stdexcept>

namespace cuik {

CommitLog::CommitLog(JobStore& store, std::function<void()> on_commit)
    : store_(store), on_commit_(std::move(on_commit)) {}

CommitLog::~CommitLog() {
  try {
    Flush();
  } catch (...) {
    // Destruction cannot report it; whoever needed these writes waited for them and saw it.
  }
}

uint64_t CommitLog::Append(Write write) {
  // (the lock also orders the writes: tickets follow the order of the calls)
  std::lock_guard lock(mutex_);
  pending_.push_back(std::move(write));
  return next_ticket_++;
}

uint64_t CommitLog::last_ticket() {
  std::lock_guard lock(mutex_);
  return next_ticket_ - 1;
}

uint64_t CommitLog::durable_ticket() {
  std::lock_guard lock(mutex_);
  return durable_;
}

CommitCounters CommitLog::counters() {
  std::lock_guard lock(mutex_);
  return counters_;
}

void CommitLog::WaitDurable(uint64_t ticket) {
  std::unique_lock lock(mutex_);
  if (ticket >= next_ticket_)
    throw std::logic_error("CommitLog: waiting for a ticket never handed out");
  while (durable_ < ticket) {
    if (leader_active_) {
      committed_.wait(lock);
      continue;
    }
    // Lead: take every write appended so far, not just up to ticket, so that the writes of the
    // callers that queued behind the previous group share this transaction.
    leader_active_ = true;
    std::deque<Write> group;
    group.swap(pending_);
    const uint64_t first = first_pending_;
    first_pending_ += group.size();
    lock.unlock();
    std::map<uint64_t, std::exception_ptr> errors = CommitGroup(group, first);
    lock.lock();
    durable_ = first + group.size() - 1;
    errors_.merge(errors);
    ++counters_.transactions;
    counters_.writes += group.size();
    leader_active_ = false;
    lock.unlock();
    committed_.notify_all();
    if (on_commit_) on_commit_();
    lock.lock();
  }
  auto failed = errors_.find(ticket);
  if (failed != errors_.end()) {
    std::exception_ptr e = failed->second;
    errors_.erase(failed);
    std::rethrow_exception(e);
  }
}

std::map<uint64_t, std::exception_ptr> CommitLog::CommitGroup(std::deque<Write>& group,
                                                              uint64_t first) {
  std::map<uint64_t, std::exception_ptr> errors;
  auto fail_all = [&](std::exception_ptr e) {
    for (uint64_t t = first; t < first + group.size(); ++t) errors[t] = e;
  };
  try {
    store_.Begin();
  } catch (...) {
    fail_all(std::current_exception());
    return errors;
  }
  for (size_t i = 0; i < group.size(); ++i) {
    try {
      group[i](store_);  // atomic: a write that throws rolled itself back
    } catch (...) {
      errors[first + i] = std::current_exception();
    }
  }
  try {
    store_.Commit();
  } catch (...) {
    store_.Rollback();
    fail_all(std::current_exception());
  }
  return errors;
}

}  // namespace cuik
