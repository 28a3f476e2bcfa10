#include "algo/recognition/feature_shift_recognizer.hpp"

#include "algo/recognition/class_membership.hpp"

#include <algorithm>
#include <cmath>

namespace omninav {
namespace {

cv::Rect square_at(const Eigen::Vector2d& c, double side) {
  const int s = std::max(1, static_cast<int>(std::lround(side)));
  return {static_cast<int>(std::lround(c.x() - 0.5 * (s - 1))), static_cast<int>(std::lround(c.y() - 0.5 * (s - 1))), s, s};
}

}  // namespace

FeatureShiftRecognizer::FeatureShiftRecognizer(RecognizerConfig config) : config_(config) {}

std::vector<Detection> FeatureShiftRecognizer::detect(const Frame& frame, const ColorBox& color,
                                                      const Eigen::Vector2d& search_centre) const {
  return detect(frame, color, search_centre, cv::Rect(0, 0, frame.width(), frame.height()));
}

std::vector<Detection> FeatureShiftRecognizer::detect(const Frame& frame, const ColorBox& color,
                                                      const Eigen::Vector2d& search_centre,
                                                      const cv::Rect& search_area) const {
  return detect(frame, color, search_centre, search_area, {});
}

std::vector<Detection> FeatureShiftRecognizer::detect(const Frame& frame, const ColorBox& color,
                                                      const Eigen::Vector2d& search_centre, const cv::Rect& search_area,
                                                      const std::vector<FollowedBlob>& followed) const {
  std::vector<Detection> found;
  if (frame.uyvy.empty() || frame.width() < config_.window_px || frame.height() < config_.window_px) return found;
  ClassMembership members(frame, color, config_.box_tolerance, search_area);
  const cv::Rect image = members.area();
  if (image.width < config_.window_px || image.height < config_.window_px) return found;
  for (const FollowedBlob& f : followed) members.suppress_blobs(square_at(f.centre, f.side));
  const double base_window = config_.window_px;
  const double largest_window = std::max(base_window, static_cast<double>(config_.max_window_px));
  const double whole_side = 2.0 * std::max(image.width, image.height);  // covers the area from anywhere

  for (int d = 0; d < config_.max_detections_per_class; ++d) {
    // Step 1: a large region near the image centre; its feature-weight centre
    double side = config_.initial_region_fraction * std::min(frame.width(), frame.height());
    cv::Rect region = square_at(search_centre, side) & image;
    Eigen::Vector2d centre = search_centre;
    members.centroid(region, &centre);
    bool accepted = false;
    int rejected = 0;
    Detection det;
    det.color = color.name;
    double window = base_window;
    for (int visit = 1;; ++visit) {
      // Step 2: match the target window around the feature centre (mean shift onto the blob)
      for (int i = 0; i < config_.mean_shift_iterations; ++i) {
        Eigen::Vector2d next = centre;
        if (members.centroid(square_at(centre, 2.0 * window), &next) == 0) break;
        const bool settled = (next - centre).squaredNorm() < 0.25 * 0.25;  // squared: the firmware takes no sqrt
        centre = next;
        if (settled) break;
      }
      Eigen::Vector2d sub_pixel = centre, unused = centre;
      const int in_window = members.centroid(square_at(centre, window), &sub_pixel);
      const int around = members.centroid(square_at(centre, 2.0 * window), &unused);
      const double fill = in_window / (window * window);
      // a blob that still overflows the largest window is larger than any landmark: a patch
      const bool overflows_largest = config_.max_window_px > config_.window_px && window >= largest_window &&
                                     fill >= config_.overflow_fill;
      if (in_window >= config_.min_blob_pixels && fill >= config_.accept_fill &&
          in_window >= config_.min_compactness * around && !overflows_largest) {
        det.center = sub_pixel;
        det.score = fill;
        det.size_px = 2.0 * std::sqrt(in_window / M_PI);
        det.iterations = visit;
        det.window_px = static_cast<int>(std::lround(window));
        det.members = around;
        det.extent_px = members.major_extent(square_at(centre, 2.0 * window));
        accepted = true;
        break;
      }
      if (window < largest_window && in_window >= config_.min_blob_pixels) {
        window = std::min(2.0 * window, largest_window);  // the blob overflows the window: measure it wider
        --visit;
        continue;
      }
      const double judged_window = window;  // the widest window the candidate was judged in
      window = base_window;
      if (region == image) {  // searched everywhere: this candidate is clutter; set it aside, try the next
        if (++rejected > config_.max_rejections) break;
        members.suppress_blobs(square_at(centre, judged_window));
        if (!members.best_box_centre(region, config_.window_px, &centre)) break;
        continue;
      }
      // Step 3: grow the region by a scale set from the background noise level, shift the centre
      const int region_members = members.count(region);
      const double outside_area = std::max(1.0, region.area() - window * window);
      const double noise = std::max(0, region_members - in_window) / outside_area;
      const double level = std::min(1.0, noise / config_.noise_density_at_min_scale);
      const double scale = config_.max_scale - (config_.max_scale - config_.min_scale) * level;
      side *= scale;
      region = side >= whole_side ? image : square_at(centre, side) & image;
      members.best_box_centre(region, config_.window_px, &centre);
    }
    if (!accepted) break;
    found.push_back(det);
    members.suppress(square_at(det.center, 1.5 * window));
  }
  std::stable_sort(found.begin(), found.end(), [](const Detection& a, const Detection& b) { return a.score > b.score; });
  return found;
}

}  // namespace omninav
