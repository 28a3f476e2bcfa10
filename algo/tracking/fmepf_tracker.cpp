#include "algo/tracking/fmepf_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace omninav {

FmepfTracker::FmepfTracker(TrackerOptions options, FmepfParams params)
    : options_(std::move(options)), params_(params) {}

std::string FmepfTracker::name() const { return "fmepf-" + std::to_string(options_.particles); }

void FmepfTracker::init(const Frame& frame, const TargetBox& box) {
  box_ = box;
  age_ = 0;
  misses_ = 0;
  ready_ = core_.init(frame, box, options_, params_.particles);
  dist_sq_.assign(static_cast<size_t>(std::max(1, core_.size())), 0.0f);
  const size_t widest = 2 * static_cast<size_t>(params_.max_margin_px) + 2;  // ROI positions per axis
  score_map_.assign(widest * widest, 0.0f);
}

cv::Rect FmepfTracker::region_of_interest(const Frame& frame, float scale) const {
  const Eigen::Vector2f mean(cloud_.mean_x, cloud_.mean_y);
  const Eigen::Vector2f spread = Eigen::Vector2f(cloud_.std_x, cloud_.std_y) * params_.cloud_sigmas;
  float margin = params_.min_margin_px + params_.velocity_gain * cloud_.speed +
                 params_.miss_growth_px * static_cast<float>(misses_);
  if (age_ < params_.acquire_frames) margin += params_.acquire_margin_px;
  margin = std::min(margin * scale, params_.max_margin_px);
  const float half_x = std::min(std::max(spread.x(), margin), params_.max_margin_px);
  const float half_y = std::min(std::max(spread.y(), margin), params_.max_margin_px);
  // window top-left positions whose centres lie within mean +- half, clipped to the frame
  int lo_x = 0, lo_y = 0, hi_x = 0, hi_y = 0;
  core_.window_top_left(frame, mean.x() - half_x, mean.y() - half_y, &lo_x, &lo_y);
  core_.window_top_left(frame, mean.x() + half_x, mean.y() + half_y, &hi_x, &hi_y);
  return {lo_x, lo_y, hi_x - lo_x + core_.win_w(), hi_y - lo_y + core_.win_h()};
}

void FmepfTracker::reform_around(const Eigen::Vector2d& match) {
  const float nearest = core_.kernels().squared_distances(core_.x().data(), core_.y().data(), core_.size(),
                                                          match.x(), match.y(), dist_sq_.data());
  if (std::sqrt(nearest) > params_.reseed_gate_px) {
    const float vx = static_cast<float>(match.x() - box_.cx);
    const float vy = static_cast<float>(match.y() - box_.cy);
    core_.reseed(static_cast<float>(match.x()), static_cast<float>(match.y()), vx, vy);
    return;
  }
  // the Gaussian position likelihood w *= exp(-(d^2 - d_min^2) / (2 sigma_m^2)), normalised
  const float inv_two_sigma_sq = 1.0f / (2.0f * params_.match_sigma_px * params_.match_sigma_px);
  core_.kernels().weigh_by_distance(dist_sq_.data(), core_.size(), inv_two_sigma_sq, core_.w().data());
}

TrackResult FmepfTracker::update(const Frame& frame) {
  if (!ready_ || frame.width() < core_.win_w() || frame.height() < core_.win_h()) return {box_, 0.0, false};
  core_.propagate();  // Step 2
  cloud_ = core_.kernels().cloud_statistics(core_.x().data(), core_.y().data(), core_.vx().data(), core_.vy().data(),
                                            core_.w().data(), core_.size());  // what 4a reads, once a frame
  // 4a-4b, widened up to max_expansions times while the best window is weak or on the ROI's inner
  // border (the target may lie beyond it: a sudden start or turn)
  RoiMatchResult match;
  float score = 0.0f;
  float scale = 1.0f;
  for (int pass = 0;; ++pass) {
    roi_ = region_of_interest(frame, scale);  // 4a, from the propagated cloud
    const int positions = (roi_.width - core_.win_w() + 1) * (roi_.height - core_.win_h() + 1);
    if (static_cast<int>(score_map_.size()) < positions) score_map_.resize(static_cast<size_t>(positions));
    match = core_.kernels().roi_match(frame.uyvy.data, static_cast<int>(frame.uyvy.step), roi_.x, roi_.y,
                                      roi_.width, roi_.height, core_.win_w(), core_.win_h(), score_map_.data());  // 4b
    score = core_.score_at(frame, match.x0, match.y0, match.score);
    const bool on_inner_border =
        (match.x0 == roi_.x && roi_.x > 0) || (match.y0 == roi_.y && roi_.y > 0) ||
        (match.x0 == roi_.x + roi_.width - core_.win_w() && roi_.x + roi_.width < frame.width()) ||
        (match.y0 == roi_.y + roi_.height - core_.win_h() && roi_.y + roi_.height < frame.height());
    if ((score >= options_.min_score && !on_inner_border) || pass >= params_.max_expansions) break;
    const cv::Rect widest = region_of_interest(frame, 1e6f);
    if (roi_ == widest) break;
    scale *= params_.expansion_factor;
  }
  core_.weigh_from_score_map(frame, roi_, score_map_.data());  // Step 3 from the same pass
  ++age_;
  TrackResult result;
  result.score = score;
  if (result.score >= options_.min_score) {
    // 4c: mean shift of the foreground centroid from the matched window, so that an offset match
    // still ends on the blob's centroid without reaching out to look-alikes nearby
    Eigen::Vector2d centre = core_.refine_centre(frame, match.x0, match.y0, params_.centroid_grow_px);
    for (int it = 0; it < params_.centroid_iterations; ++it) {
      int wx = 0, wy = 0;
      core_.window_top_left(frame, centre.x(), centre.y(), &wx, &wy);
      const Eigen::Vector2d next = core_.refine_centre(frame, wx, wy, params_.centroid_grow_px);
      const bool settled = (next - centre).squaredNorm() < 0.05 * 0.05;  // squared: the firmware takes no sqrt
      centre = next;
      if (settled) break;
    }
    reform_around(centre);  // 4d
    box_.cx = centre.x();
    box_.cy = centre.y();
    int cx0 = 0, cy0 = 0;
    core_.window_top_left(frame, centre.x(), centre.y(), &cx0, &cy0);
    if (core_.foreground_ratio_uncapped(frame, cx0, cy0) > params_.relearn_ratio) core_.relearn(frame, centre.x(), centre.y());
    misses_ = 0;
    result.valid = true;
  } else {
    ++misses_;
    const Eigen::Vector2f mean = core_.weighted_mean();
    box_.cx = mean.x();
    box_.cy = mean.y();
  }
  core_.resample();  // Step 5
  result.box = box_;
  return result;
}

}  // namespace omninav
