// A render scenario: camera, room, landmarks (with size and shape), trajectory, realism switches.
// Built-ins live in builtin_scenarios.hpp; files (YAML or JSON) in scenario_file.hpp, whose format is
// exactly scenario_to_json() of this struct, so a sequence's meta.json re-renders the sequence.
#pragma once

#include "algo/camera/equidistant_fisheye.hpp"
#include "algo/map/landmark_map.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace omninav::render {

enum class Shape { Disc, Square };

// A flat shape facing down (its normal is -z) at height z: a landmark, light, patch or occluder.
// size = diameter of a disc or side of a square; angle_deg turns a square about z (world frame).
struct FlatShape {
  Eigen::Vector3d centre{0.0, 0.0, 0.0};
  Shape shape = Shape::Disc;
  double size_m = 0.2;
  double length_m = 0.0;  // squares only: the side along angle_deg if > 0 (a rectangle), else size_m
  double angle_deg = 0.0;
};

struct YuvColor {
  double y = 128.0, u = 128.0, v = 128.0;  // BT.601 limited range
};

struct SceneLandmark {
  int id = 0;         // the integer the trackers use (landmark_names.hpp)
  std::string name;   // as files show it, e.g. A; empty: the decimal id
  std::string color;  // colour class (Table 1 unless the scenario's colors override it)
  FlatShape shape;
  bool has_yuv = false;  // else: the centre of the class's UV box and a plausible Y (landmark_yuv)
  YuvColor yuv;

  std::string shown_name() const { return name.empty() ? std::to_string(id) : name; }
};

struct Room {
  double x_min = -4.0, x_max = 6.0, y_min = -4.0, y_max = 4.0;
  double ceiling_z = 2.6;  // landmarks hang at or below it
};

// Driving from the previous waypoint to this one takes max(distance / speed, |turn| / turn_rate);
// speed <= 0 jumps there at once. Then the vehicle holds still for hold_s. Headings are not wrapped:
// 0 -> 720 spins twice.
struct Waypoint {
  double x = 0.0, y = 0.0, theta_deg = 0.0;
  double speed_m_s = 0.5;
  double turn_rate_deg_s = 90.0;
  double hold_s = 0.0;
};

struct Trajectory {
  std::vector<Waypoint> waypoints;
  bool smooth = false;  // Catmull-Rom through the positions instead of straight lines
};

// A black block moving at height z (between the lens and the ceiling: the paper's "artificial
// chaff", Fig. 13) in a straight line from `from` to `to` during [t0, t1]; absent outside.
struct Occluder {
  FlatShape shape;  // centre.x/y unused: the position comes from from/to
  Eigen::Vector2d from{0.0, 0.0}, to{0.0, 0.0};
  double t0 = 0.0, t1 = 1.0;
};

struct Distractor {
  FlatShape shape;
  YuvColor yuv;
};

struct Realism {
  bool ceiling_texture = false;
  double texture_contrast = 14.0;  // Y levels between ceiling tiles
  std::vector<FlatShape> lights;   // bright (Y 235) rectangles on the ceiling
  int auto_lights = 0;             // plus this many placed on a grid away from the landmarks
  std::vector<Distractor> distractors;
  int auto_distractors = 0;        // plus this many patches near the landmarks' colours (seeded)
  std::vector<Occluder> occluders;
  double illumination_drift = 0.0;  // gain amplitude (0.2 = +-20 %), sinusoidal
  double drift_period_s = 8.0;
  double flicker = 0.0;             // per-frame random gain, +- this fraction
  double chroma_coupling = 0.25;    // how much of a gain change reaches U-128, V-128
  double noise_y_sigma = 0.0;       // sensor noise, levels
  double noise_uv_sigma = 0.0;
  double vignetting = 0.0;          // share of brightness lost at the edge of the field of view
  double exposure_s = 0.0;          // motion blur: the shutter is open this long around each frame's t
  int blur_samples = 4;             // sub-frames averaged when exposure_s > 0
  // A PAL CCD camera into the DM6437 video port (pal_video_chain.hpp states each effect's source).
  // Interlace: the CCD exposes two fields, even rows then odd rows, field_interval_s apart (PAL: 50
  // fields/s); the VPFE's CCDC stores them woven into one frame buffer (SPRU977: SDOFST interleaves
  // the fields). The field times straddle the frame's t, so its truth is their midpoint.
  bool interlace = false;
  double field_interval_s = 0.02;
  double lens_blur_axis_px = 0.0;   // lens blur sigma on the optical axis...
  double lens_blur_edge_px = 0.0;   // ...growing with (omega / omega_max)^2 to this at the FOV edge
  double light_luma = 235.0;        // the ceiling lights' luma before the CCD clips: > 254 saturates
  double bloom_sigma_px = 0.0;      // spread of the charge a saturated well spills (0: none)
  double chroma_bandwidth_mhz = 0.0;  // composite chroma low-pass (PAL: 1.3 MHz); 0: full 4:2:2 chroma
  double chroma_delay_ns = 0.0;       // chroma later than luma by this (shifts U, V to the right)
};

struct Scenario {
  std::string name;
  std::string description;
  double fps = 25.0;
  int frames = 100;  // default frame count (--frames overrides)
  std::uint64_t seed = 1;
  EquidistantParams camera;  // the true camera the frames are rendered with
  // The camera the sequence's camera.yaml states, when it differs from the truth (a miscalibrated
  // nominal camera, for `omninav calibrate drive`); absent: camera.yaml is `camera`.
  std::optional<EquidistantParams> nominal_camera;
  Room room;
  std::vector<SceneLandmark> landmarks;
  std::vector<std::pair<int, int>> pairs;  // travel order
  std::vector<ColorBox> colors;            // Table 1 by default
  Trajectory trajectory;
  Realism realism;

  // The map the navigator gets (ids, colours, centres, pairs, colour boxes).
  LandmarkMap map() const;
  // Throws UserError naming `source` and the field if the scenario cannot be rendered.
  void validate(const std::string& source) const;
};

// A landmark's colour in YUV: its own if given, else the centre of its class's UV box with a
// plausible luma for that hue (a red disc is darker than a yellow one).
YuvColor landmark_yuv(const SceneLandmark& landmark, const std::vector<ColorBox>& colors);

// PAL's non-square pixels (ITU-R BT.601 sampling of a 4:3 picture: pixel aspect 12:11, wider than
// tall), as the camera's aspect = fy / fx. ASSUMPTION: the WAT-221S + capture pixel aspect is not
// documented; 12/11 is the BT.601 value.
inline constexpr double kPalPixelAspect = 12.0 / 11.0;

}  // namespace omninav::render
