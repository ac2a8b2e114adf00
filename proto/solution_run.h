// Solutions with consecutive sequence numbers in one flat encoding: the job store's rows of
// `solution_runs` and a watcher's packed batches (cuik.v1.SolutionBatch.packed) both hold it, so a
// completion's solutions are encoded once instead of as a message (four allocations) each.
// Per solution: u32 path length, the path, u8 flags (1 verified, 2 LP error), f64 seconds,
// u32 intervals, then (lo, hi) doubles; integers and doubles little-endian.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "solve/solve_result.h"

namespace cuik {

/// An encoded run of solutions.
class SolutionRun {
 public:
  SolutionRun() = default;
  /// The run of these solutions.
  SolutionRun(const std::vector<SolutionBox>& solutions) {  // NOLINT: implicit, as a vector
    for (const SolutionBox& s : solutions) Append(s);
  }
  /// Appends a solution.
  void Append(const SolutionBox& s) {
    AppendTo(s, &data_);
    ++count_;
  }
  /// Appends the encoding of s to out (a run being built elsewhere, e.g. in a message).
  static void AppendTo(const SolutionBox& s, std::string* out);
  /// The solutions in order; throws std::runtime_error when data was not a run of count.
  static std::vector<SolutionBox> Decode(const std::string& data, size_t count);
  /// The encoded solutions.
  const std::string& data() const { return data_; }
  /// Number of solutions.
  uint32_t size() const { return count_; }
  /// True when it holds none.
  bool empty() const { return count_ == 0; }

 private:
  std::string data_;
  uint32_t count_ = 0;
};

}  // namespace cuik
