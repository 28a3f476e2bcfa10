// The per-frame navigator pipeline (paper Fig. 9, sec. 5.3): recognition when a landmark has no
// track and tracking (both inside MultiLandmarkTracker, fed with the pixels predicted from the last
// pose for map-aided identity) -> usable landmarks -> landmark-pair choice / hand-over (Fig. 16) ->
// localization -> a NavigatorStep the sinks write out.
//
// Localization: with `ml` (the default) every usable landmark enters the maximum-likelihood fit,
// so a second pair in view only adds information; with `closed` or `paper` (two-landmark closed
// forms, paper Eqs. 10-13) only the chosen pair is used, as in the paper. Without a map pair list,
// the pair is "any two usable landmarks" and ml uses them all. With more than max_fix_landmarks
// (TUNING_MAX_FIX_LANDMARKS, 16) past the prediction gate, that many spread evenly over them in map
// order: the i-th of m is number floor(i n / m) of the n - the firmware's rule (fw_frame_loop.c),
// whose ML holds no more.
//
// Guarding identity (colours repeat along a corridor, Fig. 16): the last fix, extrapolated at the
// velocity of the last two fixes, predicts every landmark's pixel; the tracker uses it to name new
// detections, and a track farther than prediction_gate_px from its prediction is left out of the
// fix. A fix whose reprojection residual is too large for the pixel noise (max_residual_px) means a
// landmark is misnamed: the landmark whose removal lowers the residual most is dropped and the fix
// recomputed, down to two landmarks; two inconsistent landmarks give no fix.
#pragma once

#include "algo/camera/camera_model.hpp"
#include "algo/localization/localizer.hpp"
#include "algo/map/landmark_map.hpp"
#include "algo/tracking/multi_landmark_tracker.hpp"
#include "host_ref/navigator/pair_selector.hpp"
#include "tuning/omninav_tuning.h"

#include <memory>
#include <optional>
#include <vector>

namespace omninav {

struct NavigatorConfig {
  // The tracked window side: sized for the landmarks the renderer draws (0.2 m discs about 1.7 m
  // above the lens: ~22 px across at the zenith, 8-12 px at 60 deg off-axis) rather than the paper's
  // 30 x 30 (its landmarks were larger). Measured on paper_path, fast_motion (reports/).
  static constexpr int kDefaultWindowPx = TUNING_WINDOW_PX;
  MultiLandmarkTrackerConfig tracking = [] {
    MultiLandmarkTrackerConfig c;
    c.window_px = kDefaultWindowPx;
    return c;
  }();
  LocalizationMethod method = LocalizationMethod::ml;
  double pixel_sigma = TUNING_PIXEL_SIGMA;        // pixel noise assumed for the pose covariance
  int prediction_max_age = TUNING_PREDICTION_MAX_AGE;     // frames a fix (extrapolated at its velocity) predicts landmark pixels
  double prediction_gate_px = TUNING_PREDICTION_GATE_PX;  // a track farther than this from its predicted pixel is not used
  double max_residual_px = TUNING_MAX_RESIDUAL_PX;    // a fix whose reprojection residual RMS exceeds this drops its worst landmark
  int max_fix_landmarks = TUNING_MAX_FIX_LANDMARKS;  // at most this many enter a fix, spread over the gated tracks (< 1: all)
};

struct NavigatorStep {
  int frame = 0;
  double t = 0.0;
  std::vector<LandmarkTrack> tracks;  // one per map landmark, map order
  std::vector<int> usable;            // landmarks tracked inside the usable area
  std::optional<LandmarkPair> pair;   // the pair chosen this frame
  bool handed_over = false;           // the pair changed this frame
  PoseFix fix;
};

class Navigator {
 public:
  // `camera` and `map` must outlive the navigator.
  Navigator(const CameraModel& camera, const LandmarkMap& map, NavigatorConfig config);
  NavigatorStep step(const Frame& frame);

 private:
  std::optional<Pose2> predicted_pose(int frame_index) const;
  PosePrediction prediction_from(const Pose2& pose) const;
  std::vector<PixelObservation> observations_for(const NavigatorStep& step, const PosePrediction* prediction) const;
  PoseFix localize_consistent(std::vector<PixelObservation> observations) const;

  const CameraModel& camera_;
  const LandmarkMap& map_;
  NavigatorConfig config_;
  MultiLandmarkTracker tracker_;
  PairSelector pairs_;
  std::optional<Pose2> last_pose_;
  int last_fix_frame_ = 0;
  Pose2 velocity_per_frame_;  // from the last two fixes; zero until there are two
};

}  // namespace omninav
