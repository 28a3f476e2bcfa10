// The inner loops of the colour trackers (PF and FMEPF), behind one interface so that the
// fixed-point C64x+ kernels (dsp_kernels/) can replace the float reference. FloatFmepfKernels
// (float_fmepf_kernels.hpp) is the specification: every other implementation states its allowed
// difference from it.
//
// Conventions shared by every kernel:
// - Frame memory: `uyvy` points at byte 0 of row 0 of a UYVY 4:2:2 frame (bytes U0 Y0 V0 Y1 per
//   pixel pair), `stride_bytes` bytes per row (cv::Mat::step). Pixel x of a row takes the U and V
//   of its pair: U = row[(x & ~1) * 2], V = row[(x & ~1) * 2 + 2]. Every window passed in lies
//   fully inside the frame (the caller clips); x0 may be odd.
// - UV histogram: bins_per_axis = 256 >> bin_shift (bin_shift 4 -> 16 x 16 bins, the default);
//   layout U-MAJOR: bin = (U >> bin_shift) * bins_per_axis + (V >> bin_shift). Entries are pixel
//   COUNTS (uint16, so a window holds at most 65535 pixels), not normalised.
// - Model: the normalised histogram q of the target (sum q = 1, float), set once per track by
//   set_model(); kernels may precompute sqrt(q) or a fixed-point form of it there.
// - Bhattacharyya coefficient (Nummiaro et al. 2003): rho = sum_b sqrt(p_b * q_b) with p = hist/total,
//   so rho in [0, 1], 1 for identical distributions.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace omninav {

// What Step 4a reads of the propagated cloud (FmepfTracker::region_of_interest): the weighted mean
// position, the per-axis weighted standard deviation about it and the norm of the weighted mean
// velocity, pixels (per frame).
struct CloudStatistics {
  float mean_x = 0.0f, mean_y = 0.0f;
  float std_x = 0.0f, std_y = 0.0f;
  float speed = 0.0f;
};

struct RoiMatchResult {
  int x0 = 0, y0 = 0;   // top-left pixel of the best window
  float score = 0.0f;   // its Bhattacharyya coefficient
};

class FmepfKernels {
 public:
  virtual ~FmepfKernels() = default;
  virtual std::string name() const = 0;

  // Stores the target model: `model_prob` holds (256 >> bin_shift)^2 floats, U-major, sum 1.
  // bin_shift in [2, 6] (64 .. 4 bins per axis).
  virtual void set_model(const float* model_prob, int bin_shift) = 0;
  virtual int bin_shift() const = 0;

  // Counts the pixels of the w x h window at top-left (x0, y0) into `hist` (bins_per_axis^2 entries,
  // overwritten). w * h <= 65535.
  virtual void hist_uv_uyvy(const uint8_t* uyvy, int stride_bytes, int x0, int y0, int w, int h,
                            uint16_t* hist) const = 0;

  // rho of a count histogram (`total` = its sum, > 0) against the model.
  virtual float bhattacharyya(const uint16_t* hist, int total) const = 0;

  // rho of the w x h window at each of n top-left positions (x0s[i], y0s[i]) -> rho[i]: Step 3's
  // per-particle observation. The reference composes hist_uv_uyvy and bhattacharyya.
  virtual void window_coefficients(const uint8_t* uyvy, int stride_bytes, const int* x0s,
                                   const int* y0s, int n, int w, int h, float* rho) const;

  // ROI feature matching (FMEPF Step 4): slides a win_w x win_h window over every top-left position
  // of the roi_w x roi_h region at (roi_x0, roi_y0) (positions (roi_w - win_w + 1) x
  // (roi_h - win_h + 1)), with incremental histograms (one column out, one column in per step) and
  // an incrementally updated rho. Returns the position of the highest rho (ties: the first in raster
  // order, rows top to bottom). If score_map is not null it receives every position's rho, row-major,
  // (roi_w - win_w + 1) per row. Requires roi_w >= win_w, roi_h >= win_h.
  virtual RoiMatchResult roi_match(const uint8_t* uyvy, int stride_bytes, int roi_x0, int roi_y0,
                                   int roi_w, int roi_h, int win_w, int win_h,
                                   float* score_map) const = 0;

  // Sub-pixel centre: the centroid of per-bin weights `bin_weight` (bins_per_axis^2 floats, >= 0)
  // over the w x h window at (x0, y0), in frame pixel coordinates. Returns the total weight; when it
  // is 0, *cx, *cy are the window centre.
  virtual float weighted_centroid(const uint8_t* uyvy, int stride_bytes, int x0, int y0, int w, int h,
                                  const float* bin_weight, float* cx, float* cy) const = 0;

  // Paper Eqs. 5-6 with the Nummiaro likelihood p(z|x) = exp(-(1 - rho) * inv_two_sigma_sq)
  // (inv_two_sigma_sq = 1 / (2 sigma^2)): w[i] <- w[i] * p_i, then normalised to sum 1. Computed
  // relative to the largest rho so that the weights never all underflow; if every w[i] * p_i is
  // 0 the weights become uniform. Returns the effective sample size 1 / sum w^2.
  virtual float weigh_particles(const float* rho, int n, float inv_two_sigma_sq, float* w) const = 0;

  // FMEPF Step 4d, the match as a position measurement: w[i] <- w[i] * exp(-(d2[i] - d2_min) *
  // inv_two_sigma_sq) (d2 = squared distance to the matched centre, px^2, >= 0), normalised to sum
  // 1; uniform if every product is 0. The reference is weigh_particles with rho = -d2 (the same
  // formula); a fixed-point set needs its own kernel, since rho's format is [0, 1].
  virtual void weigh_by_distance(const float* d2, int n, float inv_two_sigma_sq, float* w) const;

  // Step 4a's view of the cloud (x, y, vx, vy, weights w summing to 1): mean = sum w x,
  // std = sqrt(sum w (x - mean)^2) per axis, speed = |sum w v|. The reference sums in float in
  // particle order.
  virtual CloudStatistics cloud_statistics(const float* x, const float* y, const float* vx, const float* vy,
                                           const float* w, int n) const;

  // Step 4d's squared distances d2[i] = (x[i] - mx)^2 + (y[i] - my)^2, px^2 (the reference in
  // float, the centre rounded to float); returns the smallest (INFINITY for n < 1).
  virtual float squared_distances(const float* x, const float* y, int n, double mx, double my, float* d2) const;

  // Resampling (Douc & Cappe 2005), weights w (sum 1) -> ancestor indices idx[0..n-1]:
  // systematic: the j-th pointer is (u0 + j) / n with one draw u0 in [0, 1);
  // stratified: the j-th pointer is (j + u[j]) / n with n draws u[j] in [0, 1).
  // idx[j] = the first i whose cumulative weight exceeds the pointer (n - 1 if rounding runs out).
  virtual void resample_systematic(const float* w, int n, float u0, int* idx) const = 0;
  virtual void resample_stratified(const float* w, int n, const float* u, int* idx) const = 0;

  // Constant-velocity propagation (Step 2), state (x, y, vx, vy) in pixels and pixels/frame:
  // vx += sigma_vel * g[4i]; vy += sigma_vel * g[4i+1]; x += vx + sigma_pos * g[4i+2];
  // y += vy + sigma_pos * g[4i+3]; g holds 4n standard normal draws.
  virtual void propagate_cv(float* x, float* y, float* vx, float* vy, int n, const float* g,
                            float sigma_pos, float sigma_vel) const = 0;
};

using FmepfKernelsFactory = std::function<std::unique_ptr<FmepfKernels>()>;

}  // namespace omninav
