// Natural-C kernels against the float specification (algo/tracking/FloatFmepfKernels, the
// tracker's reference) on random inputs: histograms identical, resampling indices identical to the
// exact answer (and the float's, away from its own rounding), and every coefficient, weight and
// state within the bound its kernel header states. The largest error seen is printed beside the
// bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "algo/tracking/float_fmepf_kernels.hpp"

extern "C" {
#include "dsp_kernels/fmepf/bhattacharyya.h"
#include "dsp_kernels/fmepf/fmepf_model.h"
#include "dsp_kernels/fmepf/fmepf_tables.h"
#include "dsp_kernels/fmepf/hist_uv_uyvy.h"
#include "dsp_kernels/fmepf/particle_weights.h"
#include "dsp_kernels/fmepf/propagate_cv.h"
#include "dsp_kernels/fmepf/resample_q31.h"
#include "dsp_kernels/fmepf/roi_match.h"
}

namespace omninav {
namespace {

constexpr int kCases = 2000;

uint32_t draw(std::mt19937& rng, uint32_t range) { return static_cast<uint32_t>(rng()) % range; }

// A UYVY frame of noise with a few flat-coloured blocks (landmark-like histograms).
std::vector<uint8_t> random_frame(std::mt19937& rng, int w, int h) {
  std::vector<uint8_t> f(static_cast<size_t>(2 * w * h));
  for (auto& b : f) b = static_cast<uint8_t>(96 + draw(rng, 64));
  for (int blob = 0; blob < 3; ++blob) {
    const int bx = static_cast<int>(draw(rng, static_cast<uint32_t>(w - 8))), by = static_cast<int>(draw(rng, static_cast<uint32_t>(h - 8)));
    const uint8_t u = static_cast<uint8_t>(draw(rng, 256)), v = static_cast<uint8_t>(draw(rng, 256));
    for (int y = by; y < by + 8; ++y)
      for (int x = bx & ~1; x < bx + 8; x += 2) {
        f[static_cast<size_t>(2 * (y * w + x))] = u;
        f[static_cast<size_t>(2 * (y * w + x) + 2)] = v;
      }
  }
  return f;
}

// bhattacharyya.h's worst-case bound for K non-zero bins and `total` pixels
double rho_bound(int k, int total) {
  return std::ldexp(std::sqrt(static_cast<double>(k) / total), -10) + std::ldexp(std::sqrt(k), -16) + std::ldexp(1.0, -15);
}

std::vector<float> normalized_hist(const std::vector<uint16_t>& h) {
  double s = 0;
  for (uint16_t c : h) s += c;
  std::vector<float> q(h.size());
  for (size_t b = 0; b < h.size(); ++b) q[b] = static_cast<float>(h[b] / s);
  return q;
}

TEST(FixedVsFloat, HistogramsIdenticalCoefficientsWithinTheBound) {
  std::mt19937 rng(7001);
  double worst = 0.0, worst_ratio = 0.0;
  for (int c = 0; c < kCases; ++c) {
    const int fw = 64, fh = 48;
    const auto frame = random_frame(rng, fw, fh);
    const int shift = 3 + static_cast<int>(draw(rng, 3));
    const int nbins = (256 >> shift) * (256 >> shift);
    const int w = 1 + static_cast<int>(draw(rng, 40)), h = 1 + static_cast<int>(draw(rng, 40));
    const int x0 = static_cast<int>(draw(rng, static_cast<uint32_t>(fw - w + 1))), y0 = static_cast<int>(draw(rng, static_cast<uint32_t>(fh - h + 1)));
    std::vector<uint16_t> fixed(static_cast<size_t>(nbins)), ref(static_cast<size_t>(nbins)), model_hist(static_cast<size_t>(nbins));
    ASSERT_EQ(hist_uv_uyvy_cn(frame.data(), 2 * fw, x0, y0, w, h, shift, fixed.data(), nullptr), 0);
    FloatFmepfKernels spec;
    // the model: another window of the same frame
    const int mx = static_cast<int>(draw(rng, static_cast<uint32_t>(fw - 16))), my = static_cast<int>(draw(rng, static_cast<uint32_t>(fh - 16)));
    hist_uv_uyvy_cn(frame.data(), 2 * fw, mx, my, 16, 16, shift, model_hist.data(), nullptr);
    const auto q = normalized_hist(model_hist);
    spec.set_model(q.data(), shift);
    spec.hist_uv_uyvy(frame.data(), 2 * fw, x0, y0, w, h, ref.data());
    ASSERT_EQ(fixed, ref) << "case " << c;
    std::vector<int16_t> m(static_cast<size_t>(nbins));
    fmepf_model_q15(q.data(), nbins, m.data());
    const double rho_fixed = bhattacharyya_q15_cn(fixed.data(), m.data(), nbins, w * h, nullptr) / 32768.0;
    const double rho_float = spec.bhattacharyya(ref.data(), w * h);
    int k = 0;
    for (uint16_t v : fixed) k += v != 0;
    const double bound = rho_bound(k, w * h) + 1e-6;  // + the float reference's own rounding
    ASSERT_LE(std::abs(rho_fixed - rho_float), bound) << "case " << c;
    worst = std::max(worst, std::abs(rho_fixed - rho_float));
    worst_ratio = std::max(worst_ratio, std::abs(rho_fixed - rho_float) / bound);
  }
  std::printf("bhattacharyya: max |fixed - float| = %.3g (%.1f%% of the worst-case bound at most)\n", worst, 100 * worst_ratio);
  RecordProperty("rho_max_abs_error", std::to_string(worst));
}

TEST(FixedVsFloat, RoiMatchPicksAFloatOptimalPosition) {
  std::mt19937 rng(7002);
  double worst_map = 0.0;
  for (int c = 0; c < 300; ++c) {
    const int fw = 64, fh = 48, shift = 4, nbins = 256;
    const auto frame = random_frame(rng, fw, fh);
    const int win = 6 + static_cast<int>(draw(rng, 12));
    const int roi_w = win + static_cast<int>(draw(rng, 16)), roi_h = win + static_cast<int>(draw(rng, 16));
    const int rx = static_cast<int>(draw(rng, static_cast<uint32_t>(fw - roi_w + 1))), ry = static_cast<int>(draw(rng, static_cast<uint32_t>(fh - roi_h + 1)));
    std::vector<uint16_t> model_hist(nbins), scratch(6 * nbins);
    hist_uv_uyvy_cn(frame.data(), 2 * fw, static_cast<int>(draw(rng, static_cast<uint32_t>(fw - win))), static_cast<int>(draw(rng, static_cast<uint32_t>(fh - win))), win, win, shift, model_hist.data(), nullptr);
    const auto q = normalized_hist(model_hist);
    FloatFmepfKernels spec;
    spec.set_model(q.data(), shift);
    std::vector<int16_t> m(nbins);
    fmepf_model_q15(q.data(), nbins, m.data());
    const size_t positions = static_cast<size_t>((roi_w - win + 1) * (roi_h - win + 1));
    std::vector<int16_t> map_fixed(positions);
    std::vector<float> map_float(positions);
    roi_match_result best{};
    ASSERT_EQ(roi_match_cn(frame.data(), 2 * fw, rx, ry, roi_w, roi_h, win, win, shift, m.data(), map_fixed.data(), &best, scratch.data()), 0);
    const RoiMatchResult ref = spec.roi_match(frame.data(), 2 * fw, rx, ry, roi_w, roi_h, win, win, map_float.data());
    const double bound = rho_bound(std::min(nbins, win * win), win * win) + 1e-5;  // + float incremental rounding
    for (size_t p = 0; p < positions; ++p) {
      ASSERT_LE(std::abs(map_fixed[p] / 32768.0 - map_float[p]), bound) << "case " << c << " position " << p;
      worst_map = std::max(worst_map, std::abs(map_fixed[p] / 32768.0 - map_float[p]));
    }
    const size_t chosen = static_cast<size_t>((best.y0 - ry) * (roi_w - win + 1) + (best.x0 - rx));
    ASSERT_GE(map_float[chosen], ref.score - 2 * bound) << "case " << c;  // the fixed choice is float-optimal within 2 bounds
  }
  std::printf("roi_match: max |fixed - float| over all score maps = %.3g\n", worst_map);
}

TEST(FixedVsFloat, WeightsWithinTheBound) {
  std::mt19937 rng(7003);
  double worst = 0.0, worst_ratio = 0.0;
  for (int c = 0; c < kCases; ++c) {
    const int n = 1 + static_cast<int>(draw(rng, 200));
    const int k_q8 = static_cast<int>(draw(rng, 32768));
    std::vector<int16_t> rho(static_cast<size_t>(n));
    std::vector<uint32_t> w(static_cast<size_t>(n));
    std::vector<float> rho_f(static_cast<size_t>(n)), w_f(static_cast<size_t>(n));
    const int centre = static_cast<int>(draw(rng, 32768)), spread = 1 + static_cast<int>(draw(rng, 8000));
    const bool uniform_prior = draw(rng, 2) == 0;
    for (int i = 0; i < n; ++i) {
      rho[i] = static_cast<int16_t>(std::clamp(centre + static_cast<int>(draw(rng, static_cast<uint32_t>(2 * spread))) - spread, 0, 32767));
      w[i] = uniform_prior ? 0x80000000u / static_cast<uint32_t>(n) : draw(rng, 0xC0000000u / static_cast<uint32_t>(n));
      rho_f[i] = static_cast<float>(rho[i] / 32768.0);
      w_f[i] = static_cast<float>(w[i] / 2147483648.0);
    }
    const std::vector<float> prior = w_f;
    ASSERT_EQ(particle_weights_cn(rho.data(), n, k_q8, w.data()), 0);
    FloatFmepfKernels spec;
    spec.weigh_particles(rho_f.data(), n, static_cast<float>(k_q8 / 256.0), w_f.data());
    // S_float = sum prior_j p_j, computed here in double
    double rho_max = 0, s = 0, prior_sum = 0;
    for (int i = 0; i < n; ++i) rho_max = std::max(rho_max, rho[i] / 32768.0);
    for (int i = 0; i < n; ++i) {
      s += prior[i] * std::exp(-(rho_max - rho[i] / 32768.0) * (k_q8 / 256.0));
      prior_sum += prior[i];
    }
    if (s < 1e-30) continue;  // all-zero prior: both go uniform (checked in the kernel tests)
    for (int i = 0; i < n; ++i) {
      const double bound = (PARTICLE_WEIGHTS_LIKELIHOOD_EPS * (prior[i] + w_f[i] * prior_sum) + std::ldexp(1.0 + static_cast<double>(n) * w_f[i], -32)) / s +
                           std::ldexp(1.0, -31) + 2e-6 * w_f[i];  // + the float reference's own rounding
      const double err = std::abs(w[i] / 2147483648.0 - w_f[i]);
      ASSERT_LE(err, bound) << "case " << c << " particle " << i << " n=" << n << " k_q8=" << k_q8 << " w=" << w_f[i] << " prior=" << prior[i] << " s=" << s << " rho=" << rho[i] << " err=" << err << " bound=" << bound;
      worst = std::max(worst, err);
      worst_ratio = std::max(worst_ratio, err / bound);
    }
  }
  std::printf("weights: max |fixed - float| = %.3g (%.1f%% of the bound at most)\n", worst, 100 * worst_ratio);
}

TEST(FixedVsFloat, ResamplingIndicesIdentical) {
  std::mt19937 rng(7004);
  int mismatches_vs_float = 0, pointers = 0;
  for (int c = 0; c < kCases; ++c) {
    const int n = 1 + static_cast<int>(draw(rng, 200));
    std::vector<uint32_t> w(static_cast<size_t>(n));
    uint64_t total = 0;
    for (auto& v : w) total += (v = draw(rng, 0xC0000000u / static_cast<uint32_t>(n)));
    const uint16_t u = static_cast<uint16_t>(draw(rng, 65536));
    std::vector<uint16_t> parent(static_cast<size_t>(n));
    ASSERT_EQ(resample_q31_cn(w.data(), n, &u, 0, parent.data()), 0);
    // double reference on the same inputs: pointer (u + j) / n against cumulative / total
    double cumulative = 0;
    int i = 0;
    std::vector<float> wf(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) wf[k] = static_cast<float>(w[k] / static_cast<double>(total));
    std::vector<int> idx(static_cast<size_t>(n));
    FloatFmepfKernels().resample_systematic(wf.data(), n, static_cast<float>(u / 65536.0), idx.data());
    cumulative = static_cast<double>(w[0]);
    for (int j = 0; j < n; ++j) {
      const double pointer = (j + u / 65536.0) / n * static_cast<double>(total);
      while (pointer >= cumulative && i < n - 1) cumulative += w[++i];
      ASSERT_EQ(parent[j], i) << "case " << c << " pointer " << j;
      mismatches_vs_float += idx[j] != parent[j];
      ++pointers;
    }
  }
  // the float32 reference accumulates rounding in its running sum: it may differ at pointers that
  // fall within ~1e-6 of a boundary; the fixed kernel is exact.
  std::printf("resampling: identical to the exact double reference; float32 reference differs at %d of %d pointers\n",
              mismatches_vs_float, pointers);
  EXPECT_LE(mismatches_vs_float, pointers / 1000);
}

TEST(FixedVsFloat, PropagationWithinTheBound) {
  std::mt19937 rng(7005);
  double worst_pos = 0.0;
  for (int c = 0; c < kCases; ++c) {
    const int n = 1 + static_cast<int>(draw(rng, 100));
    const int sp = static_cast<int>(draw(rng, 8 * 256)), sv = static_cast<int>(draw(rng, 4 * 256));
    std::vector<int32_t> q[4];
    std::vector<float> f[4];
    for (int p = 0; p < 4; ++p) {
      q[p].resize(static_cast<size_t>(n));
      f[p].resize(static_cast<size_t>(n));
      for (int i = 0; i < n; ++i) {
        q[p][i] = static_cast<int32_t>(draw(rng, p < 2 ? (600u << 16) : (20u << 16))) - (p < 2 ? 0 : (10 << 16));
        f[p][i] = static_cast<float>(q[p][i] / 65536.0);
      }
    }
    uint32_t state = static_cast<uint32_t>(rng()) | 1u, replay = state;
    ASSERT_EQ(propagate_cv_cn(q[0].data(), q[1].data(), q[2].data(), q[3].data(), n, sp, sv, &state), 0);
    // the same draws through the exact inverse CDF (bisection on erfc, as the table's definition)
    std::vector<uint16_t> index(static_cast<size_t>(4 * n));
    propagate_cv_draws(&replay, n, index.data());  // the kernel's draws (four streams)
    ASSERT_EQ(replay, state);                       // ... advancing the state as the kernel did
    std::vector<float> g(index.size());
    for (size_t k = 0; k < g.size(); ++k) {
      float& v = g[k];
      const double p = (index[k] + 0.5) / 1024.0;
      double lo = -10, hi = 10;
      for (int it = 0; it < 100; ++it) ((0.5 * std::erfc(-0.5 * (lo + hi) / std::sqrt(2.0)) < p) ? lo : hi) = 0.5 * (lo + hi);
      v = static_cast<float>(0.5 * (lo + hi));
    }
    FloatFmepfKernels().propagate_cv(f[0].data(), f[1].data(), f[2].data(), f[3].data(), n, g.data(), static_cast<float>(sp / 256.0),
                                     static_cast<float>(sv / 256.0));
    const double dv_bound = sv / 256.0 * std::ldexp(1.0, -13) + std::ldexp(1.0, -17);
    const double dx_bound = dv_bound + sp / 256.0 * std::ldexp(1.0, -13) + std::ldexp(1.0, -17);
    for (int i = 0; i < n; ++i) {
      for (int p = 0; p < 4; ++p) {
        const double float_eps = 1e-6 * std::abs(f[p][i]) + 1e-6;  // float32 rounding of values up to 600 px
        ASSERT_LE(std::abs(q[p][i] / 65536.0 - f[p][i]), (p < 2 ? dx_bound : dv_bound) + float_eps * 4)
            << "case " << c << " particle " << i << " component " << p;
      }
      worst_pos = std::max(worst_pos, std::abs(q[0][i] / 65536.0 - f[0][i]));
    }
  }
  std::printf("propagation: max |x fixed - x float| = %.3g px\n", worst_pos);
}

}  // namespace
}  // namespace omninav
