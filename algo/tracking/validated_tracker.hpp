// The one validity test every tracker's box goes through, whatever the tracker (FMEPF, PF, or an
// OpenCV baseline that believes every frame valid): the navigator's multi-landmark tracker and
// `omninav track` wrap each tracker in it, so a baseline that jumped to something else goes back to
// recognition exactly as the FMEPF does (paper sec. 5.3, 6.3: "the validity of the tracking result").
//   colour score  the UV histogram of the reported box against the model learned at init:
//                 min(Bhattacharyya rho, foreground ratio), the FMEPF's own score
//                 (color_particle_core.hpp); the foreground ratio is the target-only colour weight in
//                 the box over that at init (capped at 1), so a box on background that resembles the
//                 model's surround scores low even though rho stays moderate. The FMEPF and the PF
//                 compute this very score at their matched window (scores_colour()): it is read, not
//                 measured again.
//   inside        the box centre is finite and inside the frame; a centre outside is clamped to the
//                 nearest pixel (a box never leaves the frame) and the frame is not valid.
//   valid         = the tracker's own verdict AND score >= min_score AND inside. A lost target is
//                 reported lost, never valid, whatever the tracker says.
#pragma once

#include "algo/color/uv_histogram.hpp"
#include "algo/tracking/single_target_tracker.hpp"

#include <memory>
#include <vector>

namespace omninav {

class ValidatedTracker final : public SingleTargetTracker {
 public:
  ValidatedTracker(std::unique_ptr<SingleTargetTracker> inner, double min_score, int bins_per_axis);
  void init(const Frame& frame, const TargetBox& box) override;
  TrackResult update(const Frame& frame) override;
  std::string name() const override { return inner_->name(); }

  // The colour score of `box` in `frame` against the model learned at init (0 before init).
  double colour_score(const Frame& frame, const TargetBox& box) const;
  // The init box's mean foreground weight per pixel (0..1): how much of its colour its surround
  // lacks. Near 0 the model has no colour of its own (a dim, near-neutral target on a like
  // background), the foreground ratio says nothing and rho alone cannot tell a wrong target.
  double target_only_share() const { return target_only_share_; }

 private:
  std::unique_ptr<SingleTargetTracker> inner_;
  double min_score_;
  UvHistogram model_;
  std::vector<float> fg_weight_;
  double fg_total_init_ = 0.0;
  double target_only_share_ = 0.0;
  bool ready_ = false;
};

// The box's pixels: centred on (cx, cy), at least 2 x 2, clipped to the frame.
cv::Rect box_pixels(const Frame& frame, const TargetBox& box);

}  // namespace omninav
