#include "client/job_client.h"

#include <thread>

#include "proto/convert.h"
#include "proto/solution_run.h"

namespace cuik {

std::string DescribeStatus(const grpc::Status& s, const std::string& target) {
  switch (s.error_code()) {
    case grpc::StatusCode::UNAVAILABLE:
      return "cannot reach the coordinator at " + target + " (" + s.error_message() + ")";
    case grpc::StatusCode::UNIMPLEMENTED:
      return "the server at " + target + " does not speak cuik.v1 (version mismatch?): " + s.error_message();
    case grpc::StatusCode::UNAUTHENTICATED:
    case grpc::StatusCode::PERMISSION_DENIED:
      return "not allowed: " + s.error_message() + " (set CUIK_TOKEN or --token)";
    default:
      return s.error_message();
  }
}

JobClient::JobClient(std::shared_ptr<grpc::Channel> channel, std::string token)
    : channel_(std::move(channel)), stub_(v1::JobService::NewStub(channel_)), token_(std::move(token)) {}

void JobClient::Authorize(grpc::ClientContext& ctx) const {
  if (!token_.empty()) ctx.AddMetadata("authorization", "Bearer " + token_);
}

namespace {

template <typename Call>
void Unary(Call call, const std::string& what) {
  const grpc::Status s = call();
  if (!s.ok()) throw ClientError(s.error_code(), DescribeStatus(s, what));
}

// For reads, which are safe to repeat: retries while the coordinator is unreachable (restarting
// on its store, say), for up to retry_seconds. call(ctx) makes one attempt with a fresh context.
template <typename Call>
void IdempotentUnary(Call call, double retry_seconds, const std::string& what) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(retry_seconds);
  while (true) {
    const grpc::Status s = call();
    if (s.ok()) return;
    if (s.error_code() != grpc::StatusCode::UNAVAILABLE || std::chrono::steady_clock::now() > give_up)
      throw ClientError(s.error_code(), DescribeStatus(s, what));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

}  // namespace

v1::JobInfo JobClient::Submit(const ProblemTexts& texts, uint64_t seed, int priority) {
  v1::SubmitJobRequest req;
  req.set_kind(v1::JOB_KIND_SOLVE);
  *req.mutable_problem() = ToProto(texts, seed);
  req.set_priority(priority);
  return Submit(req);
}

v1::JobInfo JobClient::SubmitAtlas(const ProblemTexts& texts, uint64_t seed, int priority, const v1::AtlasSpec& spec) {
  v1::SubmitJobRequest req;
  req.set_kind(v1::JOB_KIND_ATLAS);
  *req.mutable_problem() = ToProto(texts, seed);
  req.set_priority(priority);
  *req.mutable_atlas() = spec;
  return Submit(req);
}

v1::JobInfo JobClient::Submit(const v1::SubmitJobRequest& req) {
  v1::SubmitJobResponse resp;
  grpc::ClientContext ctx;
  Authorize(ctx);
  ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  Unary([&] { return stub_->SubmitJob(&ctx, req, &resp); }, "coordinator");
  return resp.job();
}

WatchedJob JobClient::Watch(const std::string& job_id, const std::function<void(const v1::JobStatistics&)>& on_progress,
                            const std::function<void(const SolutionBox&)>& on_solution, double reconnect_seconds,
                            uint64_t from_solution) {
  WatchedJob out;
  const uint64_t skipped = from_solution;
  auto failing_since = std::chrono::steady_clock::now();
  bool failing = false;
  while (true) {
    grpc::ClientContext ctx;
    Authorize(ctx);
    v1::WatchJobRequest req;
    req.set_job_id(job_id);
    req.set_from_solution(skipped + out.solutions.size());
    req.set_batch_solutions(batch_solutions_);
    req.set_packed_solutions(packed_solutions_);
    auto reader = stub_->WatchJob(&ctx, req);
    v1::JobEvent event;
    bool finished = false;
    // Keeps a solution unless we already have it (a re-attached stream may repeat the last).
    auto keep = [&](uint64_t sequence, SolutionBox&& s) {
      if (sequence != skipped + out.solutions.size()) return;
      if (on_solution) on_solution(s);
      out.solutions.push_back(std::move(s));
    };
    auto take = [&](const v1::Solution& solution) {
      SolutionBox s;
      FromProto(solution, &s);
      keep(solution.sequence(), std::move(s));
    };
    while (reader->Read(&event)) {
      failing = false;
      if (event.has_solution()) {
        take(event.solution());
      } else if (event.has_solutions()) {
        const v1::SolutionBatch& batch = event.solutions();
        for (const v1::Solution& solution : batch.solutions()) take(solution);
        if (batch.packed_count() > 0) {
          std::vector<SolutionBox> packed;
          try {
            packed = SolutionRun::Decode(batch.packed(), batch.packed_count());
          } catch (const std::runtime_error& e) {
            throw ClientError(grpc::StatusCode::DATA_LOSS, std::string("coordinator sent a malformed batch: ") + e.what());
          }
          for (size_t i = 0; i < packed.size(); ++i) keep(batch.first_sequence() + i, std::move(packed[i]));
        }
      } else if (event.has_progress()) {
        if (on_progress) on_progress(event.progress());
      } else if (event.has_finished()) {
        out.final_info = event.finished();
        finished = true;
      }
    }
    const grpc::Status s = reader->Finish();
    if (finished) return out;
    if (!s.ok() && s.error_code() != grpc::StatusCode::UNAVAILABLE && s.error_code() != grpc::StatusCode::CANCELLED &&
        s.error_code() != grpc::StatusCode::UNKNOWN)
      throw ClientError(s.error_code(), DescribeStatus(s, "coordinator"));
    // The stream broke (coordinator restarting, network): re-attach from the solutions we have.
    if (!failing) {
      failing = true;
      failing_since = std::chrono::steady_clock::now();
    } else if (std::chrono::steady_clock::now() - failing_since > std::chrono::duration<double>(reconnect_seconds)) {
      throw ClientError(s.error_code(), DescribeStatus(s, "coordinator"));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

v1::JobInfo JobClient::Get(const std::string& job_id, bool include_problem, bool include_result) {
  v1::GetJobRequest req;
  req.set_job_id(job_id);
  req.set_include_problem(include_problem);
  req.set_include_result(include_result);
  v1::JobInfo resp;
  IdempotentUnary([&] {
    grpc::ClientContext ctx;
    Authorize(ctx);
    return stub_->GetJob(&ctx, req, &resp);
  }, read_retry_seconds_, "coordinator");
  return resp;
}

v1::ListJobsResponse JobClient::List(bool include_finished) {
  v1::ListJobsRequest req;
  req.set_include_finished(include_finished);
  v1::ListJobsResponse resp;
  IdempotentUnary([&] {
    grpc::ClientContext ctx;
    Authorize(ctx);
    return stub_->ListJobs(&ctx, req, &resp);
  }, read_retry_seconds_, "coordinator");
  return resp;
}

void JobClient::Delete(const std::string& job_id) {
  v1::DeleteJobRequest req;
  req.set_job_id(job_id);
  v1::DeleteJobResponse resp;
  grpc::ClientContext ctx;
  Authorize(ctx);
  Unary([&] { return stub_->DeleteJob(&ctx, req, &resp); }, "coordinator");
}

v1::JobInfo JobClient::Cancel(const std::string& job_id) {
  v1::CancelJobRequest req;
  req.set_job_id(job_id);
  v1::JobInfo resp;
  grpc::ClientContext ctx;
  Authorize(ctx);
  Unary([&] { return stub_->CancelJob(&ctx, req, &resp); }, "coordinator");
  return resp;
}

}  // namespace cuik
