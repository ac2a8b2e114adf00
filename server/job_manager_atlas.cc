// JobManager's atlas jobs: submission, restart, leasing chart expansions and applying their
// results. The AtlasJob holds the atlas. The store keeps, as the job's records, the AtlasSpec
// (record 0, kind 'S'), each applied round ('R', a TaskResult of its outcomes in round order) and,
// once the atlas is complete, its text ('A'). A restarted coordinator replays the rounds of an
// unfinished job and continues with the same atlas; a finished job only serves its text.
#include <spdlog/spdlog.h>

#include "atlas/atlas_format.h"
#include "diag/diagnostic.h"
#include "proto/convert.h"
#include "server/job_manager.h"
#include "server/managed_job.h"

namespace cuik {
namespace {

using Code = ServiceError::Code;

double UnixSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::vector<v1::ExpansionOutcome> Outcomes(const v1::TaskResult& round) {
  return {round.expansions().begin(), round.expansions().end()};
}

// A record is its kind's letter followed by its data.
constexpr char kSpecRecord = 'S', kRoundRecord = 'R', kAtlasRecord = 'A';
std::string Record(char kind, const std::string& data) { return kind + data; }

}  // namespace

v1::JobInfo JobManager::SubmitAtlas(const v1::SubmitJobRequest& request, const std::string& owner) {
  std::unique_ptr<Job> job = NewPreparedJob(request, owner, v1::JOB_KIND_ATLAS);
  job->atlas_spec = request.atlas();
  const v1::AtlasSpec& spec = job->atlas_spec;
  if (spec.batch() > 4096) throw ServiceError(Code::kInvalidArgument, "atlas batch above 4096");
  try {
    job->atlas = std::make_unique<AtlasJob>(*job->ready, std::vector<double>(spec.start().begin(), spec.start().end()),
                                            spec.batch(), spec.dimension(), job->problem.seed(),
                                            job->CollisionFilter());
  } catch (const std::invalid_argument& e) {
    throw ServiceError(Code::kInvalidArgument, std::string("atlas: ") + e.what());
  } catch (const InputError& e) {  // matrix factors the manifold cannot evaluate
    throw ServiceError(Code::kInvalidArgument, std::string("atlas: ") + e.what());
  }
  return AdmitRecordedJob(std::move(job), Record(kSpecRecord, spec.SerializeAsString()));
}

std::unique_ptr<JobManager::Job> JobManager::NewPreparedJob(const v1::SubmitJobRequest& request,
                                                            const std::string& owner, v1::JobKind kind) {
  auto job = std::make_unique<Job>();
  job->kind = kind;
  job->problem = request.problem();
  job->owner = owner;
  job->priority = request.priority();
  try {
    job->ready = std::make_unique<ReadyProblem>(ReadyFromTexts(TextsFromProto(job->problem)));
  } catch (const InputError& e) {
    throw ServiceError(Code::kInvalidArgument, e.what());
  }
  if (job->ready->prepared.inconsistent)
    throw ServiceError(Code::kInvalidArgument, "no solution: " + job->ready->prepared.inconsistency);
  AttachWorld(*job);
  return job;
}

v1::Task& JobManager::GrantLease(Job& job, const std::string& worker, uint64_t lease_id, std::vector<v1::Task>* tasks) {
  if (job.state == v1::JOB_STATE_QUEUED) job.state = v1::JOB_STATE_RUNNING;
  lease_owner_job_[lease_id] = job.id;
  lease_worker_[lease_id] = worker;
  WorkerStats& w = workers_[worker];
  ++w.held;
  ++w.tasks_leased;
  w.last_seen = LeaseClock::now();
  ++counters_.tasks_leased;
  v1::Task& t = tasks->emplace_back();
  t.set_lease_id(lease_id);
  t.set_job_id(job.id);
  t.set_problem_hash(job.hash);
  t.set_lease_seconds(options_.lease_seconds);
  return t;
}

v1::JobInfo JobManager::AdmitRecordedJob(std::unique_ptr<Job> job, const std::string& first_record) {
  job->submitted = UnixSeconds();
  job->hash = ProblemHash(job->problem);
  std::unique_lock lock(mutex_);
  if (active_jobs_locked() + submitting_ >= options_.max_jobs)
    throw ServiceError(Code::kResourceExhausted, "too many unfinished jobs on this coordinator");
  job->id = NewJobId();
  StoredJob row{job->id, job->kind, job->state, job->owner, job->priority, job->problem.SerializeAsString(),
                job->submitted, "", InfoOf(*job, false).statistics().SerializeAsString()};
  // Accepted once its row is durable (see Submit).
  const uint64_t created = log_.Append([row = std::move(row), first_record, files = job->world_files](JobStore& store) {
    store.CreateJob(row, first_record);
    if (!files.empty()) store.PutFiles(row.id, files);
  });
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
  Job& ref = *job;
  problem_by_hash_[job->hash] = job->id;
  jobs_[job->id] = std::move(job);
  unfinished_[ref.id] = &ref;
  ++counters_.jobs_submitted;
  FinishIfDone(ref);
  changed_.notify_all();
  spdlog::info("{} job {} submitted by '{}' ({} variables)", v1::JobKind_Name(ref.kind), ref.id, ref.owner,
               ref.ready->prepared.system.variables.size());
  v1::JobInfo info = InfoOf(ref, false);
  const uint64_t last = log_.last_ticket();
  lock.unlock();
  WaitDurableOrDie(last);
  return info;
}

void JobManager::RestoreAtlas(Job& job, const std::vector<std::string>& records) {
  try {
    if (records.empty() || records[0].empty() || records[0][0] != kSpecRecord ||
        !job.atlas_spec.ParseFromString(records[0].substr(1)))
      throw std::runtime_error("no AtlasSpec record");
    if (job.Done()) {  // serve the stored text; there is nothing left to compute
      for (const std::string& r : records)
        if (!r.empty() && r[0] == kAtlasRecord) job.atlas_text = r.substr(1);
      return;
    }
    const v1::AtlasSpec& spec = job.atlas_spec;
    job.atlas = std::make_unique<AtlasJob>(*job.ready, std::vector<double>(spec.start().begin(), spec.start().end()),
                                           spec.batch(), spec.dimension(), job.problem.seed(), job.CollisionFilter());
    for (size_t i = 1; i < records.size(); ++i) {
      if (records[i].empty() || records[i][0] != kRoundRecord) continue;  // a final text not yet followed by the state
      v1::TaskResult round;
      if (!round.ParseFromString(records[i].substr(1)))
        throw std::runtime_error("round record " + std::to_string(i) + " unreadable");
      job.atlas->ReplayRound(Outcomes(round));
    }
    if (job.state == v1::JOB_STATE_QUEUED && job.atlas->rounds() > 0) job.state = v1::JOB_STATE_RUNNING;
  } catch (const std::exception& e) {
    job.atlas.reset();
    job.state = v1::JOB_STATE_FAILED;
    job.message = std::string("cannot restore the atlas: ") + e.what();
  }
}

void JobManager::StoreFinalAtlas(Job& job) {
  AppendOrDie([id = job.id, seq = job.atlas->rounds() + 1,
               text = Record(kAtlasRecord, atlas::AtlasText(job.atlas->atlas(), job.atlas->VariableNames())),
               stats = InfoOf(job, false).statistics().SerializeAsString()](JobStore& store) {
    store.AppendRecord(id, seq, text, stats);
  });
}

bool JobManager::LeaseAtlasLocked(Job& job, const std::string& worker, uint64_t lease_id,
                                  LeaseClock::time_point deadline, std::vector<v1::Task>* tasks) {
  std::optional<AtlasLease> lease = job.atlas->LeaseNext(lease_id, worker, deadline);
  if (!lease) {
    FinishIfDone(job);  // starting a round may have found the atlas complete
    return false;
  }
  v1::Task& t = GrantLease(job, worker, lease_id, tasks);
  job.atlas->DescribeTask(*lease, &t);
  return true;
}

bool JobManager::CompleteAtlasLocked(Job& job, const std::string& worker, const v1::TaskResult& result) {
  WorkerStats& w = workers_[worker];
  w.last_seen = LeaseClock::now();
  switch (job.atlas->Complete(result.lease_id(), result.expansions())) {
    case AtlasJob::Completion::kDropped:
      ++counters_.duplicates;
      ++w.tasks_rejected;
      return false;
    case AtlasJob::Completion::kMalformed:
      spdlog::warn("worker {} sent a malformed atlas result for lease {}; ignored (the lease will expire)", worker,
                   result.lease_id());
      return false;
    case AtlasJob::Completion::kAccepted:
      break;
    case AtlasJob::Completion::kRoundApplied: {
      v1::TaskResult round;
      for (const v1::ExpansionOutcome& o : job.atlas->last_round()) *round.add_expansions() = o;
      const std::string stats = InfoOf(job, false).statistics().SerializeAsString();
      AppendOrDie([id = job.id, seq = job.atlas->rounds(), data = Record(kRoundRecord, round.SerializeAsString()),
                   stats](JobStore& store) {
        store.AppendRecord(id, seq, data, stats);
      });
      break;
    }
  }
  ForgetLease(result.lease_id());
  ++counters_.tasks_completed;
  ++w.tasks_completed;
  return true;
}

void JobManager::AtlasInfo(const Job& job, v1::JobInfo* info) const {
  info->set_variables(static_cast<int>(job.ready->prepared.system.variables.size()));
  *info->mutable_atlas() = job.atlas_spec;
  if (!job.atlas) {  // restored finished job: the counters stored with its final state
    *info->mutable_statistics() = job.stored_statistics;
    return;
  }
  const AtlasJob& a = *job.atlas;
  v1::JobStatistics* st = info->mutable_statistics();
  st->set_charts(a.atlas().size());
  st->set_open_charts(a.atlas().CountOpen());
  st->set_frontier_charts(a.atlas().CountFrontier());
  st->set_singular_charts(a.atlas().CountSingular());
  st->set_expansions(a.stats().expansions);
  st->set_rounds(a.rounds());
  st->set_leased_boxes(a.leased());
  st->set_leases_expired(a.leases_expired());
  st->set_duplicate_completions(a.duplicate_completions());
  st->set_wall_seconds(job.Done() ? job.wall_offset : job.Wall());
}

}  // namespace cuik
