// The tracker's kernel interface (algo/tracking/fmepf_kernels.hpp) on the C64x+ fixed-point
// kernels (dsp_kernels/fmepf/): what `omninav run --engine fixed` plugs into the trackers
// (TrackerOptions::kernels = fixed_fmepf_kernels_factory()).
//
// At the boundary floats become the kernels' formats and back: rho <-> Q15, weights <-> Q31,
// particle states <-> Q16.16, sigmas -> UQ8.8, k = 1/(2 sigma^2) -> UQ8.8 (UQ4.12 for 4d's
// distance weights), squared distances -> UQ23.8 (computed from the Q16.16 positions,
// particle_moments.h, as the cloud's mean, spread and speed are), foreground bin weights -> UQ1.15,
// centroids <- Q16.16, resampling offsets -> UQ0.16. Where the fixed path cannot take an input the call runs
// the float reference instead and counts it (float_fallbacks()): windows over 4095 pixels (the
// square-root table), particle sets over 1024, a 4d sigma below 0.18 px. Every call of the float
// reference goes through one counted path, so a step that falls back to float without being
// counted cannot exist (tests/host_ref/fixed_engine_fallback_test.cpp replaces the reference by a
// tripwire to prove it). Propagation draws its own noise (the kernels' xorshift32 + Gaussian
// table, seeded per instance), so it ignores the float draws g it is handed.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "algo/tracking/float_fmepf_kernels.hpp"
#include "algo/tracking/fmepf_kernels.hpp"

namespace omninav {

enum class FixedKernelForm { kIntrinsic, kNatural };

// Counts shared by every kernel set of a run (one per tracker): summary.json's float_fallbacks.
struct FixedKernelStats {
  long float_fallbacks = 0;
};

class FixedFmepfKernels : public FmepfKernels {
 public:
  explicit FixedFmepfKernels(FixedKernelForm form = FixedKernelForm::kIntrinsic, uint32_t noise_seed = 0x9E3779B9u,
                             std::shared_ptr<FixedKernelStats> stats = nullptr,
                             std::unique_ptr<FmepfKernels> reference = nullptr);

  std::string name() const override;
  void set_model(const float* model_prob, int bin_shift) override;
  int bin_shift() const override { return bin_shift_; }
  void hist_uv_uyvy(const uint8_t* uyvy, int stride_bytes, int x0, int y0, int w, int h,
                    uint16_t* hist) const override;
  float bhattacharyya(const uint16_t* hist, int total) const override;
  void window_coefficients(const uint8_t* uyvy, int stride_bytes, const int* x0s, const int* y0s, int n, int w,
                           int h, float* rho) const override;
  RoiMatchResult roi_match(const uint8_t* uyvy, int stride_bytes, int roi_x0, int roi_y0, int roi_w, int roi_h,
                           int win_w, int win_h, float* score_map) const override;
  float weighted_centroid(const uint8_t* uyvy, int stride_bytes, int x0, int y0, int w, int h,
                          const float* bin_weight, float* cx, float* cy) const override;
  float weigh_particles(const float* rho, int n, float inv_two_sigma_sq, float* w) const override;
  void weigh_by_distance(const float* d2, int n, float inv_two_sigma_sq, float* w) const override;
  CloudStatistics cloud_statistics(const float* x, const float* y, const float* vx, const float* vy, const float* w,
                                   int n) const override;
  float squared_distances(const float* x, const float* y, int n, double mx, double my, float* d2) const override;
  void resample_systematic(const float* w, int n, float u0, int* idx) const override;
  void resample_stratified(const float* w, int n, const float* u, int* idx) const override;
  void propagate_cv(float* x, float* y, float* vx, float* vy, int n, const float* g, float sigma_pos,
                    float sigma_vel) const override;

  // Calls that ran on the float reference because the fixed path could not take them (see above).
  long float_fallbacks() const { return fallbacks_; }

 private:
  int nbins() const { return (256 >> bin_shift_) * (256 >> bin_shift_); }
  int hist_into(const uint8_t* uyvy, int stride_bytes, int x0, int y0, int w, int h, uint16_t* hist) const;
  int32_t rho_q15_of(const uint16_t* aligned_hist, int total) const;
  // x, y (and vx, vy if given) into state_q16_'s planes, Q16.16.
  void positions_q16(const float* x, const float* y, const float* vx, const float* vy, int n) const;
  void resample(const float* w, int n, const float* u, int u_count, int* idx) const;

  FixedKernelForm form_;
  int bin_shift_ = 4;
  // The float reference, reached only through reference() (which counts): the fallbacks.
  const FmepfKernels& reference() const;
  std::unique_ptr<FmepfKernels> reference_;
  std::shared_ptr<FixedKernelStats> stats_;
  mutable std::vector<uint16_t> fg_q15_;  // weighted_centroid's bin weights in UQ1.15
  mutable std::vector<int32_t> d2_q8_;
  std::vector<int16_t> model_q15_;
  mutable std::vector<uint16_t> hist_, scratch_;  // 8-byte aligned (operator new aligns to 16)
  mutable std::vector<int16_t> rho_q15_, score_q15_;
  mutable std::vector<uint32_t> w_q31_;
  mutable std::vector<uint16_t> u_q16_, parent_;
  mutable std::vector<int32_t> state_q16_;
  mutable uint32_t noise_state_;
  mutable long fallbacks_ = 0;
};

// The factory for TrackerOptions::kernels (one fresh kernel set per tracker).
FmepfKernelsFactory fixed_fmepf_kernels_factory(FixedKernelForm form = FixedKernelForm::kIntrinsic,
                                                std::shared_ptr<FixedKernelStats> stats = nullptr);

}  // namespace omninav
