#include "host_ref/navigator/navigator.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

namespace omninav {
namespace {

// At most m of the observations, spread evenly over them in their order: the i-th of the m taken is
// number floor(i n / m) of the n (m < 1: all). The firmware's rule (fw_frame_loop.c, localize).
std::vector<PixelObservation> spread_evenly(std::vector<PixelObservation> observations, int m) {
  const std::size_t n = observations.size();
  if (m < 1 || n <= static_cast<std::size_t>(m)) return observations;
  std::vector<PixelObservation> taken;
  taken.reserve(static_cast<std::size_t>(m));
  for (std::size_t i = 0; i < static_cast<std::size_t>(m); ++i) taken.push_back(observations[i * n / static_cast<std::size_t>(m)]);
  return taken;
}

}  // namespace

Navigator::Navigator(const CameraModel& camera, const LandmarkMap& map, NavigatorConfig config)
    : camera_(camera), map_(map), config_(std::move(config)), tracker_(map, camera, config_.tracking), pairs_(map.pairs) {}

std::optional<Pose2> Navigator::predicted_pose(int frame_index) const {
  if (!last_pose_ || frame_index - last_fix_frame_ > config_.prediction_max_age) return std::nullopt;
  const double frames = frame_index - last_fix_frame_;
  Pose2 p = *last_pose_;
  p.x += velocity_per_frame_.x * frames;
  p.y += velocity_per_frame_.y * frames;
  p.theta_rad = wrap_angle_rad(p.theta_rad + velocity_per_frame_.theta_rad * frames);
  return p;
}

PosePrediction Navigator::prediction_from(const Pose2& pose) const {
  PosePrediction p;
  for (const Landmark& landmark : map_.landmarks)
    if (const auto pixel = project_landmark(camera_, pose, landmark)) p.pixels.emplace_back(landmark.id, *pixel);
  return p;
}

std::vector<PixelObservation> Navigator::observations_for(const NavigatorStep& step,
                                                          const PosePrediction* prediction) const {
  std::vector<PixelObservation> all, gated;
  const bool pair_only = config_.method != LocalizationMethod::ml && step.pair;
  for (const LandmarkTrack& track : step.tracks) {
    if (track.status != LandmarkTrack::tracking) continue;
    if (pair_only && track.landmark_id != step.pair->first && track.landmark_id != step.pair->second) continue;
    all.push_back({track.landmark_id, track.center});
    const Eigen::Vector2d* p = prediction ? prediction->find(track.landmark_id) : nullptr;
    if (!p || (*p - track.center).norm() <= config_.prediction_gate_px) gated.push_back(all.back());
  }
  // If the prediction rejects all but one, it is the prediction that is stale: use every track.
  // step.tracks is in map order (MultiLandmarkTracker::step), so the spread is the firmware's.
  return spread_evenly(gated.size() >= 2 ? std::move(gated) : std::move(all), config_.max_fix_landmarks);
}

PoseFix Navigator::localize_consistent(std::vector<PixelObservation> observations) const {
  PoseFix fix = localize(camera_, map_, observations, config_.method, config_.pixel_sigma);
  while (fix.ok && fix.residual_rms_px > config_.max_residual_px && observations.size() > 2) {
    PoseFix best;
    std::size_t drop = observations.size();
    for (std::size_t k = 0; k < observations.size(); ++k) {
      std::vector<PixelObservation> subset = observations;
      subset.erase(subset.begin() + static_cast<std::ptrdiff_t>(k));
      PoseFix candidate = localize(camera_, map_, subset, config_.method, config_.pixel_sigma);
      if (candidate.ok && (drop == observations.size() || candidate.residual_rms_px < best.residual_rms_px))
        best = candidate, drop = k;
    }
    if (drop == observations.size()) break;
    observations.erase(observations.begin() + static_cast<std::ptrdiff_t>(drop));
    fix = best;
  }
  if (fix.ok && fix.residual_rms_px > config_.max_residual_px) {
    char reason[96];
    std::snprintf(reason, sizeof reason, "inconsistent landmarks (residual %.1f px)", fix.residual_rms_px);
    fix = PoseFix{};
    fix.status = reason;
  }
  return fix;
}

NavigatorStep Navigator::step(const Frame& frame) {
  NavigatorStep out;
  out.frame = frame.index;
  out.t = frame.t;
  const auto pose = predicted_pose(frame.index);
  const auto predicted = pose ? std::optional<PosePrediction>(prediction_from(*pose)) : std::nullopt;
  const PosePrediction* prediction = predicted ? &*predicted : nullptr;
  out.tracks = tracker_.step(frame, prediction);

  std::set<int> usable;
  for (const LandmarkTrack& track : out.tracks)
    if (track.status == LandmarkTrack::tracking) usable.insert(track.landmark_id);
  out.usable.assign(usable.begin(), usable.end());
  out.pair = pairs_.choose(usable);
  out.handed_over = pairs_.handed_over();

  if (!map_.pairs.empty() && !out.pair && config_.method != LocalizationMethod::ml) {
    out.fix.status = usable.size() < 2 ? "fewer than 2 landmarks tracked" : "no landmark pair of the map tracked";
    return out;
  }
  const auto observations = observations_for(out, prediction);
  if (observations.size() < 2) {
    out.fix.status = observations.empty() ? "no landmark tracked" : "only 1 landmark tracked";
    return out;
  }
  out.fix = localize_consistent(observations);
  if (out.fix.ok) {
    if (last_pose_ && frame.index > last_fix_frame_) {
      const double frames = frame.index - last_fix_frame_;
      velocity_per_frame_ = {(out.fix.pose.x - last_pose_->x) / frames, (out.fix.pose.y - last_pose_->y) / frames,
                             wrap_angle_rad(out.fix.pose.theta_rad - last_pose_->theta_rad) / frames};
    }
    last_pose_ = out.fix.pose;
    last_fix_frame_ = frame.index;
  }
  return out;
}

}  // namespace omninav
