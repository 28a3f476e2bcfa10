// dsp_kernels/measurement/particle_moments.h through the fixed engine (FixedFmepfKernels::
// cloud_statistics, squared_distances: what `--engine fixed` and the firmware compute for FMEPF 4a
// and 4d) against the moments computed in double from the same float cloud, within the bounds the
// header states; and the saturations it states.
#include "host_ref/fixed_engine/fixed_fmepf_kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

extern "C" {
#include "dsp_kernels/measurement/particle_moments.h"
}

namespace omninav {
namespace {

struct Cloud {
  std::vector<float> x, y, vx, vy, w;
};

Cloud random_cloud(std::mt19937& rng, int n, float cx, float cy, float spread) {
  std::normal_distribution<float> pos(0.0f, spread), vel(0.0f, 3.0f);
  std::uniform_real_distribution<float> prior(0.05f, 1.0f);
  Cloud c;
  float sum = 0.0f;
  for (int i = 0; i < n; ++i) {
    c.x.push_back(cx + pos(rng));
    c.y.push_back(cy + pos(rng));
    c.vx.push_back(1.5f + vel(rng));
    c.vy.push_back(-2.0f + vel(rng));
    c.w.push_back(prior(rng));
    sum += c.w.back();
  }
  for (float& w : c.w) w /= sum;
  return c;
}

double weighted_sum(const std::vector<float>& w, const std::vector<float>& v) {
  double s = 0.0;
  for (size_t i = 0; i < w.size(); ++i) s += static_cast<double>(w[i]) * v[i];
  return s;
}

TEST(ParticleMoments, CloudStatisticsWithinTheStatedBoundOfTheExactMoments) {
  std::mt19937 rng(11);
  const FixedFmepfKernels fixed;
  for (int n : {1, 2, 37, 100, 128}) {
    for (float spread : {0.3f, 4.0f, 40.0f}) {
      const Cloud c = random_cloud(rng, n, 612.7f, 33.1f, spread);
      const CloudStatistics s = fixed.cloud_statistics(c.x.data(), c.y.data(), c.vx.data(), c.vy.data(), c.w.data(), n);
      const double mx = weighted_sum(c.w, c.x), my = weighted_sum(c.w, c.y);
      const double vx = weighted_sum(c.w, c.vx), vy = weighted_sum(c.w, c.vy);
      double var_x = 0.0, var_y = 0.0, sum_dx2 = 0.0, sum_dy2 = 0.0;
      for (int i = 0; i < n; ++i) {
        const double dx = c.x[i] - mx, dy = c.y[i] - my;
        var_x += c.w[i] * dx * dx;
        var_y += c.w[i] * dy * dy;
        sum_dx2 += dx * dx;
        sum_dy2 += dy * dy;
      }
      // mean: Q16 rounding of each position (2^-17) and of the mean (2^-17), Q31 weights (2^-32 each
      // times |x|), the float output (2^-24 relative)
      const double mean_bound = 2.0 * std::ldexp(1.0, -17) + n * std::ldexp(1.0, -32) * 700.0 + 700.0 * std::ldexp(1.0, -24);
      EXPECT_NEAR(s.mean_x, mx, mean_bound) << n << " " << spread;
      EXPECT_NEAR(s.mean_y, my, mean_bound) << n << " " << spread;
      EXPECT_NEAR(s.speed, std::hypot(vx, vy), 4.0 * std::ldexp(1.0, -16) + n * std::ldexp(1.0, -32) * 20.0);
      // spread: Q15 weights (2^-16 each times d^2), Q8 deviations, the mean's rounding, isqrt's floor
      const auto std_bound = [&](double var, double sum_d2) {
        const double sd = std::sqrt(var);
        return std::ldexp(1.0, -16) * sum_d2 / std::max(sd, 1e-3) + 2.0 * std::ldexp(1.0, -8);
      };
      EXPECT_NEAR(s.std_x, std::sqrt(var_x), std_bound(var_x, sum_dx2)) << n << " " << spread;
      EXPECT_NEAR(s.std_y, std::sqrt(var_y), std_bound(var_y, sum_dy2)) << n << " " << spread;
    }
  }
}

TEST(ParticleMoments, FarCloudsDoNotOverflow) {
  // positions near the Q16.16 limit (+-32768 px) and a cloud split 20000 px apart: the 64-bit sums
  // hold (the header's bound), the deviations are below their +-32768 px saturation
  const int n = 4;
  std::vector<int32_t> x = {2147000000, 2147000000, -2147000000, -2147000000}, y = {0, 0, 0, 0};
  std::vector<int32_t> v = {0, 0, 0, 0};
  std::vector<uint32_t> w(n, 1u << 29);  // 1/4 each
  particle_moments m{};
  ASSERT_EQ(particle_cloud_moments_cn(x.data(), y.data(), v.data(), v.data(), w.data(), n, &m), 0);
  EXPECT_EQ(m.mean_x_q16, 0);
  // |d| = 32760.3 px, under the saturation: std = |d|
  EXPECT_NEAR(m.std_x_q8 / 256.0, 2147000000 / 65536.0, 1.0 / 128);
  EXPECT_EQ(m.std_y_q8, 0);
  EXPECT_EQ(particle_cloud_moments_cn(x.data(), y.data(), v.data(), v.data(), w.data(), 0, &m), -1);
  EXPECT_EQ(particle_cloud_moments_cn(x.data(), y.data(), v.data(), v.data(), w.data(), PARTICLE_MOMENTS_MAX_N + 1, &m), -1);
}

TEST(ParticleMoments, SquaredDistancesWithinTheBoundAndSaturatedBeyond256Px) {
  std::mt19937 rng(5);
  const FixedFmepfKernels fixed;
  const Cloud c = random_cloud(rng, 100, 301.2f, 455.9f, 6.0f);
  std::vector<float> x = c.x, y = c.y, d2(102);
  x.push_back(301.2f + 300.0f);  // 300 px away: saturated at 65536 px^2
  y.push_back(455.9f);
  x.push_back(301.2f);
  y.push_back(455.9f - 181.0f);  // 181^2 = 32761 px^2: below the saturation
  const double mx = 301.23456789, my = 455.87654321;
  const float nearest = fixed.squared_distances(x.data(), y.data(), 102, mx, my, d2.data());
  double exact_nearest = INFINITY;
  for (int i = 0; i < 102; ++i) {
    if (i == 100) continue;  // saturated, below
    const double dx = x[i] - mx, dy = y[i] - my, exact = dx * dx + dy * dy;
    if (i < 100) exact_nearest = std::min(exact_nearest, exact);
    // Q16 rounding of position and centre (2^-16 per axis together) times 2|d|, the UQ23.8 result
    const double bound = std::ldexp(1.0, -16) * 2.0 * (std::fabs(dx) + std::fabs(dy)) + std::ldexp(1.0, -9) + 1e-9;
    EXPECT_NEAR(d2[i], exact, bound) << i;
  }
  // the difference saturates at 2^24 - 1 in Q16 (256 px less 2^-16), d2 at 2^24 - 1 in UQ23.8
  EXPECT_GE(d2[100], 65535.99f);
  EXPECT_LE(d2[100], PARTICLE_D2_MAX_Q8 / 256.0f);
  EXPECT_NEAR(nearest, exact_nearest, 0.01);
  EXPECT_EQ(fixed.squared_distances(x.data(), y.data(), 0, mx, my, d2.data()), INFINITY);
}

}  // namespace
}  // namespace omninav
