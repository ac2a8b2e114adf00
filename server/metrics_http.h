// A minimal HTTP endpoint serving Prometheus text metrics (GET /metrics) on an optional port.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <thread>

namespace cuik {

/// Serves `render()` at /metrics from a background thread until destroyed.
class MetricsHttpServer {
 public:
  /// Binds host:port (throws std::runtime_error when it cannot).
  MetricsHttpServer(const std::string& host_port, std::function<std::string()> render);
  ~MetricsHttpServer();
  /// The bound port (useful with port 0).
  int port() const { return port_; }

 private:
  void Serve();

  std::function<std::string()> render_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace cuik
