#include "algo/tracking/validated_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace omninav {
namespace {

// Sum of the per-bin foreground weights over the pixels of `rect` (each pixel with its pair's U, V).
double foreground_weight(const Frame& frame, const cv::Rect& rect, const UvHistogram& layout,
                         const std::vector<float>& weight) {
  double total = 0.0;
  for (int r = rect.y; r < rect.y + rect.height; ++r) {
    const std::uint8_t* row = frame.uyvy.ptr<std::uint8_t>(r);
    for (int c = rect.x; c < rect.x + rect.width; ++c) {
      const std::uint8_t* pair = row + 4 * (c / 2);
      total += weight[static_cast<size_t>(layout.bin(pair[0], pair[2]))];
    }
  }
  return total;
}

}  // namespace

cv::Rect box_pixels(const Frame& frame, const TargetBox& box) {
  const int w = std::clamp(static_cast<int>(std::lround(box.w)), 2, std::max(2, frame.width()));
  const int h = std::clamp(static_cast<int>(std::lround(box.h)), 2, std::max(2, frame.height()));
  const int x0 = static_cast<int>(std::floor(box.cx - 0.5 * (w - 1) + 0.5));
  const int y0 = static_cast<int>(std::floor(box.cy - 0.5 * (h - 1) + 0.5));
  return cv::Rect(x0, y0, w, h) & cv::Rect(0, 0, frame.width(), frame.height());
}

ValidatedTracker::ValidatedTracker(std::unique_ptr<SingleTargetTracker> inner, double min_score, int bins_per_axis)
    : inner_(std::move(inner)), min_score_(min_score), model_(bins_per_axis) {}

void ValidatedTracker::init(const Frame& frame, const TargetBox& box) {
  inner_->init(frame, box);
  const cv::Rect window = box_pixels(frame, box);
  ready_ = window.area() > 0;
  if (!ready_) return;
  UvHistogram target = uv_histogram(frame, window, model_.bins_per_axis());
  const int ring = std::max(16, std::max(window.width, window.height) / 2);
  const UvHistogram surround = uv_histogram_ring(frame, window, ring, model_.bins_per_axis());
  fg_weight_ = foreground_bin_weights(target, surround);
  target.normalize();
  model_ = target;
  fg_total_init_ = foreground_weight(frame, window, model_, fg_weight_);
  target_only_share_ = fg_total_init_ / window.area();
}

double ValidatedTracker::colour_score(const Frame& frame, const TargetBox& box) const {
  if (!ready_) return 0.0;
  const cv::Rect window = box_pixels(frame, box);
  if (window.area() == 0) return 0.0;
  UvHistogram here = uv_histogram(frame, window, model_.bins_per_axis());
  here.normalize();
  const double rho = bhattacharyya(here, model_);
  if (!(fg_total_init_ > 0.0)) return rho;  // no target-only colour at init: rho alone decides
  const double ratio = std::min(1.0, foreground_weight(frame, window, model_, fg_weight_) / fg_total_init_);
  return std::min(rho, ratio);
}

TrackResult ValidatedTracker::update(const Frame& frame) {
  TrackResult r = inner_->update(frame);
  const bool finite = std::isfinite(r.box.cx) && std::isfinite(r.box.cy) && std::isfinite(r.box.w) &&
                      std::isfinite(r.box.h) && r.box.w > 0 && r.box.h > 0;
  const double max_x = std::max(0, frame.width() - 1), max_y = std::max(0, frame.height() - 1);
  bool inside = finite && r.box.cx >= 0.0 && r.box.cy >= 0.0 && r.box.cx <= max_x && r.box.cy <= max_y;
  if (!finite) {
    r.box.cx = r.box.cy = 0.0;
    r.box.w = r.box.h = 2.0;
  }
  r.box.cx = std::clamp(r.box.cx, 0.0, max_x);
  r.box.cy = std::clamp(r.box.cy, 0.0, max_y);
  if (!inside) r.score = 0.0;
  else if (!inner_->scores_colour()) r.score = frame.uyvy.empty() ? 0.0 : colour_score(frame, r.box);
  r.valid = r.valid && inside && r.score >= min_score_;
  return r;
}

}  // namespace omninav
