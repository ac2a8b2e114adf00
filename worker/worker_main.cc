// `cuik-worker`: pulls tasks from a coordinator and explores them on all cores. Stateless: start
// and stop as many as you like during a job. SIGTERM drains: running tasks return their
// unfinished boxes at once.
#include <grpcpp/grpcpp.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>
#include <thread>

#include "diag/diagnostic.h"
#include "io/file_text.h"
#include "worker/worker.h"

namespace {
std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Cuik worker: explores branch-and-prune tasks leased from a cuik-coordinator"};
  std::string coordinator = "127.0.0.1:7070", tls_ca, tls_cert, tls_key, log_level = "info";
  cuik::WorkerOptions options;
  options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  char host[256] = "worker";
  gethostname(host, sizeof host - 1);
  options.worker_id = std::string(host) + "-" + std::to_string(getpid());
  app.set_config("--config", "", "Read options from a file of `key = value` lines (keys: the long flags)");
  app.allow_config_extras(CLI::config_extras_mode::error);  // a misspelt key must not pass silently
  app.add_option("--coordinator", coordinator, "Coordinator address host:port")->envname("CUIK_COORDINATOR")->capture_default_str();
  app.add_option("-j,--threads", options.threads, "Tasks run at once (default: all cores)")->envname("CUIK_WORKER_THREADS")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--prefetch", options.prefetch,
                 "Tasks leased ahead of the threads (-1: adaptive, enough to cover two round trips)")
      ->envname("CUIK_WORKER_PREFETCH")->check(CLI::Range(-1, 256))->capture_default_str();
  app.add_option("--max-prefetch", options.max_prefetch, "Cap of the adaptive prefetch")
      ->envname("CUIK_WORKER_MAX_PREFETCH")->check(CLI::Range(1, 256))->capture_default_str();
  app.add_option("--max-batch", options.max_batch, "Most results per CompleteTasks call")
      ->envname("CUIK_WORKER_MAX_BATCH")->check(CLI::Range(1, 1024))->capture_default_str();
  app.add_option("--batch-linger-ms", options.batch_linger_ms,
                 "Longest wait of a result for others to share its CompleteTasks call (while every thread has a "
                 "task queued)")
      ->envname("CUIK_WORKER_BATCH_LINGER_MS")->check(CLI::Range(0.0, 1000.0))->capture_default_str();
  app.add_option("--id", options.worker_id, "Worker name in logs and metrics")->envname("CUIK_WORKER_ID")->capture_default_str();
  app.add_option("--token", options.token, "Worker bearer token")->envname("CUIK_TOKEN");
  app.add_option("--tls-ca", tls_ca, "CA certificate (PEM) of the coordinator; enables TLS")->envname("CUIK_TLS_CA");
  app.add_option("--tls-cert", tls_cert, "Client certificate (PEM) for mutual TLS")->envname("CUIK_TLS_CERT");
  app.add_option("--tls-key", tls_key, "Client key (PEM) for mutual TLS")->envname("CUIK_TLS_KEY");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->envname("CUIK_LOG_LEVEL")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::from_str(log_level));
  try {
    std::shared_ptr<grpc::ChannelCredentials> creds = grpc::InsecureChannelCredentials();
    if (!tls_ca.empty()) {
      grpc::SslCredentialsOptions ssl;
      ssl.pem_root_certs = cuik::ReadTextFile(tls_ca, 1 << 20);
      if (!tls_cert.empty()) ssl.pem_cert_chain = cuik::ReadTextFile(tls_cert, 1 << 20);
      if (!tls_key.empty()) ssl.pem_private_key = cuik::ReadTextFile(tls_key, 1 << 20);
      creds = grpc::SslCredentials(ssl);
    }
    grpc::ChannelArguments args;
    args.SetMaxReceiveMessageSize(256 << 20);
    cuik::Worker worker(grpc::CreateCustomChannel(coordinator, creds, args), options);
    std::signal(SIGTERM, OnSignal);
    std::signal(SIGINT, OnSignal);
    spdlog::info("cuik-worker {} with {} threads, coordinator {}", options.worker_id, options.threads, coordinator);
    worker.Run(g_stop);
    const cuik::WorkerCounters& c = worker.counters();
    spdlog::info(
        "cuik-worker {} drained: {} tasks ({} returned unstarted), {} boxes, {} CompleteTasks and {} LeaseTasks calls, "
        "explored for {:.3f} s",
        options.worker_id, c.tasks.load(), c.returned.load(), c.boxes.load(), c.complete_calls.load(),
        c.lease_calls.load(), c.explore_us.load() / 1e6);
  } catch (const cuik::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
