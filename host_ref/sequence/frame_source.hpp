// One interface over every place frames come from: a rendered sequence folder, a raw UYVY/YUYV
// file, any video OpenCV can read, or a sequence of image files. Every source hands out UYVY frames
// (algo/common/frame.hpp), converting where needed (uyvy_convert.hpp: BT.601 limited range).
//
// open_frame_source() picks the reader from the path:
//   a folder with meta.json         -> the rendered folder's frames.uyvy (size and fps from meta.json)
//   a folder without meta.json      -> its image files (.png .jpg .jpeg .bmp .tif .tiff), sorted by name
//   a path with * or ?              -> the image files matching the glob, sorted
//   *.uyvy / *.yuyv / *.yuv / *.raw -> raw frames back to back; size from the options (required);
//                                      .yuyv means YUYV, otherwise options.pixel_format (UYVY default)
//   a single image file             -> a one-frame image sequence
//   anything else                   -> cv::VideoCapture through FFmpeg (BGR -> UYVY)
// Problems (missing or unreadable file, wrong size, truncated last frame, odd width) are UserErrors
// that name the file and the problem, raised as early as they can be seen (sizes at open time).
#pragma once

#include "algo/common/frame.hpp"

#include <memory>
#include <optional>
#include <string>

namespace omninav {

enum class PixelFormat { UYVY, YUYV };

struct FrameSourceOptions {
  int width = 0;    // raw files: required (> 0); other sources: 0 = take the source's own size,
  int height = 0;   //   > 0 = the source must have exactly this size (else a UserError)
  PixelFormat pixel_format = PixelFormat::UYVY;  // raw files without a .yuyv extension
  double fps = 25.0;  // raw files and image sequences (they carry no rate of their own)
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next frame (index counting from 0, t = index / fps), nullopt at the end.
  virtual std::optional<Frame> next() = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual double fps() const = 0;
  // Total number of frames when the source knows it up front (not always so for video).
  virtual std::optional<int> frame_count() const = 0;
  // What is being read, for messages (the path).
  virtual std::string name() const = 0;
};

std::unique_ptr<FrameSource> open_frame_source(const std::string& path, const FrameSourceOptions& options = {});

// "UYVY" / "YUYV" (case-insensitive); a UserError for anything else.
PixelFormat parse_pixel_format(const std::string& text);
std::string pixel_format_name(PixelFormat format);

}  // namespace omninav
