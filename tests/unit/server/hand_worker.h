// A worker's side driven by hand for atlas and planning jobs: leases from a JobManager, runs each
// task with the real worker code and problem cache (fetching by hash from the manager), and
// completes the results in reverse order, so tests see out-of-order completions.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "server/job_manager.h"
#include "worker/atlas_expansions.h"
#include "worker/plan_attempts.h"
#include "worker/problem_cache.h"

namespace cuik::testing {

class HandWorker {
 public:
  /// manager must outlive the worker.
  explicit HandWorker(JobManager& manager)
      : manager_(manager),
        problems_([&manager](const std::string& h) { return manager.ProblemByHash(h); },
                  [&manager](const std::string& h) { return manager.WorldFileByHash(h); }) {}
  /// Runs one leased task (chart expansions or a planning attempt).
  v1::TaskResult Run(const v1::Task& task) {
    v1::TaskResult r;
    r.set_lease_id(task.lease_id());
    r.set_job_id(task.job_id());
    const auto problem = problems_.Get(task.problem_hash());
    if (task.has_attempt())
      RunPlanAttempt(task, *problem, manifolds_, &r);
    else
      RunExpansions(task, *problem, manifolds_, &r);
    return r;
  }
  /// Completes one result; true when the manager accepted it.
  bool Complete(const v1::TaskResult& r) {
    google::protobuf::RepeatedPtrField<v1::TaskResult> one;
    *one.Add() = r;
    return manager_.Complete("hand", one)[0];
  }
  /// Leases up to n tasks at a time and completes them in reverse order until the job ends.
  void Finish(const std::string& job, uint32_t n) {
    for (int i = 0; i < 100000 && manager_.Get(job, false).state() < v1::JOB_STATE_SUCCEEDED; ++i) {
      std::vector<v1::TaskResult> results;
      for (const v1::Task& t : manager_.Lease("hand", n, 0)) results.push_back(Run(t));
      for (auto it = results.rbegin(); it != results.rend(); ++it) EXPECT_TRUE(Complete(*it));
    }
  }
  /// The problem cache, for its fetch counters.
  const ProblemCache& problems() const { return problems_; }

 private:
  JobManager& manager_;
  ProblemCache problems_;
  ManifoldCache manifolds_;
};

}  // namespace cuik::testing
