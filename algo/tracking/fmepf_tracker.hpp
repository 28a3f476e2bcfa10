// The feature-matching embedded particle filter, FMEPF (paper sec. 3.2, Steps 1-6, Fig. 2).
//
// Steps 1-3 and 5 are a colour particle filter (color_particle_core.hpp). Step 4, "set ROI window
// according to the weighted particles, apply feature matching in this region and output the result
// as the target distribution", is vague in the paper; this implementation reads it as:
//   Order: 4a-4b run right after Step 2 and Step 3 reads each particle's rho from 4b's score map
//   (the ROI covers the propagated cloud, so this is the very coefficient a histogram of the
//   particle's window gives, computed once per position by the sliding pass instead of once per
//   particle; particles outside the ROI are computed directly). The ROI is therefore set from the
//   propagated cloud with its prior weights rather than from the Step-3 weights: a superset of it.
//   4a ROI: the window centres the particle cloud covers, mean +- max(3 std, margin) per
//      axis, where margin = min_margin + velocity_gain * |mean velocity| (the paper: "the size of the
//      ROI could be set based on the velocity of the target"), widened while the track is young
//      (velocity not yet known) and after each missed frame; clipped to the image.
//   4b Matching: the target window slid over every position of the ROI with incremental UV
//      histograms (FmepfKernels::roi_match); the best Bhattacharyya rho gives the target location.
//      If the best window scores below min_score or lies on the ROI's inner border (the target may
//      be beyond it: a sudden start, stop or turn), the margin is widened by expansion_factor and
//      the match repeated in the same frame, up to max_expansions times (bounded by max_margin).
//   4c Sub-pixel: the centroid of the model's foreground bins (target vs surround histogram at
//      init) inside the matched window grown by 2 px, then a few mean-shift steps (window re-centred
//      on the centroid) so that an offset match still ends on the blob: rho peaks where the
//      window's colour proportions equal the model's, so a model learned on a half-covered blob
//      matches half off the full blob. (A window grown wide instead reaches look-alike patches.)
//      When the centred window then holds relearn_ratio more foreground than at init, the model
//      is re-learned there.
//   4d Re-forming the distribution: the match is a position measurement; each particle's Step-3
//      weight is multiplied by exp(-d^2 / (2 sigma_m^2)), d its distance to the matched centre
//      (sigma_m = 2 px), and renormalised. If no particle lies within reseed_gate of the match (the
//      target out-ran the cloud but not the ROI), the set is redrawn around the match with the
//      velocity (match - previous centre).
//   The score is min(rho, foreground ratio) (color_particle_core.hpp): rho alone stays high on a
//   covered target because the background inside the window is part of the model.
//   If the score is below min_score the frame is a miss: 4d is skipped, the result is not valid,
//   and the next ROI grows.
// Step 5 then resamples every frame (the paper resamples unconditionally). The location output is
// the match (as in the paper: "the location of the tracking object is represented by the result of
// matching"), not the particle mean. Deterministic for a seed (XorshiftRng).
#pragma once

#include "algo/tracking/color_particle_core.hpp"
#include "tuning/omninav_tuning.h"

namespace omninav {

struct FmepfParams {
  ParticleParams particles;
  float min_margin_px = TUNING_FMEPF_MIN_MARGIN_PX;
  float velocity_gain = TUNING_FMEPF_VELOCITY_GAIN;
  float acquire_margin_px = TUNING_FMEPF_ACQUIRE_MARGIN_PX;  // extra margin in the first acquire_frames frames
  int acquire_frames = TUNING_FMEPF_ACQUIRE_FRAMES;
  float miss_growth_px = TUNING_FMEPF_MISS_GROWTH_PX;  // extra margin per consecutive miss
  float max_margin_px = TUNING_FMEPF_MAX_MARGIN_PX;
  int max_expansions = TUNING_FMEPF_MAX_EXPANSIONS; // 4b retries with a wider ROI (same frame)
  float expansion_factor = TUNING_FMEPF_EXPANSION_FACTOR;
  float cloud_sigmas = TUNING_FMEPF_CLOUD_SIGMAS;
  float match_sigma_px = TUNING_FMEPF_MATCH_SIGMA_PX; // sigma_m of 4d
  float reseed_gate_px = TUNING_FMEPF_RESEED_GATE_PX;
  int centroid_grow_px = TUNING_FMEPF_CENTROID_GROW_PX; // the centroid window: the target window grown by this per side
  int centroid_iterations = TUNING_FMEPF_CENTROID_ITERATIONS; // mean-shift steps of the centroid window
  float relearn_ratio = TUNING_FMEPF_RELEARN_RATIO; // re-learn the model when the centred window holds this much more
                                    // foreground than at init (the track began on a half-covered blob)
};

class FmepfTracker : public SingleTargetTracker {
 public:
  explicit FmepfTracker(TrackerOptions options, FmepfParams params = {});
  void init(const Frame& frame, const TargetBox& box) override;
  TrackResult update(const Frame& frame) override;
  std::string name() const override;
  bool scores_colour() const override { return true; }

  // The last frame's ROI (4a), for overlays and tests.
  cv::Rect last_roi() const { return roi_; }

 private:
  cv::Rect region_of_interest(const Frame& frame, float margin_scale) const;
  void reform_around(const Eigen::Vector2d& match);

  TrackerOptions options_;
  FmepfParams params_;
  ColorParticleCore core_;
  bool ready_ = false;
  TargetBox box_;
  int age_ = 0;
  int misses_ = 0;
  cv::Rect roi_;
  CloudStatistics cloud_;           // 4a's view of the propagated cloud, once a frame
  std::vector<float> dist_sq_;      // 4d scratch: squared distance to the match, px^2
  std::vector<float> score_map_;    // 4b's rho per ROI position, read by Step 3
};

}  // namespace omninav
