#include "algo/tracking/quantized_gaussian.hpp"

#include <cmath>

namespace omninav {

const std::array<std::int16_t, kQuantizedGaussianLevels>& quantized_gaussian_table_q12() {
  static const std::array<std::int16_t, kQuantizedGaussianLevels> table = [] {
    std::array<std::int16_t, kQuantizedGaussianLevels> t{};
    for (int k = kQuantizedGaussianLevels / 2; k < kQuantizedGaussianLevels; ++k) {
      // Phi(x) = erfc(-x / sqrt 2) / 2 is increasing: bisect [0, 8] for Phi(x) = p > 1/2, 64 halvings
      // (8 / 2^64: far below a double's resolution at the answer)
      const double p = (k + 0.5) / kQuantizedGaussianLevels;
      double lo = 0.0, hi = 8.0;
      for (int it = 0; it < 64; ++it) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
      }
      const auto q = static_cast<std::int16_t>(std::floor(0.5 * (lo + hi) * (1 << kQuantizedGaussianFracBits) + 0.5));
      t[static_cast<std::size_t>(k)] = q;
      t[static_cast<std::size_t>(kQuantizedGaussianLevels - 1 - k)] = static_cast<std::int16_t>(-q);
    }
    return t;
  }();
  return table;
}

}  // namespace omninav
