// Processes the service benchmark runs: children killed with the benchmark (also when it dies),
// their CPU time, a cuik-coordinator on 127.0.0.1 with its metrics, and scratch directories.
// Included by service_bench.cc only.
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <grpcpp/grpcpp.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "io/file_text.h"

namespace cuik::bench {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

// Live children, in slots a signal handler can read without locking.
constexpr int kMaxChildren = 512;
inline std::atomic<pid_t> g_children[kMaxChildren];

inline void KillAllChildren() {
  for (auto& slot : g_children)
    if (const pid_t p = slot.load(); p > 0) kill(p, SIGKILL);
}

inline void OnFatalSignal(int sig) {
  KillAllChildren();
  signal(sig, SIG_DFL);
  raise(sig);
}

/// A child process running a program, its output appended to a log; killed when destroyed.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& log) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("cannot open " + log);
    const pid_t parent = getpid();
    pid_ = fork();  // only async-signal-safe calls in the child until exec
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the benchmark
      if (getppid() != parent) _exit(1);
      dup2(fd, 1);
      dup2(fd, 2);
      execv(args[0], args.data());
      _exit(127);
    }
    close(fd);
    if (pid_ < 0) throw std::runtime_error("fork failed");
    for (auto& slot : g_children) {
      pid_t empty = 0;
      if (slot.compare_exchange_strong(empty, pid_)) break;
    }
  }
  ~Child() { Kill(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// The process id.
  pid_t pid() const { return pid_; }
  /// True while the process runs.
  bool Alive() {
    if (pid_ <= 0) return false;
    int status;
    if (waitpid(pid_, &status, WNOHANG) == 0) return true;
    Forget();
    return false;
  }
  /// SIGTERM, reaped within timeout_s, else SIGKILL; true when it exited by itself.
  bool Terminate(double timeout_s) {
    if (pid_ <= 0) return false;
    kill(pid_, SIGTERM);
    const auto give_up = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < give_up) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
        Forget();
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    Kill();
    return false;
  }
  /// SIGKILL and reap.
  void Kill() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    Forget();
  }

 private:
  void Forget() {
    for (auto& slot : g_children) {
      pid_t p = pid_;
      slot.compare_exchange_strong(p, 0);
    }
    pid_ = -1;
  }
  pid_t pid_ = -1;
};

/// Build tree holding server/cuik-coordinator and worker/cuik-worker (--bin-dir).
inline std::string g_bin_dir = CUIK_BINARY_DIR;

/// user + system CPU seconds of a process, all threads (/proc/PID/stat; 10 ms resolution).
inline double ProcessCpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), {});
  std::istringstream fields(stat.substr(stat.rfind(')') + 2));
  std::string f;
  double ticks = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i)
    if (i >= 14) ticks += std::stod(f);
  return ticks / sysconf(_SC_CLK_TCK);
}

/// CPU seconds of this process (all threads).
inline double SelfCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

inline int FreeTcpPort() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  close(s);
  return ntohs(a.sin_port);
}

/// A counter from the coordinator's Prometheus text (-1 when unavailable).
inline double ScrapeMetric(int port, const std::string& name) {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string text;
  if (connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
    const std::string req = "GET /metrics HTTP/1.0\r\n\r\n";
    send(s, req.data(), req.size(), MSG_NOSIGNAL);
    char buf[4096];
    for (ssize_t n; (n = recv(s, buf, sizeof buf, 0)) > 0;) text.append(buf, n);
  }
  close(s);
  const size_t at = text.find("\n" + name + " ");
  return at == std::string::npos ? -1 : std::stod(text.substr(at + name.size() + 2));
}

/// A scratch directory, removed when destroyed.
struct TempDir {
  TempDir() {
    char tmpl[] = "/tmp/cuik-svcbench-XXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
    path = tmpl;
  }
  ~TempDir() { fs::remove_all(path); }
  std::string path;
};

/// Task settings of a coordinator.
struct TaskSettings {
  uint32_t boxes = 512;  ///< --task-boxes
  uint32_t ms = 100;     ///< --task-ms
};

/// A cuik-coordinator process on 127.0.0.1 with its job store under dir (or in memory).
class Coordinator {
 public:
  /// extra: more command-line arguments.
  Coordinator(const std::string& dir, bool durable, TaskSettings task,
              const std::vector<std::string>& extra = {})
      : metrics_port_(FreeTcpPort()) {
    const std::string port_file = dir + "/port";
    fs::remove(port_file);
    std::vector<std::string> args{
            g_bin_dir + "/server/cuik-coordinator", "--listen", "127.0.0.1:0", "--data",
            durable ? dir + "/data" : "", "--port-file", port_file, "--task-boxes",
            std::to_string(task.boxes), "--task-ms", std::to_string(task.ms), "--metrics-listen",
            "127.0.0.1:" + std::to_string(metrics_port_), "--log-level", "warn"};
    args.insert(args.end(), extra.begin(), extra.end());
    child_ = std::make_unique<Child>(args, dir + "/coordinator.log");
    for (int i = 0; i < 200 && !fs::exists(port_file); ++i) {
      if (!child_->Alive())
        throw std::runtime_error("cuik-coordinator exited; see " + dir + "/coordinator.log");
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    std::this_thread::sleep_for(
        std::chrono::milliseconds(20));  // the port file is written atomically
    address_ = "127.0.0.1:" + std::to_string(std::stoi(cuik::ReadTextFile(port_file, 64)));
  }
  /// host:port of the gRPC services.
  const std::string& address() const { return address_; }
  /// Its CPU seconds so far.
  double CpuSeconds() const { return ProcessCpuSeconds(child_->pid()); }
  /// A metric from its /metrics endpoint.
  double Metric(const std::string& name) const { return ScrapeMetric(metrics_port_, name); }
  /// A new channel with its own TCP connection.
  std::shared_ptr<grpc::Channel> Connect(int tag = 0) const {
    grpc::ChannelArguments args;
    args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
    args.SetInt("cuik.bench.channel", tag);
    args.SetMaxReceiveMessageSize(256 << 20);
    auto channel = grpc::CreateCustomChannel(address_, grpc::InsecureChannelCredentials(), args);
    if (!channel->WaitForConnected(std::chrono::system_clock::now() + std::chrono::seconds(10)))
      throw std::runtime_error("cannot connect to the coordinator at " + address_);
    return channel;
  }

 private:
  int metrics_port_;
  std::unique_ptr<Child> child_;
  std::string address_;
};

}  // namespace cuik::bench
