#include "host_ref/render/track_ring_scenario.hpp"

#include "firmware/app/fw_limits.h"
#include "host_ref/render/builtin_scenarios.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace omninav::render {
namespace {

constexpr double kHeight = 2.56, kTurnDegPerS = 10.0;
constexpr double kDegPerRad = 180.0 / M_PI;

// The palette: one colour class per UV histogram bin (16 levels a side, U >> 4 and V >> 4 as the
// FMEPF bins them) at even bin coordinates 4..12 but not within a bin of grey (8, 8): 23 classes,
// every two >= 32 levels apart in U or V, each box 11 levels wide (Table 1's are 10-20) around its bin's
// centre, so a landmark's colour and its neighbours' never share a tracker bin. Table 1's six would put
// ~43 landmarks in each class at N = 256: the recognizer (4 detections a class and frame, from the
// first waiting landmark's prediction) kept re-finding tracked blobs and acquisition stalled at ~50
// (measured before recognition set the blobs tracks follow aside, feature_shift_recognizer.hpp).
std::vector<ColorBox> palette() {
  std::vector<std::array<int, 2>> bins;
  for (int u : {4, 6, 10, 12})
    for (int v : {4, 6, 10, 12})
      if (u != 10 || v != 12) bins.push_back({u, v});  // (168, 200): its landmarks were never recognized (see above)
  for (const std::array<int, 2> b : {std::array<int, 2>{4, 8}, {12, 8}, {8, 4}, {8, 12}, {6, 8}, {10, 8}, {8, 6}, {8, 10}})
    bins.push_back(b);
  std::vector<ColorBox> boxes;
  for (const auto& b : bins) {
    const int u = 16 * b[0] + 8, v = 16 * b[1] + 8;
    boxes.push_back({"u" + std::to_string(u) + "v" + std::to_string(v), u - 5, u + 5, v - 5, v + 5});
  }
  return boxes;
}

struct Spot {
  double omega_deg, azimuth;  // off axis, and the landmark's azimuth in the world frame (rad)
};

// N spots: ring i gets round(N r_i / sum r) (largest remainders first), evenly spaced, each ring
// starting half a step further round than the one inside it.
std::vector<Spot> spots(unsigned n) {
  constexpr size_t kRings = std::size(kSweepRingOmegaDeg);
  double total = 0.0;
  for (double w : kSweepRingOmegaDeg) total += w;  // r = k omega: circumference in proportion to omega
  std::array<unsigned, kRings> count{};
  std::array<double, kRings> remainder{};
  unsigned given = 0;
  for (size_t i = 0; i < kRings; ++i) {
    const double share = n * kSweepRingOmegaDeg[i] / total;
    count[i] = static_cast<unsigned>(std::floor(share));
    remainder[i] = share - count[i];
    given += count[i];
  }
  while (given < n) {
    size_t best = 0;
    for (size_t i = 1; i < kRings; ++i)
      if (remainder[i] > remainder[best] || (remainder[i] == remainder[best] && kSweepRingOmegaDeg[i] > kSweepRingOmegaDeg[best]))
        best = i;
    ++count[best];
    remainder[best] = -1.0;
    ++given;
  }
  std::vector<Spot> out;
  for (size_t i = kRings; i-- > 0;)  // outer ring first: landmarks 1 and 2 lie on it, opposite
    for (unsigned k = 0; k < count[i]; ++k)
      out.push_back({kSweepRingOmegaDeg[i], 2.0 * M_PI * (k + 0.5 * static_cast<double>(i % 2)) / count[i]});
  // Landmark 2 opposite landmark 1 on the outer ring.
  const size_t opposite = count[kRings - 1] / 2;
  if (opposite > 1 && opposite < out.size()) std::rotate(out.begin() + 1, out.begin() + static_cast<long>(opposite),
                                                          out.begin() + static_cast<long>(opposite) + 1);
  return out;
}

// The spot's nominal pixel offset from the image centre (equidistant, square pixels: for spacing only).
std::array<double, 2> pixel(const Spot& s, double k) {
  const double r = k * s.omega_deg;
  return {r * std::cos(s.azimuth), r * std::sin(s.azimuth)};
}

}  // namespace

Scenario track_ring_scenario(unsigned tracks, unsigned frames) {
  Scenario s = *builtin_scenario("paper_path");
  s.name = "track_ring_" + std::to_string(tracks);
  s.description = std::to_string(tracks) + " landmarks in view on six rings 14-64 deg off axis, ~" +
                  std::to_string(static_cast<int>(kSweepLandmarkPx)) +
                  " px each, the vehicle turning in place at 10 deg/s; only the first two show for the first " +
                  std::to_string(kSweepRevealFrames) + " frames";
  s.frames = static_cast<int>(frames);
  s.room = {-4.0, 4.0, -4.0, 4.0, 2.60};
  s.landmarks.clear();
  s.pairs.clear();
  s.realism.occluders.clear();
  s.colors = palette();
  const double k = s.camera.k_px_per_deg, h = kHeight - s.camera.lens_height_m;
  const std::vector<Spot> at = spots(tracks);
  std::vector<std::array<double, 2>> placed;
  std::vector<size_t> colour_of;
  for (size_t j = 0; j < at.size(); ++j) {
    const double omega = at[j].omega_deg / kDegPerRad, ring = h * std::tan(omega);
    // Greedy colour: the one whose nearest landmark of that colour is farthest (an unused one first).
    const std::array<double, 2> p = pixel(at[j], k);
    size_t best = 0;
    double best_d = -1.0;
    for (size_t c = 0; c < s.colors.size(); ++c) {
      double nearest = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < placed.size(); ++i)
        if (colour_of[i] == c) nearest = std::min(nearest, std::hypot(placed[i][0] - p[0], placed[i][1] - p[1]));
      if (nearest > best_d) {
        best_d = nearest;
        best = c;
      }
    }
    placed.push_back(p);
    colour_of.push_back(best);
    SceneLandmark l;
    l.id = static_cast<int>(j + 1);
    l.color = s.colors[best].name;
    l.shape.centre = {ring * std::cos(at[j].azimuth), ring * std::sin(at[j].azimuth), kHeight};
    l.shape.shape = Shape::Square;
    // Across the ring: the azimuth span (k omega px of radius per radian of azimuth).
    l.shape.size_m = kSweepLandmarkPx * ring / (k * at[j].omega_deg);
    // Along the radius: d omega = dR cos^2(omega) / h, k px per degree.
    l.shape.length_m = kSweepLandmarkPx * h / (k * kDegPerRad * std::cos(omega) * std::cos(omega));
    l.shape.angle_deg = at[j].azimuth * kDegPerRad;
    s.landmarks.push_back(l);
    if (j >= 2) {  // covered at first: a black cover just below it, larger by a quarter
      Occluder o;
      o.shape = l.shape;
      o.shape.size_m *= 1.25;
      o.shape.length_m *= 1.25;
      o.shape.centre.z() = kHeight - 0.05;
      o.from = o.to = {l.shape.centre.x(), l.shape.centre.y()};
      o.t0 = -1.0;
      o.t1 = (kSweepRevealFrames - 0.5) / s.fps;
      s.realism.occluders.push_back(o);
    }
  }
  if (tracks >= 2) s.pairs.emplace_back(1, 2);
  for (size_t j = 2; j + 1 < at.size() && s.pairs.size() < FW_MAX_PAIRS; ++j)
    if (colour_of[j] != colour_of[j + 1]) s.pairs.emplace_back(static_cast<int>(j + 1), static_cast<int>(j + 2));
  const double seconds = frames / s.fps;
  Waypoint start, end;
  start.speed_m_s = end.speed_m_s = 0.0;
  start.turn_rate_deg_s = end.turn_rate_deg_s = kTurnDegPerS;
  end.theta_deg = kTurnDegPerS * seconds;
  end.hold_s = 1.0;
  s.trajectory.smooth = false;
  s.trajectory.waypoints = {start, end};
  return s;
}

double sweep_scene_min_twin_distance_px(const Scenario& scene) {
  const double k = scene.camera.k_px_per_deg, h = kHeight - scene.camera.lens_height_m;
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < scene.landmarks.size(); ++a)
    for (size_t b = a + 1; b < scene.landmarks.size(); ++b) {
      if (scene.landmarks[a].color != scene.landmarks[b].color) continue;
      const auto px = [&](const SceneLandmark& l) {
        const double ring = std::hypot(l.shape.centre.x(), l.shape.centre.y());
        const double r = k * std::atan2(ring, h) * kDegPerRad, az = std::atan2(l.shape.centre.y(), l.shape.centre.x());
        return std::array<double, 2>{r * std::cos(az), r * std::sin(az)};
      };
      const auto pa = px(scene.landmarks[a]), pb = px(scene.landmarks[b]);
      nearest = std::min(nearest, std::hypot(pa[0] - pb[0], pa[1] - pb[1]));
    }
  return nearest;
}

}  // namespace omninav::render
