// Ground truth of a rendered sequence folder: truth.csv (vehicle pose per frame) and
// truth_landmarks.csv (each landmark's image position per frame). Written by SequenceWriter
// (sequence_writer.hpp), read by the evaluation.
//
// truth.csv:            frame,t,x,y,theta_deg
//   t in seconds (centre of the exposure), x, y in metres (world frame), theta_deg counter-clockwise
//   from world +x (docs/conventions.md).
// truth_landmarks.csv:  frame,id,u,v,visible,cu,cv,in_view,occluded_frac,area_px
//   id      the landmark's name as the folder's map.yaml gives it (A, or a number).
//   One row per landmark whose centre lies inside the lens's field of view (others have no row).
//   u,v     the projection of the landmark's centre through the camera model: the geometry the
//           localizer inverts (compare localizer inputs with these).
//   cu,cv   the centroid of the landmark's image: its area centroid as rendered (anti-aliased
//           coverage integrated over the pixel), what a colour-blob segmentation measures. Under
//           the fisheye the two differ (by up to a pixel or so for large or off-axis landmarks);
//           compare tracker outputs with cu,cv. With motion blur cu,cv is the exposure average.
//   in_view 1 when the whole landmark lies inside the image and the field of view.
//   occluded_frac  share of the landmark's image area hidden by occluders (0..1); a pixel's share is
//           the product of the landmark's and the occluder's coverage of it, so it errs on the side
//           of "occluded" when an occluder's edge just touches the landmark's edge pixels.
//   visible 1 when in_view and occluded_frac == 0 (the blob is whole: cu,cv is exact).
//   area_px the landmark's image area in pixels (sum of coverage, occluders not subtracted).
// Numbers never NaN; values in fixed notation.
#pragma once

#include "algo/map/landmark_map.hpp"

#include <string>
#include <vector>

namespace omninav {

struct TruthPose {
  int frame = 0;
  double t = 0.0;
  double x = 0.0, y = 0.0, theta_deg = 0.0;
};

struct TruthLandmark {
  int frame = 0;
  int id = 0;
  double u = 0.0, v = 0.0;    // projected centre (geometry)
  bool visible = false;       // in_view && occluded_frac == 0
  double cu = 0.0, cv = 0.0;  // image area centroid (what a blob segmentation measures)
  bool in_view = false;
  double occluded_frac = 0.0;
  double area_px = 0.0;
};

inline constexpr const char* kTruthPosesFile = "truth.csv";
inline constexpr const char* kTruthLandmarksFile = "truth_landmarks.csv";
inline constexpr const char* kTruthPosesHeader = "frame,t,x,y,theta_deg";
inline constexpr const char* kTruthLandmarksHeader = "frame,id,u,v,visible,cu,cv,in_view,occluded_frac,area_px";

std::string truth_pose_csv_row(const TruthPose& pose);
std::string truth_landmark_csv_row(const TruthLandmark& landmark, const LandmarkMap& map);

// Readers take the sequence folder (or the CSV file itself); a UserError names the file and line
// of anything malformed. A landmark name that is not a number is resolved through the map.yaml
// beside truth_landmarks.csv.
std::vector<TruthPose> read_truth_poses(const std::string& dir_or_file);
std::vector<TruthLandmark> read_truth_landmarks(const std::string& dir_or_file);

}  // namespace omninav
