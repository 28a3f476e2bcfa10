// `omninav track --input VIDEO --init x,y,w,h --out DIR [--tracker ...] [--particles N]
//  [--start-frame N] [--overlay]`: one target in any video (or raw file, image files, rendered
// folder) with any tracker kind, from frame N (the --init box is in that frame); writes track.csv
// (`frame,x,y,w,h,score,status`, x,y the window's top-left pixel as in --init), summary.json and,
// with --overlay, overlay.avi (the window drawn on every frame, red when lost).
#include "algo/tracking/tracker_factory.hpp"
#include "algo/tracking/validated_tracker.hpp"
#include "host_ref/baselines/baseline_trackers.hpp"
#include "host_ref/cli/command_registry.hpp"
#include "host_ref/common/user_error.hpp"
#include "host_ref/io/partial_file.hpp"
#include "host_ref/io/text_file.hpp"
#include "host_ref/navigator/cpu_clock.hpp"
#include "host_ref/sequence/frame_source.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace omninav::cli {
namespace {

namespace fs = std::filesystem;

struct TrackOptions {
  std::string input, init, out_dir, tracker = "fmepf", size;
  int particles = 100;
  int start_frame = 0;
  unsigned long long seed = 1;
  bool force = false, overlay = false;
};

// "x,y,w,h" (top-left and size, pixels) -> TargetBox (centre convention of single_target_tracker.hpp).
TargetBox parse_init(const std::string& text) {
  double x = 0, y = 0, w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &x, &y, &w, &h, &extra) != 4 || !(w >= 2) || !(h >= 2))
    throw UserError("--init '" + text + "': expected x,y,w,h with w, h >= 2 (pixels)");
  return {x + w / 2.0 - 0.5, y + h / 2.0 - 0.5, w, h};
}

void run_track(const TrackOptions& o) {
  baselines::register_baseline_trackers();
  const TargetBox init = parse_init(o.init);
  TrackerOptions tracker_options;
  tracker_options.particles = o.particles;
  tracker_options.seed = o.seed;
  std::unique_ptr<ValidatedTracker> tracker;
  try {
    // every kind through the same validity test as in the navigator (validated_tracker.hpp)
    tracker = std::make_unique<ValidatedTracker>(make_tracker(o.tracker, tracker_options), tracker_options.min_score,
                                                 tracker_options.bins_per_axis);
  } catch (const std::invalid_argument& e) {
    throw UserError(std::string("--tracker/--particles: ") + e.what());
  }
  FrameSourceOptions source_options;
  if (!o.size.empty() && std::sscanf(o.size.c_str(), "%dx%d", &source_options.width, &source_options.height) != 2)
    throw UserError("--size '" + o.size + "': expected WxH");
  auto source = open_frame_source(o.input, source_options);
  if (o.start_frame < 0) throw UserError("--start-frame must be >= 0");
  if (init.cx - init.w / 2 < -0.5 || init.cy - init.h / 2 < -0.5 || init.cx + init.w / 2 > source->width() - 0.5 ||
      init.cy + init.h / 2 > source->height() - 0.5)
    throw UserError("--init '" + o.init + "': the box is not inside the " + std::to_string(source->width()) + "x" +
                    std::to_string(source->height()) + " frame");

  const fs::path out(o.out_dir);
  const std::string csv_path = (out / "track.csv").string(), summary_path = (out / "summary.json").string();
  ensure_writable(csv_path, o.force);
  ensure_writable(summary_path, o.force);
  const std::string overlay_path = (out / "overlay.avi").string();
  if (o.overlay) ensure_writable(overlay_path, o.force);
  fs::create_directories(out);
  PartialFile csv_file(csv_path);  // track.csv gets its name when complete (io/partial_file.hpp)
  std::ofstream csv(csv_file.write_path(), std::ios::binary | std::ios::trunc);
  if (!csv) throw UserError(csv_path + ": cannot open for writing");
  csv << "frame,x,y,w,h,score,status\n";
  auto write_row = [&csv](int frame, const TargetBox& b, double score, const char* status) {
    char row[160];
    std::snprintf(row, sizeof row, "%d,%.3f,%.3f,%.3f,%.3f,%.4f,%s\n", frame, b.cx - b.w / 2.0 + 0.5,
                  b.cy - b.h / 2.0 + 0.5, b.w, b.h, std::isfinite(score) ? score : 0.0, status);
    csv << row;
  };

  std::optional<Frame> frame = source->next();
  for (int skipped = 0; frame && skipped < o.start_frame; ++skipped) frame = source->next();
  if (!frame)
    throw UserError(o.input + ": no frame " + std::to_string(o.start_frame) + (o.start_frame ? " (--start-frame)" : ""));
  std::unique_ptr<PartialFile> overlay_file;
  cv::VideoWriter overlay;
  if (o.overlay) {
    overlay_file = std::make_unique<PartialFile>(overlay_path);
    if (!overlay.open(overlay_file->write_path(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                      source->fps() > 0 ? source->fps() : 25.0, cv::Size(source->width(), source->height()), true))
      throw UserError(overlay_path + ": cannot open an MJPG video writer");
  }
  auto draw = [&](const Frame& f, const TargetBox& b, bool valid) {
    if (!o.overlay) return;
    cv::Mat bgr;
    cv::cvtColor(f.uyvy, bgr, cv::COLOR_YUV2BGR_UYVY);
    const cv::Rect2d box(b.cx - b.w / 2.0 + 0.5, b.cy - b.h / 2.0 + 0.5, b.w, b.h);
    cv::rectangle(bgr, box, valid ? cv::Scalar(0, 220, 0) : cv::Scalar(0, 0, 230), 2);
    cv::putText(bgr, std::to_string(f.index), {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1,
                cv::LINE_AA);
    overlay.write(bgr);
  };
  double seconds = 0.0;  // process CPU time in the tracker (as `omninav run`'s fps)
  double t0 = process_cpu_seconds();
  tracker->init(*frame, init);
  seconds += process_cpu_seconds() - t0;
  write_row(frame->index, init, 1.0, "init");
  draw(*frame, init, true);
  int frames = 1, valid = 0;
  while ((frame = source->next())) {
    t0 = process_cpu_seconds();
    const TrackResult r = tracker->update(*frame);
    seconds += process_cpu_seconds() - t0;
    write_row(frame->index, r.box, r.score, r.valid ? "ok" : "lost");
    draw(*frame, r.box, r.valid);
    ++frames;
    valid += r.valid ? 1 : 0;
  }
  csv.close();
  if (!csv) throw UserError(csv_path + ": write failed");
  csv_file.commit();
  if (o.overlay) {
    overlay.release();
    overlay_file->commit();
  }
  const nlohmann::json summary = {{"frames", frames},          {"valid_frames", valid},
                                  {"fps", seconds > 0 ? frames / seconds : 0.0},
                                  {"tracker", o.tracker},      {"particles", o.particles},
                                  {"seed", o.seed},            {"input", o.input},
                                  {"start_frame", o.start_frame}, {"overlay", o.overlay},
                                  {"target_only_share", tracker->target_only_share()},
                                  {"init", {init.cx - init.w / 2 + 0.5, init.cy - init.h / 2 + 0.5, init.w, init.h}}};
  write_text_file(summary_path, summary.dump(2) + "\n");
  std::cout << "track: " << frames << " frames, " << valid << " valid, " << static_cast<long>(summary["fps"].get<double>())
            << " frames/s (" << o.tracker << ") -> " << csv_path << "\n";
}

void add_track(CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  app.add_option("--input", o->input, "video, raw .uyvy (with --size), image files or rendered folder")->required();
  app.add_option("--init", o->init, "initial window x,y,w,h (top-left and size, pixels) in the first frame tracked (--start-frame)")
      ->required();
  app.add_option("--out", o->out_dir, "output folder")->required();
  app.add_option("--tracker", o->tracker, "fmepf, pf, csrt, kcf, mosse or camshift")->capture_default_str();
  app.add_option("--particles", o->particles, "particles (pf, fmepf)")->capture_default_str();
  app.add_option("--seed", o->seed, "random seed")->capture_default_str();
  app.add_option("--size", o->size, "frame size WxH of a raw input");
  app.add_option("--start-frame", o->start_frame, "first frame to track (the --init box is in this frame)");
  app.add_flag("--overlay", o->overlay, "also write overlay.avi (MJPG) with the window drawn");
  app.add_flag("--force", o->force, "overwrite outputs that already exist");
  app.callback([o] { run_track(*o); });
}

CommandRegistration registration{"track", "Track one target in any video from an initial box", add_track};

}  // namespace
}  // namespace omninav::cli
