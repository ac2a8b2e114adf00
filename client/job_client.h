// A thin client of cuik.v1.JobService: submit a problem, watch its events (re-attaching after a
// dropped stream without losing or repeating solutions), fetch results.
#pragma once

#include <grpcpp/grpcpp.h>

#include <functional>
#include <memory>
#include <string>

#include "cuik/v1/jobs.grpc.pb.h"
#include "problem/problem_texts.h"
#include "solve/solve_result.h"

namespace cuik {

/// A failed call, with a message for the user (unreachable server, unknown job, rejected
/// problem with its file:line:column, version mismatch).
class ClientError : public std::runtime_error {
 public:
  ClientError(grpc::StatusCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  /// The gRPC status code behind it.
  grpc::StatusCode code() const { return code_; }

 private:
  grpc::StatusCode code_;
};

/// What a watch collected.
struct WatchedJob {
  v1::JobInfo final_info;              ///< the `finished` event
  std::vector<SolutionBox> solutions;  ///< in commit order
};

/// Client of one coordinator.
class JobClient {
 public:
  /// How long a watch rides out an unreachable coordinator by default (a restart on its store).
  static constexpr double kReconnectSeconds = 60;
  /// token: bearer token ("" for an open coordinator).
  JobClient(std::shared_ptr<grpc::Channel> channel, std::string token);
  /// Submits; throws ClientError.
  v1::JobInfo Submit(const ProblemTexts& texts, uint64_t seed, int priority);
  /// Submits any job; throws ClientError.
  v1::JobInfo Submit(const v1::SubmitJobRequest& request);
  /// Submits an atlas job; throws ClientError.
  v1::JobInfo SubmitAtlas(const ProblemTexts& texts, uint64_t seed, int priority, const v1::AtlasSpec& spec);
  /// Watches until the job finishes; on_progress gets periodic statistics and on_solution every
  /// solution. Re-attaches (up to reconnect_seconds of failures) when the stream breaks. With
  /// from_solution = k the first k solutions are not fetched (the caller already has them).
  WatchedJob Watch(const std::string& job_id, const std::function<void(const v1::JobStatistics&)>& on_progress,
                   const std::function<void(const SolutionBox&)>& on_solution,
                   double reconnect_seconds = kReconnectSeconds,
                   uint64_t from_solution = 0);
  /// The job, optionally with its problem texts and (atlas jobs) its atlas. Get and List retry
  /// while the coordinator is unreachable, for up to read_retry_seconds.
  v1::JobInfo Get(const std::string& job_id, bool include_problem, bool include_result = false);
  /// All jobs, and the workers the coordinator has seen.
  v1::ListJobsResponse List(bool include_finished);
  /// Removes a finished job and its results from the coordinator.
  void Delete(const std::string& job_id);
  /// Cancels.
  v1::JobInfo Cancel(const std::string& job_id);
  /// Whether Watch asks for solutions in batches (default true; false gives one event each, as
  /// clients before batch_solutions did: kept for comparisons).
  void set_batch_solutions(bool batch) { batch_solutions_ = batch; }
  /// Whether batches are asked for packed (SolutionBatch.packed; default true; false gives
  /// Solution messages, as clients before packed_solutions got).
  void set_packed_solutions(bool packed) { packed_solutions_ = packed; }
  /// How long Get and List keep retrying an unreachable coordinator (default 0: one attempt, as
  /// an interactive command should fail fast; commands that watch a job and then fetch its
  /// result set the same window as the watch).
  void set_read_retry_seconds(double seconds) { read_retry_seconds_ = seconds; }

 private:
  void Authorize(grpc::ClientContext& ctx) const;

  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::JobService::Stub> stub_;
  std::string token_;
  bool batch_solutions_ = true;
  bool packed_solutions_ = true;
  double read_retry_seconds_ = 0;
};

/// A user-facing message for a failed call to target.
std::string DescribeStatus(const grpc::Status& status, const std::string& target);

}  // namespace cuik
