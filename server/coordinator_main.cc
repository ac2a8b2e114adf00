// `cuik-coordinator`: holds every job's search tree, leases tasks to workers, stores results.
#include <absl/synchronization/mutex.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/spdlog.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <thread>

#include "diag/diagnostic.h"
#include "io/file_text.h"
#include "server/auth.h"
#include "server/job_manager.h"
#include "server/metrics_http.h"
#include "server/services.h"

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

std::string RenderMetrics(cuik::JobManager& manager) {
  const cuik::ManagerCounters c = manager.counters();
  std::string out;
  auto metric = [&](const char* name, const char* help, const char* type, double value) {
    out += fmt::format("# HELP {} {}\n# TYPE {} {}\n{} {}\n", name, help, name, type, name, value);
  };
  metric("cuik_tasks_leased_total", "Task leases granted.", "counter", c.tasks_leased);
  metric("cuik_tasks_completed_total", "Task completions applied.", "counter", c.tasks_completed);
  metric("cuik_complete_calls_total", "CompleteTasks calls (a call carries a batch of results).", "counter",
         c.complete_calls);
  metric("cuik_duplicate_completions_total", "Late or duplicate completions dropped.", "counter", c.duplicates);
  metric("cuik_leases_expired_total", "Leases returned to a frontier after their deadline.", "counter", c.leases_expired);
  metric("cuik_store_commits_total", "Job-store transactions (each commits a group of writes).", "counter", c.store_commits);
  metric("cuik_store_writes_total", "Job-store writes committed (a completion call is one).", "counter", c.store_writes);
  metric("cuik_jobs_submitted_total", "Jobs accepted.", "counter", c.jobs_submitted);
  metric("cuik_jobs_active", "Jobs not finished.", "gauge", manager.active_jobs());
  out += "# HELP cuik_job_boxes_processed Boxes processed per job.\n# TYPE cuik_job_boxes_processed gauge\n";
  std::string pending = "# HELP cuik_job_pending_boxes Queue depth per job.\n# TYPE cuik_job_pending_boxes gauge\n";
  std::string rate = "# HELP cuik_job_boxes_per_second Throughput per job.\n# TYPE cuik_job_boxes_per_second gauge\n";
  for (const auto& j : manager.List(false)) {
    const auto& st = j.statistics();
    out += fmt::format("cuik_job_boxes_processed{{job=\"{}\"}} {}\n", j.job_id(), st.boxes_processed());
    pending += fmt::format("cuik_job_pending_boxes{{job=\"{}\"}} {}\n", j.job_id(), st.pending_boxes());
    rate += fmt::format("cuik_job_boxes_per_second{{job=\"{}\"}} {}\n", j.job_id(),
                        st.wall_seconds() > 0 ? st.boxes_processed() / st.wall_seconds() : 0.0);
  }
  std::string workers = "# HELP cuik_worker_boxes_processed Boxes processed per worker.\n# TYPE cuik_worker_boxes_processed counter\n";
  std::string expired = "# HELP cuik_worker_leases_expired Leases of a worker that timed out.\n# TYPE cuik_worker_leases_expired counter\n";
  std::string wrate = "# HELP cuik_worker_boxes_per_second Throughput per worker.\n# TYPE cuik_worker_boxes_per_second gauge\n";
  for (const auto& w : manager.Workers()) {
    workers += fmt::format("cuik_worker_boxes_processed{{worker=\"{}\"}} {}\n", w.worker_id(), w.boxes_processed());
    expired += fmt::format("cuik_worker_leases_expired{{worker=\"{}\"}} {}\n", w.worker_id(), w.leases_expired());
    wrate += fmt::format("cuik_worker_boxes_per_second{{worker=\"{}\"}} {}\n", w.worker_id(), w.boxes_per_second());
  }
  return out + pending + rate + workers + expired + wrate;
}

// Holds an exclusive lock on DIR/coordinator.lock for the life of the process: a second
// coordinator on the same store would lease the same boxes twice and interleave its writes.
// Returns false (with the reason in *why) when another process holds it.
bool LockDataDir(const std::string& dir, std::string* why) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = (std::filesystem::path(dir) / "coordinator.lock").string();
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    *why = "cannot open " + path + ": " + std::strerror(errno);
    return false;
  }
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    *why = errno == EWOULDBLOCK ? "job store " + dir + " is in use by another cuik-coordinator (" + path + " is locked)"
                                : "cannot lock " + path + ": " + std::strerror(errno);
    close(fd);
    return false;
  }
  const std::string pid = std::to_string(getpid()) + "\n";
  if (ftruncate(fd, 0) == 0) {
    [[maybe_unused]] const ssize_t written = write(fd, pid.data(), pid.size());  // for operators only
  }
  return true;  // fd stays open (and locked) until exit
}

constexpr int kMaxIdlePollers = 256;

// Per-call costs that buy nothing here: absl's mutex deadlock detection (on in Debian's build; it
// keeps a lock graph, about 2% of the coordinator's CPU under load) and channelz call counters
// (atomic updates on every call; no channelz service is registered to read them).
void ConfigureForThroughput(grpc::ServerBuilder& builder) {
  absl::SetMutexDeadlockDetectionMode(absl::OnDeadlockCycle::kIgnore);
  builder.AddChannelArgument(GRPC_ARG_ENABLE_CHANNELZ, 0);
  // Lease requests wait (long-poll) in their handler thread. With the default of at most two idle
  // pollers, every wait makes the server start a thread and every return makes one exit: with
  // 64 workers that churn (clone, stack mapping, arena teardown) cost more than the handlers.
  // Idle pollers sleep on the queue, so keeping more of them is cheap.
  builder.SetSyncServerOption(grpc::ServerBuilder::SyncServerOption::MAX_POLLERS, kMaxIdlePollers);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Cuik coordinator: holds job search trees, leases tasks to cuik-worker processes"};
  std::string listen = "127.0.0.1:7070", data_dir = "cuik-data", tokens_file, tls_cert, tls_key, tls_client_ca,
              metrics_listen, health_listen, port_file, log_level = "info";
  cuik::ManagerOptions options;
  app.set_config("--config", "", "Read options from a file of `key = value` lines (keys: the long flags)");
  app.allow_config_extras(CLI::config_extras_mode::error);  // a misspelt key must not pass silently
  app.add_option("--listen", listen, "Address to serve gRPC on")->envname("CUIK_LISTEN")->capture_default_str();
  app.add_option("--data", data_dir, "Job store directory (SQLite, WAL); empty: in memory, lost on exit")->envname("CUIK_DATA")->capture_default_str();
  app.add_option("--tokens", tokens_file, "Token file: lines 'client|worker|admin SUBJECT TOKEN' (default: open)")
      ->envname("CUIK_TOKENS");
  app.add_option("--tls-cert", tls_cert, "Server certificate (PEM); enables TLS")->envname("CUIK_TLS_CERT");
  app.add_option("--tls-key", tls_key, "Server private key (PEM)")->envname("CUIK_TLS_KEY");
  app.add_option("--tls-client-ca", tls_client_ca, "Require client certificates signed by this CA")
      ->envname("CUIK_TLS_CLIENT_CA");
  app.add_option("--metrics-listen", metrics_listen, "Serve Prometheus text at http://HOST:PORT/metrics")
      ->envname("CUIK_METRICS_LISTEN");
  app.add_option("--health-listen", health_listen,
                 "Also serve grpc.health.v1 alone, in plaintext, on HOST:PORT (for kubelet gRPC probes, which "
                 "cannot speak TLS)")
      ->envname("CUIK_HEALTH_LISTEN");
  app.add_option("--lease-seconds", options.lease_seconds, "Lease duration before a task is handed out again")
      ->envname("CUIK_LEASE_SECONDS")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--task-boxes", options.task_boxes, "Boxes per task")->envname("CUIK_TASK_BOXES")->capture_default_str();
  app.add_option("--task-ms", options.task_ms, "Milliseconds per task")->envname("CUIK_TASK_MS")->capture_default_str();
  app.add_option("--max-problem-bytes", options.max_problem_bytes, "Largest accepted problem")
      ->envname("CUIK_MAX_PROBLEM_BYTES")->capture_default_str();
  app.add_option("--max-pending-boxes", options.max_pending_boxes, "Per-job limit on boxes in memory")
      ->envname("CUIK_MAX_PENDING_BOXES")->capture_default_str();
  app.add_option("--max-job-seconds", options.max_job_seconds, "Per-job wall-time limit (0: none)")
      ->envname("CUIK_MAX_JOB_SECONDS")->capture_default_str();
  app.add_option("--max-complete-rate", options.max_complete_rate,
                 "CompleteTasks calls/s the worker pool should stay under: beyond, workers are asked "
                 "to batch longer (0: never ask)")
      ->envname("CUIK_MAX_COMPLETE_RATE")->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--max-jobs", options.max_jobs, "Unfinished jobs held at once (more: RESOURCE_EXHAUSTED)")
      ->envname("CUIK_MAX_JOBS")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--port-file", port_file, "Write the bound gRPC port to this file (for --listen HOST:0)")
      ->envname("CUIK_PORT_FILE");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->envname("CUIK_LOG_LEVEL")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::from_str(log_level));
  options.data_dir = data_dir;
  // An in-memory store (empty --data) has no directory to guard.
  if (std::string why; !data_dir.empty() && !LockDataDir(data_dir, &why)) {
    std::cerr << "cuik-coordinator: " << why << "\n";
    return 1;
  }

  try {
    cuik::Authenticator auth = tokens_file.empty() ? cuik::Authenticator() : cuik::Authenticator::FromFile(tokens_file);
    cuik::JobManager manager(options);
    cuik::JobServiceImpl jobs(manager, auth);
    cuik::WorkServiceImpl work(manager, auth);
    grpc::EnableDefaultHealthCheckService(true);
    std::shared_ptr<grpc::ServerCredentials> creds = grpc::InsecureServerCredentials();
    if (!tls_cert.empty()) {
      grpc::SslServerCredentialsOptions ssl(tls_client_ca.empty() ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
                                                                  : GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY);
      ssl.pem_key_cert_pairs.push_back({cuik::ReadTextFile(tls_key, 1 << 20), cuik::ReadTextFile(tls_cert, 1 << 20)});
      if (!tls_client_ca.empty()) ssl.pem_root_certs = cuik::ReadTextFile(tls_client_ca, 1 << 20);
      creds = grpc::SslServerCredentials(ssl);
    }
    grpc::ServerBuilder builder;
    ConfigureForThroughput(builder);
    int port = 0;
    builder.AddListeningPort(listen, creds, &port);
    builder.RegisterService(&jobs);
    builder.RegisterService(&work);
    builder.SetMaxReceiveMessageSize(static_cast<int>(std::min<uint64_t>(options.max_problem_bytes * 2 + (1 << 20), 1u << 30)));
    std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
    if (!server || port == 0) {
      std::cerr << "cuik-coordinator: cannot listen on " << listen << "\n";
      return 1;
    }
    // A second server holding nothing but the default health service: probes reach it without
    // TLS or tokens, and it reports SERVING exactly while this process serves the main port.
    std::unique_ptr<grpc::Server> health_server;
    // The generated base class answers every WorkService call with UNIMPLEMENTED; it is here
    // because a server without any synchronous method polls no queue and will not start.
    cuik::v1::WorkService::Service unimplemented;
    if (!health_listen.empty()) {
      grpc::ServerBuilder health_builder;
      health_builder.RegisterService(&unimplemented);
      int health_port = 0;
      health_builder.AddListeningPort(health_listen, grpc::InsecureServerCredentials(), &health_port);
      health_server = health_builder.BuildAndStart();
      if (!health_server || health_port == 0) {
        std::cerr << "cuik-coordinator: cannot listen on " << health_listen << " (--health-listen)\n";
        return 1;
      }
    }
    std::unique_ptr<cuik::MetricsHttpServer> metrics;
    if (!metrics_listen.empty())
      metrics = std::make_unique<cuik::MetricsHttpServer>(metrics_listen, [&] { return RenderMetrics(manager); });
    // The port file says the coordinator is ready, so it comes last: a SIGTERM sent as soon as it
    // appears must find the handler (before, it could kill the process, exit status by signal).
    std::signal(SIGTERM, OnSignal);
    std::signal(SIGINT, OnSignal);
    if (!port_file.empty()) cuik::WriteTextFileAtomically(port_file, std::to_string(port) + "\n");
    spdlog::info("cuik-coordinator listening on {} (port {}), data in {}{}{}", listen, port, data_dir,
                 auth.open() ? ", no tokens (open)" : "", tls_cert.empty() ? "" : ", TLS");
    while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    spdlog::info("shutting down");
    manager.Shutdown();
    if (health_server) health_server->Shutdown(std::chrono::system_clock::now());
    server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
  } catch (const cuik::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cuik-coordinator: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
