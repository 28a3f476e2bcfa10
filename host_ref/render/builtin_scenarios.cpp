#include "host_ref/render/builtin_scenarios.hpp"

#include "host_ref/io/camera_file.hpp"
#include "host_ref/render/calibration_scenarios.hpp"
#include "host_ref/render/track_ring_scenario.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <map>

namespace omninav::render {
namespace {

constexpr double kLandmarkDiameter = 0.25;  // ~27 px across at the zenith with k = 3.2 px/deg

SceneLandmark disc(int id, const std::string& color, double x, double y, double z) {
  SceneLandmark l;
  l.id = id;
  l.color = color;
  l.shape.centre = {x, y, z};
  l.shape.shape = Shape::Disc;
  l.shape.size_m = kLandmarkDiameter;
  return l;
}

// The paper's layout (sec. 6.4): A (1, red) at the origin 2.56 m high, B (2, yellow) 2.65 m along +x
// at 2.49 m; lens 0.87 m above the floor.
Scenario paper_room(const std::string& name, const std::string& description) {
  Scenario s;
  s.name = name;
  s.description = description;
  s.camera = paper_camera_params();
  s.room = {-3.0, 6.0, -4.0, 4.0, 2.60};
  s.landmarks = {disc(1, "red", 0.0, 0.0, 2.56), disc(2, "yellow", 2.65, 0.0, 2.49)};
  s.pairs = {{1, 2}};
  s.colors = table1_color_boxes();
  return s;
}

// Sensor noise (levels) as a PAL CCD shows it at office light.
void add_noise(Scenario& s, double y_sigma, double uv_sigma) {
  s.realism.noise_y_sigma = y_sigma;
  s.realism.noise_uv_sigma = uv_sigma;
}

// Table 2 "actual" poses (cm, cm, deg).
const double kTable2[8][3] = {{210, -214, 14}, {186, -160, 25}, {159, -133, 17}, {146, -80, 9},
                              {133, -23, 6},   {119, 53, 7},    {106, 105, 15},  {80, 159, 11}};

Waypoint at(double x, double y, double theta, double speed, double turn_rate, double hold) {
  return {x, y, theta, speed, turn_rate, hold};
}

Scenario paper_table2() {
  Scenario s = paper_room("paper_table2", "The 8 static poses of the paper's Table 2, 5 frames each");
  constexpr int kFramesPerPose = 5;
  for (int i = 0; i < 8; ++i) {
    // Jumps fall half-way between frames, so every frame sits squarely on one pose.
    const double hold = (i == 0 ? kFramesPerPose - 0.5 : kFramesPerPose) / s.fps;
    s.trajectory.waypoints.push_back(at(kTable2[i][0] / 100.0, kTable2[i][1] / 100.0, kTable2[i][2], 0.0, 0.0, hold));
  }
  s.frames = 8 * kFramesPerPose;
  return s;
}

Scenario paper_path() {
  Scenario s = paper_room("paper_path", "A smooth drive through the 8 Table 2 points (Fig. 14), about 20 s");
  s.trajectory.smooth = true;
  for (int i = 0; i < 8; ++i)
    s.trajectory.waypoints.push_back(at(kTable2[i][0] / 100.0, kTable2[i][1] / 100.0, kTable2[i][2], 0.25, 30.0, i == 0 ? 0.5 : 0.4));
  add_noise(s, 1.5, 0.8);
  s.frames = 485;
  return s;
}

Scenario fast_motion() {
  Scenario s = paper_room("fast_motion", "Spins at 300 deg/s and a 1.5 m/s whip: landmarks move >= 20 px/frame, motion blur");
  s.trajectory.waypoints = {at(1.30, -0.50, 0.0, 0.5, 90.0, 0.4),
                            at(1.30, -0.50, 600.0, 0.5, 300.0, 0.2),   // two turns in 2 s: ~25 px/frame at r ~ 125 px
                            at(1.30, 0.90, 600.0, 1.5, 300.0, 0.2),    // whip sideways
                            at(1.30, -0.50, 360.0, 1.5, 300.0, 0.4)};  // and back, turning
  s.realism.exposure_s = 0.008;
  s.realism.blur_samples = 4;
  add_noise(s, 1.5, 0.8);
  s.frames = 125;
  return s;
}

Occluder chaff(double from_x, double from_y, double to_x, double to_y, double t0, double t1) {
  Occluder o;
  o.shape.shape = Shape::Square;
  o.shape.size_m = 0.30;
  o.shape.centre = {0.0, 0.0, 1.90};  // held ~1 m above the lens
  o.from = {from_x, from_y};
  o.to = {to_x, to_y};
  o.t0 = t0;
  o.t1 = t1;
  return o;
}

Scenario occlusion_chaff() {
  Scenario s = paper_room("occlusion_chaff", "Black blocks pass between the lens and each landmark and leave again (Fig. 13)");
  s.trajectory.waypoints = {at(1.33, -0.23, 6.0, 0.1, 3.0, 0.5), at(1.45, -0.05, 12.0, 0.05, 3.0, 0.5)};
  // Sight lines at z = 1.9 m from the lens at about (1.36, -0.19): to A near (0.53, -0.07), to B near (2.18, -0.07).
  s.realism.occluders = {chaff(0.53, -1.30, 0.53, 1.20, 0.8, 3.8), chaff(1.40, -0.07, 3.20, -0.07, 4.4, 7.4)};
  add_noise(s, 1.5, 0.8);
  s.frames = 200;
  return s;
}

// A smooth drive through (x, y, theta_deg) points at `speed`, turning at up to 20 deg/s, pausing
// `hold` at each point and `hold_last` at the end.
void smooth_drive(Scenario& s, const std::vector<std::array<double, 3>>& points, double speed, double hold,
                  double hold_last) {
  s.trajectory.smooth = true;
  s.trajectory.waypoints.clear();
  for (const auto& p : points) s.trajectory.waypoints.push_back(at(p[0], p[1], p[2], speed, 20.0, hold));
  s.trajectory.waypoints.back().hold_s = hold_last;
}

Scenario illumination() {
  Scenario s = paper_room("illumination", "Light drifting +-25 % and flickering, vignetting, noise, textured ceiling");
  smooth_drive(s, {{1.46, -0.80, 9.0}, {1.33, -0.23, 6.0}, {1.19, 0.53, 7.0}, {1.06, 1.05, 15.0}}, 0.3, 0.3, 2.0);
  s.realism.ceiling_texture = true;
  s.realism.illumination_drift = 0.25;
  s.realism.drift_period_s = 6.0;
  s.realism.flicker = 0.06;
  s.realism.vignetting = 0.35;
  add_noise(s, 2.5, 1.0);
  s.frames = 230;
  return s;
}

Scenario distractors() {
  Scenario s = paper_room("distractors", "Ceiling lights and similar-coloured patches beside the landmarks, textured ceiling");
  smooth_drive(s, {{2.10, -2.14, 14.0}, {1.46, -0.80, 9.0}, {1.19, 0.53, 7.0}, {0.80, 1.59, 11.0}}, 0.35, 0.0, 0.5);
  s.trajectory.waypoints.front().hold_s = 0.3;
  s.realism.ceiling_texture = true;
  s.realism.auto_lights = 8;
  s.realism.auto_distractors = 8;
  add_noise(s, 2.0, 0.8);
  s.frames = 300;
  return s;
}

Scenario landmark_sequence() {
  Scenario s;
  s.name = "landmark_sequence";
  s.description = "5 beacon pairs along an 18 m corridor, colours reused across pairs (Fig. 16)";
  s.camera = paper_camera_params();
  s.room = {-2.0, 20.0, -2.5, 2.5, 2.70};
  s.colors = table1_color_boxes();
  const char* colours[5][2] = {{"red", "yellow"}, {"green", "blue"}, {"red", "yellow"}, {"purple", "orange"}, {"green", "blue"}};
  for (int k = 0; k < 5; ++k) {
    const int a = 2 * k + 1, b = 2 * k + 2;
    const double x = 4.0 * k;
    s.landmarks.push_back(disc(a, colours[k][0], x, 0.5, 2.62));
    s.landmarks.push_back(disc(b, colours[k][1], x + 1.3, -0.5, 2.62));
    s.pairs.emplace_back(a, b);
  }
  s.trajectory.waypoints = {at(-1.0, 0.0, 0.0, 1.2, 30.0, 0.5), at(18.0, 0.0, 0.0, 1.2, 30.0, 0.5)};
  s.realism.ceiling_texture = true;
  add_noise(s, 1.5, 0.8);
  s.frames = 420;
  return s;
}

// The PAL CCD camera into the DM6437 video port (Realism's PAL knobs, pal_video_chain.hpp): two
// interlaced fields 20 ms apart, a 4 ms field exposure, lens blur growing off axis, composite chroma of
// 1.3 MHz arriving 100 ns late, and the principal point off the image centre as a real lens mount has
// it (a few pixels: ASSUMPTION, the WAT-221S + FE185C046HA-1 centring is not published).
void pal_camera(Scenario& s) {
  Realism& r = s.realism;
  r.interlace = true;
  r.field_interval_s = 0.02;  // PAL: 50 fields/s
  r.exposure_s = 0.004;
  r.blur_samples = 3;
  r.lens_blur_axis_px = 0.5;
  r.lens_blur_edge_px = 1.8;
  r.chroma_bandwidth_mhz = 1.3;
  r.chroma_delay_ns = 100.0;
  s.camera.cx = 366.0;
  s.camera.cy = 281.0;
}

// Ceiling lamps brighter than the white the exposure is set for: the CCD saturates and blooms.
void saturating_lights(Scenario& s, int count) {
  s.realism.auto_lights = count;
  s.realism.light_luma = 520.0;
  s.realism.bloom_sigma_px = 3.0;
}

SceneLandmark sized_disc(int id, const std::string& color, double x, double y, double z, double diameter) {
  SceneLandmark l = disc(id, color, x, y, z);
  l.shape.size_m = diameter;
  return l;
}

// Landmarks larger and nearer than the paper's: 0.18-0.25 m discs 1.2-1.4 m above the lens, 30-40 px
// across near the zenith (the window of the paper's 30 x 30 is then smaller than the blob).
Scenario pal_turn_in_place() {
  Scenario s;
  s.name = "pal_turn_in_place";
  s.description = "PAL camera (interlace, chroma 1.3 MHz, lens blur) turning in place under three large discs and saturating lights";
  s.camera = paper_camera_params();
  s.room = {-3.0, 4.0, -3.0, 3.0, 2.30};
  s.colors = table1_color_boxes();
  s.landmarks = {sized_disc(1, "red", 0.0, 0.0, 2.25, 0.25), sized_disc(2, "yellow", 1.1, 0.2, 2.12, 0.22),
                 sized_disc(3, "green", 0.4, -0.9, 2.20, 0.18)};
  s.pairs = {{1, 2}, {1, 3}};
  s.trajectory.waypoints = {at(0.45, -0.15, 0.0, 0.0, 0.0, 0.3), at(0.45, -0.15, 360.0, 0.0, 90.0, 0.3)};
  s.realism.ceiling_texture = true;
  s.realism.texture_contrast = 20.0;
  pal_camera(s);
  saturating_lights(s, 6);
  add_noise(s, 2.0, 1.0);
  s.frames = 115;
  return s;
}

// The paper's P1..P8 drive (Fig. 14) with the PAL camera, landmarks of 0.1-0.4 m at heights from 1.3
// to 1.7 m above the lens, a tiled ceiling and saturating lights.
Scenario pal_drive() {
  Scenario s = paper_room("pal_drive", "The P1..P8 drive with the PAL camera: interlace, chroma 1.3 MHz, lens blur, lights; landmarks 0.1-0.4 m");
  s.room.ceiling_z = 2.60;
  s.landmarks = {sized_disc(1, "red", 0.0, 0.0, 2.45, 0.30), sized_disc(2, "yellow", 2.65, 0.0, 2.20, 0.22),
                 sized_disc(3, "green", 1.35, -1.60, 2.57, 0.40), sized_disc(4, "blue", 1.05, 1.45, 2.30, 0.12)};
  s.pairs = {{1, 2}, {2, 3}, {2, 4}};
  s.trajectory.smooth = true;
  for (int i = 0; i < 8; ++i)
    s.trajectory.waypoints.push_back(at(kTable2[i][0] / 100.0, kTable2[i][1] / 100.0, kTable2[i][2], 0.25, 30.0, i == 0 ? 0.5 : 0.4));
  s.realism.ceiling_texture = true;
  s.realism.texture_contrast = 20.0;
  pal_camera(s);
  saturating_lights(s, 8);
  add_noise(s, 2.0, 1.0);
  s.frames = 485;
  return s;
}

// A landmark whose apparent size grows from ~10 px (omega ~ 72 deg) to ~60 px (the zenith): a 0.4 m
// disc 1.2 m above the lens approached from 3.6 m away, a second one beside the route for the fix.
Scenario size_sweep() {
  Scenario s;
  s.name = "size_sweep";
  s.description = "A 0.4 m disc approached from the horizon to the zenith: its image grows from ~10 to ~60 px";
  s.camera = paper_camera_params();
  s.room = {-5.0, 2.0, -2.0, 2.0, 2.10};
  s.colors = table1_color_boxes();
  s.landmarks = {sized_disc(1, "red", 0.0, 0.0, 2.07, 0.40), sized_disc(2, "yellow", -1.2, -0.9, 2.05, 0.30)};
  s.pairs = {{1, 2}};
  s.trajectory.waypoints = {at(-3.7, 0.0, 0.0, 0.0, 0.0, 0.3), at(0.0, 0.0, 0.0, 0.5, 30.0, 0.6)};
  s.realism.ceiling_texture = true;
  add_noise(s, 1.5, 0.8);
  s.frames = 208;
  return s;
}

const std::map<std::string, std::function<Scenario()>>& registry() {
  static const std::map<std::string, std::function<Scenario()>> scenarios = {
      {"paper_table2", paper_table2}, {"paper_path", paper_path},     {"fast_motion", fast_motion},
      {"occlusion_chaff", occlusion_chaff}, {"illumination", illumination}, {"distractors", distractors},
      {"landmark_sequence", landmark_sequence}, {"pal_turn_in_place", pal_turn_in_place}, {"pal_drive", pal_drive},
      {"size_sweep", size_sweep}, {"calibration_drive", calibration_drive},
      {"track_ring_32", [] { return track_ring_scenario(32, 40); }}};
  return scenarios;
}

}  // namespace

std::vector<std::string> builtin_scenario_names() {
  std::vector<std::string> names;
  for (const auto& entry : registry()) names.push_back(entry.first);
  return names;
}

std::optional<Scenario> builtin_scenario(const std::string& name) {
  const auto it = registry().find(name);
  if (it == registry().end()) return std::nullopt;
  return it->second();
}

}  // namespace omninav::render
