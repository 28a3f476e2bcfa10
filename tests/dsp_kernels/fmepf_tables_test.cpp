// The generated constant tables, recomputed entry by entry from their definitions in
// fmepf_tables.h (here in double precision; the inverse normal CDF by bisection on erfc).
#include <gtest/gtest.h>

#include <cmath>

#include "dsp_kernels/fmepf/fmepf_scalar.h"
#include "dsp_kernels/fmepf/fmepf_tables.h"

namespace {

__extension__ typedef unsigned __int128 u128;  // GCC and clang; the generator's big integers

TEST(FmepfTables, SquareRootOfCountsInUq6_9) {
  for (int c = 0; c < FMEPF_SQRT_LUT_SIZE; ++c)
    ASSERT_EQ(fmepf_sqrt_count_q9[c], static_cast<int16_t>(std::floor(std::sqrt(c) * 512.0 + 0.5))) << c;
}

// floor(sqrt(x)) of a 128-bit x below 2^80, by bisection (the generator's math.isqrt).
uint64_t isqrt_u128(u128 x) {
  uint64_t lo = 0, hi = uint64_t{1} << 40;
  while (hi - lo > 1) {
    const uint64_t mid = lo + (hi - lo) / 2;
    (static_cast<u128>(mid) * mid <= x ? lo : hi) = mid;
  }
  return lo;
}

TEST(FmepfTables, ReciprocalSquareRootNewtonSeedsInQ30) {
  for (int i = 0; i < FMEPF_RSQRT_SEED_SIZE; ++i) {
    const u128 t = static_cast<unsigned>(64 + i);
    const u128 y0 = isqrt_u128((t + 1) << 70) - isqrt_u128(t << 70);  // 2 / (sqrt x_lo + sqrt x_hi)
    ASSERT_EQ(fmepf_rsqrt_newton_q30[2 * i], static_cast<uint32_t>((3 * y0) >> 1)) << i;
    ASSERT_EQ(fmepf_rsqrt_newton_q30[2 * i + 1], static_cast<uint32_t>((y0 * y0 * y0) >> 61)) << i;
    // the seed within 2^-8 of 1 / sqrt(x) over its interval [t / 256, (t + 1) / 256)
    for (const double x : {static_cast<double>(t) / 256.0, static_cast<double>(t + 1) / 256.0})
      ASSERT_LT(std::fabs(static_cast<double>(y0) / 1073741824.0 * std::sqrt(x) - 1.0), 1.0 / 256.0) << i;
  }
}

TEST(FmepfTables, NegativeExponentialInQ15) {
  for (int i = 0; i < FMEPF_EXP_LUT_SIZE; ++i)
    ASSERT_EQ(fmepf_exp_neg_q15[i], static_cast<uint16_t>(std::floor(std::exp(-i / 64.0) * 32767.0 + 0.5))) << i;
  EXPECT_EQ(fmepf_exp_neg_q15[FMEPF_EXP_LUT_SIZE - 1], 0);
}

TEST(FmepfTables, GaussianInverseCdfAtMidpoints) {
  for (int k = 0; k < FMEPF_GAUSS_LUT_SIZE; ++k) {
    const double p = (k + 0.5) / FMEPF_GAUSS_LUT_SIZE;
    double lo = -10.0, hi = 10.0;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
    }
    ASSERT_NEAR(fmepf_gauss_icdf_q12[k], 0.5 * (lo + hi) * 4096.0, 0.5 + 1e-6) << k;
  }
  for (int k = 0; k < FMEPF_GAUSS_LUT_SIZE / 2; ++k)  // symmetric
    ASSERT_EQ(fmepf_gauss_icdf_q12[k], -fmepf_gauss_icdf_q12[FMEPF_GAUSS_LUT_SIZE - 1 - k]) << k;
}

TEST(FmepfScalar, ReciprocalSquareRootAndReciprocalAreFloors) {
  for (uint32_t n = 1; n < 70000; n += (n < 5000 ? 1 : 97)) {
    const uint64_t s = fmepf_rsqrt_q30(n);
    // s = floor(2^30 / sqrt(n)) <=> s^2 n <= 2^60 < (s + 1)^2 n
    ASSERT_LE(s * s * n, uint64_t{1} << 60) << n;
    ASSERT_GT((s + 1) * (s + 1) * n, uint64_t{1} << 60) << n;
  }
  EXPECT_EQ(fmepf_rsqrt_q30(0), 0u);
  EXPECT_EQ(fmepf_rsqrt_q30(1), 1u << 30);
  EXPECT_EQ(fmepf_rsqrt_q30(4), 1u << 29);
  EXPECT_EQ(fmepf_recip_q63(0x80000000u), 0xFFFFFFFFu);
  EXPECT_EQ(fmepf_recip_q63(0xFFFFFFFFu), static_cast<uint32_t>(((uint64_t{1} << 63) - 1) / 0xFFFFFFFFu));
  EXPECT_EQ(fmepf_rho_q15(0, 10), 0);
  EXPECT_EQ(fmepf_rho_q15(100, 0), 0);
  // acc for rho = 1 at n = 4: sqrt(4) * 2^24 -> 32768, clamped to 32767
  EXPECT_EQ(fmepf_rho_q15(2 << 24, 4), 32767);
  EXPECT_EQ(fmepf_rho_q15(1 << 24, 4), 16384);
}

// fmepf_rsqrt_q30 is division-free (a seed, two Newton steps, one candidate test): it must be the
// floor of its definition, r^2 n <= 2^60 < (r + 1)^2 n (in 128 bits), for every n below 2^20, for
// n = 2^20 + k * 65521 (a prime stride) up to 2^32, and next to every power of two and every
// seed interval's edge (m = t * 2^24 shifted down by an even amount). One exhaustive run over
// all n in [1, 2^32) passed (fmepf_scalar.h).
TEST(FmepfScalar, DivisionFreeReciprocalSquareRootIsTheFloor) {
  const auto expect_floor = [](uint64_t n) {
    const u128 r = fmepf_rsqrt_q30(static_cast<uint32_t>(n)), two60 = static_cast<u128>(1) << 60;
    ASSERT_LE(r * r * n, two60) << n;
    ASSERT_GT((r + 1) * (r + 1) * n, two60) << n;
  };
  for (uint64_t n = 1; n < (uint64_t{1} << 20); ++n) expect_floor(n);
  for (uint64_t n = uint64_t{1} << 20; n < (uint64_t{1} << 32); n += 65521) expect_floor(n);
  for (int b = 0; b < 32; ++b)
    for (int64_t d = -2; d <= 2; ++d) {
      const int64_t n = (int64_t{1} << b) + d;
      if (n >= 1 && n < (int64_t{1} << 32)) expect_floor(static_cast<uint64_t>(n));
    }
  for (uint64_t t = 64; t <= 256; ++t)
    for (int shift = 0; shift <= 30; shift += 2)
      for (int64_t d = -1; d <= 1; ++d) {
        const int64_t n = static_cast<int64_t>((t << 24) >> shift) + d;
        if (n >= 1 && n < (int64_t{1} << 32)) expect_floor(static_cast<uint64_t>(n));
      }
  EXPECT_EQ(fmepf_rsqrt_q30(0xFFFFFFFFu), 16384u);
}

// fmepf_recip_q63 is division-free (Newton steps and one correction): it must equal the 64-bit
// division it replaced. Every 2^31 + k * 509 (a prime stride: all residues of the low bits), the
// values next to every power-of-two step of s, and the two ends.
TEST(FmepfScalar, DivisionFreeReciprocalEqualsTheDivision) {
  const auto divided = [](uint64_t s) { return static_cast<uint32_t>(((uint64_t{1} << 63) - 1) / s); };
  for (uint64_t s = uint64_t{1} << 31; s < (uint64_t{1} << 32); s += 509)
    ASSERT_EQ(fmepf_recip_q63(static_cast<uint32_t>(s)), divided(s)) << s;
  for (int b = 0; b < 31; ++b) {
    for (int d = -3; d <= 3; ++d) {
      const uint64_t s = (uint64_t{1} << 31) + (uint64_t{1} << b) + static_cast<uint64_t>(d + 3);
      ASSERT_EQ(fmepf_recip_q63(static_cast<uint32_t>(s)), divided(s)) << s;
      const uint64_t t = (uint64_t{1} << 32) - (uint64_t{1} << b) - static_cast<uint64_t>(d + 3);
      ASSERT_EQ(fmepf_recip_q63(static_cast<uint32_t>(t)), divided(t)) << t;
    }
  }
  EXPECT_EQ(fmepf_recip_q63(0x80000001u), divided(0x80000001u));
  EXPECT_EQ(fmepf_recip_q63(0xFFFFFFFEu), divided(0xFFFFFFFEu));
}

}  // namespace
