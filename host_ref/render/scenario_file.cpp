#include "host_ref/render/scenario_file.hpp"

#include "host_ref/common/user_error.hpp"
#include "host_ref/io/landmark_names.hpp"
#include "host_ref/io/text_file.hpp"
#include "host_ref/render/builtin_scenarios.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <set>
#include <type_traits>

namespace omninav::render {
namespace {

using nlohmann::json;

// YAML -> JSON, scalars typed the way YAML 1.2's core schema would (bool, int, float, string).
json yaml_to_json(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: {
      json array = json::array();
      for (const auto& item : node) array.push_back(yaml_to_json(item));
      return array;
    }
    case YAML::NodeType::Map: {
      json object = json::object();
      for (const auto& entry : node) object[entry.first.as<std::string>()] = yaml_to_json(entry.second);
      return object;
    }
    case YAML::NodeType::Scalar: {
      const std::string text = node.Scalar();
      if (node.Tag() == "!") return text;  // quoted
      bool b;
      long long i;
      double d;
      if (YAML::convert<long long>::decode(node, i)) return i;
      if (YAML::convert<double>::decode(node, d)) return d;
      if (YAML::convert<bool>::decode(node, b)) return b;
      return text;
    }
    default:
      return nullptr;
  }
}

// Reads the fields of one JSON object, remembering which keys were used, so that unknown ones are
// reported as errors.
class Fields {
 public:
  // `top_level`: `where` is the file, and a field is named "FILE: key" (nested: "FILE: a.b").
  Fields(const json& j, std::string where, bool top_level = false)
      : j_(j), where_(std::move(where)), separator_(top_level ? ": " : ".") {
    if (!j_.is_object()) throw UserError(where_ + ": expected a mapping");
  }
  ~Fields() noexcept(false) {
    if (std::uncaught_exceptions() > 0) return;
    for (const auto& item : j_.items())
      if (!used_.count(item.key())) throw UserError(where_ + ": unknown field '" + item.key() + "'");
  }
  Fields(const Fields&) = delete;
  Fields& operator=(const Fields&) = delete;

  bool has(const char* key) {
    used_.insert(key);
    return j_.contains(key);
  }
  const json& at(const char* key) {
    used_.insert(key);
    return j_.at(key);
  }
  std::string where(const char* key) const { return where_ + separator_ + key; }

  template <typename T>
  void get(const char* key, T& out) {
    if (!has(key)) return;
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      out = integer<T>(key, j_.at(key));
      return;
    }
    try {
      out = j_.at(key).get<T>();
    } catch (const json::exception&) {
      throw UserError(where(key) + ": wrong type");
    }
  }
  // nlohmann's get<int> casts a float (and any out-of-range number) to the integer: undefined for
  // 5.6e76 (a fuzz finding, fuzz/regressions/scenario_file/frames_beyond_int.yaml). So an integer
  // field takes an integer, or a float with an integral value, within T's range; else one line.
  template <typename T>
  T integer(const char* key, const json& v) const {
    const std::string expected = std::is_signed_v<T> ? "an integer" : "a non-negative integer";
    if (v.is_number_unsigned()) {
      const auto u = v.get<std::uint64_t>();
      if (u <= static_cast<std::uint64_t>(std::numeric_limits<T>::max())) return static_cast<T>(u);
    } else if (v.is_number_integer()) {
      const auto i = v.get<std::int64_t>();
      if (i >= 0 ? static_cast<std::uint64_t>(i) <= static_cast<std::uint64_t>(std::numeric_limits<T>::max())
                 : std::is_signed_v<T> && i >= static_cast<std::int64_t>(std::numeric_limits<T>::min()))
        return static_cast<T>(i);
    } else if (v.is_number_float()) {
      const double d = v.get<double>();
      if (std::isfinite(d) && d == std::floor(d) && d >= static_cast<double>(std::numeric_limits<T>::min()) &&
          d < std::ldexp(1.0, std::numeric_limits<T>::digits))  // T's max + 1, exact in a double
        return static_cast<T>(d);
    } else {
      throw UserError(where(key) + ": wrong type (" + expected + " is expected)");
    }
    throw UserError(where(key) + ": " + v.dump() + " is not " + expected + " in range (up to " +
                    std::to_string(std::numeric_limits<T>::max()) + ")");
  }
  template <typename T>
  T require(const char* key) {
    if (!has(key)) throw UserError(where(key) + ": missing");
    T out{};
    get(key, out);
    return out;
  }
  std::pair<double, double> range(const char* key, std::pair<double, double> fallback) {
    if (!has(key)) return fallback;
    const json& r = j_.at(key);
    if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number())
      throw UserError(where(key) + ": expected [lo, hi]");
    return {r[0].get<double>(), r[1].get<double>()};
  }

 private:
  const json& j_;
  std::string where_;
  const char* separator_;
  std::set<std::string> used_;
};

// A landmark's `id` in a scenario: a name (a string: A) or an integer (its value too).
LandmarkName landmark_name(const json& id, const std::string& where) {
  if (id.is_number_integer()) {
    const long long value = id.get<long long>();
    if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
      throw UserError(where + ": out of range");
    return {std::to_string(value), static_cast<int>(value)};
  }
  if (!id.is_string()) throw UserError(where + ": must be a name or an integer (e.g. A or 1)");
  const std::string text = id.get<std::string>();
  check_landmark_name(text, where);
  return {text, std::nullopt};
}

json landmark_id_json(const SceneLandmark& l) { return l.name.empty() ? json(l.id) : json(l.name); }

// One end of a pair: the landmark's name or number, written as its `id` was.
json pair_end_json(const Scenario& s, int id) {
  for (const auto& l : s.landmarks)
    if (l.id == id) return landmark_id_json(l);
  return id;
}

int pair_end(const LandmarkMap& map, const json& end, const std::string& where) {
  const std::string text = end.is_string()           ? end.get<std::string>()
                           : end.is_number_integer() ? std::to_string(end.get<long long>())
                                                     : std::string();
  const std::optional<int> id = text.empty() ? std::nullopt : map.id_of(text);
  if (!id) throw UserError(where + ": " + (text.empty() ? end.dump() : text) + " is not a landmark's id");
  return *id;
}

std::string shape_name(Shape s) { return s == Shape::Disc ? "disc" : "square"; }

json shape_json(const FlatShape& s, bool with_position) {
  json j = {{"shape", shape_name(s.shape)}, {"size", s.size_m}, {"angle_deg", s.angle_deg}, {"z", s.centre.z()}};
  if (s.length_m > 0.0) j["length"] = s.length_m;
  if (with_position) j["x"] = s.centre.x(), j["y"] = s.centre.y();
  return j;
}

void read_shape(Fields& f, FlatShape& s, bool with_position) {
  if (f.has("shape")) {
    const std::string name = f.require<std::string>("shape");
    if (name != "disc" && name != "square") throw UserError(f.where("shape") + ": must be disc or square");
    s.shape = name == "disc" ? Shape::Disc : Shape::Square;
  }
  f.get("size", s.size_m);
  f.get("length", s.length_m);
  f.get("angle_deg", s.angle_deg);
  f.get("z", s.centre.z());
  if (with_position) {
    s.centre.x() = f.require<double>("x");
    s.centre.y() = f.require<double>("y");
  }
}

YuvColor read_yuv(Fields& f) {
  const json& a = f.at("yuv");
  if (!a.is_array() || a.size() != 3 || !a[0].is_number() || !a[1].is_number() || !a[2].is_number())
    throw UserError(f.where("yuv") + ": expected [y, u, v]");
  return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
}

Eigen::Vector2d read_xy(Fields& f, const char* key) {
  const auto r = f.range(key, {0.0, 0.0});
  if (!f.has(key)) throw UserError(f.where(key) + ": missing");
  return {r.first, r.second};
}

void read_camera(const json& j, const std::string& where, EquidistantParams& c) {
  Fields f(j, where);
  f.get("width", c.width);
  f.get("height", c.height);
  f.get("cx", c.cx);
  f.get("cy", c.cy);
  f.get("k_px_per_deg", c.k_px_per_deg);
  f.get("aspect", c.aspect);
  f.get("fov_deg", c.fov_deg);
  f.get("mirror", c.mirror);
  f.get("lens_height_m", c.lens_height_m);
  bool pal = false;
  f.get("pal_pixels", pal);
  if (pal) c.aspect = kPalPixelAspect;
  const auto tilt = f.range("tilt_deg", {c.tilt.a_deg, c.tilt.b_deg});
  c.tilt = {tilt.first, tilt.second};
}

json camera_json(const EquidistantParams& c) {
  json j = {{"width", c.width}, {"height", c.height}, {"cx", c.cx}, {"cy", c.cy}, {"k_px_per_deg", c.k_px_per_deg},
            {"aspect", c.aspect}, {"fov_deg", c.fov_deg}, {"mirror", c.mirror}, {"lens_height_m", c.lens_height_m}};
  if (!c.tilt.is_zero()) j["tilt_deg"] = {c.tilt.a_deg, c.tilt.b_deg};  // untilted scenarios keep their bytes
  return j;
}

void read_realism(const json& j, const std::string& where, Realism& r) {
  Fields f(j, where);
  f.get("ceiling_texture", r.ceiling_texture);
  f.get("texture_contrast", r.texture_contrast);
  f.get("auto_lights", r.auto_lights);
  f.get("auto_distractors", r.auto_distractors);
  f.get("illumination_drift", r.illumination_drift);
  f.get("drift_period_s", r.drift_period_s);
  f.get("flicker", r.flicker);
  f.get("chroma_coupling", r.chroma_coupling);
  f.get("noise_y_sigma", r.noise_y_sigma);
  f.get("noise_uv_sigma", r.noise_uv_sigma);
  f.get("vignetting", r.vignetting);
  f.get("exposure_s", r.exposure_s);
  f.get("blur_samples", r.blur_samples);
  f.get("interlace", r.interlace);
  f.get("field_interval_s", r.field_interval_s);
  f.get("lens_blur_axis_px", r.lens_blur_axis_px);
  f.get("lens_blur_edge_px", r.lens_blur_edge_px);
  f.get("light_luma", r.light_luma);
  f.get("bloom_sigma_px", r.bloom_sigma_px);
  f.get("chroma_bandwidth_mhz", r.chroma_bandwidth_mhz);
  f.get("chroma_delay_ns", r.chroma_delay_ns);
  auto list = [&](const char* key, auto read_one) {
    if (!f.has(key)) return;
    const json& items = f.at(key);
    if (!items.is_array()) throw UserError(f.where(key) + ": expected a list");
    for (size_t i = 0; i < items.size(); ++i) {
      Fields item(items[i], f.where(key) + "[" + std::to_string(i) + "]");
      read_one(item);
    }
  };
  if (f.has("lights")) r.lights.clear();
  list("lights", [&](Fields& item) {
    FlatShape s;
    s.shape = Shape::Square;
    read_shape(item, s, true);
    r.lights.push_back(s);
  });
  if (f.has("distractors")) r.distractors.clear();
  list("distractors", [&](Fields& item) {
    Distractor d;
    read_shape(item, d.shape, true);
    d.yuv = read_yuv(item);
    r.distractors.push_back(d);
  });
  if (f.has("occluders")) r.occluders.clear();
  list("occluders", [&](Fields& item) {
    Occluder o;
    o.shape.shape = Shape::Square;
    read_shape(item, o.shape, false);
    o.from = read_xy(item, "from");
    o.to = read_xy(item, "to");
    o.t0 = item.require<double>("t0");
    o.t1 = item.require<double>("t1");
    r.occluders.push_back(o);
  });
}

}  // namespace

nlohmann::json scenario_to_json(const Scenario& s) {
  const EquidistantParams& c = s.camera;
  json landmarks = json::array();
  for (const auto& l : s.landmarks) {
    json j = shape_json(l.shape, true);
    j["id"] = landmark_id_json(l);
    j["color"] = l.color;
    if (l.has_yuv) j["yuv"] = {l.yuv.y, l.yuv.u, l.yuv.v};
    landmarks.push_back(j);
  }
  json pairs = json::array();
  for (const auto& p : s.pairs) pairs.push_back({pair_end_json(s, p.first), pair_end_json(s, p.second)});
  json colors = json::object();
  for (const auto& b : s.colors) colors[b.name] = {{"u", {b.u_lo, b.u_hi}}, {"v", {b.v_lo, b.v_hi}}};
  json waypoints = json::array();
  for (const auto& w : s.trajectory.waypoints)
    waypoints.push_back({{"x", w.x}, {"y", w.y}, {"theta_deg", w.theta_deg}, {"speed", w.speed_m_s},
                         {"turn_rate", w.turn_rate_deg_s}, {"hold", w.hold_s}});
  const Realism& r = s.realism;
  json lights = json::array(), distractors = json::array(), occluders = json::array();
  for (const auto& l : r.lights) lights.push_back(shape_json(l, true));
  for (const auto& d : r.distractors) {
    json j = shape_json(d.shape, true);
    j["yuv"] = {d.yuv.y, d.yuv.u, d.yuv.v};
    distractors.push_back(j);
  }
  for (const auto& o : r.occluders) {
    json j = shape_json(o.shape, false);
    j["from"] = {o.from.x(), o.from.y()};
    j["to"] = {o.to.x(), o.to.y()};
    j["t0"] = o.t0;
    j["t1"] = o.t1;
    occluders.push_back(j);
  }
  json j = {{"name", s.name},
          {"description", s.description},
          {"fps", s.fps},
          {"frames", s.frames},
          {"seed", s.seed},
          {"camera", camera_json(c)},
          {"room", {{"x", {s.room.x_min, s.room.x_max}}, {"y", {s.room.y_min, s.room.y_max}}, {"ceiling_z", s.room.ceiling_z}}},
          {"landmarks", landmarks},
          {"pairs", pairs},
          {"colors", colors},
          {"trajectory", {{"smooth", s.trajectory.smooth}, {"waypoints", waypoints}}},
          {"realism",
           {{"ceiling_texture", r.ceiling_texture}, {"texture_contrast", r.texture_contrast}, {"lights", lights},
            {"auto_lights", r.auto_lights}, {"distractors", distractors}, {"auto_distractors", r.auto_distractors},
            {"occluders", occluders}, {"illumination_drift", r.illumination_drift}, {"drift_period_s", r.drift_period_s},
            {"flicker", r.flicker}, {"chroma_coupling", r.chroma_coupling}, {"noise_y_sigma", r.noise_y_sigma},
            {"noise_uv_sigma", r.noise_uv_sigma}, {"vignetting", r.vignetting}, {"exposure_s", r.exposure_s},
            {"blur_samples", r.blur_samples}, {"interlace", r.interlace}, {"field_interval_s", r.field_interval_s},
            {"lens_blur_axis_px", r.lens_blur_axis_px}, {"lens_blur_edge_px", r.lens_blur_edge_px},
            {"light_luma", r.light_luma}, {"bloom_sigma_px", r.bloom_sigma_px},
            {"chroma_bandwidth_mhz", r.chroma_bandwidth_mhz}, {"chroma_delay_ns", r.chroma_delay_ns}}}};
  if (s.nominal_camera) j["nominal_camera"] = camera_json(*s.nominal_camera);  // absent: camera.yaml is `camera`
  return j;
}

namespace {

// Fills `s` from `j`. The Fields of `j` checks for unknown keys in its destructor, which may throw:
// it must run out of scope here, not after a returned Scenario exists (a destructor throwing
// after the return value is built leaks that value: CWG 2176, found by fuzz/scenario_file).
void read_scenario(const json& j, const std::string& source, Scenario& s) {
  Fields f(j, source, true);
  s.camera = EquidistantParams{};
  s.colors = table1_color_boxes();
  if (f.has("base")) {
    const std::string base = f.require<std::string>("base");
    const auto builtin = builtin_scenario(base);
    if (!builtin) throw UserError(f.where("base") + ": no built-in scenario '" + base + "'");
    s = *builtin;
  }
  f.get("name", s.name);
  f.get("description", s.description);
  f.get("fps", s.fps);
  f.get("frames", s.frames);
  f.get("seed", s.seed);
  if (f.has("camera")) read_camera(f.at("camera"), f.where("camera"), s.camera);
  // A wrong nominal camera: what camera.yaml says, over the true `camera` the frames are rendered with.
  if (f.has("nominal_camera")) {
    EquidistantParams nominal = s.nominal_camera.value_or(s.camera);
    read_camera(f.at("nominal_camera"), f.where("nominal_camera"), nominal);
    s.nominal_camera = nominal;
  }
  if (f.has("room")) {
    Fields room(f.at("room"), f.where("room"));
    const auto x = room.range("x", {s.room.x_min, s.room.x_max}), y = room.range("y", {s.room.y_min, s.room.y_max});
    s.room.x_min = x.first, s.room.x_max = x.second, s.room.y_min = y.first, s.room.y_max = y.second;
    room.get("ceiling_z", s.room.ceiling_z);
  }
  if (f.has("colors")) {
    const json& colors = f.at("colors");
    if (!colors.is_object()) throw UserError(f.where("colors") + ": expected a mapping");
    for (const auto& item : colors.items()) {
      Fields box(item.value(), f.where("colors") + "." + item.key());
      const auto u = box.range("u", {0, 255}), v = box.range("v", {0, 255});
      ColorBox c{item.key(), static_cast<int>(u.first), static_cast<int>(u.second), static_cast<int>(v.first),
                 static_cast<int>(v.second)};
      bool replaced = false;
      for (auto& existing : s.colors)
        if (existing.name == c.name) existing = c, replaced = true;
      if (!replaced) s.colors.push_back(c);
    }
  }
  if (f.has("landmarks")) {
    const json& items = f.at("landmarks");
    if (!items.is_array()) throw UserError(f.where("landmarks") + ": expected a list");
    s.landmarks.clear();
    s.pairs.clear();  // the base's pairs name the base's landmarks
    std::vector<LandmarkName> names;
    for (size_t i = 0; i < items.size(); ++i) {
      Fields item(items[i], f.where("landmarks") + "[" + std::to_string(i) + "]");
      SceneLandmark l;
      l.shape.size_m = 0.2;
      if (!item.has("id")) throw UserError(item.where("id") + ": missing");
      names.push_back(landmark_name(item.at("id"), item.where("id")));
      l.color = item.require<std::string>("color");
      l.shape.centre.z() = item.require<double>("z");
      read_shape(item, l.shape, true);
      if (item.has("yuv")) l.has_yuv = true, l.yuv = read_yuv(item);
      s.landmarks.push_back(l);
    }
    const std::vector<int> ids =
        assign_landmark_ids(names, [&](std::size_t i) { return f.where("landmarks") + "[" + std::to_string(i) + "]"; });
    for (size_t i = 0; i < ids.size(); ++i) {
      s.landmarks[i].id = ids[i];
      s.landmarks[i].name = names[i].number ? "" : names[i].text;
    }
  }
  if (f.has("pairs")) {
    const json& pairs = f.at("pairs");
    const LandmarkMap named = s.map();
    s.pairs.clear();
    if (!pairs.is_array()) throw UserError(f.where("pairs") + ": expected [[id, id], ...]");
    for (const auto& p : pairs) {
      if (!p.is_array() || p.size() != 2) throw UserError(f.where("pairs") + ": expected [[id, id], ...]");
      s.pairs.emplace_back(pair_end(named, p[0], f.where("pairs")), pair_end(named, p[1], f.where("pairs")));
    }
  }
  if (f.has("trajectory")) {
    Fields t(f.at("trajectory"), f.where("trajectory"));
    t.get("smooth", s.trajectory.smooth);
    if (t.has("waypoints")) {
      const json& items = t.at("waypoints");
      if (!items.is_array()) throw UserError(t.where("waypoints") + ": expected a list");
      s.trajectory.waypoints.clear();
      for (size_t i = 0; i < items.size(); ++i) {
        Fields item(items[i], t.where("waypoints") + "[" + std::to_string(i) + "]");
        Waypoint w;
        w.x = item.require<double>("x");
        w.y = item.require<double>("y");
        item.get("theta_deg", w.theta_deg);
        item.get("speed", w.speed_m_s);
        item.get("turn_rate", w.turn_rate_deg_s);
        item.get("hold", w.hold_s);
        s.trajectory.waypoints.push_back(w);
      }
    }
  }
  if (f.has("realism")) read_realism(f.at("realism"), f.where("realism"), s.realism);
  if (s.name.empty()) s.name = std::filesystem::path(source).stem().string();
}

}  // namespace

Scenario scenario_from_json(const json& j, const std::string& source) {
  Scenario s;
  try {
    read_scenario(j, source, s);
  } catch (const json::exception& e) {  // a value of the wrong shape where the reader indexes it
    throw UserError(source + ": " + e.what());
  }
  return s;
}

Scenario parse_scenario_text(const std::string& text, const std::string& source) {
  json j;
  try {
    j = yaml_to_json(YAML::Load(text));  // a mapping key that is not a scalar throws here too
  } catch (const YAML::Exception& e) {
    throw UserError(source + ": not valid YAML or JSON (" + e.msg + ")");
  }
  // A rendered sequence's meta.json carries its scenario: re-render it.
  if (j.is_object() && j.contains("frame_count") && j.contains("scenario") && j["scenario"].is_object())
    return scenario_from_json(j["scenario"], source + ": scenario");
  return scenario_from_json(j, source);
}

Scenario load_scenario(const std::string& name_or_path) {
  Scenario s;
  if (auto builtin = builtin_scenario(name_or_path)) {
    s = *builtin;
  } else if (std::filesystem::exists(name_or_path)) {
    s = parse_scenario_text(read_text_file(name_or_path), name_or_path);
  } else {
    std::string names;
    for (const auto& n : builtin_scenario_names()) names += (names.empty() ? "" : ", ") + n;
    throw UserError("scenario '" + name_or_path + "': not a built-in (" + names + ") nor an existing file");
  }
  s.validate(name_or_path);
  return s;
}

}  // namespace omninav::render
