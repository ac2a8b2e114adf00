// A job's committed solutions in the coordinator's memory, in sequence order, kept in the run
// encoding they arrive in (proto/solution_run.h): adding a completion's solutions takes its bytes
// (a large run becomes a chunk as it is; small ones are copied together), and a packed watcher's
// batch is a copy of a byte range, where a `SolutionBox` each cost two allocations to build and an
// encoding per watcher. Not thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "proto/solution_run.h"

namespace cuik {

/// Solutions 0, 1, ... of one job, encoded.
class SolutionLog {
 public:
  /// Appends the solutions of run (sequence numbers size(), size() + 1, ...), taking its bytes.
  void Append(SolutionRun run);
  /// Number of solutions.
  size_t size() const { return size_; }
  /// True when there are none.
  bool empty() const { return size_ == 0; }
  /// Solution i (< size()), decoded.
  SolutionBox at(size_t i) const;
  /// Appends the encodings of solutions [from, to) (to <= size()) to out: a run of to - from.
  void CopyEncoded(size_t from, size_t to, std::string* out) const;

 private:
  // Runs this large become chunks as they are: copying them into a growing chunk cost the
  // coordinator of a solution-dense job a tenth of its time, mostly in page faults of the
  // reallocated buffers. Smaller runs are merged into chunks up to kChunkBytes, so that
  // one-solution tasks do not cost a chunk each, and a chunk's growth copies a bounded amount.
  static constexpr size_t kAdoptBytes = 4096;
  static constexpr size_t kChunkBytes = 1 << 20;
  struct Chunk {
    size_t first = 0;               // sequence number of its first solution
    std::string data;               // its solutions, encoded
    std::vector<uint32_t> offsets;  // where each starts in data
  };
  // The chunk holding solution i.
  const Chunk& ChunkOf(size_t i) const;
  // Where solution i ends in its chunk c.
  static size_t EndOf(const Chunk& c, size_t i) {
    return i + 1 - c.first < c.offsets.size() ? c.offsets[i + 1 - c.first] : c.data.size();
  }

  std::vector<Chunk> chunks_;
  size_t size_ = 0;
};

}  // namespace cuik
