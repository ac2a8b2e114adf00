#include "server/solution_log.h"

#include <algorithm>
#include <stdexcept>

namespace cuik {

void SolutionLog::Append(SolutionRun run) {
  if (run.empty()) return;
  const size_t bytes = run.data().size();
  if (bytes > UINT32_MAX) throw std::length_error("solution run too large");
  const bool adopt = bytes >= kAdoptBytes;
  if (adopt || chunks_.empty() || chunks_.back().data.size() + bytes > kChunkBytes)
    chunks_.push_back(Chunk{size_, {}, {}});
  Chunk& c = chunks_.back();
  const size_t base = c.data.size();
  // Only a fresh chunk: an exact reserve on every small run appended would defeat the vector's
  // geometric growth and copy its offsets once per run.
  if (c.offsets.empty()) c.offsets.reserve(run.size());
  size_t at = 0;
  for (uint32_t i = 0; i < run.size(); ++i) {
    c.offsets.push_back(static_cast<uint32_t>(base + at));
    SolutionRun::Read(run.data(), &at);
  }
  size_ += run.size();
  if (adopt)
    c.data = std::move(run).TakeData();
  else
    c.data.append(run.data());
}

const SolutionLog::Chunk& SolutionLog::ChunkOf(size_t i) const {
  if (i >= size_) throw std::out_of_range("no solution " + std::to_string(i));
  auto after = std::upper_bound(chunks_.begin(), chunks_.end(), i,
                                [](size_t k, const Chunk& c) { return k < c.first; });
  return *std::prev(after);
}

SolutionBox SolutionLog::at(size_t i) const {
  const Chunk& c = ChunkOf(i);
  size_t start = c.offsets[i - c.first];
  return SolutionRun::Read(c.data, &start).ToBox();
}

void SolutionLog::CopyEncoded(size_t from, size_t to, std::string* out) const {
  while (from < to) {
    const Chunk& c = ChunkOf(from);
    const size_t last = std::min(to, c.first + c.offsets.size());  // one past, within c
    const size_t begin = c.offsets[from - c.first];
    const size_t end = EndOf(c, last - 1);
    out->append(c.data, begin, end - begin);
    from = last;
  }
}

}  // namespace cuik
