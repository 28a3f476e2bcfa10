// The multi-landmark tracker of the paper (Fig. 2, Fig. 9, sec. 5.3, 6.3): one single-target tracker
// per map landmark; per frame, each track is checked for validity (match score, inside the usable
// image area), and every landmark without a valid track goes back to recognition (region of feature
// shift, sec. 2). When colours repeat, identity comes from the map: the navigator passes the pixel
// where each landmark should appear given the last pose (localizer's project_landmark), and a
// detection goes to the landmark whose predicted pixel is nearest.
#pragma once

#include "algo/camera/camera_model.hpp"
#include "algo/common/frame.hpp"
#include "algo/map/landmark_map.hpp"
#include "algo/recognition/feature_shift_recognizer.hpp"
#include "algo/tracking/tracker_factory.hpp"
#include "tuning/omninav_tuning.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace omninav {

struct LandmarkTrack {
  enum Status {
    tracking,   // valid this frame
    lost,       // occluded for longer than occluded_frames, or dropped for an identity conflict
    occluded,   // the match score fell while the landmark was inside the usable area
    outside,    // beyond the usable area (omega > max_omega_deg), by track or by prediction
    not_found,  // never acquired: recognition has not found it yet
  };
  int landmark_id = 0;
  std::string color;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // pixels; the last known centre when not tracking
  double score = 0.0;
  int window_px = 0;                   // the tracked window's side (0 before the first acquisition)
  Status status = not_found;
  bool reacquired_this_frame = false;  // recognition (re)started this track in this frame
};

const char* to_string(LandmarkTrack::Status status);

// Pixels where the landmarks should appear, predicted from the last pose. When a prediction is
// passed, a landmark it does not list is taken to be out of view (status outside, not searched).
struct PosePrediction {
  std::vector<std::pair<int, Eigen::Vector2d>> pixels;  // (landmark id, pixel)
  const Eigen::Vector2d* find(int landmark_id) const;
};

struct MultiLandmarkTrackerConfig {
  std::string tracker_kind = "fmepf";  // any registered kind (tracker_factory.hpp)
  TrackerOptions tracker;              // its seed is offset by the landmark index
  int window_px = 30;                  // largest target window side (paper: 30 x 30 at 720 x 576); also
                                       // the recognizer's window
  double window_per_blob_size = TUNING_WINDOW_PER_BLOB_SIZE;   // > 0: tracker window = this x the detected blob's diameter,
  int min_window_px = TUNING_MIN_WINDOW_PX;              //   clamped to [min_window_px, window_px]; 0: always window_px
                                       //   (a far landmark's few pixels would drown in a 30 px window)
  bool auto_window = false;            // landmarks of any apparent size (tuning/window_size_rule.h): the
                                       // recognizer doubles its window (from TUNING_WINDOW_START_PX up to
                                       // the rule's maximum) while a blob overflows it, a track starts
                                       // with the window the rule fits to the blob's extent, and the
                                       // window is refitted while the landmark's image grows or shrinks
                                       // across the fisheye. window_px and window_per_blob_size are then
                                       // unused. Opt-in (run --window auto) until the firmware follows.
  double max_omega_deg = TUNING_MAX_OMEGA_DEG;         // usable image area: off-axis angle limit
  double identity_gate_px = TUNING_IDENTITY_GATE_PX;      // a detection farther than this from a prediction is not that landmark
  int regate_after_frames = 0;         // > 0: ... widened once the landmark has been missing this long
  double max_gate_factor = TUNING_MAX_GATE_FACTOR;        //     (identity_gate() says how); 0: the gate stays fixed
  int occluded_frames = TUNING_OCCLUDED_FRAMES;            // occluded -> lost after this many frames
  double min_member_share = TUNING_TRACK_MIN_MEMBER_SHARE; // a valid track's window keeps at least this share
                                       // of the colour-class members it held when fitted (0: not checked)
  bool class_centroid = false;         // a valid track's centre is the mean-shifted centroid of the class
                                       // members in its window (the recognizer's measure), not the
                                       // tracker's own estimate
  double chroma_delay_px = 0.0;         // the camera's colour lag (equidistant_fisheye.hpp): tracks are
                                       // reported, and predictions taken, in the geometric image
  long recognition_budget_px = TUNING_RECOGNITION_BUDGET_PX;       // a frame's recognition: search-area pixels,
  long recognition_px_per_track = TUNING_RECOGNITION_PX_PER_TRACK;  //   less this much per track held
                                       //   (budget LONG_MAX: every colour every frame)
  RecognizerConfig recognizer;
};

class MultiLandmarkTracker {
 public:
  // `camera` must outlive the tracker. Throws std::invalid_argument for an unknown tracker kind or a
  // landmark whose colour the map does not define.
  MultiLandmarkTracker(const LandmarkMap& map, const CameraModel& camera, MultiLandmarkTrackerConfig config);
  ~MultiLandmarkTracker();
  MultiLandmarkTracker(const MultiLandmarkTracker&) = delete;
  MultiLandmarkTracker& operator=(const MultiLandmarkTracker&) = delete;

  // One entry per map landmark, in map order. `prediction` may be null (no pose yet: every missing
  // landmark is searched for over the whole image).
  std::vector<LandmarkTrack> step(const Frame& frame, const PosePrediction* prediction);

  bool inside_usable_area(const Eigen::Vector2d& pixel) const;

 private:
  struct Slot;
  void update_tracks(const Frame& frame, const PosePrediction* prediction);
  void resolve_identity_conflicts(const PosePrediction* prediction);
  void recognize_missing(const Frame& frame, const PosePrediction* prediction);
  // auto_window: the side the rule fits to a blob of `members` pixels, and the refit of a live track
  int fitted_side(const Detection& d) const;
  // How near two blobs of one colour may be before they count as one: the tracked window's side
  int span(const Slot& slot) const;
  // Members of the landmark's colour class in the slot's window centred at `centre`, and the test
  // every tracker's box passes besides its own score (min_member_share)
  int class_members(const Frame& frame, const Slot& slot, const Eigen::Vector2d& centre) const;
  bool holds_its_colour(const Frame& frame, const Slot& slot, const Eigen::Vector2d& centre) const;
  Eigen::Vector2d class_centroid(const Frame& frame, const Slot& slot, const Eigen::Vector2d& centre) const;
  double identity_gate(const Slot& slot) const;
  void refit_window(const Frame& frame, Slot& slot);

  const CameraModel* camera_;
  MultiLandmarkTrackerConfig config_;
  std::vector<ColorBox> colors_;
  FeatureShiftRecognizer recognizer_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::string resume_colour_;  // the colour the last frame's recognition budget stopped at ("" none)
};

}  // namespace omninav
