#include "solve/search_node.h"

namespace cuik {
namespace {

uint64_t SplitMix(uint64_t& x) {
  uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

NodeRandom::NodeRandom(uint64_t seed, const std::string& path) : state_(seed) {
  // FNV-1a over the path, mixed with the seed: distinct nodes get unrelated streams.
  uint64_t h = 1469598103934665603ULL;
  for (char c : path) h = (h ^ static_cast<uint8_t>(c)) * 1099511628211ULL;
  h ^= path.size();
  state_ ^= h;
  SplitMix(state_);
}

uint64_t NodeRandom::Next() { return SplitMix(state_); }

double NodeRandom::Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

}  // namespace cuik
