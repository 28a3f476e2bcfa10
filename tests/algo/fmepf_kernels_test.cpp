// The float tracker kernels against brute-force definitions (fmepf_kernels.hpp).
#include "algo/tracking/float_fmepf_kernels.hpp"
#include "tests/algo/tracker_scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace omninav {
namespace {

std::vector<float> uniform_model(int bin_shift) {
  const int n = (256 >> bin_shift) * (256 >> bin_shift);
  return std::vector<float>(static_cast<size_t>(n), 1.0f / static_cast<float>(n));
}

// A normalised model from a window of a frame, through the kernel under test's own histogram.
std::vector<float> model_of(FloatFmepfKernels& k, const Frame& f, int x0, int y0, int w, int h) {
  const int n = (256 >> k.bin_shift()) * (256 >> k.bin_shift());
  std::vector<uint16_t> hist(static_cast<size_t>(n));
  k.hist_uv_uyvy(f.uyvy.data, static_cast<int>(f.uyvy.step), x0, y0, w, h, hist.data());
  std::vector<float> q(static_cast<size_t>(n));
  for (int b = 0; b < n; ++b) q[b] = static_cast<float>(hist[b]) / static_cast<float>(w * h);
  return q;
}

TEST(FmepfKernels, HistogramIsUMajorCountsOfPixels) {
  FloatFmepfKernels k;
  k.set_model(uniform_model(4).data(), 4);
  const Frame f = test::render_scene(64, 48, {}, 0.0, 1);  // flat U = V = 128
  std::vector<uint16_t> hist(32 * 32);  // room for the 32-bin case below
  k.hist_uv_uyvy(f.uyvy.data, static_cast<int>(f.uyvy.step), 3, 5, 7, 9, hist.data());
  EXPECT_EQ(hist[8 * 16 + 8], 63);
  EXPECT_EQ(std::accumulate(hist.begin(), hist.begin() + 256, 0), 63);

  Frame g = f;
  g.uyvy = f.uyvy.clone();
  // Pair (4, 5) of row 0 gets U = 115 (bin 7), V = 165 (bin 10): both of its pixels take it.
  g.uyvy.ptr<uint8_t>(0)[8] = 115;
  g.uyvy.ptr<uint8_t>(0)[10] = 165;
  k.hist_uv_uyvy(g.uyvy.data, static_cast<int>(g.uyvy.step), 5, 0, 3, 1, hist.data());  // odd x0
  EXPECT_EQ(hist[7 * 16 + 10], 1);
  EXPECT_EQ(hist[8 * 16 + 8], 2);
  k.hist_uv_uyvy(g.uyvy.data, static_cast<int>(g.uyvy.step), 4, 0, 2, 1, hist.data());
  EXPECT_EQ(hist[7 * 16 + 10], 2);

  k.set_model(uniform_model(3).data(), 3);  // 32 bins per axis: U 115 -> 14, V 165 -> 20
  k.hist_uv_uyvy(g.uyvy.data, static_cast<int>(g.uyvy.step), 4, 0, 2, 1, hist.data());
  EXPECT_EQ(hist[14 * 32 + 20], 2);
}

TEST(FmepfKernels, BhattacharyyaIdentities) {
  FloatFmepfKernels k;
  std::vector<float> q(256, 0.0f);
  q[10] = 0.25f;
  q[20] = 0.75f;
  k.set_model(q.data(), 4);
  std::vector<uint16_t> same(256, 0), scaled(256, 0), disjoint(256, 0), half(256, 0);
  same[10] = 1, same[20] = 3;
  scaled[10] = 100, scaled[20] = 300;
  disjoint[11] = 40;
  half[10] = 2, half[30] = 2;  // p = (0.5 at 10, 0.5 at 30): rho = sqrt(0.5 * 0.25)
  EXPECT_NEAR(k.bhattacharyya(same.data(), 4), 1.0f, 1e-6f);
  EXPECT_NEAR(k.bhattacharyya(scaled.data(), 400), 1.0f, 1e-6f);
  EXPECT_EQ(k.bhattacharyya(disjoint.data(), 40), 0.0f);
  EXPECT_NEAR(k.bhattacharyya(half.data(), 4), std::sqrt(0.125f), 1e-6f);
}

TEST(FmepfKernels, RoiMatchEqualsBruteForceEverywhere) {
  FloatFmepfKernels k;
  const Frame f = test::render_scene(120, 90, {test::red_disc(61.3, 40.7), test::yellow_disc(30, 60, 9)}, 6.0, 7);
  k.set_model(uniform_model(4).data(), 4);
  const std::vector<float> q = model_of(k, f, 46, 26, 31, 29);  // odd sizes exercise the pair split
  k.set_model(q.data(), 4);
  const int roi_x0 = 21, roi_y0 = 13, roi_w = 77, roi_h = 60, ww = 31, wh = 29;
  const int nx = roi_w - ww + 1, ny = roi_h - wh + 1;
  std::vector<float> map(static_cast<size_t>(nx * ny), -1.0f);
  const RoiMatchResult best = k.roi_match(f.uyvy.data, static_cast<int>(f.uyvy.step), roi_x0, roi_y0,
                                          roi_w, roi_h, ww, wh, map.data());
  std::vector<uint16_t> hist(256);
  float best_brute = -1.0f;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      k.hist_uv_uyvy(f.uyvy.data, static_cast<int>(f.uyvy.step), roi_x0 + i, roi_y0 + j, ww, wh, hist.data());
      const float rho = k.bhattacharyya(hist.data(), ww * wh);
      ASSERT_NEAR(map[j * nx + i], rho, 2e-5f) << i << "," << j;
      best_brute = std::max(best_brute, rho);
    }
  }
  EXPECT_NEAR(best.score, best_brute, 2e-5f);
  EXPECT_EQ(map[(best.y0 - roi_y0) * nx + (best.x0 - roi_x0)], best.score);
  EXPECT_NEAR(map[(26 - roi_y0) * nx + (46 - roi_x0)], 1.0f, 1e-5f);  // the model's own window
  // the best window overlaps the model's (several near-identical windows may tie at rho ~ 1)
  EXPECT_LE(std::abs(best.x0 - 46), 8);
  EXPECT_LE(std::abs(best.y0 - 26), 8);
}

TEST(FmepfKernels, WindowCoefficientsComposeHistogramAndRho) {
  FloatFmepfKernels k;
  const Frame f = test::render_scene(80, 60, {test::red_disc(40, 30)}, 4.0, 3);
  k.set_model(uniform_model(4).data(), 4);
  const std::vector<float> q = model_of(k, f, 25, 15, 30, 30);
  k.set_model(q.data(), 4);
  const int xs[3] = {25, 0, 49}, ys[3] = {15, 0, 29};
  float rho[3];
  k.window_coefficients(f.uyvy.data, static_cast<int>(f.uyvy.step), xs, ys, 3, 30, 30, rho);
  EXPECT_NEAR(rho[0], 1.0f, 1e-5f);
  EXPECT_LT(rho[1], 0.8f);
  EXPECT_GT(rho[1], 0.0f);  // background pixels are part of the model too
  EXPECT_LT(rho[2], rho[0]);
}

TEST(FmepfKernels, WeightedCentroidFindsSubPixelDiscCentre) {
  FloatFmepfKernels k;
  k.set_model(uniform_model(4).data(), 4);
  const Frame f = test::render_scene(80, 60, {test::red_disc(40.25, 29.5)}, 0.0, 1);
  std::vector<float> weight(256, 0.0f);
  weight[7 * 16 + 10] = 1.0f;  // the red bin only
  float cx = 0.0f, cy = 0.0f;
  const float total = k.weighted_centroid(f.uyvy.data, static_cast<int>(f.uyvy.step), 20, 10, 40, 40,
                                          weight.data(), &cx, &cy);
  EXPECT_GT(total, 300.0f);
  EXPECT_NEAR(cx, 40.25f, 0.3f);
  EXPECT_NEAR(cy, 29.5f, 0.3f);
  std::fill(weight.begin(), weight.end(), 0.0f);
  EXPECT_EQ(k.weighted_centroid(f.uyvy.data, static_cast<int>(f.uyvy.step), 20, 10, 41, 40, weight.data(), &cx, &cy), 0.0f);
  EXPECT_FLOAT_EQ(cx, 40.0f);
  EXPECT_FLOAT_EQ(cy, 29.5f);
}

TEST(FmepfKernels, WeightedCentroidIsThePixelByPixelSumAtOddEdgesToo) {
  // The kernel looks a UYVY pair's bin up once; its floats must be those of the definition summed
  // pixel by pixel in x order, with a window starting or ending inside a pair, and nothing for w = 0.
  FloatFmepfKernels k;
  k.set_model(uniform_model(4).data(), 4);
  const Frame f = test::render_scene(80, 60, {test::red_disc(40.25, 29.5)}, 6.0, 5);
  std::vector<float> weight(256);
  for (int b = 0; b < 256; ++b) weight[static_cast<size_t>(b)] = static_cast<float>((b * 37) % 11) / 7.0f;
  const int stride = static_cast<int>(f.uyvy.step);
  for (const int x0 : {19, 20}) {
    for (const int w : {0, 1, 2, 7, 30, 31}) {
      float sw = 0.0f, sx = 0.0f, sy = 0.0f;
      for (int y = 12; y < 12 + 20; ++y) {
        const uint8_t* row = f.uyvy.data + static_cast<std::ptrdiff_t>(y) * stride;
        float row_w = 0.0f;
        for (int x = x0; x < x0 + w; ++x) {
          const uint8_t* pair = row + (x & ~1) * 2;
          const float wb = weight[static_cast<size_t>((pair[0] >> 4) * 16 + (pair[2] >> 4))];
          row_w += wb;
          sx += wb * static_cast<float>(x);
        }
        sw += row_w;
        sy += row_w * static_cast<float>(y);
      }
      float cx = -1.0f, cy = -1.0f;
      const float total = k.weighted_centroid(f.uyvy.data, stride, x0, 12, w, 20, weight.data(), &cx, &cy);
      EXPECT_EQ(total, sw) << "x0 " << x0 << " w " << w;
      if (sw > 0.0f) {
        EXPECT_EQ(cx, sx / sw) << "x0 " << x0 << " w " << w;
        EXPECT_EQ(cy, sy / sw) << "x0 " << x0 << " w " << w;
      }
    }
  }
}

TEST(FmepfKernels, WeighParticlesIsNummiaroLikelihoodNormalised) {
  FloatFmepfKernels k;
  const float rho[3] = {0.9f, 0.8f, 0.5f};
  float w[3] = {0.5f, 0.25f, 0.25f};
  const float s2 = 2.0f * 0.1f * 0.1f;
  const float ess = k.weigh_particles(rho, 3, 1.0f / s2, w);
  const double e0 = 0.5 * std::exp(-0.1 / s2), e1 = 0.25 * std::exp(-0.2 / s2), e2 = 0.25 * std::exp(-0.5 / s2);
  const double sum = e0 + e1 + e2;
  EXPECT_NEAR(w[0], e0 / sum, 1e-6);
  EXPECT_NEAR(w[1], e1 / sum, 1e-6);
  EXPECT_NEAR(w[2], e2 / sum, 1e-6);
  EXPECT_NEAR(ess, 1.0 / (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]), 1e-4);

  float zero[3] = {0.0f, 0.0f, 0.0f};  // a degenerate prior falls back to uniform
  EXPECT_FLOAT_EQ(k.weigh_particles(rho, 3, 1.0f / s2, zero), 3.0f);
  EXPECT_FLOAT_EQ(zero[1], 1.0f / 3.0f);
  const float far[2] = {1.0f, 0.0f};  // exp(-1/0.0002) would underflow without the max shift
  float w2[2] = {0.5f, 0.5f};
  k.weigh_particles(far, 2, 1.0f / 0.0002f, w2);
  EXPECT_FLOAT_EQ(w2[0], 1.0f);
}

TEST(FmepfKernels, ResamplingFollowsTheWeights) {
  FloatFmepfKernels k;
  const float one_hot[4] = {0.0f, 1.0f, 0.0f, 0.0f};
  int idx[4];
  k.resample_systematic(one_hot, 4, 0.999f, idx);
  for (int i : idx) EXPECT_EQ(i, 1);
  const float u[4] = {0.0f, 0.3f, 0.6f, 0.99f};
  k.resample_stratified(one_hot, 4, u, idx);
  for (int i : idx) EXPECT_EQ(i, 1);

  const float flat[5] = {0.2f, 0.2f, 0.2f, 0.2f, 0.2f};
  int idx5[5];
  k.resample_systematic(flat, 5, 0.5f, idx5);
  for (int j = 0; j < 5; ++j) EXPECT_EQ(idx5[j], j);

  // Systematic keeps each particle floor(n w) or ceil(n w) times.
  const int n = 100;
  std::vector<float> w(n);
  for (int i = 0; i < n; ++i) w[i] = static_cast<float>(i + 1);
  const float total = std::accumulate(w.begin(), w.end(), 0.0f);
  for (float& x : w) x /= total;
  std::vector<int> out(n), count(n, 0);
  k.resample_systematic(w.data(), n, 0.37f, out.data());
  for (int i : out) ++count[i];
  for (int i = 0; i < n; ++i) {
    EXPECT_GE(count[i], static_cast<int>(std::floor(n * w[i])) - 1) << i;
    EXPECT_LE(count[i], static_cast<int>(std::ceil(n * w[i])) + 1) << i;
  }
  EXPECT_TRUE(std::is_sorted(out.begin(), out.end()));
}

TEST(FmepfKernels, PropagationIsConstantVelocityPlusScaledNoise) {
  FloatFmepfKernels k;
  float x[2] = {10, 20}, y[2] = {5, 6}, vx[2] = {3, -1}, vy[2] = {0, 2};
  const float g[8] = {0, 0, 0, 0, 1, -1, 0.5f, 2};
  k.propagate_cv(x, y, vx, vy, 2, g, 2.0f, 0.5f);
  EXPECT_FLOAT_EQ(x[0], 13);
  EXPECT_FLOAT_EQ(y[0], 5);
  EXPECT_FLOAT_EQ(vx[1], -0.5f);
  EXPECT_FLOAT_EQ(vy[1], 1.5f);
  EXPECT_FLOAT_EQ(x[1], 20 - 0.5f + 1.0f);
  EXPECT_FLOAT_EQ(y[1], 6 + 1.5f + 4.0f);
}

}  // namespace
}  // namespace omninav
