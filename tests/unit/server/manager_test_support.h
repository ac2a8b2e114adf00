// What the JobManager tests share: example problems and requests, the local reference run, a
// hand-driven worker (Lease -> ExploreSubtree -> Complete) and a reader of the event feed.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "client/problem_loader.h"
#include "proto/convert.h"
#include "proto/solution_run.h"
#include "server/job_manager.h"
#include "solve/local_driver.h"
#include "solve/subtree.h"

namespace cuik::test {

using Code = ServiceError::Code;

inline ProblemTexts ExampleTexts(const std::string& name) {
  std::string base;
  return ReadProblemTexts({std::string(CUIK_SOURCE_DIR) + "/examples/" + name + ".cuik", "", {}},
                          &base);
}

inline v1::SubmitJobRequest Request(const ProblemTexts& texts, uint64_t seed = 1,
                                    int priority = 0) {
  v1::SubmitJobRequest req;
  req.set_kind(v1::JOB_KIND_SOLVE);
  *req.mutable_problem() = ToProto(texts, seed);
  req.set_priority(priority);
  return req;
}

inline v1::SubmitJobRequest Request(const std::string& cuik_text,
                                    const std::string& param_text = "") {
  return Request(
      ProblemTexts{"bad.cuik", cuik_text, param_text.empty() ? "" : "bad.param", param_text, {}});
}

// The code and message of the ServiceError body throws (fails the test when it throws none).
inline std::pair<Code, std::string> ErrorOf(const std::function<void()>& body) {
  try {
    body();
  } catch (const ServiceError& e) {
    return {e.code(), e.what()};
  }
  ADD_FAILURE() << "no ServiceError";
  return {Code::kFailedPrecondition, ""};
}

// The canonical solution boxes of a local run of an example (computed once per example).
inline const std::vector<SolutionBox>& LocalSolutions(const std::string& name, uint64_t seed = 1,
                                                      SolveStatistics* statistics = nullptr) {
  static std::map<std::pair<std::string, uint64_t>, SolveResult> cache;
  auto it = cache.find({name, seed});
  if (it == cache.end()) {
    const ReadyProblem ready = ReadyFromTexts(ExampleTexts(name));
    LocalDriverOptions options;
    options.seed = seed;
    options.criterion = CriterionOf(ready);
    it = cache
             .emplace(std::make_pair(name, seed),
                      SolveLocally(ready.prepared.system, ready.params, options))
             .first;
  }
  if (statistics) *statistics = it->second.statistics;
  return it->second.solutions;
}

inline void ExpectSameBoxes(std::vector<SolutionBox> got, const std::vector<SolutionBox>& want,
                            const ReadyProblem& ready) {
  SortCanonically(got, ready.prepared.system.search, CriterionOf(ready));
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].path, want[i].path) << i;
    EXPECT_EQ(got[i].box, want[i].box) << i;
    EXPECT_EQ(got[i].verified, want[i].verified) << i;
  }
}

// Plays the worker's part: explores leased tasks with one BranchAndPruneStep per problem. Like
// cuik-worker it sends the solutions packed when the task allows it; with messages, as Solution
// messages (a worker that predates packed results).
class HandWorker {
 public:
  explicit HandWorker(JobManager& manager, bool messages = false)
      : manager_(manager), messages_(messages) {}

  /// The result a worker would send for task.
  v1::TaskResult Explore(const v1::Task& task) {
    Entry& e = entries_[task.problem_hash()];
    if (!e.step) {
      const v1::Problem problem = manager_.ProblemByHash(task.problem_hash());
      e.ready = std::make_unique<ReadyProblem>(ReadyFromTexts(TextsFromProto(problem)));
      e.step = std::make_unique<BranchAndPruneStep>(e.ready->prepared.system, e.ready->params,
                                                    problem.seed());
    }
    SearchNode root;
    EXPECT_TRUE(FromProto(task.root(), &root));
    SubtreeBudget budget;
    budget.max_boxes = task.budget_boxes();
    budget.max_seconds = task.budget_ms() / 1000.0;
    const SubtreeResult r = ExploreSubtree(*e.step, std::move(root), budget);
    v1::TaskResult result;
    result.set_lease_id(task.lease_id());
    result.set_job_id(task.job_id());
    if (task.packed_solutions() && !messages_) {
      result.set_packed_solutions(SolutionRun(r.solutions).data());
      result.set_packed_count(static_cast<uint32_t>(r.solutions.size()));
    } else {
      for (const SolutionBox& s : r.solutions) *result.add_solutions() = ToProto(s, 0);
    }
    for (const SearchNode& n : r.unfinished) *result.add_unfinished() = ToProto(n);
    *result.mutable_counters() = ToProto(r.counters);
    return result;
  }

  /// Completes results in one call; how many were accepted.
  int Complete(const std::vector<v1::TaskResult>& results) {
    google::protobuf::RepeatedPtrField<v1::TaskResult> batch(results.begin(), results.end());
    const std::vector<bool> accepted = manager_.Complete("hand", batch);
    EXPECT_EQ(accepted.size(), results.size());
    return static_cast<int>(std::count(accepted.begin(), accepted.end(), true));
  }

  /// Leases up to max_tasks, explores and completes them; the number of tasks leased.
  int Round(uint32_t max_tasks = 2) {
    std::vector<v1::TaskResult> results;
    for (const v1::Task& t : manager_.Lease("hand", max_tasks, 20)) results.push_back(Explore(t));
    Complete(results);
    return static_cast<int>(results.size());
  }

  /// Runs rounds until the job is over (late completions after a slow round are fine: the
  /// boxes come back).
  void Finish(const std::string& job_id) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(40);
    while (manager_.Get(job_id, false).state() < v1::JOB_STATE_SUCCEEDED) {
      ASSERT_LT(std::chrono::steady_clock::now(), give_up) << "job did not finish";
      Round();
    }
  }

 private:
  struct Entry {
    std::unique_ptr<ReadyProblem> ready;
    std::unique_ptr<BranchAndPruneStep> step;
  };
  JobManager& manager_;
  bool messages_;
  std::map<std::string, Entry> entries_;
};

// Every event of a finished job from solution `from` on, checking the feed's shape.
// With batch, the feed is read as `solutions` batches (WatchJobRequest.batch_solutions); with
// packed too, as packed batches only (WatchJobRequest.packed_solutions).
inline std::vector<SolutionBox> FeedSolutions(JobManager& manager, const std::string& id,
                                              uint64_t from = 0, v1::JobInfo* finished = nullptr,
                                              bool batch = false, bool packed = false) {
  WatchCursor cursor;
  cursor.next_solution = from;
  cursor.batch_solutions = batch;
  cursor.packed_solutions = packed;
  std::vector<v1::JobEvent> events;
  while (!cursor.finished_sent) manager.NextEvents(id, cursor, 0.05, &events);
  std::vector<SolutionBox> out;
  EXPECT_TRUE(events.front().has_accepted());
  EXPECT_TRUE(events.back().has_finished());
  auto take = [&](const v1::Solution& solution) {
    EXPECT_EQ(solution.sequence(), from + out.size());
    SolutionBox s;
    EXPECT_TRUE(FromProto(solution, &s));
    out.push_back(std::move(s));
  };
  for (const v1::JobEvent& e : events) {
    EXPECT_FALSE(batch ? e.has_solution() : e.has_solutions());
    if (e.has_solution()) take(e.solution());
    if (!e.has_solutions()) continue;
    const v1::SolutionBatch& b = e.solutions();
    EXPECT_EQ(packed, b.packed_count() > 0);
    EXPECT_EQ(packed, b.solutions_size() == 0);
    for (const v1::Solution& solution : b.solutions()) take(solution);
    if (!packed) continue;
    EXPECT_EQ(b.first_sequence(), from + out.size());
    for (SolutionBox& s : SolutionRun::Decode(b.packed(), b.packed_count())) out.push_back(std::move(s));
  }
  if (finished) *finished = events.back().finished();
  return out;
}

// A finished job's feed against the local run of the same example and seed: the same solution
// boxes, and every box processed once (the same count). Returns the job's final info.
inline v1::JobInfo ExpectLocalResult(JobManager& manager, const std::string& id, const std::string& example,
                                     uint64_t seed = 1) {
  v1::JobInfo done;
  const std::vector<SolutionBox> got = FeedSolutions(manager, id, 0, &done);
  SolveStatistics local;
  ExpectSameBoxes(got, LocalSolutions(example, seed, &local), ReadyFromTexts(ExampleTexts(example)));
  EXPECT_EQ(done.statistics().boxes_processed(), local.boxes_processed);  // no box twice
  return done;
}

// A store directory of its own and short leases for every test.
class ManagerFixture : public ::testing::Test {
 protected:
  ManagerFixture() {
    std::string pattern = (std::filesystem::temp_directory_path() / "cuik_manager_XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
    options_.data_dir = dir_;
    options_.lease_seconds = 0.3;
    options_.task_boxes = 64;
    options_.task_ms = 50;
  }
  ~ManagerFixture() override { std::filesystem::remove_all(dir_); }

  std::string dir_;
  ManagerOptions options_;
};

}  // namespace cuik::test
