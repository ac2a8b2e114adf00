// A one-line progress display on a terminal (stderr), redrawn in place.
#pragma once

#include <string>

#include "solve/solve_result.h"

namespace cuik {

/// Draws search progress when stderr is a terminal and the user did not ask for quiet.
class ProgressLine {
 public:
  /// enabled=false makes every call a no-op.
  explicit ProgressLine(bool enabled);
  ~ProgressLine();
  /// Redraws the line with the latest counters.
  void Update(const SolveProgress& p);
  /// Clears the line (before other output).
  void Finish();

 private:
  bool enabled_;
  bool drawn_ = false;
};

/// True when stderr is an interactive terminal.
bool StderrIsTerminal();

}  // namespace cuik
