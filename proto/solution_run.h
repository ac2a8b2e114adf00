// Solutions with consecutive sequence numbers in one flat encoding: workers' packed results
// (cuik.v1.TaskResult.packed_solutions), the coordinator's copy in memory, the job store's rows of
// `solution_runs` and a watcher's packed batches (cuik.v1.SolutionBatch.packed) all hold it, so a
// solution is encoded once, by the worker that found it, instead of as a message (four
// allocations) at every hop.
// Per solution: u32 path length, the path, u8 flags (1 verified, 2 LP error), f64 seconds,
// u32 intervals, then (lo, hi) doubles; integers and doubles little-endian.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "solve/solve_result.h"

namespace cuik {

/// One solution of an encoded run, read in place: valid while the run's bytes are.
struct SolutionView {
  std::string_view path;          ///< its path in the search tree
  bool verified = false;          ///< existence and uniqueness proved
  bool lp_error = false;          ///< an LP failed while reducing it
  double seconds = 0;             ///< job time when found
  size_t seconds_at = 0;          ///< byte offset of seconds in the run (to restamp it)
  uint32_t intervals = 0;         ///< number of intervals
  const char* bounds = nullptr;   ///< 2 * intervals doubles (lo, hi, ...), unaligned

  /// Interval i (i < intervals).
  Interval interval(size_t i) const;
  /// The solution decoded.
  SolutionBox ToBox() const;
};

/// An encoded run of solutions.
class SolutionRun {
 public:
  SolutionRun() = default;
  /// The run of these solutions.
  SolutionRun(const std::vector<SolutionBox>& solutions) {  // NOLINT: implicit, as a vector
    for (const SolutionBox& s : solutions) Append(s);
  }
  /// Takes data as a run of count solutions; throws std::runtime_error when it is not one.
  SolutionRun(std::string data, uint32_t count);
  /// Appends a solution.
  void Append(const SolutionBox& s) {
    AppendTo(s, &data_);
    ++count_;
  }
  /// Sets the seconds of every solution.
  void SetSeconds(double seconds);
  /// Appends the encoding of s to out (a run being built elsewhere, e.g. in a message).
  static void AppendTo(const SolutionBox& s, std::string* out);
  /// Reads the solution that starts at *at and moves *at past it; throws std::runtime_error when
  /// the bytes there are not a whole solution.
  static SolutionView Read(std::string_view run, size_t* at);
  /// The solutions in order; throws std::runtime_error when data was not a run of count.
  static std::vector<SolutionBox> Decode(const std::string& data, size_t count);
  /// The encoded solutions.
  const std::string& data() const { return data_; }
  /// Moves the encoded solutions out, leaving the run empty.
  std::string TakeData() && {
    count_ = 0;
    return std::move(data_);
  }
  /// Number of solutions.
  uint32_t size() const { return count_; }
  /// True when it holds none.
  bool empty() const { return count_ == 0; }

 private:
  std::string data_;
  uint32_t count_ = 0;
};

}  // namespace cuik
