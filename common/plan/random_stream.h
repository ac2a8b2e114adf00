// The random stream of a planning run: xoshiro256** seeded through SplitMix64, with the few
// draws the planners need written out here (not with <random>'s distributions, whose output is
// implementation-defined), so that one seed gives the same path on every platform.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>

namespace cuik::plan {

/// A deterministic stream of draws. Value type; copy it to fork a stream.
class RandomStream {
 public:
  /// The stream of seed (any value, 0 included).
  explicit RandomStream(uint64_t seed) {
    uint64_t z = seed;
    for (uint64_t& s : s_) s = SplitMix(z);
  }

  /// 64 random bits.
  uint64_t Bits() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1).
  double Uniform() { return static_cast<double>(Bits() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n) (n > 0).
  int Index(int n) { return static_cast<int>(Uniform() * n) % n; }
  /// Standard normal (Box-Muller; one value per call, the other is discarded for simplicity).
  double Normal() {
    const double u = 1.0 - Uniform();  // (0, 1]: log is finite
    const double v = Uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }
  /// Uniform in the k-ball of the given radius.
  Eigen::VectorXd InBall(int k, double radius) {
    Eigen::VectorXd d(k);
    for (int i = 0; i < k; ++i) d(i) = Normal();
    const double n = d.norm();
    if (n > 0) {
      d /= n;
    } else {
      d = Eigen::VectorXd::Unit(k, 0);  // probability zero; keeps the result finite
    }
    return d * (radius * std::pow(Uniform(), 1.0 / k));
  }

 private:
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static uint64_t SplitMix(uint64_t& z) {
    uint64_t r = (z += 0x9E3779B97F4A7C15ULL);
    r = (r ^ (r >> 30)) * 0xBF58476D1CE4E5B9ULL;
    r = (r ^ (r >> 27)) * 0x94D049BB133111EBULL;
    return r ^ (r >> 31);
  }
  uint64_t s_[4];
};

}  // namespace cuik::plan
