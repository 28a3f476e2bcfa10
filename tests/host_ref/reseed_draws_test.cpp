// The reseed's quantized normals (algo/tracking/quantized_gaussian.hpp) are one stream in every
// build: the float reference's table is dsp_kernels' fmepf_gauss_icdf_q12 entry for entry (the
// firmware reads that one), the firmware's fw_rng64_quantized_gaussian gives the reference's
// XorshiftRng::quantized_gaussian draw for draw from the same seed (and leaves the Box-Muller
// stream where the reference leaves it), and the draws are distributed as stated (within 1/2048 +
// the sampling error of Phi, mean 0, variance 0.9987, tails at 3.297).
#include "algo/tracking/quantized_gaussian.hpp"
#include "algo/tracking/xorshift_rng.hpp"
#include "dsp_kernels/fmepf/fmepf_tables.h"
#include "firmware/app/fw_fmepf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using omninav::XorshiftRng;

TEST(ReseedDraws, TheReferencesTableIsTheKernelsTable) {
  static_assert(omninav::kQuantizedGaussianLevels == FMEPF_GAUSS_LUT_SIZE, "one table size");
  static_assert(omninav::kQuantizedGaussianFracBits == FMEPF_GAUSS_FRAC_BITS, "one Q format");
  const auto& table = omninav::quantized_gaussian_table_q12();
  for (int k = 0; k < FMEPF_GAUSS_LUT_SIZE; ++k) ASSERT_EQ(table[static_cast<size_t>(k)], fmepf_gauss_icdf_q12[k]) << k;
  EXPECT_EQ(table.back(), 13505);  // Phi^-1(1 - 0.5 / 1024) = 3.29719 -> 13505.3 in Q12
}

TEST(ReseedDraws, FirmwareAndReferenceDrawTheSameNumbersAndLeaveTheSameStream) {
  for (uint64_t seed : {uint64_t{0}, uint64_t{1}, uint64_t{12345}, ~uint64_t{0}}) {
    XorshiftRng reference(seed);
    fw_rng64 firmware;
    fw_rng64_seed(&firmware, seed);
    for (int i = 0; i < 20000; ++i) {
      // interleaved with Box-Muller draws (an odd count leaves a spare) and uniforms, as the trackers do
      if (i % 97 == 0) {
        ASSERT_EQ(fw_rng64_gaussian(&firmware), reference.gaussian()) << seed << " " << i;
      }
      if (i % 89 == 0) {
        ASSERT_EQ(fw_rng64_uniform(&firmware), reference.uniform()) << seed << " " << i;
      }
      ASSERT_EQ(fw_rng64_quantized_gaussian(&firmware), reference.quantized_gaussian()) << seed << " " << i;
    }
    ASSERT_EQ(fw_rng64_gaussian(&firmware), reference.gaussian()) << seed;
    ASSERT_EQ(fw_rng64_gaussian(&firmware), reference.gaussian()) << seed;
  }
}

TEST(ReseedDraws, DistributedAsStated) {
  XorshiftRng rng(7);
  const int n = 400000;
  std::vector<float> z(n);
  double sum = 0.0, sum_sq = 0.0;
  for (float& v : z) {
    v = rng.quantized_gaussian();
    sum += v;
    sum_sq += static_cast<double>(v) * v;
  }
  std::sort(z.begin(), z.end());
  // Kolmogorov distance to Phi: the stated 5.4e-4 plus the sample's, 1.63 / sqrt(n) at 1 %
  double distance = 0.0;
  for (int i = 0; i < n; ++i) {
    const double phi = 0.5 * std::erfc(-z[static_cast<size_t>(i)] / std::sqrt(2.0));
    distance = std::max({distance, std::abs(phi - static_cast<double>(i) / n), std::abs(phi - (i + 1.0) / n)});
  }
  EXPECT_LT(distance, 5.4e-4 + 1.63 / std::sqrt(static_cast<double>(n)));
  const double mean = sum / n, variance = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 4.0 / std::sqrt(static_cast<double>(n)));
  EXPECT_NEAR(variance, 0.9987, 0.01);
  EXPECT_FLOAT_EQ(z.back(), 13505.0f / 4096.0f);  // the tails stop at the outermost level
  EXPECT_FLOAT_EQ(z.front(), -13505.0f / 4096.0f);
}

}  // namespace
