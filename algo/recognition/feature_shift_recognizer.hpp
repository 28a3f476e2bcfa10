// Landmark recognition by region of feature shift (paper sec. 2, Fig. 1).
//
// The feature is membership of a pixel's (U, V) in a colour class box (Table 1 or learned with
// learn_color, optionally widened by `box_tolerance` levels). Per class:
//   Step 1: in a large region around the search centre (the image centre by default, where the
//           usable landmarks are), the feature-weight centre = centroid of the member pixels.
//   Step 2: "feature match again" in the target window around that centre: a few mean-shift
//           iterations of the centroid inside a window of 2 x the target size pull the centre onto
//           the nearest blob. Its feature weight is the member count of the target window; accept
//           when it reaches min_blob_pixels (and a share accept_fill of the window, 0 by
//           default) and the blob is compact (at least `min_compactness` of
//           the members of the 2x window lie in the target window, so a patch of look-alike
//           texture is not a landmark). Far landmarks are small (~50 px at omega 60 deg in the
//           paper room), so the threshold is a count, not a share of the window.
//   Step 3: otherwise grow the region by a scale s in [1.5, 2] (below), centred on the current
//           feature centre, and shift the centre to the result of feature matching in the extended
//           region: the target-sized window with the most member pixels (a box sum, which finds a
//           blob even when two blobs pull the plain centroid between them). Back to Step 2. Once the
//           region is the whole image, a rejected candidate (too small, or part of a large patch) is
//           set aside and the next-best window tried, up to max_rejections times.
// The scale floats with the background noise level: the member density of the region outside the
// candidate window. A clean background grows fast (s = 2); a noisy one grows slowly (down to 1.5)
// so that clutter entering the region pulls the centre less.
// Repeated colours: after a detection is accepted its window is suppressed and the search restarts
// from Step 1, up to max_detections_per_class. Blobs trackers already follow (`followed`) are set
// aside before Step 1: with many landmarks of one colour in the searched area they would otherwise
// be found again first and use up every detection, so a waiting landmark of that colour would never
// be reached (issue 12: 256 landmarks, ~11 a colour, 15 never acquired).
// Apparent size: in a fisheye the same landmark is ~10 px near the horizon and 60 px or more at the
// zenith. With max_window_px set, Step 2 doubles the target window while the blob overflows it, so
// each detection carries the window it fits in and its member count (its measured size).
#pragma once

#include "algo/common/frame.hpp"
#include "algo/map/landmark_map.hpp"
#include "tuning/omninav_tuning.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace omninav {

struct Detection {
  std::string color;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // sub-pixel: member centroid in the window
  double score = 0.0;                                // member share of the target window, 0..1
  double size_px = 0.0;                              // equivalent disc diameter 2 sqrt(members / pi)
  int iterations = 0;                                // Step 2 visits it took
  int window_px = 0;                                 // the target window it was accepted in
  int members = 0;                                   // the blob's member pixels: those of the 2x window
                                                     // (all of a compact blob smaller than it)
  double extent_px = 0.0;                            // the blob's length along its major axis (ibid.),
                                                     // ClassMembership::major_extent
};

struct RecognizerConfig {
  int window_px = 30;                   // target window side
  double initial_region_fraction = TUNING_RECOGNIZER_INITIAL_REGION_FRACTION; // Step 1 region side / min(width, height)
  int min_blob_pixels = TUNING_RECOGNIZER_MIN_BLOB_PIXELS;             // Step 2 threshold (member pixels in the target window)
  double accept_fill = TUNING_RECOGNIZER_ACCEPT_FILL;             // optional second threshold: member share of the target window
  double min_compactness = TUNING_RECOGNIZER_MIN_COMPACTNESS;
  double min_scale = TUNING_RECOGNIZER_MIN_SCALE, max_scale = TUNING_RECOGNIZER_MAX_SCALE;
  double noise_density_at_min_scale = TUNING_RECOGNIZER_NOISE_DENSITY_AT_MIN_SCALE;  // member density at which the scale reaches min_scale
  int mean_shift_iterations = TUNING_RECOGNIZER_MEAN_SHIFT_ITERATIONS;
  int max_detections_per_class = TUNING_RECOGNIZER_MAX_DETECTIONS_PER_CLASS;
  int max_rejections = TUNING_RECOGNIZER_MAX_REJECTIONS;               // clutter candidates set aside per detection once the region is the image
  int box_tolerance = TUNING_RECOGNIZER_BOX_TOLERANCE;                // levels added on each side of a class box: 0 keeps Table 1 (or
                                        // learned) thresholds; look-alike colours sit just outside them
  int max_window_px = 0;                // > window_px: landmarks of any apparent size. A candidate with
                                        // enough members that fails compactness may be a blob larger
                                        // than the window, not yet a large patch: Step 2 is repeated
                                        // with the window doubled, up to this side, and only then
                                        // judged; a blob that still fills overflow_fill of the largest
                                        // window is a large patch
  double overflow_fill = 0.5;
};

// A blob a tracker follows: every blob with a member in the `side`-pixel square at `centre` is
// set aside (8-connected, as a rejected candidate's).
struct FollowedBlob {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  int side = 0;
};

class FeatureShiftRecognizer {
 public:
  explicit FeatureShiftRecognizer(RecognizerConfig config = {});

  // Every blob of class `color` found, best score first. `search_centre` is where Step 1 starts
  // (the principal point for a fisheye). Work is proportional to the region searched.
  std::vector<Detection> detect(const Frame& frame, const ColorBox& color,
                                const Eigen::Vector2d& search_centre) const;
  // The same, confined to `search_area` (e.g. around predicted pixels): "the whole image" of Step 3
  // is then that area, and nothing outside it is read.
  std::vector<Detection> detect(const Frame& frame, const ColorBox& color, const Eigen::Vector2d& search_centre,
                                const cv::Rect& search_area) const;
  // The same, the blobs of `followed` set aside first (they are never detected).
  std::vector<Detection> detect(const Frame& frame, const ColorBox& color, const Eigen::Vector2d& search_centre,
                                const cv::Rect& search_area, const std::vector<FollowedBlob>& followed) const;

  const RecognizerConfig& config() const { return config_; }

 private:
  RecognizerConfig config_;
};

}  // namespace omninav
