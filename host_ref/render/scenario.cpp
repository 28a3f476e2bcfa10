#include "host_ref/render/scenario.hpp"

#include "host_ref/common/user_error.hpp"

#include <cmath>
#include <set>

namespace omninav::render {
namespace {

// Luma that makes each Table 1 hue a plausible, in-gamut colour (BT.601 limited range). The UV
// boxes fix the chroma; the luma is free, so it is picked per hue as a printed colour would have it.
double plausible_luma(const std::string& color) {
  if (color == "red") return 82.0;
  if (color == "yellow") return 168.0;
  if (color == "green") return 122.0;
  if (color == "blue") return 92.0;
  if (color == "purple") return 86.0;
  if (color == "orange") return 138.0;
  return 120.0;
}

void check_shape(const FlatShape& s, const std::string& where) {
  if (!s.centre.allFinite()) throw UserError(where + ": position is not finite");
  if (!(s.size_m > 0.0) || !std::isfinite(s.size_m)) throw UserError(where + ": size must be > 0");
  if (!(s.length_m >= 0.0) || !std::isfinite(s.length_m)) throw UserError(where + ": length must be >= 0");
  if (!std::isfinite(s.angle_deg)) throw UserError(where + ": angle is not finite");
}

}  // namespace

LandmarkMap Scenario::map() const {
  LandmarkMap m;
  for (const auto& l : landmarks) {
    m.landmarks.push_back({l.id, l.color, l.shape.centre});
    if (!l.name.empty()) m.names[l.id] = l.name;
  }
  m.pairs = pairs;
  m.colors = colors;
  return m;
}

YuvColor landmark_yuv(const SceneLandmark& landmark, const std::vector<ColorBox>& colors) {
  if (landmark.has_yuv) return landmark.yuv;
  for (const auto& box : colors)
    if (box.name == landmark.color)
      return {plausible_luma(box.name), 0.5 * (box.u_lo + box.u_hi), 0.5 * (box.v_lo + box.v_hi)};
  throw UserError("landmark " + landmark.shown_name() + ": unknown colour '" + landmark.color + "'");
}

void Scenario::validate(const std::string& source) const {
  const std::string s = source + ": ";
  if (!(fps > 0.0) || !std::isfinite(fps)) throw UserError(s + "fps must be > 0");
  if (frames < 1) throw UserError(s + "frames must be >= 1");
  if (camera.width % 2 != 0) throw UserError(s + "camera width must be even (UYVY)");
  try {
    EquidistantFisheye check(camera);
  } catch (const std::exception& e) {
    throw UserError(s + "camera: " + e.what());
  }
  if (nominal_camera) {
    if (nominal_camera->width != camera.width || nominal_camera->height != camera.height)
      throw UserError(s + "nominal_camera: must have the camera's width and height");
    try {
      EquidistantFisheye check(*nominal_camera);
    } catch (const std::exception& e) {
      throw UserError(s + "nominal_camera: " + e.what());
    }
  }
  const double lens = camera.lens_height_m;
  if (!(room.x_min < room.x_max && room.y_min < room.y_max)) throw UserError(s + "room: need x_min < x_max, y_min < y_max");
  if (!(room.ceiling_z > lens)) throw UserError(s + "room: the ceiling must be above the lens");
  if (landmarks.empty()) throw UserError(s + "no landmarks");
  std::set<int> ids;
  std::set<std::string> names;
  for (const auto& l : landmarks) {
    const std::string where = s + "landmark " + l.shown_name();
    check_shape(l.shape, where);
    if (!ids.insert(l.id).second || !names.insert(l.shown_name()).second) throw UserError(where + ": duplicate id");
    if (!(l.shape.centre.z() > lens && l.shape.centre.z() <= room.ceiling_z))
      throw UserError(where + ": z must be above the lens and at or below the ceiling");
    landmark_yuv(l, colors);
  }
  for (const auto& p : pairs)
    if (!ids.count(p.first) || !ids.count(p.second) || p.first == p.second)
      throw UserError(s + "pair [" + map().name_of(p.first) + ", " + map().name_of(p.second) + "] is not two known landmarks");
  if (trajectory.waypoints.empty()) throw UserError(s + "trajectory: no waypoints");
  for (size_t i = 0; i < trajectory.waypoints.size(); ++i) {
    const Waypoint& w = trajectory.waypoints[i];
    const std::string where = s + "trajectory waypoint " + std::to_string(i);
    if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.theta_deg) || !std::isfinite(w.speed_m_s) ||
        !std::isfinite(w.turn_rate_deg_s) || !std::isfinite(w.hold_s))
      throw UserError(where + ": a value is not finite");
    if (w.hold_s < 0.0) throw UserError(where + ": hold must be >= 0");
    if (w.x <= room.x_min || w.x >= room.x_max || w.y <= room.y_min || w.y >= room.y_max)
      throw UserError(where + ": outside the room");
  }
  const Realism& r = realism;
  for (const auto& light : r.lights) check_shape(light, s + "light");
  for (const auto& d : r.distractors) check_shape(d.shape, s + "distractor");
  for (const auto& o : r.occluders) {
    check_shape(o.shape, s + "occluder");
    if (!(o.shape.centre.z() > lens)) throw UserError(s + "occluder: z must be above the lens");
    if (!(o.t1 > o.t0)) throw UserError(s + "occluder: need t0 < t1");
  }
  if (r.auto_lights < 0 || r.auto_distractors < 0) throw UserError(s + "realism: counts must be >= 0");
  if (!(r.blur_samples >= 1 && r.blur_samples <= 32)) throw UserError(s + "realism: blur_samples must be 1..32");
  if (r.exposure_s < 0.0 || r.noise_y_sigma < 0.0 || r.noise_uv_sigma < 0.0 || r.flicker < 0.0 ||
      r.illumination_drift < 0.0 || !(r.vignetting >= 0.0 && r.vignetting < 1.0) || !(r.drift_period_s > 0.0))
    throw UserError(s + "realism: exposure, noise, flicker, drift >= 0, drift_period > 0, vignetting in [0, 1)");
  const auto in = [](double x, double lo, double hi) { return std::isfinite(x) && x >= lo && x <= hi; };
  if (!in(r.field_interval_s, 0.0, 1.0) || !in(r.lens_blur_axis_px, 0.0, 8.0) || !in(r.lens_blur_edge_px, 0.0, 8.0) ||
      !in(r.bloom_sigma_px, 0.0, 32.0) || !in(r.chroma_bandwidth_mhz, 0.0, 6.75) || !in(r.chroma_delay_ns, -1000.0, 1000.0) ||
      !in(r.light_luma, 16.0, 2000.0))
    throw UserError(s + "realism: field_interval_s in [0, 1], lens blur sigmas in [0, 8] px, bloom_sigma_px in [0, 32], "
                        "chroma_bandwidth_mhz in [0, 6.75], chroma_delay_ns in [-1000, 1000], light_luma in [16, 2000]");
}

}  // namespace omninav::render
