#include "host_ref/sequence/video_frame_source.hpp"

#include "host_ref/common/user_error.hpp"
#include "host_ref/sequence/uyvy_convert.hpp"

#include <filesystem>
#include <iostream>

namespace omninav {

VideoFrameSource::VideoFrameSource(const std::string& path, const FrameSourceOptions& options) : path_(path) {
  if (!std::filesystem::is_regular_file(path)) throw UserError(path + ": no such file");
  // FFmpeg only: it reads every common container, and one decoder on every machine gives the same
  // frames, hence the same outputs, wherever omninav runs. OpenCV's CAP_ANY, once the fallback here,
  // tries every backend on a file FFmpeg rejects, its gPhoto2 camera backend among them: that one
  // scans the USB bus for cameras (gp_camera_autodetect) and leaks 22 542 bytes in libgphoto2 /
  // libusb each time (LeakSanitizer, ./dev asan: CliContract and VideoFrameSource.NotAVideo), and
  // the GStreamer backend logs to stderr.
  if (!capture_.open(path, cv::CAP_FFMPEG))
    throw UserError(path + ": unreadable (not a video OpenCV can decode)");
  width_ = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH));
  height_ = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT));
  const double fps = capture_.get(cv::CAP_PROP_FPS);
  fps_ = fps > 0.0 && std::isfinite(fps) ? fps : options.fps;
  if (width_ <= 0 || height_ <= 0) throw UserError(path + ": unreadable (the video reports no frame size)");
  if (width_ % 2 != 0) throw UserError(path + ": width " + std::to_string(width_) + " is odd; UYVY needs an even width");
  if ((options.width > 0 && options.width != width_) || (options.height > 0 && options.height != height_))
    throw UserError(path + ": frames are " + std::to_string(width_) + "x" + std::to_string(height_) + ", expected " +
                    std::to_string(options.width) + "x" + std::to_string(options.height));
}

std::optional<int> VideoFrameSource::frame_count() const {
  const double n = capture_.get(cv::CAP_PROP_FRAME_COUNT);
  if (n > 0.0 && std::isfinite(n)) return static_cast<int>(n);
  return std::nullopt;
}

std::optional<Frame> VideoFrameSource::next() {
  cv::Mat bgr;
  if (!capture_.read(bgr) || bgr.empty()) {
    // A damaged or truncated video ends early with the decoder's complaints silenced
    // (library_logging.hpp): say how many frames were lost rather than end quietly.
    const std::optional<int> promised = frame_count();
    if (!end_reported_ && promised && next_index_ < *promised)
      std::cerr << "omninav: warning: " << path_ << ": " << next_index_ << " frames decoded of " << *promised
                << " in the container (" << (*promised - next_index_) << " lost)\n";
    end_reported_ = true;
    return std::nullopt;
  }
  if (bgr.cols != width_ || bgr.rows != height_)
    throw UserError(path_ + ": frame " + std::to_string(next_index_) + " changes size to " + std::to_string(bgr.cols) +
                    "x" + std::to_string(bgr.rows));
  if (bgr.type() != CV_8UC3) throw UserError(path_ + ": frame " + std::to_string(next_index_) + " is not 8-bit BGR");
  Frame frame;
  frame.index = next_index_++;
  frame.t = frame.index / fps_;
  frame.uyvy = bgr_to_uyvy(bgr);
  return frame;
}

}  // namespace omninav
