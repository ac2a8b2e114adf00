#include "proto/solution_run.h"

#include <cstring>
#include <stdexcept>

namespace cuik {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the run encoding is this machine's order");

template <typename T>
void Put(std::string* out, T v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <typename T>
T Take(const std::string& in, size_t* at) {
  if (in.size() - *at < sizeof(T)) throw std::runtime_error("truncated solution run");
  T v;
  std::memcpy(&v, in.data() + *at, sizeof v);
  *at += sizeof v;
  return v;
}

}  // namespace

void SolutionRun::AppendTo(const SolutionBox& s, std::string* run) {
  run->reserve(run->size() + 17 + s.path.size() + s.box.size() * 2 * sizeof(double));
  Put<uint32_t>(run, static_cast<uint32_t>(s.path.size()));
  run->append(s.path);
  Put<uint8_t>(run, static_cast<uint8_t>((s.verified ? 1 : 0) | (s.lp_error ? 2 : 0)));
  Put<double>(run, s.seconds);
  Put<uint32_t>(run, static_cast<uint32_t>(s.box.size()));
  for (const Interval& x : s.box) {
    Put<double>(run, x.lo);
    Put<double>(run, x.hi);
  }
}

std::vector<SolutionBox> SolutionRun::Decode(const std::string& run, size_t count) {
  // Each solution takes at least 17 bytes: a count beyond that is refused before allocating.
  if (count > run.size() / 17) throw std::runtime_error("solution run shorter than its count");
  std::vector<SolutionBox> out(count);
  size_t at = 0;
  for (SolutionBox& s : out) {
    const uint32_t path = Take<uint32_t>(run, &at);
    if (run.size() - at < path) throw std::runtime_error("truncated solution run");
    s.path.assign(run, at, path);
    at += path;
    const uint8_t flags = Take<uint8_t>(run, &at);
    s.verified = (flags & 1) != 0;
    s.lp_error = (flags & 2) != 0;
    s.seconds = Take<double>(run, &at);
    const uint32_t n = Take<uint32_t>(run, &at);
    if ((run.size() - at) / (2 * sizeof(double)) < n) throw std::runtime_error("truncated solution run");
    s.box.resize(n);
    for (Interval& x : s.box) {
      x.lo = Take<double>(run, &at);
      x.hi = Take<double>(run, &at);
    }
  }
  if (at != run.size()) throw std::runtime_error("solution run longer than its count");
  return out;
}

}  // namespace cuik
