// The trackers' own random numbers: xorshift64* (Marsaglia 2003; Vigna's multiplier), uniform floats
// from the top 24 bits, standard normals by the Box-Muller transform (Step 2's float draws) or
// quantized to 1024 levels (the reseed draws, quantized_gaussian.hpp). Written out here rather than
// taken from <random> so that a seed gives the same particles on every standard library (the std
// distributions are implementation-defined) and so the DSP firmware can reproduce the stream.
#pragma once

#include "algo/tracking/quantized_gaussian.hpp"

#include <cmath>
#include <cstdint>

namespace omninav {

class XorshiftRng {
 public:
  explicit XorshiftRng(std::uint64_t seed) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    // splitmix64 of the seed: any seed (0 included) gives a non-zero, well-mixed state
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    state_ = (z ^ (z >> 31)) | 1u;
    has_spare_ = false;
  }

  std::uint64_t next_u64() {
    state_ ^= state_ >> 12;
    state_ ^= state_ << 25;
    state_ ^= state_ >> 27;
    return state_ * 0x2545F4914F6CDD1Dull;
  }

  // Uniform in [0, 1).
  float uniform() { return static_cast<float>(next_u64() >> 40) * (1.0f / 16777216.0f); }

  // Standard normal (Box-Muller; the second value of each pair is kept for the next call).
  float gaussian() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(next_u64() >> 11) + 1.0) * (1.0 / 9007199254740992.0);  // (0, 1]
    const double u2 = static_cast<double>(next_u64() >> 11) * (1.0 / 9007199254740992.0);
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 6.283185307179586 * u2;
    spare_ = static_cast<float>(r * std::sin(a));
    has_spare_ = true;
    return static_cast<float>(r * std::cos(a));
  }

  // Standard normal quantized to 1024 equiprobable levels, one 64-bit draw (quantized_gaussian.hpp:
  // the reseed's draws, the same in the firmware; the Box-Muller spare is left as it is).
  float quantized_gaussian() { return omninav::quantized_gaussian(next_u64()); }

 private:
  std::uint64_t state_ = 1;
  float spare_ = 0.0f;
  bool has_spare_ = false;
};

}  // namespace omninav
