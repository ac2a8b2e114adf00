#include "proto/solution_run.h"

#include <cstring>
#include <stdexcept>

namespace cuik {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the run encoding is this machine's order");

// The fixed part of a solution: path length, flags, seconds, interval count.
constexpr size_t kFixedBytes = 4 + 1 + 8 + 4;

template <typename T>
void Put(std::string* out, T v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <typename T>
T Take(std::string_view in, size_t* at) {
  if (in.size() < *at || in.size() - *at < sizeof(T)) throw std::runtime_error("truncated solution run");
  T v;
  std::memcpy(&v, in.data() + *at, sizeof v);
  *at += sizeof v;
  return v;
}

}  // namespace

Interval SolutionView::interval(size_t i) const {
  Interval x;
  std::memcpy(&x.lo, bounds + 2 * i * sizeof(double), sizeof(double));
  std::memcpy(&x.hi, bounds + (2 * i + 1) * sizeof(double), sizeof(double));
  return x;
}

SolutionBox SolutionView::ToBox() const {
  SolutionBox s;
  s.path.assign(path);
  s.verified = verified;
  s.lp_error = lp_error;
  s.seconds = seconds;
  s.box.resize(intervals);
  for (size_t i = 0; i < intervals; ++i) s.box[i] = interval(i);
  return s;
}

SolutionRun::SolutionRun(std::string data, uint32_t count) : data_(std::move(data)), count_(count) {
  if (count > data_.size() / kFixedBytes) throw std::runtime_error("solution run shorter than its count");
  size_t at = 0;
  for (uint32_t i = 0; i < count; ++i) Read(data_, &at);
  if (at != data_.size()) throw std::runtime_error("solution run longer than its count");
}

void SolutionRun::SetSeconds(double seconds) {
  size_t at = 0;
  for (uint32_t i = 0; i < count_; ++i) {
    const SolutionView v = Read(data_, &at);
    std::memcpy(&data_[v.seconds_at], &seconds, sizeof seconds);
  }
}

void SolutionRun::AppendTo(const SolutionBox& s, std::string* run) {
  run->reserve(run->size() + kFixedBytes + s.path.size() + s.box.size() * 2 * sizeof(double));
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

SolutionView SolutionRun::Read(std::string_view run, size_t* at) {
  SolutionView v;
  const uint32_t path = Take<uint32_t>(run, at);
  if (run.size() - *at < path) throw std::runtime_error("truncated solution run");
  v.path = run.substr(*at, path);
  *at += path;
  const uint8_t flags = Take<uint8_t>(run, at);
  v.verified = (flags & 1) != 0;
  v.lp_error = (flags & 2) != 0;
  v.seconds_at = *at;
  v.seconds = Take<double>(run, at);
  v.intervals = Take<uint32_t>(run, at);
  if ((run.size() - *at) / (2 * sizeof(double)) < v.intervals) throw std::runtime_error("truncated solution run");
  v.bounds = run.data() + *at;
  *at += v.intervals * 2 * sizeof(double);
  return v;
}

std::vector<SolutionBox> SolutionRun::Decode(const std::string& run, size_t count) {
  // Each solution takes at least kFixedBytes: a count beyond that is refused before allocating.
  if (count > run.size() / kFixedBytes) throw std::runtime_error("solution run shorter than its count");
  std::vector<SolutionBox> out;
  out.reserve(count);
  size_t at = 0;
  for (size_t i = 0; i < count; ++i) out.push_back(Read(run, &at).ToBox());
  if (at != run.size()) throw std::runtime_error("solution run longer than its count");
  return out;
}

}  // namespace cuik
