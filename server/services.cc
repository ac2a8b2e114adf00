#include "server/services.h"

#include <spdlog/spdlog.h>

namespace cuik {
namespace {

// Runs body, mapping ServiceError to its status and anything else to INTERNAL.
template <typename Body>
grpc::Status Guarded(const char* rpc, Body body) {
  try {
    body();
    return grpc::Status::OK;
  } catch (const ServiceError& e) {
    return grpc::Status(static_cast<grpc::StatusCode>(e.code()), e.what());
  } catch (const std::exception& e) {
    spdlog::error("{}: internal error: {}", rpc, e.what());
    return grpc::Status(grpc::StatusCode::INTERNAL, std::string(rpc) + ": internal error: " + e.what());
  }
}

bool IsAdmin(const Caller& c) { return c.role == Role::kAdmin; }

}  // namespace

grpc::Status JobServiceImpl::SubmitJob(grpc::ServerContext* ctx, const v1::SubmitJobRequest* req,
                                       v1::SubmitJobResponse* resp) {
  Caller caller;
  grpc::Status denied;
  if (!auth_.Check(ctx, Role::kClient, &caller, &denied)) return denied;
  return Guarded("SubmitJob", [&] { *resp->mutable_job() = manager_.Submit(*req, caller.subject); });
}

grpc::Status JobServiceImpl::WatchJob(grpc::ServerContext* ctx, const v1::WatchJobRequest* req,
                                      grpc::ServerWriter<v1::JobEvent>* writer) {
  Caller caller;
  grpc::Status denied;
  if (!auth_.Check(ctx, Role::kClient, &caller, &denied)) return denied;
  const double period = req->progress_period() > 0 ? std::max(0.05, req->progress_period()) : 0.5;
  return Guarded("WatchJob", [&] {
    WatchCursor cursor;
    cursor.next_solution = req->from_solution();
    cursor.batch_solutions = req->batch_solutions();
    cursor.packed_solutions = req->batch_solutions() && req->packed_solutions();
    std::vector<v1::JobEvent> events;
    while (!cursor.finished_sent && !ctx->IsCancelled()) {
      events.clear();
      manager_.NextEvents(req->job_id(), cursor, period, &events);
      // Plain writes: with buffer hints, a sync writer can block on a full flow-control window
      // while the unflushed events never reach the client (seen: the smoke test hung).
      for (const v1::JobEvent& e : events)
        if (!writer->Write(e)) return;  // the client went away; it can re-attach
      if (events.empty()) return;       // shutting down
    }
  });
}

grpc::Status JobServiceImpl::GetJob(grpc::ServerContext* ctx, const v1::GetJobRequest* req, v1::JobInfo* resp) {
  Caller caller;
  grpc::Status denied;
  if (!auth_.Check(ctx, Role::kClient, &caller, &denied)) return denied;
  return Guarded("GetJob", [&] { *resp = manager_.Get(req->job_id(), req->include_problem(), req->include_result()); });
}

grpc::Status JobServiceImpl::ListJobs(grpc::ServerContext* ctx, const v1::ListJobsRequest* req,
                                      v1::ListJobsResponse* resp) {
  Caller caller;
  grpc::Status denied;
  if (!auth_.Check(ctx, Role::kClient, &caller, &denied)) return denied;
  return Guarded("ListJobs", [&] {
    for (v1::JobInfo& j : manager_.List(req->include_finished())) *resp->add_jobs() = std::move(j);
    for (v1::WorkerInfo& w : manager_.Workers()) *resp->add_workers() = std::move(w);
  });
}

grpc::Status JobServiceImpl::CancelJob(grpc::ServerContext* ctx, const v1::CancelJobRequest* req, v1::JobInfo* resp) {
  Caller caller;
  grpc::Status denied;
  if (!auth_.Check(ctx, Role::kClient, &caller, &denied)) return denied;
  return Guarded("CancelJob", [&] { *resp = manager_.Cancel(req->job_id(), caller.subject, IsAdmin(caller)); });
}

grpc::Status JobServiceImpl::DeleteJob(grpc::ServerContext* ctx, const v1::DeleteJobRequest* req,
                                       v1::DeleteJobResponse*) {
  Caller caller;
  grpc::Status denied;
  if (!auth_.Check(ctx, Role::kClient, &caller, &denied)) return denied;
  return Guarded("DeleteJob", [&] { manager_.Delete(req->job_id(), caller.subject, IsAdmin(caller)); });
}

grpc::Status WorkServiceImpl::LeaseTasks(grpc::ServerContext* ctx, const v1::LeaseTasksRequest* req,
                                         v1::LeaseTasksResponse* resp) {
  Caller caller;
  grpc::Status denied;
  if (!auth_.Check(ctx, Role::kWorker, &caller, &denied)) return denied;
  const uint32_t max_tasks = std::min<uint32_t>(std::max<uint32_t>(req->max_tasks(), 1), 256);
  const uint32_t wait_ms = std::min<uint32_t>(req->wait_ms(), 30000);
  return Guarded("LeaseTasks", [&] {
    for (v1::Task& t : manager_.Lease(req->worker_id(), max_tasks, wait_ms, req->threads())) *resp->add_tasks() = std::move(t);
  });
}

grpc::Status WorkServiceImpl::CompleteTasks(grpc::ServerContext* ctx, const v1::CompleteTasksRequest* req,
                                            v1::CompleteTasksResponse* resp) {
  Caller caller;
  grpc::Status denied;
  if (!auth_.Check(ctx, Role::kWorker, &caller, &denied)) return denied;
  return Guarded("CompleteTasks", [&] {
    std::vector<v1::Task> tasks;
    const uint32_t more = std::min<uint32_t>(req->lease_tasks(), 256);
    for (bool ok : manager_.Complete(req->worker_id(), req->results(), more, &tasks, req->threads())) resp->add_accepted(ok);
    for (v1::Task& t : tasks) *resp->add_tasks() = std::move(t);
    resp->set_linger_ms(manager_.LingerHintMs());
  });
}

grpc::Status WorkServiceImpl::Heartbeat(grpc::ServerContext* ctx, const v1::HeartbeatRequest* req,
                                        v1::HeartbeatResponse* resp) {
  Caller caller;
  grpc::Status denied;
  if (!auth_.Check(ctx, Role::kWorker, &caller, &denied)) return denied;
  return Guarded("Heartbeat", [&] {
    std::vector<uint64_t> leases(req->lease_ids().begin(), req->lease_ids().end());
    for (uint64_t id : manager_.Heartbeat(req->worker_id(), leases, req->threads(), req->busy_threads()))
      resp->add_cancelled_lease_ids(id);
  });
}

grpc::Status WorkServiceImpl::GetProblem(grpc::ServerContext* ctx, const v1::GetProblemRequest* req,
                                         v1::GetProblemResponse* resp) {
  Caller caller;
  grpc::Status denied;
  if (!auth_.Check(ctx, Role::kWorker, &caller, &denied)) return denied;
  return Guarded("GetProblem", [&] { *resp->mutable_problem() = manager_.ProblemByHash(req->problem_hash()); });
}

grpc::Status WorkServiceImpl::GetWorldFile(grpc::ServerContext* ctx, const v1::GetWorldFileRequest* req,
                                           v1::GetWorldFileResponse* resp) {
  Caller caller;
  grpc::Status denied;
  if (!auth_.Check(ctx, Role::kWorker, &caller, &denied)) return denied;
  return Guarded("GetWorldFile", [&] { resp->set_content(manager_.WorldFileByHash(req->sha256())); });
}

}  // namespace cuik
