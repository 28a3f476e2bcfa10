// `omninav colors learn --input FRAME_OR_DIR --box x,y,w,h [--frame N] [--name NAME]`: fits a colour
// class (UV threshold box, and the UV histogram a tracker would use) to one landmark seen in a
// frame (algo/color/color_learn.hpp), because Table 1's thresholds move with the illumination.
// Prints the map YAML `colors:` entry to paste into a map file (or JSON with --json).
//
// `omninav colors learn --input DRIVE --map M [--camera C] --out MAP [--force]`: refits every colour
// class of the map from a whole drive under the user's lighting (host_ref/calibration/drive_colors.hpp)
// and writes the map back: to a new file, or in place (--out M) with --force.
#include "algo/color/color_learn.hpp"
#include "host_ref/calibration/drive_colors.hpp"
#include "host_ref/cli/command_registry.hpp"
#include "host_ref/common/user_error.hpp"
#include "host_ref/io/camera_file.hpp"
#include "host_ref/io/map_file.hpp"
#include "host_ref/io/text_file.hpp"
#include "host_ref/sequence/sequence_folder.hpp"
#include "host_ref/sequence/frame_source.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace omninav::cli {
namespace {

struct LearnOptions {
  std::string input, box, name = "learned", size;
  int frame = 0;
  int bins = 16;
  bool json = false;
  std::string map, camera, out;  // the drive mode
  int stride = 5;
  bool force = false;
};

void run_refit(LearnOptions o) {
  if (o.out.empty()) throw UserError("--out is required with --map (the map file to write; --out " + o.map + " --force rewrites it)");
  if (o.stride < 1) throw UserError("--stride must be >= 1");
  o.camera = input_camera_and_map(o.input, o.camera, o.map).camera;
  ensure_writable(o.out, o.force);
  const auto camera = load_camera_file(o.camera);
  const LandmarkMap map = load_map_file(o.map);
  if (map.landmarks.empty()) throw UserError(o.map + ": the map has no landmarks");
  DriveColorsOptions options;
  options.stride = o.stride;
  const DriveColors refit = refit_map_colors(o.input, *camera, map, options);
  int refitted = 0;
  for (const auto& [name, count] : refit.samples) {
    refitted += count > 0;
    if (count == 0 && std::any_of(map.landmarks.begin(), map.landmarks.end(), [&](const Landmark& l) { return l.color == name; }))
      std::cerr << "omninav: warning: colour '" << name << "': no landmark of it was tracked in the drive, its box is kept\n";
  }
  if (refitted == 0) throw UserError("colors learn: no landmark was tracked in " + o.input + ": nothing to refit (the map is not written)");
  write_text_file(o.out, map_yaml(refit.map));
  std::cout << "colors learn: " << refit.frames_read << " frames\n";
  for (const auto& box : refit.map.colors)
    std::cout << "  " << box.name << ": {u: [" << box.u_lo << ", " << box.u_hi << "], v: [" << box.v_lo << ", " << box.v_hi
              << "]}  (" << refit.samples.at(box.name) << " pixels sampled)\n";
  std::cout << "-> " << o.out << "\n";
}

cv::Rect parse_box(const std::string& text) {
  int x = 0, y = 0, w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d,%d,%d,%d%c", &x, &y, &w, &h, &extra) != 4 || w < 2 || h < 2)
    throw UserError("--box '" + text + "': expected x,y,w,h (integers, top-left and size, w, h >= 2)");
  return {x, y, w, h};
}

Frame frame_at(const LearnOptions& o) {
  if (o.frame < 0) throw UserError("--frame must be >= 0");
  FrameSourceOptions source_options;
  if (!o.size.empty() && std::sscanf(o.size.c_str(), "%dx%d", &source_options.width, &source_options.height) != 2)
    throw UserError("--size '" + o.size + "': expected WxH");
  auto source = open_frame_source(o.input, source_options);
  for (int i = 0;; ++i) {
    std::optional<Frame> frame = source->next();
    if (!frame) throw UserError(o.input + ": has only " + std::to_string(i) + " frames, --frame " + std::to_string(o.frame));
    if (i == o.frame) return *frame;
  }
}

void run_learn(const LearnOptions& o) {
  if (!o.map.empty()) {
    if (!o.box.empty()) throw UserError("--box and --map: give one (a box in one frame, or a drive under the map)");
    return run_refit(o);
  }
  if (o.box.empty()) throw UserError("--box x,y,w,h (one landmark in one frame) or --map M --out M2 (a whole drive) is required");
  const cv::Rect box = parse_box(o.box);
  const Frame frame = frame_at(o);
  if ((box & cv::Rect(0, 0, frame.width(), frame.height())) != box)
    throw UserError("--box '" + o.box + "': not inside the " + std::to_string(frame.width()) + "x" +
                    std::to_string(frame.height()) + " frame");
  ColorLearnOptions options;
  options.bins_per_axis = o.bins;
  LearnedColor learned;
  try {
    learned = learn_color(frame, box, o.name, options);
  } catch (const std::invalid_argument& e) {
    throw UserError(std::string("colors learn: ") + e.what());
  }
  const ColorBox& c = learned.box;
  if (o.json) {
    nlohmann::json j = {{"name", c.name},
                        {"u", {c.u_lo, c.u_hi}},
                        {"v", {c.v_lo, c.v_hi}},
                        {"foreground_pixels", learned.foreground_pixels},
                        {"bins_per_axis", learned.histogram.bins_per_axis()},
                        {"histogram", learned.histogram.values()}};
    std::cout << j.dump() << "\n";
    return;
  }
  std::cout << "# learned from " << o.input << " frame " << o.frame << ", box " << o.box << ": "
            << learned.foreground_pixels << " landmark pixels\n"
            << "colors:\n  " << c.name << ": {u: [" << c.u_lo << ", " << c.u_hi << "], v: [" << c.v_lo << ", "
            << c.v_hi << "]}\n";
}

void add_colors(CLI::App& app) {
  app.require_subcommand(1);
  CLI::App* learn = app.add_subcommand("learn", "Fit a colour class (UV box and histogram) to a landmark in a frame");
  auto o = std::make_shared<LearnOptions>();
  learn->add_option("--input", o->input, "an image, a video, a raw file (with --size) or a rendered folder")->required();
  learn->add_option("--box", o->box, "x,y,w,h around one landmark (top-left and size, pixels)");
  learn->add_option("--frame", o->frame, "frame index in a video or sequence")->capture_default_str();
  learn->add_option("--name", o->name, "colour class name")->capture_default_str();
  learn->add_option("--bins", o->bins, "UV histogram bins per axis (4..64, a power of two)")->capture_default_str();
  learn->add_option("--size", o->size, "frame size WxH of a raw input");
  learn->add_flag("--json", o->json, "print JSON (box, pixel count, histogram)");
  learn->add_option("--map", o->map, "refit this map's colour classes from the whole drive --input (instead of --box)");
  learn->add_option("--camera", o->camera, "with --map: camera YAML (default: the rendered folder's)");
  learn->add_option("--out", o->out, "with --map: the map file to write (the same as --map with --force: in place)");
  learn->add_option("--stride", o->stride, "with --map: frames between samples")->capture_default_str();
  learn->add_flag("--force", o->force, "with --map: overwrite --out");
  learn->callback([o] { run_learn(*o); });
}

CommandRegistration registration{"colors", "Colour classes: `colors learn` fits one to a landmark in a frame",
                                 add_colors};

}  // namespace
}  // namespace omninav::cli
