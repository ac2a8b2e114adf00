#include "client/progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace cuik {

bool StderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled) {}

ProgressLine::~ProgressLine() { Finish(); }

void ProgressLine::Update(const SolveProgress& p) {
  if (!enabled_) return;
  const double explored = 100.0 * (1.0 - p.remaining_fraction);
  std::fprintf(stderr, "\r\033[K%llu boxes processed, %llu pending, %llu solutions, %.1f s, %.2f%% of the volume explored",
               static_cast<unsigned long long>(p.processed), static_cast<unsigned long long>(p.pending),
               static_cast<unsigned long long>(p.solutions), p.elapsed_seconds, explored);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::Finish() {
  if (!enabled_ || !drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace cuik
