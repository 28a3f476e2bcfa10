#include "algo/tracking/color_particle_core.hpp"

#include "algo/color/uv_histogram.hpp"
#include "algo/tracking/float_fmepf_kernels.hpp"

#include <algorithm>
#include <cmath>

namespace omninav {

bool ColorParticleCore::init(const Frame& frame, const TargetBox& box, const TrackerOptions& options,
                             const ParticleParams& params) {
  params_ = params;
  rng_.reseed(options.seed);
  win_w_ = std::max(2, static_cast<int>(std::lround(box.w)));
  win_h_ = std::max(2, static_cast<int>(std::lround(box.h)));
  if (frame.uyvy.empty() || frame.width() < win_w_ || frame.height() < win_h_ || win_w_ * win_h_ > 65535) {
    return false;
  }
  if (!kernels_) kernels_ = options.kernels ? options.kernels() : std::make_unique<FloatFmepfKernels>();

  bins_per_axis_ = options.bins_per_axis;
  learn_model(frame, box.cx, box.cy);

  const size_t n = static_cast<size_t>(std::max(1, options.particles));
  for (auto* v : {&x_, &y_, &vx_, &vy_, &w_, &rho_, &draws_, &tmp_}) v->assign(n, 0.0f);
  gauss_.assign(4 * n, 0.0f);
  for (auto* v : {&x0s_, &y0s_, &idx_}) v->assign(n, 0);
  reseed(static_cast<float>(box.cx), static_cast<float>(box.cy), 0.0f, 0.0f);
  return true;
}

void ColorParticleCore::learn_model(const Frame& frame, double cx, double cy) {
  int x0 = 0, y0 = 0;
  window_top_left(frame, cx, cy, &x0, &y0);
  const cv::Rect window(x0, y0, win_w_, win_h_);
  UvHistogram model = uv_histogram(frame, window, bins_per_axis_);
  // a ring of at least 16 px so that a small window still sees a fair sample of its background
  const UvHistogram surround = uv_histogram_ring(frame, window, std::max(16, std::max(win_w_, win_h_) / 2), bins_per_axis_);
  fg_weight_ = foreground_bin_weights(model, surround);
  model.normalize();
  kernels_->set_model(model.values().data(), model.bin_shift());
  float mx = 0.0f, my = 0.0f;
  fg_total_init_ = kernels_->weighted_centroid(frame.uyvy.data, static_cast<int>(frame.uyvy.step), x0, y0,
                                               win_w_, win_h_, fg_weight_.data(), &mx, &my);
}

void ColorParticleCore::relearn(const Frame& frame, double cx, double cy) { learn_model(frame, cx, cy); }

// The draws are quantized normals (quantized_gaussian.hpp), so the firmware draws the same ones
// without evaluating a transcendental.
void ColorParticleCore::reseed(float cx, float cy, float vx, float vy) {
  const float inv_n = 1.0f / static_cast<float>(size());
  for (int i = 0; i < size(); ++i) {
    x_[i] = cx + params_.init_sigma_pos_px * rng_.quantized_gaussian();
    y_[i] = cy + params_.init_sigma_pos_px * rng_.quantized_gaussian();
    vx_[i] = vx + params_.init_sigma_vel_px * rng_.quantized_gaussian();
    vy_[i] = vy + params_.init_sigma_vel_px * rng_.quantized_gaussian();
    w_[i] = inv_n;
  }
}

void ColorParticleCore::propagate() {
  for (float& g : gauss_) g = rng_.gaussian();
  kernels_->propagate_cv(x_.data(), y_.data(), vx_.data(), vy_.data(), size(), gauss_.data(),
                         params_.sigma_pos_px, params_.sigma_vel_px);
}

float ColorParticleCore::weigh(const Frame& frame) {
  for (int i = 0; i < size(); ++i) window_top_left(frame, x_[i], y_[i], &x0s_[i], &y0s_[i]);
  kernels_->window_coefficients(frame.uyvy.data, static_cast<int>(frame.uyvy.step), x0s_.data(),
                                y0s_.data(), size(), win_w_, win_h_, rho_.data());
  const float inv_two_sigma_sq = 1.0f / (2.0f * params_.likelihood_sigma * params_.likelihood_sigma);
  return kernels_->weigh_particles(rho_.data(), size(), inv_two_sigma_sq, w_.data());
}

float ColorParticleCore::weigh_from_score_map(const Frame& frame, const cv::Rect& roi, const float* score_map) {
  const int nx = roi.width - win_w_ + 1;
  const int ny = roi.height - win_h_ + 1;
  int outside = 0;  // particles to compute directly, packed at the front of x0s_ / y0s_ / idx_
  for (int i = 0; i < size(); ++i) {
    int x0 = 0, y0 = 0;
    window_top_left(frame, x_[i], y_[i], &x0, &y0);
    const int px = x0 - roi.x, py = y0 - roi.y;
    if (px >= 0 && py >= 0 && px < nx && py < ny) {
      rho_[i] = score_map[py * nx + px];
    } else {
      x0s_[outside] = x0;
      y0s_[outside] = y0;
      idx_[outside++] = i;
    }
  }
  if (outside > 0) {
    kernels_->window_coefficients(frame.uyvy.data, static_cast<int>(frame.uyvy.step), x0s_.data(),
                                  y0s_.data(), outside, win_w_, win_h_, tmp_.data());
    for (int k = 0; k < outside; ++k) rho_[idx_[k]] = tmp_[k];
  }
  const float inv_two_sigma_sq = 1.0f / (2.0f * params_.likelihood_sigma * params_.likelihood_sigma);
  return kernels_->weigh_particles(rho_.data(), size(), inv_two_sigma_sq, w_.data());
}

void ColorParticleCore::resample() {
  if (params_.stratified) {
    for (float& u : draws_) u = rng_.uniform();
    kernels_->resample_stratified(w_.data(), size(), draws_.data(), idx_.data());
  } else {
    kernels_->resample_systematic(w_.data(), size(), rng_.uniform(), idx_.data());
  }
  // idx is non-decreasing and idx[j] <= j is not guaranteed, so gather through a copy
  for (auto* v : {&x_, &y_, &vx_, &vy_}) {
    std::copy(v->begin(), v->end(), tmp_.begin());
    for (int j = 0; j < size(); ++j) (*v)[j] = tmp_[idx_[j]];
  }
  std::fill(w_.begin(), w_.end(), 1.0f / static_cast<float>(size()));
}

Eigen::Vector2f ColorParticleCore::weighted_mean() const {
  Eigen::Vector2f m = Eigen::Vector2f::Zero();
  for (int i = 0; i < size(); ++i) m += w_[i] * Eigen::Vector2f(x_[i], y_[i]);
  return m;
}

void ColorParticleCore::window_top_left(const Frame& frame, double cx, double cy, int* x0, int* y0) const {
  // pixel centres are integers, so a window of w pixels centred at cx starts at cx - (w - 1) / 2
  const auto clamp_start = [](double c, int win, int size) {
    const double start = std::floor(c - 0.5 * (win - 1) + 0.5);
    if (!(start >= 0.0)) return 0;  // also catches NaN
    return static_cast<int>(std::min(start, static_cast<double>(size - win)));
  };
  *x0 = clamp_start(cx, win_w_, frame.width());
  *y0 = clamp_start(cy, win_h_, frame.height());
}

float ColorParticleCore::coefficient_at(const Frame& frame, double cx, double cy) const {
  int x0 = 0, y0 = 0;
  window_top_left(frame, cx, cy, &x0, &y0);
  float rho = 0.0f;
  kernels_->window_coefficients(frame.uyvy.data, static_cast<int>(frame.uyvy.step), &x0, &y0, 1,
                                win_w_, win_h_, &rho);
  return rho;
}

float ColorParticleCore::foreground_ratio_uncapped(const Frame& frame, int x0, int y0) const {
  if (!(fg_total_init_ > 0.0f)) return 1.0f;  // no target-only colour at init: rho alone decides
  float cx = 0.0f, cy = 0.0f;
  const float total = kernels_->weighted_centroid(frame.uyvy.data, static_cast<int>(frame.uyvy.step), x0,
                                                  y0, win_w_, win_h_, fg_weight_.data(), &cx, &cy);
  return total / fg_total_init_;
}

float ColorParticleCore::foreground_ratio(const Frame& frame, int x0, int y0) const {
  return std::min(1.0f, foreground_ratio_uncapped(frame, x0, y0));
}

float ColorParticleCore::score_at(const Frame& frame, int x0, int y0, float rho) const {
  return std::min(rho, foreground_ratio(frame, x0, y0));
}

Eigen::Vector2d ColorParticleCore::refine_centre(const Frame& frame, int x0, int y0, int grow) const {
  const cv::Rect r = cv::Rect(x0 - grow, y0 - grow, win_w_ + 2 * grow, win_h_ + 2 * grow) &
                     cv::Rect(0, 0, frame.width(), frame.height());
  float cx = 0.0f, cy = 0.0f;
  kernels_->weighted_centroid(frame.uyvy.data, static_cast<int>(frame.uyvy.step), r.x, r.y, r.width,
                              r.height, fg_weight_.data(), &cx, &cy);
  return {cx, cy};
}

}  // namespace omninav
