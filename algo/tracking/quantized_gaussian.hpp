// The trackers' reseed draws (Step 1 and 4d's reseed): a standard normal quantized to 1024
// equiprobable levels, from one 64-bit uniform. The top 10 bits k of the uniform pick
// Phi^-1((k + 0.5) / 1024), the inverse normal CDF at the midpoint of the k-th 1024th, rounded to
// Q3.12 (int16, round(x * 2^12) half up; |x| <= 13505 / 4096 = 3.297). The float reference, the
// fixed engine (the same control code) and the firmware (which reads the very same values from
// dsp_kernels' fmepf_gauss_icdf_q12, the table Step 2's noise uses; tests/host_ref/
// reseed_draws_test.cpp checks them equal entry for entry and the three streams equal draw for
// draw) draw the same numbers from a seed, with no transcendental call: a Box-Muller pair in the
// C64x+'s emulated double was ~6000 cycles (log, sqrt, sin, cos), ~2 ms per reseeded track.
// Error against N(0, 1), stated: the quantized draw's CDF is within 1/2048 of Phi at every x (a
// step of 1/1024 at each level, centred on Phi there) plus 4.9e-5 for the Q12 rounding (a shift
// of <= 2^-13 times Phi's density <= 0.399): <= 5.4e-4 (Kolmogorov distance); its tails stop at
// +-3.297, the outermost midpoints (P(|z| > 3.297) = 1/1024 under the normal); mean 0 (the table
// is odd), variance 0.9987.
#pragma once

#include <array>
#include <cstdint>

namespace omninav {

constexpr int kQuantizedGaussianBits = 10;  // levels = 2^10
constexpr int kQuantizedGaussianLevels = 1 << kQuantizedGaussianBits;
constexpr int kQuantizedGaussianFracBits = 12;  // Q3.12

// round(Phi^-1((k + 0.5) / 1024) * 2^12) for k = 0..1023, computed once (bisection on erfc to
// double precision, then mirrored: the table is odd by construction).
const std::array<std::int16_t, kQuantizedGaussianLevels>& quantized_gaussian_table_q12();

// The draw for a 64-bit uniform: its top 10 bits' level, Q3.12.
inline std::int16_t quantized_gaussian_q12(std::uint64_t uniform) {
  return quantized_gaussian_table_q12()[static_cast<std::size_t>(uniform >> (64 - kQuantizedGaussianBits))];
}

// The same as a float (exact: |q| < 2^14 and a power-of-two scale).
inline float quantized_gaussian(std::uint64_t uniform) {
  return static_cast<float>(quantized_gaussian_q12(uniform)) * (1.0f / static_cast<float>(1 << kQuantizedGaussianFracBits));
}

}  // namespace omninav
