#include "client/embedded_service.h"

namespace cuik {

EmbeddedService::EmbeddedService(int threads, ManagerOptions options) {
  options.data_dir.clear();  // in memory: nothing to resume after the process ends
  manager_ = std::make_unique<JobManager>(options);
  jobs_ = std::make_unique<JobServiceImpl>(*manager_, auth_);
  work_ = std::make_unique<WorkServiceImpl>(*manager_, auth_);
  grpc::ServerBuilder builder;
  builder.RegisterService(jobs_.get());
  builder.RegisterService(work_.get());
  builder.SetMaxReceiveMessageSize(256 << 20);
  server_ = builder.BuildAndStart();
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(256 << 20);
  channel_ = server_->InProcessChannel(args);
  WorkerOptions w;
  w.worker_id = "embedded";
  w.threads = threads;
  w.lease_wait_ms = 200;
  worker_ = std::make_unique<Worker>(channel_, w);
  worker_thread_ = std::thread([this] { worker_->Run(stop_); });
}

EmbeddedService::~EmbeddedService() {
  stop_ = true;
  manager_->Shutdown();  // wakes long-polling leases
  if (worker_thread_.joinable()) worker_thread_.join();
  server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
}

}  // namespace cuik
