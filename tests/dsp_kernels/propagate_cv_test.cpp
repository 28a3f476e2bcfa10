// Propagation kernel: intrinsic == natural (states and the RNG state, memcmp) on >= 5000 random
// particle sets, saturation at the int32 edges, the xorshift's known sequence.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <vector>

#include "dsp_kernels/fmepf/fmepf_tables.h"

#include "dsp_kernels/fmepf/propagate_cv.h"
#include "tests/dsp_kernels/kernel_harness.hpp"

namespace {

using kernel_test::GuardedBuffer;
using kernel_test::Rng;

struct State {
  GuardedBuffer<int32_t> x, y, vx, vy;
  uint32_t rng;
  explicit State(size_t n) : x(n), y(n), vx(n), vy(n), rng(0) {}
  bool same(const State& o) const { return x.same_bytes(o.x) && y.same_bytes(o.y) && vx.same_bytes(o.vx) && vy.same_bytes(o.vy) && rng == o.rng; }
  bool guards() const { return x.guards_intact() && y.guards_intact() && vx.guards_intact() && vy.guards_intact(); }
};

State random_state(Rng& rng, size_t n, bool extreme) {
  State s(n);
  for (size_t i = 0; i < n; ++i) {
    s.x[i] = extreme ? (rng.chance(50) ? INT32_MAX - rng.uniform(0, 1000) : INT32_MIN + rng.uniform(0, 1000)) : static_cast<int32_t>(rng.next() % (720u << 16));
    s.y[i] = static_cast<int32_t>(rng.next() % (576u << 16));
    s.vx[i] = extreme ? INT32_MAX : static_cast<int32_t>(rng.next() % (40u << 16)) - (20 << 16);
    s.vy[i] = extreme ? INT32_MIN : static_cast<int32_t>(rng.next() % (40u << 16)) - (20 << 16);
  }
  s.rng = rng.chance(5) ? 0u : rng.next();
  return s;
}

TEST(PropagateCv, IntrinsicEqualsNaturalOnRandomSets) {
  Rng rng(6501);
  for (int c = 0; c < kernel_test::kRandomCases; ++c) {
    const size_t n = static_cast<size_t>(rng.uniform(1, 150));
    State a = random_state(rng, n, rng.chance(5));
    State b(n);
    for (size_t i = 0; i < n; ++i) b.x[i] = a.x[i], b.y[i] = a.y[i], b.vx[i] = a.vx[i], b.vy[i] = a.vy[i];
    b.rng = a.rng;
    const int sp = rng.uniform(0, 32767), sv = rng.uniform(0, 32767);
    ASSERT_EQ(propagate_cv_cn(a.x.data(), a.y.data(), a.vx.data(), a.vy.data(), static_cast<int>(n), sp, sv, &a.rng), 0);
    ASSERT_EQ(propagate_cv(b.x.data(), b.y.data(), b.vx.data(), b.vy.data(), static_cast<int>(n), sp, sv, &b.rng), 0);
    ASSERT_TRUE(a.same(b)) << "case " << c;
    ASSERT_TRUE(b.guards()) << c;
  }
}

TEST(PropagateCv, SaturatesInsteadOfWrapping) {
  State s(1);
  s.x[0] = INT32_MAX - 5;
  s.vx[0] = INT32_MAX;
  s.y[0] = INT32_MIN + 5;
  s.vy[0] = INT32_MIN;
  s.rng = 12345u;
  ASSERT_EQ(propagate_cv(s.x.data(), s.y.data(), s.vx.data(), s.vy.data(), 1, 0, 0, &s.rng), 0);
  EXPECT_EQ(s.x[0], INT32_MAX);
  EXPECT_EQ(s.y[0], INT32_MIN);
}

TEST(PropagateCv, ZeroNoiseIsPureConstantVelocity) {
  State s(3);
  for (size_t i = 0; i < 3; ++i) s.x[i] = 100 << 16, s.y[i] = 50 << 16, s.vx[i] = (3 << 16) / 2, s.vy[i] = -(1 << 16);
  s.rng = 1;
  ASSERT_EQ(propagate_cv_cn(s.x.data(), s.y.data(), s.vx.data(), s.vy.data(), 3, 0, 0, &s.rng), 0);
  EXPECT_EQ(s.x[2], (100 << 16) + (3 << 16) / 2);
  EXPECT_EQ(s.y[2], 49 << 16);
}

TEST(PropagateCv, XorshiftKnownSequenceAndArguments) {
  // Marsaglia's xorshift32 (13, 17, 5) from 1: 270369, 67634689, 2647435461
  EXPECT_EQ(propagate_cv_xorshift32(1u), 270369u);
  EXPECT_EQ(propagate_cv_xorshift32(270369u), 67634689u);
  EXPECT_EQ(propagate_cv_xorshift32(67634689u), 2647435461u);
  State s(1);
  uint32_t r = 5;
  EXPECT_EQ(propagate_cv(s.x.data(), s.y.data(), s.vx.data(), s.vy.data(), 0, 1, 1, &r), -1);
  EXPECT_EQ(propagate_cv_cn(s.x.data(), s.y.data(), s.vx.data(), s.vy.data(), 1, -1, 1, &r), -1);
  EXPECT_EQ(r, 5u);
}

// With sigma 16 (1/16 px in UQ8.8) a draw's noise is its table value itself in Q16, so the
// velocities after one call from zero are the draws: propagate_cv_draws must name the same
// table entries, particle by particle and stream by stream, and leave the same state.
TEST(PropagateCv, DrawsHelperNamesTheKernelsNoise) {
  for (uint32_t seed : {0u, 1u, 0xDEADBEEFu}) {
    for (int n : {1, 7, 100}) {
      State s(static_cast<size_t>(n));
      for (size_t i = 0; i < static_cast<size_t>(n); ++i) s.x[i] = s.y[i] = s.vx[i] = s.vy[i] = 0;
      s.rng = seed;
      ASSERT_EQ(propagate_cv(s.x.data(), s.y.data(), s.vx.data(), s.vy.data(), n, 16, 16, &s.rng), 0);
      uint32_t replay = seed;
      std::vector<uint16_t> index(4 * static_cast<size_t>(n));
      propagate_cv_draws(&replay, n, index.data());
      EXPECT_EQ(replay, s.rng);
      for (int i = 0; i < n; ++i) {
        const size_t k = 4 * static_cast<size_t>(i);
        ASSERT_EQ(s.vx[static_cast<size_t>(i)], fmepf_gauss_icdf_q12[index[k]]) << n << " " << i;
        ASSERT_EQ(s.vy[static_cast<size_t>(i)], fmepf_gauss_icdf_q12[index[k + 1]]) << n << " " << i;
        ASSERT_EQ(s.x[static_cast<size_t>(i)], s.vx[static_cast<size_t>(i)] + fmepf_gauss_icdf_q12[index[k + 2]]) << i;
        ASSERT_EQ(s.y[static_cast<size_t>(i)], s.vy[static_cast<size_t>(i)] + fmepf_gauss_icdf_q12[index[k + 3]]) << i;
      }
    }
  }
}

// The four streams must be independent noise: over 200 calls of 100 particles (the tracker's
// loop, state carried), the correlation of any two of a particle's draws, and of a draw with the
// next particle's from the same stream, stays within 4 standard errors of 0 (1 / sqrt(20000)),
// and each stream's mean and variance are a standard normal's. Identical or shifted streams (a
// seeding mistake) correlate fully; the old single stream passed too, so this guards the seeding.
TEST(PropagateCv, StreamsAreUncorrelatedStandardNormals) {
  constexpr int kCalls = 200, kN = 100;
  std::vector<double> g[4];
  uint32_t state = 12345u;
  for (int c = 0; c < kCalls; ++c) {
    std::vector<uint16_t> index(4 * kN);
    propagate_cv_draws(&state, kN, index.data());
    for (int i = 0; i < kN; ++i)
      for (int k = 0; k < 4; ++k) g[k].push_back(fmepf_gauss_icdf_q12[index[4 * static_cast<size_t>(i) + static_cast<size_t>(k)]] / 4096.0);
  }
  const double m = static_cast<double>(g[0].size()), limit = 4.0 / std::sqrt(m);
  const auto mean = [&](const std::vector<double>& v, size_t from, size_t to) {
    double s = 0;
    for (size_t i = from; i < to; ++i) s += v[i];
    return s / static_cast<double>(to - from);
  };
  for (int a = 0; a < 4; ++a) {
    double var = 0;
    for (double v : g[a]) var += v * v;
    EXPECT_NEAR(mean(g[a], 0, g[a].size()), 0.0, limit) << a;
    EXPECT_NEAR(var / m, 1.0, 0.05) << a;
    double lag = 0;
    for (size_t i = 0; i + 1 < g[a].size(); ++i) lag += g[a][i] * g[a][i + 1];
    EXPECT_NEAR(lag / (m - 1), 0.0, limit) << "stream " << a << " with itself, next particle";
    for (int b = a + 1; b < 4; ++b) {
      double cross = 0;
      for (size_t i = 0; i < g[a].size(); ++i) cross += g[a][i] * g[b][i];
      EXPECT_NEAR(cross / m, 0.0, limit) << "streams " << a << " and " << b;
    }
  }
}

}  // namespace
