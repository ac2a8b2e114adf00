// The gRPC services of the coordinator: thin handlers that authenticate, call JobManager and
// translate its ServiceErrors into statuses.
#pragma once

#include "cuik/v1/jobs.grpc.pb.h"
#include "cuik/v1/work.grpc.pb.h"
#include "server/auth.h"
#include "server/job_manager.h"

namespace cuik {

/// cuik.v1.JobService for clients.
class JobServiceImpl final : public v1::JobService::Service {
 public:
  /// Both must outlive the service.
  JobServiceImpl(JobManager& manager, const Authenticator& auth) : manager_(manager), auth_(auth) {}

  grpc::Status SubmitJob(grpc::ServerContext* ctx, const v1::SubmitJobRequest* req, v1::SubmitJobResponse* resp) override;
  grpc::Status WatchJob(grpc::ServerContext* ctx, const v1::WatchJobRequest* req,
                        grpc::ServerWriter<v1::JobEvent>* writer) override;
  grpc::Status GetJob(grpc::ServerContext* ctx, const v1::GetJobRequest* req, v1::JobInfo* resp) override;
  grpc::Status ListJobs(grpc::ServerContext* ctx, const v1::ListJobsRequest* req, v1::ListJobsResponse* resp) override;
  grpc::Status CancelJob(grpc::ServerContext* ctx, const v1::CancelJobRequest* req, v1::JobInfo* resp) override;
  grpc::Status DeleteJob(grpc::ServerContext* ctx, const v1::DeleteJobRequest* req, v1::DeleteJobResponse* resp) override;

 private:
  JobManager& manager_;
  const Authenticator& auth_;
};

/// cuik.v1.WorkService for workers.
class WorkServiceImpl final : public v1::WorkService::Service {
 public:
  /// Both must outlive the service.
  WorkServiceImpl(JobManager& manager, const Authenticator& auth) : manager_(manager), auth_(auth) {}

  grpc::Status LeaseTasks(grpc::ServerContext* ctx, const v1::LeaseTasksRequest* req, v1::LeaseTasksResponse* resp) override;
  grpc::Status CompleteTasks(grpc::ServerContext* ctx, const v1::CompleteTasksRequest* req,
                             v1::CompleteTasksResponse* resp) override;
  grpc::Status Heartbeat(grpc::ServerContext* ctx, const v1::HeartbeatRequest* req, v1::HeartbeatResponse* resp) override;
  grpc::Status GetProblem(grpc::ServerContext* ctx, const v1::GetProblemRequest* req, v1::GetProblemResponse* resp) override;
  grpc::Status GetWorldFile(grpc::ServerContext* ctx, const v1::GetWorldFileRequest* req,
                            v1::GetWorldFileResponse* resp) override;

 private:
  JobManager& manager_;
  const Authenticator& auth_;
};

}  // namespace cuik
