// Resampling kernel: intrinsic == natural on >= 5000 random weight sets (systematic and
// stratified), the exact-rational definition checked independently, and the edge cases; the
// intrinsic form's counting walk (resample_q31.c) also on boundaries at and just past a pointer
// and totals near 2^32, where its quotient estimate is one short.
#include <gtest/gtest.h>

#include <algorithm>

#include "dsp_kernels/fmepf/resample_q31.h"
#include "tests/dsp_kernels/kernel_harness.hpp"

namespace {

using kernel_test::GuardedBuffer;
using kernel_test::Rng;

// The definition, by brute force: parent j = first i with (j + u_j) / n < C_i / T, compared as
// integers (uint64_t: both sides < 2^58; no shared code with the kernels).
std::vector<uint16_t> by_definition(const std::vector<uint32_t>& w, const std::vector<uint16_t>& u, int stride) {
  const int n = static_cast<int>(w.size());
  uint64_t total = 0;
  for (uint32_t v : w) total += v;
  std::vector<uint16_t> parent(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) {
    const uint64_t lhs = (static_cast<uint64_t>(j) * 65536u + u[static_cast<size_t>(j * stride)]) * total;
    uint64_t cumulative = 0;
    int i = 0;
    for (; i < n; ++i) {
      cumulative += w[static_cast<size_t>(i)];
      if (lhs < cumulative * static_cast<unsigned>(n) * 65536) break;
    }
    parent[static_cast<size_t>(j)] = static_cast<uint16_t>(std::min(i, n - 1));
  }
  return parent;
}

struct ResampleCase {
  std::vector<uint32_t> w;
  std::vector<uint16_t> u;
  int stride;
};

ResampleCase random_case(Rng& rng) {
  const int n = rng.uniform(1, 200);
  ResampleCase c{std::vector<uint32_t>(static_cast<size_t>(n)), {}, rng.uniform(0, 1)};
  const int style = rng.uniform(0, 3);
  for (auto& v : c.w) {
    if (style == 0) v = 0x80000000u / static_cast<uint32_t>(n);                 // uniform
    else if (style == 1) v = rng.next() % (0xFFFFFFFFu / static_cast<uint32_t>(n));
    else if (style == 2) v = rng.chance(80) ? 0u : rng.next() % (0xFFFFFFFFu / static_cast<uint32_t>(n));  // sparse
    else v = 0;                                                                  // all zero
  }
  if (style == 3 && rng.chance(50)) c.w[static_cast<size_t>(rng.uniform(0, n - 1))] = 0x80000000u;  // one-hot
  c.u.resize(c.stride ? static_cast<size_t>(n) : 1u);
  for (auto& v : c.u) v = static_cast<uint16_t>(rng.chance(10) ? (rng.chance(50) ? 0 : 65535) : rng.next());
  return c;
}

template <typename Kernel>
GuardedBuffer<uint16_t> run(Kernel kernel, const ResampleCase& c, int* status) {
  GuardedBuffer<uint32_t> w(c.w.size());
  std::copy(c.w.begin(), c.w.end(), w.data());
  GuardedBuffer<uint16_t> parent(c.w.size());
  parent.poison();
  *status = kernel(w.data(), static_cast<int>(c.w.size()), c.u.data(), c.stride, parent.data());
  return parent;
}

TEST(ResampleQ31, IntrinsicEqualsNaturalEqualsDefinition) {
  Rng rng(6401);
  for (int i = 0; i < kernel_test::kRandomCases; ++i) {
    const ResampleCase c = random_case(rng);
    int sn = 1, si = 1;
    const auto pn = run(resample_q31_cn, c, &sn);
    const auto pi = run(resample_q31, c, &si);
    ASSERT_EQ(sn, 0);
    ASSERT_EQ(si, 0);
    ASSERT_TRUE(pn.same_bytes(pi)) << "case " << i;
    ASSERT_TRUE(pi.guards_intact());
    const auto expected = by_definition(c.w, c.u, c.stride);
    ASSERT_EQ(std::memcmp(expected.data(), pn.data(), expected.size() * 2), 0) << "case " << i;
  }
}

// Weights k_i m with sum k_i = n make every C_i n / T an integer (boundaries on the pointers of
// u = 0); adding 1 to w_0 puts each just past one (C_i n - q T = n - q, tiny against T), where
// the counting walk's estimate of q is one short and its second candidate pointer decides. Up to
// n = RESAMPLE_MAX_N, T near 2^32.
TEST(ResampleQ31, CountingWalkEqualsTheWalkAtAndJustPastPointers) {
  Rng rng(6402);
  int just_past = 0;
  for (int i = 0; i < kernel_test::kRandomCases; ++i) {
    const int n = rng.chance(10) ? rng.uniform(1, RESAMPLE_MAX_N) : rng.uniform(1, 200);
    const bool past = rng.chance(50);
    ResampleCase c{std::vector<uint32_t>(static_cast<size_t>(n)), {}, rng.uniform(0, 1)};
    const uint32_t m = 0xFFFFFFFFu / static_cast<uint32_t>(n) - 1u;
    int left = n;
    for (int p = 0; p < n; ++p) {
      const int k = p == n - 1 ? left : std::min(left, rng.uniform(0, 2));
      left -= k;
      c.w[static_cast<size_t>(p)] = m * static_cast<uint32_t>(k);
    }
    if (past) c.w[0] += 1u;
    just_past += past ? 1 : 0;
    c.u.resize(c.stride ? static_cast<size_t>(n) : 1u);
    for (auto& v : c.u) v = static_cast<uint16_t>(rng.chance(70) ? 0 : rng.next());
    int sn = 1, si = 1;
    const auto pn = run(resample_q31_cn, c, &sn);
    const auto pi = run(resample_q31, c, &si);
    ASSERT_EQ(sn, 0);
    ASSERT_EQ(si, 0);
    ASSERT_TRUE(pn.same_bytes(pi)) << "case " << i << " n " << n;
    ASSERT_TRUE(pi.guards_intact());
  }
  EXPECT_GT(just_past, kernel_test::kRandomCases / 3);
}

TEST(ResampleQ31, UniformWeightsKeepEveryParticleAndOneHotTakesAll) {
  const int n = 100;
  ResampleCase uniform{std::vector<uint32_t>(n, 0x80000000u / n), {0}, 0};
  int status = 1;
  const auto p = run(resample_q31, uniform, &status);
  for (int j = 0; j < n; ++j) ASSERT_EQ(p[static_cast<size_t>(j)], j);
  ResampleCase one_hot{std::vector<uint32_t>(n, 0u), {65535}, 0};
  one_hot.w[42] = 0x80000000u;
  for (auto kernel : {resample_q31_cn, resample_q31}) {
    const auto q = run(kernel, one_hot, &status);
    for (int j = 0; j < n; ++j) ASSERT_EQ(q[static_cast<size_t>(j)], 42);
  }
  ResampleCase zero{std::vector<uint32_t>(n, 0u), {0}, 0};  // T = 0: every pointer past every boundary
  for (auto kernel : {resample_q31_cn, resample_q31}) {
    const auto z = run(kernel, zero, &status);
    for (int j = 0; j < n; ++j) ASSERT_EQ(z[static_cast<size_t>(j)], n - 1);
  }
}

TEST(ResampleQ31, RestrictionsRejected) {
  std::vector<uint32_t> w(4, 0xF0000000u);  // total over 2^32 - 1
  std::vector<uint16_t> u(4, 0), parent(4, 9);
  for (auto kernel : {resample_q31_cn, resample_q31}) {
    EXPECT_EQ(kernel(w.data(), 4, u.data(), 0, parent.data()), -1);
    EXPECT_EQ(kernel(w.data(), 0, u.data(), 0, parent.data()), -1);
    EXPECT_EQ(kernel(w.data(), 2, u.data(), 2, parent.data()), -1);
    EXPECT_EQ(parent[0], 9);
  }
}

}  // namespace
