// A simulated worker for the scale part of service_bench: the real worker's pipeline
// (worker/task_pipeline.h: prefetch, batched completions that lease in the same call, the
// coordinator's linger requests) around one exploring thread whose "work" is a sleep, so that many
// of them fit in one process and the coordinator's cost is what is measured.
#pragma once

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cuik/v1/work.grpc.pb.h"
#include "worker/task_pipeline.h"

namespace cuik::bench {

/// Counters shared by all simulated workers of a run.
struct SimCounters {
  std::atomic<uint64_t> completed{0};  ///< accepted completions
  std::atomic<uint64_t> calls{0};      ///< CompleteTasks calls
  std::atomic<uint64_t> empty{0};      ///< LeaseTasks calls that granted nothing
  std::atomic<uint32_t> linger_ms{0};  ///< the coordinator's last linger request
};

/// One simulated worker: three threads (explore, send, lease) until Stop().
class PipelinedSimWorker {
 public:
  using ResultOf = std::function<v1::TaskResult(const v1::Task&)>;

  /// counters must outlive the worker.
  PipelinedSimWorker(std::shared_ptr<grpc::Channel> channel, std::string id, double task_ms,
                     ResultOf result_of, SimCounters& counters)
      : stub_(v1::WorkService::NewStub(channel)),
        id_(std::move(id)),
        task_ms_(task_ms),
        result_of_(std::move(result_of)),
        counters_(counters),
        pipeline_(PipelineOptions{.threads = 1}) {
    threads_.emplace_back([this] { Explore(); });
    threads_.emplace_back([this] { Send(); });
    threads_.emplace_back([this] { Lease(); });
  }
  ~PipelinedSimWorker() { Stop(); }

  /// Drains (queued tasks go back unstarted) and joins the threads.
  void Stop() {
    pipeline_.Stop();
    for (std::thread& t : threads_)
      if (t.joinable()) t.join();
  }

 private:
  void Explore() {
    while (std::optional<StartedTask> s = pipeline_.Next()) {
      const auto t0 = std::chrono::steady_clock::now();
      if (task_ms_ > 0)
        std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(task_ms_));
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      pipeline_.Finished(s->task.lease_id(), result_of_(s->task), std::max(seconds, 1e-6));
    }
  }

  void Send() {
    std::vector<v1::TaskResult> batch;
    while (pipeline_.TakeResults(&batch)) {
      const auto t0 = std::chrono::steady_clock::now();
      const uint32_t want = pipeline_.Reserve();
      v1::CompleteTasksRequest req;
      req.set_worker_id(id_);
      for (v1::TaskResult& r : batch) *req.add_results() = std::move(r);
      req.set_lease_tasks(want);
      grpc::ClientContext ctx;
      v1::CompleteTasksResponse resp;
      const bool ok = stub_->CompleteTasks(&ctx, req, &resp).ok();
      ++counters_.calls;
      for (bool accepted : resp.accepted()) counters_.completed += accepted;
      counters_.linger_ms = resp.linger_ms();
      pipeline_.Delivered(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          resp.linger_ms() / 1000.0);
      pipeline_.Received(want, ok ? std::vector<v1::Task>(resp.tasks().begin(), resp.tasks().end())
                                  : std::vector<v1::Task>{});
    }
  }

  void Lease() {
    while (pipeline_.WaitToLease()) {
      const uint32_t want = pipeline_.Reserve();
      if (want == 0) continue;
      v1::LeaseTasksRequest req;
      req.set_worker_id(id_);
      req.set_max_tasks(want);
      req.set_wait_ms(100);
      grpc::ClientContext ctx;
      v1::LeaseTasksResponse resp;
      const bool ok = stub_->LeaseTasks(&ctx, req, &resp).ok();
      if (ok && resp.tasks_size() == 0) ++counters_.empty;
      pipeline_.Received(want, ok ? std::vector<v1::Task>(resp.tasks().begin(), resp.tasks().end())
                                  : std::vector<v1::Task>{});
    }
  }

  std::unique_ptr<v1::WorkService::Stub> stub_;
  std::string id_;
  double task_ms_;
  ResultOf result_of_;
  SimCounters& counters_;
  TaskPipeline pipeline_;
  std::vector<std::thread> threads_;
};

}  // namespace cuik::bench
