// All jobs of a coordinator: submission and validation, fair leasing of tasks to workers, applying
// completions durably, lease expiry, cancellation, and the event feed watchers read. Thread-safe;
// the gRPC handlers are thin wrappers around these calls.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cuik/v1/jobs.pb.h"
#include "cuik/v1/work.pb.h"
#include "problem/problem_texts.h"
#include "server/commit_log.h"
#include "server/job_search.h"
#include "server/job_store.h"

namespace cuik {

/// An error a request caused, with the gRPC status it maps to.
class ServiceError : public std::runtime_error {
 public:
  /// Mirrors the grpc::StatusCode values used by the services.
  enum class Code { kInvalidArgument = 3, kNotFound = 5, kPermissionDenied = 7, kResourceExhausted = 8,
                    kFailedPrecondition = 9 };
  ServiceError(Code code, const std::string& message) : std::runtime_error(message), code_(code) {}
  /// The status code.
  Code code() const { return code_; }

 private:
  Code code_;
};

/// Coordinator settings.
struct ManagerOptions {
  std::string data_dir;               ///< job store directory ("" = in memory, embedded mode)
  double lease_seconds = 10;          ///< a lease not completed or extended in this time expires
  uint32_t task_boxes = 512;          ///< boxes per task
  uint32_t task_ms = 100;             ///< milliseconds per task
  uint64_t max_problem_bytes = 16u << 20;   ///< larger problems are refused
  uint64_t max_pending_boxes = 20'000'000;  ///< per job; beyond it the job fails
  double max_job_seconds = 0;         ///< per job wall time (0 = unlimited)
  int max_jobs = 10000;               ///< unfinished jobs at once
  double max_complete_rate = 500;     ///< CompleteTasks calls/s the pool should stay under (0: no hint)
};

/// Where a watcher is in a job's event feed.
struct WatchCursor {
  uint64_t next_solution = 0;        ///< first solution sequence not yet sent
  bool accepted_sent = false;        ///< the `accepted` event went out
  bool finished_sent = false;        ///< the `finished` event went out (stream over)
  bool batch_solutions = false;      ///< send `solutions` batches instead of single `solution`s
  bool packed_solutions = false;     ///< with batch_solutions: batches in SolutionBatch.packed form
  std::chrono::steady_clock::time_point last_progress{};  ///< when the last `progress` went out
};

/// Per-coordinator counters (for metrics).
struct ManagerCounters {
  uint64_t tasks_leased = 0;        ///< leases granted
  uint64_t tasks_completed = 0;     ///< completions applied
  uint64_t complete_calls = 0;      ///< Complete() calls (CompleteTasks RPCs)
  uint64_t duplicates = 0;          ///< completions dropped
  uint64_t leases_expired = 0;      ///< leases returned to frontiers
  uint64_t store_commits = 0;       ///< store transactions (each commits a group of writes)
  uint64_t store_writes = 0;        ///< store writes committed (a completion call is one)
  uint64_t jobs_submitted = 0;      ///< accepted submissions
};

/// Owns every job and the store.
class JobManager {
 public:
  /// Opens the store and restores every unfinished job; starts the expiry thread.
  explicit JobManager(ManagerOptions options);
  /// Stops the expiry thread and wakes every waiter.
  ~JobManager();

  /// Validates (parses and prepares) and queues a job; throws ServiceError.
  v1::JobInfo Submit(const v1::SubmitJobRequest& request, const std::string& owner);
  /// A job's info (with include_result, an atlas job's atlas text); throws kNotFound.
  v1::JobInfo Get(const std::string& id, bool include_problem, bool include_result = false);
  /// All jobs (unfinished ones, and finished ones when asked).
  std::vector<v1::JobInfo> List(bool include_finished);
  /// Cancels a job; caller must own it unless admin. Throws kNotFound / kPermissionDenied.
  v1::JobInfo Cancel(const std::string& id, const std::string& caller, bool admin);
  /// Deletes a finished job and its results.
  void Delete(const std::string& id, const std::string& caller, bool admin);

  /// Up to max_tasks leases, fairly across jobs; waits up to wait_ms for work when there is none.
  /// threads: the worker's exploring threads (0: unknown, as last reported or 1).
  std::vector<v1::Task> Lease(const std::string& worker, uint32_t max_tasks, uint32_t wait_ms,
                              uint32_t threads = 0);
  /// Applies results and returns, per result, whether it was accepted, once they are durable
  /// (concurrent calls share one store transaction). With lease_tasks > 0, also leases up to that
  /// many new tasks into *leased, without waiting for work.
  std::vector<bool> Complete(const std::string& worker, const google::protobuf::RepeatedPtrField<v1::TaskResult>& results,
                             uint32_t lease_tasks = 0, std::vector<v1::Task>* leased = nullptr,
                             uint32_t threads = 0);
  /// The linger (ms) to ask of workers so that the active ones (seen in the last 10 s) together
  /// call CompleteTasks at most max_complete_rate times a second; 0 while they are few.
  uint32_t LingerHintMs();
  /// Extends leases; returns those the worker should abandon.
  std::vector<uint64_t> Heartbeat(const std::string& worker, const std::vector<uint64_t>& leases,
                                  uint32_t threads = 0, uint32_t busy_threads = 0);
  /// The problem behind a content hash; throws kNotFound.
  v1::Problem ProblemByHash(const std::string& hash);
  /// The bytes of a file of a job's world (WorldGeometry) by SHA-256; throws kNotFound.
  std::string WorldFileByHash(const std::string& sha256);

  /// Appends the events due for cursor to out, waiting up to timeout_s for something new. With
  /// cursor.batch_solutions, solutions that arrive within a short coalescing window (20 ms) after
  /// the first join its batch: one message and one wake-up for many commits.
  /// Throws kNotFound for an unknown job.
  void NextEvents(const std::string& id, WatchCursor& cursor, double timeout_s, std::vector<v1::JobEvent>* out);
  /// Wakes all waiters and makes them return (server shutdown).
  void Shutdown();

  /// Counters of every worker seen since start-up.
  std::vector<v1::WorkerInfo> Workers();
  /// Coordinator-wide counters.
  ManagerCounters counters();
  /// Jobs not finished.
  int active_jobs();

 private:
  struct Job;

  Job& FindJob(const std::string& id);
  // Appends a store write that must not fail: a failure aborts (the store is the truth a restart
  // resumes from, so memory must not run ahead of a store that cannot follow).
  uint64_t AppendOrDie(CommitLog::Write write);
  // Waits (without mutex_) until the writes up to ticket are durable; aborts when they cannot be.
  void WaitDurableOrDie(uint64_t ticket);
  void LeaseLocked(const std::string& worker, uint32_t max_tasks, std::vector<v1::Task>* tasks);
  // Records that worker called now, with threads exploring threads (0: keep what is known).
  void SeenLocked(const std::string& worker, uint32_t threads);
  // Threads of the workers other than `except`, seen lately, that hold fewer leases than they
  // have threads: those waiting (or about to wait) for a box. In *live (when given): all threads
  // of the workers seen lately, `except` included.
  uint32_t HungryThreadsLocked(const std::string& except, uint32_t* live = nullptr) const;
  // Solutions of a job that are durable (the only ones watchers see).
  size_t VisibleSolutions(Job& job, uint64_t durable_ticket);
  // Completing solve tasks (job_manager_complete.cc): one result checked and applied, its store
  // write queued in batch (false: refused); then, after the batch's write (ticket), which
  // solutions of the touched jobs become visible when.
  bool CompleteSearchLocked(Job* job, const std::string& worker, const v1::TaskResult& result,
                            std::vector<StoredCompletion>* batch);
  void NoteSolutionTicketsLocked(const std::vector<Job*>& touched, uint64_t ticket);
  void ForgetLease(uint64_t lease_id);
  int active_jobs_locked() const;
  v1::JobInfo InfoOf(const Job& job, bool include_problem) const;
  void RestoreJobs();
  // Atlas jobs (job_manager_atlas.cc).
  v1::JobInfo SubmitAtlas(const v1::SubmitJobRequest& request, const std::string& owner);
  void RestoreAtlas(Job& job, const std::vector<std::string>& records);
  bool LeaseAtlasLocked(Job& job, const std::string& worker, uint64_t lease_id, LeaseClock::time_point deadline,
                        std::vector<v1::Task>* tasks);
  bool CompleteAtlasLocked(Job& job, const std::string& worker, const v1::TaskResult& result);
  void AtlasInfo(const Job& job, v1::JobInfo* info) const;
  // Stores the complete atlas's text, before the job's final state.
  void StoreFinalAtlas(Job& job);
  // Planning jobs (job_manager_plan.cc).
  v1::JobInfo SubmitPlan(const v1::SubmitJobRequest& request, const std::string& owner);
  void RestorePlan(Job& job, const std::vector<std::string>& records);
  bool LeasePlanLocked(Job& job, const std::string& worker, uint64_t lease_id, LeaseClock::time_point deadline,
                       std::vector<v1::Task>* tasks);
  bool CompletePlanLocked(Job& job, const std::string& worker, const v1::TaskResult& result);
  void PlanInfo(const Job& job, v1::JobInfo* info) const;
  // Queues a job whose row is being created by created (a log ticket): waits for it, then makes
  // the job visible. Shared by the job kinds whose state is a sequence of records.
  v1::JobInfo AdmitRecordedJob(std::unique_ptr<Job> job, const std::string& first_record);
  // World geometry (job_manager_world.cc). A submitted job's world: checks the files, builds
  // the collision test, keeps the bytes in job.world_files and strips them from job.problem;
  // throws kInvalidArgument. No-op without a world.
  void AttachWorld(Job& job);
  // A restored job's world from its stored files; throws std::exception.
  void RestoreWorld(Job& job, const std::map<std::string, std::string>& files);
  // A job of kind for request, its problem parsed and prepared; throws kInvalidArgument.
  std::unique_ptr<Job> NewPreparedJob(const v1::SubmitJobRequest& request, const std::string& owner, v1::JobKind kind);
  // Records a new lease of job for worker and appends its task (ids and lease time set).
  v1::Task& GrantLease(Job& job, const std::string& worker, uint64_t lease_id, std::vector<v1::Task>* tasks);
  void ExpiryLoop();
  void FinishIfDone(Job& job);
  // Stops a job's search (leases and pending boxes dropped) and marks it failed.
  void Fail(Job& job, const std::string& message);
  void SetState(Job& job, v1::JobState state, const std::string& message);
  Job* PickJobForLease();
  std::string NewJobId();

  ManagerOptions options_;
  std::mutex mutex_;
  std::condition_variable changed_;     // any job changed, work appeared, or results became durable
  // A job reached a final state, or shutdown: ends watchers' coalescing windows early. Apart
  // from changed_ because that one fires per completion, and a window woken by each would cost a
  // wake-up per commit (the 2 ms sleep steps it replaced cost about 5% of the coordinator's CPU
  // on a solution-dense job).
  std::condition_variable finished_;
  JobStore store_;
  // Every store write goes through the log, appended under mutex_ in the order memory changed.
  CommitLog log_;
  std::map<std::string, std::unique_ptr<Job>> jobs_;
  std::map<std::string, Job*> unfinished_;  // jobs not Done(), in id order (leasing, expiry)
  std::condition_variable expiry_wake_;     // wakes the expiry thread at shutdown
  std::map<std::string, std::string> problem_by_hash_;  // hash -> job id holding it
  std::map<uint64_t, std::string> lease_owner_job_;     // lease id -> job id
  std::map<uint64_t, std::string> lease_worker_;        // lease id -> worker holding it
  // Per-worker counters, for `cuik jobs --stats` and the metrics.
  struct WorkerStats {
    uint64_t tasks_leased = 0, tasks_completed = 0, tasks_rejected = 0, leases_expired = 0, boxes = 0;
    uint32_t threads = 0, busy_threads = 0;
    uint32_t held = 0;  // leases it holds now (granted, not yet completed, expired or dropped)
    LeaseClock::time_point first_seen = LeaseClock::now(), last_seen = LeaseClock::now();
  };
  std::map<std::string, WorkerStats> workers_;
  struct LingerHint {  // LingerHintMs's last answer
    LeaseClock::time_point computed{};
    size_t workers_seen = 0;
    uint32_t ms = 0;
  } linger_hint_;
  uint64_t next_lease_id_ = 1;
  int submitting_ = 0;  // submissions waiting for their job row to be durable
  ManagerCounters counters_;
  bool shutting_down_ = false;
  std::thread expiry_thread_;
};

/// Content hash of a problem's texts (hex SHA-256), the key workers cache problems by.
std::string ProblemHash(const v1::Problem& problem);

}  // namespace cuik
