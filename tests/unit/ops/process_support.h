// Running the service binaries (cuik-coordinator, cuik-worker) from tests as real processes:
// started with extra environment variables, output to a log file, stopped by signal.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

namespace cuik::test {

inline const std::string kCoordinatorBin = std::string(CUIK_BINARY_DIR) + "/server/cuik-coordinator";
inline const std::string kWorkerBin = std::string(CUIK_BINARY_DIR) + "/worker/cuik-worker";

/// A child process; killed (SIGKILL) when destroyed if still running.
class Process {
 public:
  /// Starts argv[0] with argv, CUIK_* variables of the test's environment removed and env added,
  /// stdout and stderr appended to log.
  Process(const std::vector<std::string>& argv, const std::vector<std::pair<std::string, std::string>>& env,
          const std::string& log)
      : log_(log) {
    // Everything is prepared before fork: the test process has threads (gRPC), so the child may
    // only call async-signal-safe functions until execve.
    std::vector<std::string> entries;
    for (char** e = environ; *e; ++e)
      if (std::string_view(*e).rfind("CUIK_", 0) != 0) entries.emplace_back(*e);
    for (const auto& [k, v] : env) entries.push_back(k + "=" + v);
    std::vector<char*> envp, args;
    for (auto& e : entries) envp.push_back(e.data());
    envp.push_back(nullptr);
    std::vector<std::string> argv_copy = argv;
    for (auto& a : argv_copy) args.push_back(a.data());
    args.push_back(nullptr);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    pid_ = fork();
    if (pid_ == 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      execve(args[0], args.data(), envp.data());
      _exit(127);
    }
    close(fd);
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  ~Process() {
    if (running()) Signal(SIGKILL);
    Wait(10);
  }
  /// Sends a signal.
  void Signal(int sig) { if (pid_ > 0) kill(pid_, sig); }
  /// Whether it has not exited yet.
  bool running() {
    if (exited_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) Reap(status);
    return !exited_;
  }
  /// Waits up to seconds for the exit; returns the exit code (128+signal; -1 when still running).
  int Wait(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (running() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return exited_ ? code_ : -1;
  }
  /// The log so far.
  std::string log() const {
    std::ifstream f(log_);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }

 private:
  void Reap(int status) {
    exited_ = true;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  pid_t pid_ = -1;
  std::string log_;
  bool exited_ = false;
  int code_ = -1;
};

/// Waits up to seconds for a file to be non-empty; returns its content ("" on timeout).
inline std::string WaitForFile(const std::filesystem::path& p, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::error_code ec;
    if (std::filesystem::file_size(p, ec) > 0 && !ec) {
      std::ifstream f(p);
      std::stringstream s;
      s << f.rdbuf();
      return s.str();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return "";
}

/// Waits up to seconds until pred() holds.
template <typename Pred>
bool WaitUntil(Pred pred, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace cuik::test
