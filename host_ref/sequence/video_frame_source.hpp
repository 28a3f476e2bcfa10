// Any video OpenCV's VideoCapture reads through FFmpeg (AVI/MJPG, MP4, ...), decoded to BGR and converted to UYVY
// (BT.601 limited range, uyvy_convert.hpp).
#pragma once

#include "host_ref/sequence/frame_source.hpp"

#include <opencv2/videoio.hpp>

namespace omninav {

class VideoFrameSource final : public FrameSource {
 public:
  VideoFrameSource(const std::string& path, const FrameSourceOptions& options);

  std::optional<Frame> next() override;
  int width() const override { return width_; }
  int height() const override { return height_; }
  double fps() const override { return fps_; }
  std::optional<int> frame_count() const override;
  std::string name() const override { return path_; }

 private:
  std::string path_;
  cv::VideoCapture capture_;
  int width_ = 0, height_ = 0;
  double fps_ = 25.0;
  int next_index_ = 0;
  bool end_reported_ = false;
};

}  // namespace omninav
