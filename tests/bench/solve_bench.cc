// Runs branch-and-prune on the example problems and prints, per problem: boxes processed,
// solutions, LPs solved, wall time, boxes per second, the time to write the `.sol` text and peak
// memory. Each problem runs in a child process so that its peak resident memory is its own.
//
//   cuik_solve_bench [--threads N] [--repeat R] [--set KEY=VALUE] [problem ...]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "expr/cuik_parser.h"
#include "io/sol_format.h"
#include "param/param_reader.h"
#include "prepare/prepare.h"
#include "solve/local_driver.h"

namespace {

const std::vector<std::string> kDefaultProblems = {
    "examples/welding0D/welding0D", "examples/planar2r/planar2r",   "examples/fourbar/fourbar",
    "examples/rpr3/rpr3",           "examples/cyclohexane/cyclohexane", "examples/welding1D/welding1D",
    "examples/sixr/sixr",
};

struct Figures {
  unsigned long long boxes = 0, solutions = 0, lps = 0;
  double seconds = 0;
  double sol_seconds = 0;  // SolFileText: the `.sol` text built in memory
};

std::vector<std::string> g_overrides;  // --set KEY=VALUE, applied after the problem's .param

Figures Solve(const std::string& base, int threads) {
  cuik::Params params;
  if (access((base + ".param").c_str(), R_OK) == 0) params = cuik::ReadParams(base + ".param");
  for (const std::string& o : g_overrides) {
    const auto eq = o.find('=');
    params = cuik::ParseParams(o.substr(0, eq) + " = " + o.substr(eq + 1) + "\n", "--set", params);
  }
  const cuik::System original = cuik::ReadCuikFile(base + ".cuik", params);
  const cuik::PreparedSystem prepared = cuik::Prepare(original, params);
  cuik::LocalDriverOptions options;
  options.threads = threads;
  options.seed = 1;
  const cuik::SolveResult r = cuik::SolveLocally(prepared.system, params, options);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string sol = cuik::SolFileText({&original, &prepared, &params, &r, 1, base + ".cuik"});
  const double sol_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {r.statistics.boxes_processed, r.statistics.solutions, r.statistics.lps_solved,
          r.statistics.wall_seconds, sol_seconds};
}

// Runs one problem in a child; the child writes its figures to a pipe.
bool RunInChild(const std::string& base, int threads, Figures* f, long* peak_kib) {
  int fd[2];
  if (pipe(fd) != 0) return false;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    try {
      Figures r = Solve(base, threads);
      if (write(fd[1], &r, sizeof r) != sizeof r) _exit(3);
      _exit(0);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", base.c_str(), e.what());
      _exit(2);
    }
  }
  close(fd[1]);
  const bool got = read(fd[0], f, sizeof *f) == static_cast<ssize_t>(sizeof *f);
  close(fd[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  *peak_kib = usage.ru_maxrss;
  return got && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Branch-and-prune benchmark over the example problems"};
  int threads = 1;
  int repeat = 1;
  std::vector<std::string> problems;
  app.add_option("-j,--threads", threads, "Threads per solve")->capture_default_str();
  app.add_option("--repeat", repeat, "Runs per problem (the fastest is reported)")->capture_default_str();
  app.add_option("--set", g_overrides, "Override a parameter of every problem, e.g. --set SIGMA=0.1")
      ->allow_extra_args(false);
  app.add_option("problems", problems, "Problem base names (default: the examples)");
  CLI11_PARSE(app, argc, argv);
  if (problems.empty())
    for (const auto& p : kDefaultProblems) problems.push_back(std::string(CUIK_SOURCE_DIR) + "/" + p);

  std::printf("%-28s %10s %9s %10s %10s %12s %9s %10s\n", "problem", "boxes", "solutions", "LPs", "wall s",
              "boxes/s", "sol s", "peak MiB");
  for (const std::string& base : problems) {
    Figures best;
    long peak = 0;
    bool ok = true;
    for (int r = 0; r < repeat && ok; ++r) {
      Figures f;
      long p = 0;
      ok = RunInChild(base, threads, &f, &p);
      if (ok && (r == 0 || f.seconds < best.seconds)) best = f;
      peak = std::max(peak, p);
    }
    const std::string name = base.substr(base.find_last_of('/') + 1);
    if (!ok) {
      std::printf("%-28s failed\n", name.c_str());
      continue;
    }
    std::printf("%-28s %10llu %9llu %10llu %10.3f %12.0f %9.4f %10.1f\n", name.c_str(), best.boxes, best.solutions,
                best.lps, best.seconds, best.seconds > 0 ? best.boxes / best.seconds : 0.0, best.sol_seconds,
                peak / 1024.0);
  }
  return 0;
}
