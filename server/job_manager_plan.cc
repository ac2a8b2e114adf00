// JobManager's planning jobs: submission, restart, leasing attempts and recording their outcomes.
// The store keeps the PlanSpec as the job's record 0 (kind 'P') and each attempt's outcome as a
// further record ('O'); a restarted coordinator re-records the outcomes and leases the rest.
#include <spdlog/spdlog.h>

#include "diag/diagnostic.h"
#include "proto/convert.h"
#include "server/job_manager.h"
#include "server/managed_job.h"

namespace cuik {
namespace {

using Code = ServiceError::Code;

constexpr char kSpecRecord = 'P', kOutcomeRecord = 'O';

}  // namespace

v1::JobInfo JobManager::SubmitPlan(const v1::SubmitJobRequest& request, const std::string& owner) {
  std::unique_ptr<Job> job = NewPreparedJob(request, owner, v1::JOB_KIND_PLAN);
  job->plan_spec = request.plan();
  try {
    job->plan = std::make_unique<PlanJob>(*job->ready, job->plan_spec, job->problem.seed(), job->CollisionFilter());
  } catch (const std::invalid_argument& e) {
    throw ServiceError(Code::kInvalidArgument, std::string("plan: ") + e.what());
  } catch (const InputError& e) {  // matrix factors the manifold cannot evaluate
    throw ServiceError(Code::kInvalidArgument, std::string("plan: ") + e.what());
  }
  const std::string record = kSpecRecord + job->plan_spec.SerializeAsString();
  return AdmitRecordedJob(std::move(job), record);
}

void JobManager::RestorePlan(Job& job, const std::vector<std::string>& records) {
  try {
    if (records.empty() || records[0].empty() || records[0][0] != kSpecRecord ||
        !job.plan_spec.ParseFromString(records[0].substr(1)))
      throw std::runtime_error("no PlanSpec record");
    job.plan = std::make_unique<PlanJob>(*job.ready, job.plan_spec, job.problem.seed(), job.CollisionFilter());
    for (size_t i = 1; i < records.size(); ++i) {
      v1::PlanOutcome outcome;
      if (records[i].empty() || records[i][0] != kOutcomeRecord || !outcome.ParseFromString(records[i].substr(1)))
        throw std::runtime_error("outcome record " + std::to_string(i) + " unreadable");
      job.plan->Restore(outcome);
    }
    if (job.state == v1::JOB_STATE_QUEUED && job.plan->done() > 0) job.state = v1::JOB_STATE_RUNNING;
  } catch (const std::exception& e) {
    job.plan.reset();
    job.state = v1::JOB_STATE_FAILED;
    job.message = std::string("cannot restore the planning job: ") + e.what();
  }
}

bool JobManager::LeasePlanLocked(Job& job, const std::string& worker, uint64_t lease_id,
                                 LeaseClock::time_point deadline, std::vector<v1::Task>* tasks) {
  if (!job.plan->LeaseNext(lease_id, deadline)) return false;
  v1::Task& t = GrantLease(job, worker, lease_id, tasks);
  job.plan->DescribeTask(lease_id, &t);
  return true;
}

bool JobManager::CompletePlanLocked(Job& job, const std::string& worker, const v1::TaskResult& result) {
  WorkerStats& w = workers_[worker];
  w.last_seen = LeaseClock::now();
  const size_t done_before = job.plan->done();
  switch (job.plan->Complete(result.lease_id(), result)) {
    case PlanJob::Completion::kDropped:
      ++counters_.duplicates;
      ++w.tasks_rejected;
      return false;
    case PlanJob::Completion::kMalformed:
      spdlog::warn("worker {} sent a malformed planning result for lease {}; ignored (the lease will expire)", worker,
                   result.lease_id());
      return false;
    case PlanJob::Completion::kAccepted:
      break;
  }
  if (job.plan->done() > done_before) {
    const std::string stats = InfoOf(job, false).statistics().SerializeAsString();
    // As PlanJob keeps it: the tree and atlas only while it is the result attempt. (A better seed
    // arriving later does not rewrite this record; Restore drops them again.)
    const v1::PlanOutcome& outcome = *job.plan->Outcome(result.plan().seed());
    AppendOrDie([id = job.id, seq = job.plan->done(), data = kOutcomeRecord + outcome.SerializeAsString(),
                 stats](JobStore& store) { store.AppendRecord(id, seq, data, stats); });
  }
  ForgetLease(result.lease_id());
  ++counters_.tasks_completed;
  ++w.tasks_completed;
  return true;
}

void JobManager::PlanInfo(const Job& job, v1::JobInfo* info) const {
  info->set_variables(static_cast<int>(job.ready->prepared.system.variables.size()));
  *info->mutable_plan() = job.plan_spec;
  if (!job.plan) return;
  v1::JobStatistics* st = info->mutable_statistics();
  st->set_attempts_done(job.plan->done());
  st->set_attempts_solved(job.plan->solved());
  st->set_leased_boxes(job.plan->leased());
  st->set_leases_expired(job.plan->leases_expired());
  st->set_duplicate_completions(job.plan->duplicate_completions());
  st->set_wall_seconds(job.Done() ? job.wall_offset : job.Wall());
}

}  // namespace cuik
