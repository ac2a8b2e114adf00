// Completing tasks: a worker's results checked against their leases, applied to the jobs' state
// and written to the store in one batch before the worker is answered.
#include "server/job_manager.h"

#include <spdlog/spdlog.h>

#include <map>

#include "proto/convert.h"
#include "server/managed_job.h"

namespace cuik {
namespace {

// A box a worker returns for a lease must be a non-empty part of the leased box, reached by
// bisections below it: anything else is a malformed (or hostile) result, refused whole.
bool WithinLease(const Box& box, const std::string& path, const SearchNode& root) {
  if (box.size() != root.box.size() || path.compare(0, root.path.size(), root.path) != 0) return false;
  for (size_t i = 0; i < box.size(); ++i) {
    const Interval& x = box[i];
    if (!(x.lo <= x.hi) || x.lo < root.box[i].lo || x.hi > root.box[i].hi) return false;
  }
  return true;
}

// The same for a solution read in place (n: the job's variables).
bool WithinLease(const SolutionView& s, size_t n, const SearchNode& root) {
  if (s.intervals != n || n != root.box.size() || s.path.substr(0, root.path.size()) != root.path) return false;
  for (size_t i = 0; i < n; ++i) {
    const Interval x = s.interval(i);
    if (!(x.lo <= x.hi) || x.lo < root.box[i].lo || x.hi > root.box[i].hi) return false;
  }
  return true;
}

// The solutions of a result as one run stamped with the job time `seconds`: its packed bytes as
// they came, then its Solution messages (a worker sends one form or the other). False when one
// is malformed or outside the lease's box.
bool ResultSolutions(const v1::TaskResult& r, size_t n, const SearchNode& root, double seconds, SolutionRun* out) {
  try {
    SolutionRun run(r.packed_solutions(), r.packed_count());
    size_t at = 0;
    for (uint32_t i = 0; i < run.size(); ++i)
      if (!WithinLease(SolutionRun::Read(run.data(), &at), n, root)) return false;
    for (const v1::Solution& s : r.solutions()) {
      SolutionBox box;
      if (!FromProto(s, &box) || box.box.size() != n || !WithinLease(box.box, box.path, root)) return false;
      run.Append(box);
    }
    run.SetSeconds(seconds);
    *out = std::move(run);
    return true;
  } catch (const std::runtime_error&) {
    return false;  // packed bytes that are not a run of packed_count
  }
}

}  // namespace

std::vector<bool> JobManager::Complete(const std::string& worker,
                                       const google::protobuf::RepeatedPtrField<v1::TaskResult>& results,
                                       uint32_t lease_tasks, std::vector<v1::Task>* leased,
                                       uint32_t threads) {
  std::unique_lock lock(mutex_);
  SeenLocked(worker, threads);
  const uint64_t first_ticket = log_.last_ticket() + 1;
  ++counters_.complete_calls;
  std::vector<bool> accepted;
  std::vector<StoredCompletion> batch;
  std::vector<Job*> touched;
  std::map<Job*, size_t> last_of_job;  // its last completion in batch: the one storing counters
  std::vector<Job*> overflowing;
  batch.reserve(results.size());
  for (int i = 0; i < results.size(); ++i) {
    const v1::TaskResult& r = results[i];
    auto owner = lease_owner_job_.find(r.lease_id());
    // An expired or dropped lease has no owner entry any more: count it against the job it names.
    auto found = jobs_.find(owner == lease_owner_job_.end() ? r.job_id() : owner->second);
    Job* job = found == jobs_.end() ? nullptr : found->second.get();
    if (job && (job->atlas || job->plan) && job->id == r.job_id()) {
      accepted.push_back(job->atlas ? CompleteAtlasLocked(*job, worker, r) : CompletePlanLocked(*job, worker, r));
      if (accepted.back()) touched.push_back(job);
      continue;
    }
    accepted.push_back(CompleteSearchLocked(job, worker, r, &batch));
    if (!accepted.back()) continue;
    last_of_job[job] = batch.size() - 1;
    touched.push_back(job);
    if (job->search->pending() > options_.max_pending_boxes) overflowing.push_back(job);
  }
  // Counters once per job and call: each write would overwrite the previous one's anyway.
  for (const auto& [job, index] : last_of_job) {
    v1::JobStatistics st = ToProto(job->search->statistics());
    st.set_wall_seconds(job->Wall());
    st.set_leases_expired(job->search->leases_expired());
    st.set_duplicate_completions(job->search->duplicate_completions());
    batch[index].statistics = st.SerializeAsString();
  }
  if (!batch.empty()) {
    // Memory is ahead of the store until the write commits: leases may already hand out the new
    // boxes (a crash loses them together with the completion: the store keeps a prefix of the
    // writes), but watchers see the solutions only once they are durable.
    const uint64_t ticket = AppendOrDie([batch = std::move(batch)](JobStore& store) { store.ApplyCompletions(batch); });
    NoteSolutionTicketsLocked(touched, ticket);
  }
  // After the batch's write, so that its boxes are dropped from the store too.
  for (Job* job : overflowing)
    if (!job->Done()) Fail(*job, "more than " + std::to_string(options_.max_pending_boxes) + " pending boxes");
  for (Job* job : touched) FinishIfDone(*job);
  changed_.notify_all();
  if (leased && lease_tasks > 0 && !shutting_down_) LeaseLocked(worker, lease_tasks, leased);
  const uint64_t last = log_.last_ticket();
  lock.unlock();
  if (last >= first_ticket) WaitDurableOrDie(last);  // nothing to wait for when all were dropped
  return accepted;
}

// One solve task's result: checks it against its lease (a duplicate, late or malformed result is
// refused), hands it to the job's search and queues its store write in batch.
bool JobManager::CompleteSearchLocked(Job* job, const std::string& worker, const v1::TaskResult& r,
                                      std::vector<StoredCompletion>* batch) {
  const cuik::Lease* lease = job && job->search ? job->search->FindLease(r.lease_id()) : nullptr;
  if (!lease || job->id != r.job_id()) {
    ++counters_.duplicates;
    if (job && job->search && !lease) job->search->Complete(r.lease_id(), {});  // counts it
    ++workers_[worker].tasks_rejected;
    return false;
  }
  const size_t n = job->ready->prepared.system.variables.size();
  TaskOutcome o;
  bool valid = true;
  for (const v1::BoxNode& b : r.unfinished()) {
    SearchNode node;
    valid = valid && FromProto(b, &node) && node.box.size() == n && WithinLease(node.box, node.path, lease->node);
    o.unfinished.push_back(std::move(node));
  }
  valid = valid && ResultSolutions(r, n, lease->node, job->Wall(), &o.solutions);
  if (!valid) {
    spdlog::warn("worker {} sent a malformed result for lease {}; ignored (the lease will expire)", worker, r.lease_id());
    return false;
  }
  o.counters = FromProto(r.counters());
  const std::string root_path = lease->node.path;
  const uint64_t first_sequence = job->search->solutions().size();
  // The store's copy of the boxes and of the encoded solutions; the search takes the originals.
  StoredCompletion& stored = batch->emplace_back();
  stored.job_id = job->id;
  stored.root_path = root_path;
  stored.unfinished = o.unfinished;
  stored.solutions = o.solutions;
  stored.first_sequence = first_sequence;
  const uint64_t boxes = o.counters.boxes_processed;
  job->search->Complete(r.lease_id(), std::move(o));
  ForgetLease(r.lease_id());
  ++counters_.tasks_completed;
  WorkerStats& w = workers_[worker];
  ++w.tasks_completed;
  w.boxes += boxes;
  w.last_seen = LeaseClock::now();
  return true;
}

// Remembers, per job, the log ticket after which its newest solutions are durable (watchers see
// solutions only then); only writes that add solutions are remembered, and durable ones let go.
void JobManager::NoteSolutionTicketsLocked(const std::vector<Job*>& touched, uint64_t ticket) {
  const uint64_t durable = log_.durable_ticket();
  for (Job* job : touched) {
    if (!job->search) continue;  // atlas jobs store their rounds themselves
    VisibleSolutions(*job, durable);
    const size_t known = job->solution_tickets.empty() ? job->durable_solutions : job->solution_tickets.back().second;
    if (job->search->solutions().size() == known) continue;
    if (job->solution_tickets.empty() || job->solution_tickets.back().first != ticket)
      job->solution_tickets.emplace_back(ticket, 0);
    job->solution_tickets.back().second = job->search->solutions().size();
  }
}

}  // namespace cuik
