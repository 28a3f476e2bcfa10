// `omninav run`: the navigator on a video, a raw UYVY file, image files or a rendered folder;
// writes poses.csv, tracks.csv, summary.json (and overlay.avi with --overlay) into --out.
#include "host_ref/cli/command_registry.hpp"
#include "host_ref/cli/window_option.hpp"
#include "host_ref/navigator/navigator_run.hpp"

#include "host_ref/common/user_error.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace omninav::cli {
namespace {

void print_summary(const RunOptions& o, const nlohmann::json& s) {
  std::cout << "run: " << s["frames"].get<int>() << " frames, " << s["fixes"].get<int>() << " fixes, "
            << s.value("distinct_pairs_used", 0) << " landmark pairs, " << static_cast<long>(s["fps"].get<double>())
            << " frames/s (" << o.tracker << ", " << o.particles << " particles) -> " << o.out_dir
            << (s.value("status", "") == "interrupted" ? " (interrupted: the files hold the frames done)" : "") << "\n";
}

// --window auto | N
void set_window(const std::string& text, RunOptions& o) {
  const std::optional<int> side = parse_window(text);
  o.auto_window = !side;
  if (side) o.window_px = *side;
}

void add_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  app.add_option("--input", o->input, "rendered folder, raw .uyvy file, video or image files")->required();
  app.add_option("--camera", o->camera, "camera YAML (default: the rendered folder's camera.yaml)");
  app.add_option("--map", o->map, "landmark map YAML (default: the rendered folder's map.yaml)");
  app.add_option("--out", o->out_dir, "output folder")->required();
  app.add_option("--tracker", o->tracker, "fmepf, pf, csrt, kcf, mosse or camshift")->capture_default_str();
  app.add_option("--particles", o->particles, "particles per landmark (pf, fmepf)")->capture_default_str();
  auto window = std::make_shared<std::string>("auto");
  app.add_option("--window", *window,
                 "auto: each track's window fitted to its landmark's blob and refitted as the blob's image grows "
                 "or shrinks (landmarks of any apparent size; every engine), or a fixed side in pixels (the paper: "
                 "30 for its landmarks; --engine firmware: even, 8 to 32)")
      ->capture_default_str();
  app.add_option("--seed", o->seed, "random seed: same input and seed give the same poses.csv")->capture_default_str();
  app.add_option("--engine", o->engine, "float (reference), fixed (the C64x+ fixed-point kernels) or firmware (the DM6437 firmware's host build, uart.bin kept)")->capture_default_str();
  app.add_option("--method", o->method, "localization: ml (all usable landmarks), closed or paper (the pair)")
      ->capture_default_str();
  app.add_option("--fields", o->fields,
                 "interlaced video: frame (the woven frame), single (the first field, its missing rows "
                 "interpolated) or both (each field in turn, 20 ms apart; the frame's pose the mean of the two)")
      ->capture_default_str();
  app.add_option("--size", o->size, "frame size WxH of a raw .uyvy input (default: the camera's)");
  app.add_option("--max-frames", o->max_frames, "stop after this many frames (0: every frame, as unset)");
  app.add_flag("--overlay", o->overlay, "also write overlay.avi (MJPG)");
  app.add_flag("--force", o->force, "overwrite outputs that already exist");
  app.add_flag_callback("--no-progress", [o] { o->progress = false; }, "no progress lines on stderr");
  app.callback([o, window] {
    set_window(*window, *o);
    if (o->max_frames == 0) o->max_frames.reset();  // 0: every frame, as calibrate drive --max-frames
    print_summary(*o, run_navigator(*o));
  });
}

CommandRegistration registration{"run", "Run the navigator: recognition, tracking, pair choice, localization", add_run};

}  // namespace
}  // namespace omninav::cli
