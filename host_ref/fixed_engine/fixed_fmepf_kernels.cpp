#include "host_ref/fixed_engine/fixed_fmepf_kernels.hpp"

#include <algorithm>
#include <cmath>

extern "C" {
#include "dsp_kernels/fmepf/bhattacharyya.h"
#include "dsp_kernels/fmepf/fmepf_model.h"
#include "dsp_kernels/fmepf/fmepf_tables.h"
#include "dsp_kernels/fmepf/hist_uv_uyvy.h"
#include "dsp_kernels/fmepf/particle_weights.h"
#include "dsp_kernels/fmepf/propagate_cv.h"
#include "dsp_kernels/fmepf/resample_q31.h"
#include "dsp_kernels/fmepf/roi_match.h"
#include "dsp_kernels/measurement/distance_weights.h"
#include "dsp_kernels/measurement/particle_moments.h"
#include "dsp_kernels/measurement/weighted_centroid.h"
}

namespace omninav {
namespace {

constexpr double kQ15 = 32768.0;
constexpr double kQ16 = 65536.0;
constexpr double kQ31 = 2147483648.0;

int32_t to_fixed(double v, double scale, double lo, double hi) {
  const double r = std::floor(v * scale + 0.5);
  return static_cast<int32_t>(std::clamp(std::isfinite(r) ? r : 0.0, lo, hi));
}

// A weight in [0, 1] as Q31 (2^31 = 1.0), round to nearest.
uint32_t to_q31(double v) {
  const double r = std::floor(v * kQ31 + 0.5);
  return static_cast<uint32_t>(std::clamp(std::isfinite(r) ? r : 0.0, 0.0, kQ31));
}

}  // namespace

FixedFmepfKernels::FixedFmepfKernels(FixedKernelForm form, uint32_t noise_seed, std::shared_ptr<FixedKernelStats> stats,
                                     std::unique_ptr<FmepfKernels> reference)
    : form_(form),
      reference_(reference ? std::move(reference) : std::make_unique<FloatFmepfKernels>()),
      stats_(std::move(stats)),
      noise_state_(noise_seed) {}

const FmepfKernels& FixedFmepfKernels::reference() const {
  ++fallbacks_;
  if (stats_) ++stats_->float_fallbacks;
  return *reference_;
}

std::string FixedFmepfKernels::name() const {
  return form_ == FixedKernelForm::kIntrinsic ? "fixed" : "fixed-natural";
}

void FixedFmepfKernels::set_model(const float* model_prob, int bin_shift) {
  reference_->set_model(model_prob, bin_shift);  // validates bin_shift in [2, 6]; kept for the fallbacks
  bin_shift_ = bin_shift;
  model_q15_.resize(static_cast<size_t>(nbins()));
  fmepf_model_q15(model_prob, nbins(), model_q15_.data());
  hist_.assign(static_cast<size_t>(nbins()), 0);
  scratch_.assign(6 * static_cast<size_t>(nbins()), 0);
}

int FixedFmepfKernels::hist_into(const uint8_t* uyvy, int stride_bytes, int x0, int y0, int w, int h,
                                 uint16_t* hist) const {
  auto kernel = form_ == FixedKernelForm::kIntrinsic ? ::hist_uv_uyvy : ::hist_uv_uyvy_cn;
  return kernel(uyvy, stride_bytes, x0, y0, w, h, bin_shift_, hist, scratch_.data());
}

void FixedFmepfKernels::hist_uv_uyvy(const uint8_t* uyvy, int stride_bytes, int x0, int y0, int w, int h,
                                     uint16_t* hist) const {
  // the caller's buffer need not be 8-byte aligned: the kernel writes the member buffer
  if (hist_into(uyvy, stride_bytes, x0, y0, w, h, hist_.data()) != 0) {
    reference().hist_uv_uyvy(uyvy, stride_bytes, x0, y0, w, h, hist);
    return;
  }
  std::copy(hist_.begin(), hist_.end(), hist);
}

int32_t FixedFmepfKernels::rho_q15_of(const uint16_t* aligned_hist, int total) const {
  auto kernel = form_ == FixedKernelForm::kIntrinsic ? ::bhattacharyya_q15 : ::bhattacharyya_q15_cn;
  if (total > FMEPF_SQRT_LUT_SIZE - 1) return -1;
  return kernel(aligned_hist, model_q15_.data(), nbins(), total, nullptr);
}

float FixedFmepfKernels::bhattacharyya(const uint16_t* hist, int total) const {
  std::copy(hist, hist + nbins(), hist_.begin());
  const int32_t rho = rho_q15_of(hist_.data(), total);
  if (rho < 0) {
    return reference().bhattacharyya(hist, total);
  }
  return static_cast<float>(rho / kQ15);
}

void FixedFmepfKernels::window_coefficients(const uint8_t* uyvy, int stride_bytes, const int* x0s, const int* y0s,
                                            int n, int w, int h, float* rho) const {
  for (int i = 0; i < n; ++i) {
    const int32_t r = hist_into(uyvy, stride_bytes, x0s[i], y0s[i], w, h, hist_.data()) == 0
                          ? rho_q15_of(hist_.data(), w * h)
                          : -1;
    if (r < 0) {
        reference().window_coefficients(uyvy, stride_bytes, x0s + i, y0s + i, 1, w, h, rho + i);
    } else {
      rho[i] = static_cast<float>(r / kQ15);
    }
  }
}

RoiMatchResult FixedFmepfKernels::roi_match(const uint8_t* uyvy, int stride_bytes, int roi_x0, int roi_y0,
                                            int roi_w, int roi_h, int win_w, int win_h, float* score_map) const {
  auto kernel = form_ == FixedKernelForm::kIntrinsic ? ::roi_match : ::roi_match_cn;
  const size_t positions = static_cast<size_t>(std::max(0, (roi_w - win_w + 1) * (roi_h - win_h + 1)));
  if (score_map) score_q15_.resize(positions);
  roi_match_result best{};
  if (kernel(uyvy, stride_bytes, roi_x0, roi_y0, roi_w, roi_h, win_w, win_h, bin_shift_, model_q15_.data(),
             score_map ? score_q15_.data() : nullptr, &best, scratch_.data()) != 0) {
    return reference().roi_match(uyvy, stride_bytes, roi_x0, roi_y0, roi_w, roi_h, win_w, win_h, score_map);
  }
  if (score_map)
    for (size_t p = 0; p < positions; ++p) score_map[p] = static_cast<float>(score_q15_[p] / kQ15);
  return {best.x0, best.y0, static_cast<float>(best.rho_q15 / kQ15)};
}

float FixedFmepfKernels::weighted_centroid(const uint8_t* uyvy, int stride_bytes, int x0, int y0, int w, int h,
                                           const float* bin_weight, float* cx, float* cy) const {
  fg_q15_.resize(static_cast<size_t>(nbins()));
  for (int b = 0; b < nbins(); ++b) fg_q15_[b] = static_cast<uint16_t>(to_fixed(bin_weight[b], kQ15, 0.0, kQ15));
  weighted_centroid_result r{};
  if (weighted_centroid_cn(uyvy, stride_bytes, x0, y0, w, h, bin_shift_, fg_q15_.data(), &r) != 0)
    return reference().weighted_centroid(uyvy, stride_bytes, x0, y0, w, h, bin_weight, cx, cy);
  *cx = static_cast<float>(r.cx_q16 / kQ16);
  *cy = static_cast<float>(r.cy_q16 / kQ16);
  return static_cast<float>(r.total / kQ15);
}

void FixedFmepfKernels::weigh_by_distance(const float* d2, int n, float inv_two_sigma_sq, float* w) const {
  if (n <= 0) return;
  if (n > DISTANCE_WEIGHTS_MAX_N || !(inv_two_sigma_sq >= 0.0f) || inv_two_sigma_sq * 4096.0f > 65535.0f) {
    reference().weigh_by_distance(d2, n, inv_two_sigma_sq, w);
    return;
  }
  d2_q8_.resize(static_cast<size_t>(n));
  w_q31_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    d2_q8_[i] = to_fixed(d2[i], 256.0, 0.0, 2147483647.0);
    w_q31_[i] = to_q31(w[i]);
  }
  distance_weights_cn(d2_q8_.data(), n, static_cast<uint32_t>(to_fixed(inv_two_sigma_sq, 4096.0, 0.0, 65535.0)),
                      w_q31_.data());
  for (int i = 0; i < n; ++i) w[i] = static_cast<float>(w_q31_[i] / kQ31);
}

float FixedFmepfKernels::weigh_particles(const float* rho, int n, float inv_two_sigma_sq, float* w) const {
  if (n <= 0) return 0.0f;
  if (n > PARTICLE_WEIGHTS_MAX_N || !(inv_two_sigma_sq >= 0.0f) || inv_two_sigma_sq > 127.0f) {
    return reference().weigh_particles(rho, n, inv_two_sigma_sq, w);
  }
  rho_q15_.resize(static_cast<size_t>(n));
  w_q31_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    rho_q15_[i] = static_cast<int16_t>(to_fixed(rho[i], kQ15, 0.0, 32767.0));
    w_q31_[i] = to_q31(w[i]);
  }
  const int k_q8 = to_fixed(inv_two_sigma_sq, 256.0, 0.0, 32767.0);
  auto kernel = form_ == FixedKernelForm::kIntrinsic ? ::particle_weights : ::particle_weights_cn;
  kernel(rho_q15_.data(), n, k_q8, w_q31_.data());
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    w[i] = static_cast<float>(w_q31_[i] / kQ31);
    sum_sq += static_cast<double>(w[i]) * w[i];
  }
  return sum_sq > 0.0 ? static_cast<float>(1.0 / sum_sq) : static_cast<float>(n);
}

void FixedFmepfKernels::positions_q16(const float* x, const float* y, const float* vx, const float* vy, int n) const {
  const size_t m = static_cast<size_t>(n);
  state_q16_.resize(4 * m);
  const float* const planes[4] = {x, y, vx, vy};
  for (size_t p = 0; p < 4 && planes[p] != nullptr; ++p)
    for (size_t i = 0; i < m; ++i) state_q16_[p * m + i] = to_fixed(planes[p][i], kQ16, -2147483648.0, 2147483647.0);
}

CloudStatistics FixedFmepfKernels::cloud_statistics(const float* x, const float* y, const float* vx, const float* vy,
                                                    const float* w, int n) const {
  if (n < 1 || n > PARTICLE_MOMENTS_MAX_N) return reference().cloud_statistics(x, y, vx, vy, w, n);
  const size_t m = static_cast<size_t>(n);
  positions_q16(x, y, vx, vy, n);
  w_q31_.resize(m);
  for (size_t i = 0; i < m; ++i) w_q31_[i] = to_q31(w[i]);
  particle_moments r{};
  particle_cloud_moments_cn(&state_q16_[0], &state_q16_[m], &state_q16_[2 * m], &state_q16_[3 * m], w_q31_.data(), n,
                            &r);
  CloudStatistics c;
  c.mean_x = static_cast<float>(r.mean_x_q16 / kQ16);
  c.mean_y = static_cast<float>(r.mean_y_q16 / kQ16);
  c.std_x = static_cast<float>(r.std_x_q8 / 256.0);
  c.std_y = static_cast<float>(r.std_y_q8 / 256.0);
  c.speed = static_cast<float>(r.speed_q16 / kQ16);
  return c;
}

float FixedFmepfKernels::squared_distances(const float* x, const float* y, int n, double mx, double my,
                                           float* d2) const {
  if (n < 1) return INFINITY;
  positions_q16(x, y, nullptr, nullptr, n);
  d2_q8_.resize(static_cast<size_t>(n));
  const int32_t nearest = particle_squared_distances_cn(&state_q16_[0], &state_q16_[static_cast<size_t>(n)], n,
                                                        to_fixed(mx, kQ16, -2147483648.0, 2147483647.0),
                                                        to_fixed(my, kQ16, -2147483648.0, 2147483647.0), d2_q8_.data());
  for (int i = 0; i < n; ++i) d2[i] = static_cast<float>(d2_q8_[i] / 256.0);  // exact: d2_q8 < 2^24
  return static_cast<float>(nearest / 256.0);
}

void FixedFmepfKernels::resample(const float* w, int n, const float* u, int u_count, int* idx) const {
  w_q31_.resize(static_cast<size_t>(n));
  u_q16_.resize(static_cast<size_t>(u_count));
  parent_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) w_q31_[i] = to_q31(w[i]);
  for (int j = 0; j < u_count; ++j) u_q16_[j] = static_cast<uint16_t>(std::clamp(std::floor(u[j] * kQ16), 0.0, 65535.0));
  auto kernel = form_ == FixedKernelForm::kIntrinsic ? ::resample_q31 : ::resample_q31_cn;
  kernel(w_q31_.data(), n, u_q16_.data(), u_count == 1 ? 0 : 1, parent_.data());
  for (int j = 0; j < n; ++j) idx[j] = parent_[j];
}

void FixedFmepfKernels::resample_systematic(const float* w, int n, float u0, int* idx) const {
  if (n <= 0) return;
  if (n > RESAMPLE_MAX_N) {
    reference().resample_systematic(w, n, u0, idx);
    return;
  }
  resample(w, n, &u0, 1, idx);
}

void FixedFmepfKernels::resample_stratified(const float* w, int n, const float* u, int* idx) const {
  if (n <= 0) return;
  if (n > RESAMPLE_MAX_N) {
    reference().resample_stratified(w, n, u, idx);
    return;
  }
  resample(w, n, u, n, idx);
}

void FixedFmepfKernels::propagate_cv(float* x, float* y, float* vx, float* vy, int n, const float* g,
                                     float sigma_pos, float sigma_vel) const {
  (void)g;  // the fixed path draws its own noise (xorshift32 + Gaussian table), see the header
  if (n <= 0) return;
  const size_t m = static_cast<size_t>(n);
  positions_q16(x, y, vx, vy, n);
  float* const planes[4] = {x, y, vx, vy};
  const int sp = to_fixed(sigma_pos, 256.0, 0.0, 32767.0), sv = to_fixed(sigma_vel, 256.0, 0.0, 32767.0);
  auto kernel = form_ == FixedKernelForm::kIntrinsic ? ::propagate_cv : ::propagate_cv_cn;
  kernel(&state_q16_[0], &state_q16_[m], &state_q16_[2 * m], &state_q16_[3 * m], n, sp, sv, &noise_state_);
  for (size_t p = 0; p < 4; ++p)
    for (size_t i = 0; i < m; ++i) planes[p][i] = static_cast<float>(state_q16_[p * m + i] / kQ16);
}

FmepfKernelsFactory fixed_fmepf_kernels_factory(FixedKernelForm form, std::shared_ptr<FixedKernelStats> stats) {
  return [form, stats] { return std::make_unique<FixedFmepfKernels>(form, 0x9E3779B9u, stats); };
}

}  // namespace omninav
