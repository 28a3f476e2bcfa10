// What the colour particle filter (sec. 3.1) and the FMEPF (sec. 3.2) share: the UV-histogram target
// model, the particle set (x, y, vx, vy, w in pixels, pixels/frame; structure of arrays sized once at
// init so that no frame allocates), and Steps 1, 2, 3 and 5 of the paper, each one kernel call
// (fmepf_kernels.hpp) so that the fixed-point kernels slot in underneath.
#pragma once

#include "algo/common/frame.hpp"
#include "algo/tracking/fmepf_kernels.hpp"
#include "algo/tracking/single_target_tracker.hpp"
#include "algo/tracking/tracker_factory.hpp"
#include "algo/tracking/xorshift_rng.hpp"
#include "tuning/omninav_tuning.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace omninav {

struct ParticleParams {
  float sigma_pos_px = TUNING_SIGMA_POS_PX;        // Step 2 position noise per frame
  float sigma_vel_px = TUNING_SIGMA_VEL_PX;        // Step 2 velocity noise per frame (acceleration)
  float init_sigma_pos_px = TUNING_INIT_SIGMA_POS_PX;   // Step 1 spread around the initial box
  float init_sigma_vel_px = TUNING_INIT_SIGMA_VEL_PX;
  float likelihood_sigma = TUNING_LIKELIHOOD_SIGMA;    // Nummiaro's sigma in exp(-(1 - rho) / (2 sigma^2))
  bool stratified = false;          // resampling scheme: systematic (default) or stratified
};

class ColorParticleCore {
 public:
  // Step 1: learns the model q from the box (and the surround weights for the sub-pixel centroid),
  // draws the particles around the box centre with equal weights. Returns false if the frame is
  // smaller than the window or the box is empty.
  bool init(const Frame& frame, const TargetBox& box, const TrackerOptions& options,
            const ParticleParams& params);

  void propagate();                   // Step 2, constant velocity
  float weigh(const Frame& frame);    // Step 3 (Eqs. 5-6); returns the effective sample size
  // Step 3 with each particle's rho read from a roi_match score map of `roi` (the same coefficient
  // a histogram of its window gives); particles whose window lies outside the ROI are computed
  // directly.
  float weigh_from_score_map(const Frame& frame, const cv::Rect& roi, const float* score_map);
  void resample();                    // Step 5, resets the weights to 1/N

  // Re-forms the whole set around (cx, cy) with velocity (vx, vy), spread by the Step 1 sigmas.
  void reseed(float cx, float cy, float vx, float vy);

  Eigen::Vector2f weighted_mean() const;

  // Top-left of the window centred at (cx, cy), clamped inside the frame.
  void window_top_left(const Frame& frame, double cx, double cy, int* x0, int* y0) const;
  float coefficient_at(const Frame& frame, double cx, double cy) const;
  // Foreground weight (the model's target-only bins) in the window at (x0, y0) over that of the
  // initial window, capped at 1: near 0 once the target is covered, even though the background
  // that is part of the model still matches (so rho alone stays around sqrt(background share)).
  float foreground_ratio(const Frame& frame, int x0, int y0) const;
  float foreground_ratio_uncapped(const Frame& frame, int x0, int y0) const;
  // Re-learns the model (and foreground weights) from the window centred at (cx, cy): when the
  // target shows more of itself than when it was learned (re-acquired half covered).
  void relearn(const Frame& frame, double cx, double cy);
  // The trackers' score: min(rho, foreground_ratio), so both must be high for a valid frame.
  float score_at(const Frame& frame, int x0, int y0, float rho) const;
  // Sub-pixel centre: centroid of the foreground bin weights over the window at (x0, y0) grown by
  // `grow` px per side (clipped); the window centre if no foreground pixel is there.
  Eigen::Vector2d refine_centre(const Frame& frame, int x0, int y0, int grow) const;

  int size() const { return static_cast<int>(x_.size()); }
  int win_w() const { return win_w_; }
  int win_h() const { return win_h_; }
  FmepfKernels& kernels() const { return *kernels_; }
  std::vector<float>& x() { return x_; }
  std::vector<float>& y() { return y_; }
  const std::vector<float>& vx() const { return vx_; }
  const std::vector<float>& vy() const { return vy_; }
  std::vector<float>& w() { return w_; }
  const ParticleParams& params() const { return params_; }
  XorshiftRng& rng() { return rng_; }

 private:
  std::unique_ptr<FmepfKernels> kernels_;
  ParticleParams params_;
  XorshiftRng rng_{1};
  int win_w_ = 0, win_h_ = 0;
  void learn_model(const Frame& frame, double cx, double cy);

  std::vector<float> fg_weight_;
  float fg_total_init_ = 0.0f;
  int bins_per_axis_ = 16;
  std::vector<float> x_, y_, vx_, vy_, w_;
  // scratch, sized at init
  std::vector<float> gauss_, rho_, draws_;
  std::vector<int> x0s_, y0s_, idx_;
  std::vector<float> tmp_;
};

}  // namespace omninav
