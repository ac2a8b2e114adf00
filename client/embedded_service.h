// The coordinator and a worker running inside this process, connected by an in-process gRPC
// channel: the default path of `cuik solve`, so that a laptop run and a cluster run are one code
// path.
#pragma once

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <memory>
#include <thread>

#include "server/auth.h"
#include "server/job_manager.h"
#include "server/services.h"
#include "worker/worker.h"

namespace cuik {

/// An in-process coordinator (in-memory job store) plus one worker with `threads` threads.
class EmbeddedService {
 public:
  /// Starts everything.
  explicit EmbeddedService(int threads, ManagerOptions options = {});
  /// Drains the worker and shuts the server down.
  ~EmbeddedService();
  /// A channel to the coordinator's services.
  std::shared_ptr<grpc::Channel> channel() const { return channel_; }

 private:
  Authenticator auth_;
  std::unique_ptr<JobManager> manager_;
  std::unique_ptr<JobServiceImpl> jobs_;
  std::unique_ptr<WorkServiceImpl> work_;
  std::unique_ptr<grpc::Server> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<Worker> worker_;
  std::atomic<bool> stop_{false};
  std::thread worker_thread_;
};

}  // namespace cuik
