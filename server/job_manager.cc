#include "server/job_manager.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <deque>
#include <random>

#include "diag/diagnostic.h"
#include "proto/convert.h"
#include "atlas/atlas_format.h"
#include "server/managed_job.h"
#include "worldgeo/world_collision_test.h"

namespace cuik {

using Code = ServiceError::Code;

std::string ProblemHash(const v1::Problem& problem) {
  return worldgeo::Sha256Hex(problem.SerializeAsString());  // deterministic for one message
}

namespace {

double UnixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

JobManager::JobManager(ManagerOptions options)
    : options_(std::move(options)), store_(options_.data_dir), log_(store_, [this] {
        // Watchers wait for durable results under mutex_: taking it orders this wake-up after
        // their check.
        std::lock_guard lock(mutex_);
        changed_.notify_all();
      }) {
  // Lease ids must not repeat across restarts: workers deliver results for leases granted before
  // a restart, and such a result must not match a lease granted since (for another box). A random
  // start in [1, 2^62) makes a collision between two incarnations negligible.
  std::random_device entropy;
  next_lease_id_ = ((static_cast<uint64_t>(entropy()) << 32 | entropy()) >> 2) | 1;
  // A task must process at least one box, or the search never advances.
  options_.task_boxes = std::max<uint32_t>(options_.task_boxes, 1);
  options_.task_ms = std::max<uint32_t>(options_.task_ms, 1);
  RestoreJobs();
  WaitDurableOrDie(log_.last_ticket());
  expiry_thread_ = std::thread([this] { ExpiryLoop(); });
}

JobManager::~JobManager() {
  Shutdown();
  if (expiry_thread_.joinable()) expiry_thread_.join();
  WaitDurableOrDie(log_.last_ticket());
}

uint64_t JobManager::AppendOrDie(CommitLog::Write write) {
  return log_.Append([write = std::move(write)](JobStore& store) {
    try {
      write(store);
    } catch (const std::exception& e) {
      spdlog::critical("job store write failed: {}; stopping so a restart resumes from the store", e.what());
      std::abort();
    }
  });
}

void JobManager::WaitDurableOrDie(uint64_t ticket) {
  if (ticket == 0) return;
  try {
    log_.WaitDurable(ticket);
  } catch (const std::exception& e) {
    spdlog::critical("job store commit failed: {}; stopping so a restart resumes from the store", e.what());
    std::abort();
  }
}

void JobManager::Shutdown() {
  std::lock_guard lock(mutex_);
  shutting_down_ = true;
  changed_.notify_all();
  finished_.notify_all();
  expiry_wake_.notify_all();
}

std::string JobManager::NewJobId() {
  static thread_local std::mt19937_64 rng(std::random_device{}());
  char buf[32];
  std::snprintf(buf, sizeof buf, "j%012llx", static_cast<unsigned long long>(rng() & 0xffffffffffffULL));
  return buf;
}

void JobManager::RestoreJobs() {
  for (StoredJobContents& c : store_.LoadAll()) {
    auto job = std::make_unique<Job>();
    job->id = c.job.id;
    job->kind = static_cast<v1::JobKind>(c.job.kind);
    job->state = static_cast<v1::JobState>(c.job.state);
    job->owner = c.job.owner;
    job->priority = c.job.priority;
    job->submitted = c.job.submitted;
    job->message = c.job.message;
    job->problem.ParseFromString(c.job.problem);
    job->hash = ProblemHash(job->problem);
    v1::JobStatistics stats;
    stats.ParseFromString(c.job.statistics);
    job->stored_statistics = stats;
    job->wall_offset = stats.wall_seconds();
    // QUEUED -> RUNNING is not written to the store; a job with processed boxes was running.
    if (job->state == v1::JOB_STATE_QUEUED && stats.boxes_processed() > 0) job->state = v1::JOB_STATE_RUNNING;
    try {
      job->ready = std::make_unique<ReadyProblem>(ReadyFromTexts(TextsFromProto(job->problem)));
      if (job->problem.has_world()) RestoreWorld(*job, c.files);
    } catch (const std::exception& e) {
      job->ready.reset();
      job->state = v1::JOB_STATE_FAILED;
      job->message = std::string("cannot restore: ") + e.what();
    }
    if (job->ready && job->kind == v1::JOB_KIND_ATLAS) {
      RestoreAtlas(*job, c.records);
    } else if (job->ready && job->kind == v1::JOB_KIND_PLAN) {
      RestorePlan(*job, c.records);
    } else if (job->ready) {
      job->search = std::make_unique<JobSearch>(job->ready->prepared.system.search, CriterionOf(*job->ready),
                                                job->ready->params.n_solutions);
      job->search->RestoreStatistics(FromProto(stats));
      job->search->RestoreLeaseCounters(stats.leases_expired(), stats.duplicate_completions());
      job->search->RestoreSolutions(c.solutions);
      job->durable_solutions = job->search->solutions().size();
      if (!job->Done())
        for (SearchNode& n : c.pending) job->search->AddPending(std::move(n));
    }
    spdlog::info("restored job {} ({} pending boxes, {} solutions)", job->id, c.pending.size(), c.solutions.size());
    problem_by_hash_[job->hash] = job->id;
    Job& ref = *job;
    jobs_[job->id] = std::move(job);
    if (!ref.Done()) unfinished_[ref.id] = &ref;
    // The last completion may have been committed without the state change that follows it.
    FinishIfDone(ref);
  }
}

v1::JobInfo JobManager::Submit(const v1::SubmitJobRequest& request, const std::string& owner) {
  const v1::Problem& problem = request.problem();
  uint64_t size = problem.cuik_text().size() + problem.param_text().size();
  for (const v1::WorldFile& f : problem.world().files()) size += f.content().size() + f.path().size();
  if (size > options_.max_problem_bytes)
    throw ServiceError(Code::kResourceExhausted, "problem too large (" + std::to_string(size) + " bytes; limit " +
                                                     std::to_string(options_.max_problem_bytes) + ")");
  if (request.kind() == v1::JOB_KIND_ATLAS) return SubmitAtlas(request, owner);
  if (request.kind() == v1::JOB_KIND_PLAN) return SubmitPlan(request, owner);
  if (request.kind() != v1::JOB_KIND_SOLVE && request.kind() != v1::JOB_KIND_UNSPECIFIED)
    throw ServiceError(Code::kInvalidArgument, "unknown job kind " + std::to_string(request.kind()));
  if (problem.has_world())
    throw ServiceError(Code::kInvalidArgument, "world geometry is for atlas and planning jobs (branch-and-prune "
                                               "does not check collisions)");
  auto job = std::make_unique<Job>();
  try {
    job->ready = std::make_unique<ReadyProblem>(ReadyFromTexts(TextsFromProto(problem)));
  } catch (const InputError& e) {
    throw ServiceError(Code::kInvalidArgument, e.what());
  }
  if (job->ready->original.HasMatrixEquations())
    throw ServiceError(Code::kInvalidArgument, ToString(job->ready->original.matrix_equations.front().where) +
                                                   ": solve only operates on scalar systems (matrix equations found)");
  job->kind = v1::JOB_KIND_SOLVE;
  job->owner = owner;
  job->priority = request.priority();
  job->submitted = UnixNow();
  job->problem = problem;
  job->hash = ProblemHash(problem);
  const System& system = job->ready->prepared.system;
  job->search = std::make_unique<JobSearch>(system.search, CriterionOf(*job->ready), job->ready->params.n_solutions);
  SearchNode root{Box(system.variables.size()), "", {}};
  for (size_t i = 0; i < root.box.size(); ++i) root.box[i] = system.variables[i].range;

  std::unique_lock lock(mutex_);
  if (active_jobs_locked() + submitting_ >= options_.max_jobs)
    throw ServiceError(Code::kResourceExhausted, "too many unfinished jobs on this coordinator");
  job->id = NewJobId();
  StoredJob row{job->id, job->kind, job->state, owner, job->priority, problem.SerializeAsString(),
                job->submitted, "", ToProto(SolveStatistics{}).SerializeAsString()};
  // Accepted once its row is durable; only then can it be leased, so every later write of the
  // job follows its row in the store.
  const uint64_t created = log_.Append([row = std::move(row), root](JobStore& store) { store.CreateJob(row, root); });
  ++submitting_;
  lock.unlock();
  try {
    log_.WaitDurable(created);
  } catch (...) {
    lock.lock();
    --submitting_;
    throw;
  }
  lock.lock();
  --submitting_;
  if (job->ready->prepared.inconsistent) {
    job->message = "no solution: " + job->ready->prepared.inconsistency;
  } else {
    job->search->AddPending(std::move(root));
  }
  Job& ref = *job;
  problem_by_hash_[job->hash] = job->id;
  jobs_[job->id] = std::move(job);
  unfinished_[ref.id] = &ref;
  ++counters_.jobs_submitted;
  FinishIfDone(ref);
  changed_.notify_all();
  spdlog::info("job {} submitted by '{}' ({} variables)", ref.id, owner, system.variables.size());
  v1::JobInfo info = InfoOf(ref, false);
  const uint64_t last = log_.last_ticket();
  lock.unlock();
  WaitDurableOrDie(last);  // an inconsistent problem's job is finished at once
  return info;
}

int JobManager::active_jobs_locked() const {
  int n = 0;
  for (const auto& [id, job] : unfinished_) n += !job->Done();
  return n;
}

int JobManager::active_jobs() {
  std::lock_guard lock(mutex_);
  return active_jobs_locked();
}

JobManager::Job& JobManager::FindJob(const std::string& id) {
  auto it = jobs_.find(id);
  if (it == jobs_.end()) throw ServiceError(Code::kNotFound, "no job '" + id + "'");
  return *it->second;
}

v1::JobInfo JobManager::InfoOf(const Job& job, bool include_problem) const {
  v1::JobInfo info;
  info.set_job_id(job.id);
  info.set_kind(job.kind);
  info.set_state(job.state);
  info.set_owner(job.owner);
  info.set_priority(job.priority);
  info.set_file_name(job.problem.file_name());
  info.set_message(job.message);
  info.set_submitted_unix(job.submitted);
  if (job.ready) info.set_variables(static_cast<int>(job.ready->prepared.system.variables.size()));
  if (job.search) {
    v1::JobStatistics* st = info.mutable_statistics();
    *st = ToProto(job.search->statistics());
    st->set_solutions(job.search->solutions().size());
    st->set_pending_boxes(job.search->pending());
    st->set_leased_boxes(job.search->leased());
    st->set_leases_expired(job.search->leases_expired());
    st->set_duplicate_completions(job.search->duplicate_completions());
    st->set_remaining_fraction(job.search->remaining_fraction());
    st->set_wall_seconds(job.Done() ? job.wall_offset : job.Wall());
  }
  if (job.kind == v1::JOB_KIND_ATLAS && job.ready) AtlasInfo(job, &info);
  if (job.kind == v1::JOB_KIND_PLAN && job.ready) PlanInfo(job, &info);
  if (include_problem) *info.mutable_problem() = job.problem;
  return info;
}

v1::JobInfo JobManager::Get(const std::string& id, bool include_problem, bool include_result) {
  std::lock_guard lock(mutex_);
  const Job& job = FindJob(id);
  v1::JobInfo info = InfoOf(job, include_problem);
  if (include_result && job.kind == v1::JOB_KIND_ATLAS)
    info.set_atlas_text(job.atlas ? atlas::AtlasText(job.atlas->atlas(), job.atlas->VariableNames()) : job.atlas_text);
  if (include_result && job.plan) {
    if (std::optional<v1::PlanOutcome> result = job.plan->Result()) *info.mutable_plan_result() = std::move(*result);
  }
  return info;
}

std::vector<v1::JobInfo> JobManager::List(bool include_finished) {
  std::lock_guard lock(mutex_);
  std::vector<v1::JobInfo> out;
  for (const auto& [id, job] : jobs_)
    if (include_finished || !job->Done()) out.push_back(InfoOf(*job, false));
  return out;
}

void JobManager::SetState(Job& job, v1::JobState state, const std::string& message) {
  if (state >= v1::JOB_STATE_SUCCEEDED) job.wall_offset = job.Wall();
  job.state = state;
  if (job.Done()) unfinished_.erase(job.id);
  if (!message.empty()) job.message = message;
  const std::string stats = InfoOf(job, false).statistics().SerializeAsString();
  const uint64_t ticket = AppendOrDie([id = job.id, state, message = job.message, stats](JobStore& store) {
    store.UpdateJobState(id, state, message, stats);
  });
  if (job.Done()) {
    job.done_ticket = ticket;
    finished_.notify_all();
  }
}

void JobManager::Fail(Job& job, const std::string& message) {
  for (uint64_t id : job.ClearWork()) ForgetLease(id);
  AppendOrDie([id = job.id](JobStore& store) { store.DropPending(id); });
  SetState(job, v1::JOB_STATE_FAILED, message);
}

void JobManager::FinishIfDone(Job& job) {
  if (job.Done() || !job.WorkFinished()) return;
  if (job.atlas) {
    StoreFinalAtlas(job);
    SetState(job, v1::JOB_STATE_SUCCEEDED, "");
    spdlog::info("job {} finished: {} charts in {} rounds", job.id, job.atlas->atlas().size(), job.atlas->rounds());
    return;
  }
  if (job.plan) {
    const bool solved = job.plan->solved() > 0;
    SetState(job, solved ? v1::JOB_STATE_SUCCEEDED : v1::JOB_STATE_FAILED,
             solved ? "" : "no attempt found a path within its limits");
    spdlog::info("job {} finished: {} of {} attempts found a path", job.id, job.plan->solved(), job.plan->done());
    return;
  }
  const bool early = job.search->pending() > 0 || job.search->leased() > 0;
  for (uint64_t id : job.search->Clear()) ForgetLease(id);
  if (early) AppendOrDie([id = job.id](JobStore& store) { store.DropPending(id); });
  SolveStatistics st = job.search->statistics();
  st.stopped_early = early;
  job.search->RestoreStatistics(st);
  SetState(job, v1::JOB_STATE_SUCCEEDED, "");
  spdlog::info("job {} finished: {} solutions, {} boxes", job.id, job.search->solutions().size(), st.boxes_processed);
}

v1::JobInfo JobManager::Cancel(const std::string& id, const std::string& caller, bool admin) {
  std::unique_lock lock(mutex_);
  Job& job = FindJob(id);
  if (!admin && job.owner != caller) throw ServiceError(Code::kPermissionDenied, "job '" + id + "' belongs to another client");
  if (!job.Done()) {
    for (uint64_t lease : job.ClearWork()) ForgetLease(lease);
    AppendOrDie([id = job.id](JobStore& store) { store.DropPending(id); });
    SetState(job, v1::JOB_STATE_CANCELLED, "cancelled by " + (caller.empty() ? std::string("client") : caller));
    changed_.notify_all();
  }
  v1::JobInfo info = InfoOf(job, false);
  const uint64_t last = log_.last_ticket();
  lock.unlock();
  WaitDurableOrDie(last);
  return info;
}

void JobManager::Delete(const std::string& id, const std::string& caller, bool admin) {
  std::unique_lock lock(mutex_);
  Job& job = FindJob(id);
  if (!admin && job.owner != caller) throw ServiceError(Code::kPermissionDenied, "job '" + id + "' belongs to another client");
  if (!job.Done()) throw ServiceError(Code::kFailedPrecondition, "job '" + id + "' is still running: cancel it first");
  const uint64_t deleted = AppendOrDie([id](JobStore& store) { store.DeleteJob(id); });
  const std::string hash = job.hash;
  unfinished_.erase(id);
  jobs_.erase(id);
  // Another job of the same problem still needs it to be fetchable by hash.
  problem_by_hash_.erase(hash);
  for (const auto& [other_id, other] : jobs_)
    if (other->hash == hash) {
      problem_by_hash_[hash] = other_id;
      break;
    }
  changed_.notify_all();
  lock.unlock();
  WaitDurableOrDie(deleted);
}

JobManager::Job* JobManager::PickJobForLease() {
  Job* best = nullptr;
  for (auto& [id, job] : unfinished_) {
    if (job->Done() || !job->HasWork()) continue;
    if (!best || job->priority > best->priority ||
        (job->priority == best->priority && job->leased() < best->leased()))
      best = job;
  }
  return best;
}

void JobManager::SeenLocked(const std::string& worker, uint32_t threads) {
  WorkerStats& w = workers_[worker];
  w.last_seen = LeaseClock::now();
  if (threads > 0) w.threads = threads;
}

uint32_t JobManager::HungryThreadsLocked(const std::string& except, uint32_t* live) const {
  // A live worker calls at least every lease_wait (1 s) or heartbeat (1 s); one silent for longer
  // is gone or stuck, and keeping boxes back for it would only slow the others.
  const auto recent = LeaseClock::now() - std::chrono::seconds(3);
  uint32_t hungry = 0;
  if (live) *live = 0;
  for (const auto& [id, w] : workers_) {
    if (w.last_seen < recent) continue;
    const uint32_t threads = std::max<uint32_t>(w.threads, 1);
    if (live) *live += threads;
    if (id == except) continue;
    if (w.held < threads) hungry += threads - w.held;
  }
  return hungry;
}

void JobManager::LeaseLocked(const std::string& worker, uint32_t max_tasks, std::vector<v1::Task>* tasks) {
  // A task ends after task_boxes boxes; only then do its unfinished boxes reach the frontier for
  // others. While the frontier holds fewer boxes than there are threads waiting for one (at the
  // start it holds the root alone), tasks get this share of the budget, in boxes and in time (a
  // box can take tens of milliseconds: stewart's first task ran 8 boxes in 111 ms while the second
  // worker waited), so that they come back split soon instead of leaving the rest of the pool idle
  // for a whole task.
  constexpr uint32_t kShortFrontierShare = 16;
  // The same, when other workers share the job, while the frontier could not give every thread of
  // the pool this many more tasks: a long task taken then leaves the others idle at the end,
  // waiting for its unfinished boxes (stewart, 2 workers: busy 0.92-0.94 of the time before,
  // 0.98 after).
  constexpr uint32_t kShortFrontierPerThread = 2;
  const auto deadline = LeaseClock::now() + std::chrono::duration_cast<LeaseClock::duration>(
                                                std::chrono::duration<double>(options_.lease_seconds));
  WorkerStats& me = workers_[worker];
  const uint32_t my_threads = std::max<uint32_t>(me.threads, 1);
  uint32_t live_threads = 0;
  const uint32_t hungry_others = HungryThreadsLocked(worker, &live_threads);
  live_threads = std::max(live_threads, my_threads);
  for (uint32_t n = 0; n < max_tasks; ++n) {
    Job* job = PickJobForLease();
    if (!job) break;
    if (job->search && me.held >= my_threads && job->search->pending() <= hungry_others)
      break;  // a prefetch would take the last boxes from threads that have none
    const uint64_t lease_id = next_lease_id_++;
    if (job->atlas || job->plan) {
      if (!(job->atlas ? LeaseAtlasLocked(*job, worker, lease_id, deadline, tasks)
                       : LeasePlanLocked(*job, worker, lease_id, deadline, tasks)))
        break;
      continue;
    }
    // A worker with nothing while others explore the job (it starved) takes the largest subtree
    // pending; one that keeps going takes the next in search order.
    const bool steal = me.held == 0 && job->search->leased() > 0;
    std::optional<cuik::Lease> lease = job->search->LeaseNext(lease_id, worker, deadline, steal);
    if (!lease) break;
    if (job->state == v1::JOB_STATE_QUEUED) job->state = v1::JOB_STATE_RUNNING;
    lease_owner_job_[lease_id] = job->id;
    lease_worker_[lease_id] = worker;
    ++me.held;
    ++me.tasks_leased;
    me.last_seen = LeaseClock::now();
    const uint32_t hungry = hungry_others + (my_threads > me.held ? my_threads - me.held : 0);
    const uint32_t pool_floor = live_threads > my_threads ? kShortFrontierPerThread * live_threads : 0;
    const bool short_frontier = job->search->pending() < std::max(hungry, pool_floor);
    v1::Task& t = tasks->emplace_back();
    t.set_lease_id(lease_id);
    t.set_job_id(job->id);
    t.set_problem_hash(job->hash);
    *t.mutable_root() = ToProto(lease->node);
    t.set_budget_boxes(short_frontier ? std::max<uint32_t>(1, options_.task_boxes / kShortFrontierShare)
                                      : options_.task_boxes);
    t.set_budget_ms(short_frontier ? std::max<uint32_t>(1, options_.task_ms / kShortFrontierShare)
                                   : options_.task_ms);
    t.set_lease_seconds(options_.lease_seconds);
    t.set_packed_solutions(true);
    ++counters_.tasks_leased;
  }
}

std::vector<v1::Task> JobManager::Lease(const std::string& worker, uint32_t max_tasks, uint32_t wait_ms,
                                        uint32_t threads) {
  std::unique_lock lock(mutex_);
  SeenLocked(worker, threads);
  std::vector<v1::Task> tasks;
  const auto give_up = LeaseClock::now() + std::chrono::milliseconds(wait_ms);
  while (!shutting_down_) {
    LeaseLocked(worker, max_tasks, &tasks);
    if (!tasks.empty() || LeaseClock::now() >= give_up) break;
    changed_.wait_until(lock, give_up);
  }
  return tasks;
}

uint32_t JobManager::LingerHintMs() {
  // Each active worker calls about once per linger, so W workers lingering L ms make 1000 W / L
  // calls a second: L = 1000 W / rate keeps the pool under the rate.
  constexpr double kMaxLingerMs = 250;  // beyond it, results would wait longer than tasks take
  if (options_.max_complete_rate <= 0) return 0;
  std::lock_guard lock(mutex_);
  // Every CompleteTasks asks, and workers_ keeps every worker ever seen: count the active ones
  // at most once a second, or when a new worker appears.
  const auto now = LeaseClock::now();
  if (now - linger_hint_.computed < std::chrono::seconds(1) &&
      linger_hint_.workers_seen == workers_.size())
    return linger_hint_.ms;
  const auto recent = now - std::chrono::seconds(10);
  const auto active = std::count_if(workers_.begin(), workers_.end(),
                                    [&](const auto& w) { return w.second.last_seen >= recent; });
  const double ms = 1000.0 * static_cast<double>(active) / options_.max_complete_rate;
  linger_hint_ = {now, workers_.size(),
                  ms < 1 ? 0 : static_cast<uint32_t>(std::ceil(std::min(ms, kMaxLingerMs)))};
  return linger_hint_.ms;
}

std::vector<uint64_t> JobManager::Heartbeat(const std::string& worker, const std::vector<uint64_t>& leases,
                                            uint32_t threads, uint32_t busy_threads) {
  std::lock_guard lock(mutex_);
  WorkerStats& w = workers_[worker];
  w.threads = threads;
  w.busy_threads = busy_threads;
  w.last_seen = LeaseClock::now();
  std::vector<uint64_t> abandon;
  const auto deadline = LeaseClock::now() + std::chrono::duration_cast<LeaseClock::duration>(
                                                std::chrono::duration<double>(options_.lease_seconds));
  for (uint64_t id : leases) {
    auto owner = lease_owner_job_.find(id);
    auto job = owner == lease_owner_job_.end() ? jobs_.end() : jobs_.find(owner->second);
    if (job == jobs_.end() || !job->second->ExtendLease(id, deadline)) abandon.push_back(id);
  }
  return abandon;
}

v1::Problem JobManager::ProblemByHash(const std::string& hash) {
  std::lock_guard lock(mutex_);
  auto it = problem_by_hash_.find(hash);
  if (it == problem_by_hash_.end()) throw ServiceError(Code::kNotFound, "no problem with hash " + hash);
  return FindJob(it->second).problem;
}

void JobManager::ExpiryLoop() {
  std::unique_lock lock(mutex_);
  while (!shutting_down_) {
    // Its own wake-up: woken by every completion, it would scan every lease per completion.
    expiry_wake_.wait_for(lock, std::chrono::milliseconds(200));
    const auto now = LeaseClock::now();
    bool any = false;
    std::vector<Job*> over_time;  // failed after the loop: failing erases from unfinished_
    for (auto& [id, job] : unfinished_) {
      if (job->Done()) continue;
      for (uint64_t lease : job->ExpireLeases(now)) {
        auto holder = lease_worker_.find(lease);
        if (holder != lease_worker_.end()) ++workers_[holder->second].leases_expired;
        ForgetLease(lease);
        ++counters_.leases_expired;
        any = true;
      }
      if (options_.max_job_seconds > 0 && job->Wall() > options_.max_job_seconds) over_time.push_back(job);
    }
    for (Job* job : over_time) Fail(*job, "wall-time limit reached");
    if (any || !over_time.empty()) changed_.notify_all();
    if (!over_time.empty()) {
      const uint64_t last = log_.last_ticket();
      lock.unlock();
      WaitDurableOrDie(last);
      lock.lock();
    }
  }
}

void JobManager::ForgetLease(uint64_t lease_id) {
  lease_owner_job_.erase(lease_id);
  auto holder = lease_worker_.find(lease_id);
  if (holder == lease_worker_.end()) return;
  auto w = workers_.find(holder->second);
  if (w != workers_.end() && w->second.held > 0) --w->second.held;
  lease_worker_.erase(holder);
}

}  // namespace cuik
