// `omninav run` as a library call: open the input (a rendered folder, a raw .uyvy file, a video or
// image files), take camera and map (defaults from a rendered folder's meta.json), run the
// navigator frame by frame and stream poses.csv, tracks.csv and optionally overlay.avi into the
// output folder, then write summary.json. Only the current frame is held in memory.
#pragma once

#include "host_ref/navigator/navigator.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace omninav {

struct RunOptions {
  std::string input;
  std::string camera;     // empty: the rendered folder's camera.yaml
  std::string map;        // empty: the rendered folder's map.yaml
  std::string out_dir;
  std::string tracker = "fmepf";
  int particles = 100;
  int window_px = NavigatorConfig::kDefaultWindowPx;  // --window N: tracked window side
  bool auto_window = true;   // --window auto (the default): windows fitted to each landmark's blob
                             // (tuning/window_size_rule.h), identity gates that widen for a landmark missing a
                             // while, and the colour-class tests of multi_landmark_tracker.hpp (the firmware
                             // the same: firmware/app/fw_frame_loop.c)
  unsigned long long seed = 1;
  std::string engine = "float";
  std::string method = "ml";
  std::string fields = "frame";  // --fields frame|single|both: interlaced video (interlace_fields.hpp)
  std::string size;       // "WxH" for raw input; empty: from the camera file
  bool overlay = false;
  bool force = false;
  bool progress = true;   // progress on stderr
  std::optional<int> max_frames;  // stop early (tests, benchmarks)
};

// Returns summary.json's content. Bad input is a UserError (one line), raised before any output
// file is created where it can be seen up front.
nlohmann::json run_navigator(const RunOptions& options);

}  // namespace omninav
