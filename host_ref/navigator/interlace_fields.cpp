#include "host_ref/navigator/interlace_fields.hpp"

#include <cmath>

namespace omninav {

std::optional<FieldMode> parse_field_mode(const std::string& text) {
  if (text == "frame") return FieldMode::frame;
  if (text == "single") return FieldMode::single;
  if (text == "both") return FieldMode::both;
  return std::nullopt;
}

Frame field_frame(const Frame& woven, int parity, int index, double t) {
  Frame out;
  out.index = index;
  out.t = t;
  out.uyvy = woven.uyvy.clone();
  const int rows = woven.height(), bytes = woven.width() * 2;
  for (int r = 1 - parity; r < rows; r += 2) {  // the other field's rows
    const int above = r - 1, below = r + 1;
    const std::uint8_t* a = woven.uyvy.ptr<std::uint8_t>(above >= 0 ? above : below);
    const std::uint8_t* b = woven.uyvy.ptr<std::uint8_t>(below < rows ? below : above);
    std::uint8_t* dst = out.uyvy.ptr<std::uint8_t>(r);
    // U, Y, V, Y bytes alike: each the rounded mean of the same byte above and below
    for (int k = 0; k < bytes; ++k) dst[k] = static_cast<std::uint8_t>((a[k] + b[k] + 1) / 2);
  }
  return out;
}

namespace {

LandmarkTrack merge_tracks(const LandmarkTrack& first, const LandmarkTrack& second) {
  const bool a = first.status == LandmarkTrack::tracking, b = second.status == LandmarkTrack::tracking;
  if (!(a && b)) return b || !a ? second : first;
  LandmarkTrack out = second;
  out.center = 0.5 * (first.center + second.center);
  out.score = 0.5 * (first.score + second.score);
  out.reacquired_this_frame = first.reacquired_this_frame || second.reacquired_this_frame;
  return out;
}

}  // namespace

NavigatorStep merge_field_steps(const NavigatorStep& first, const NavigatorStep& second, int frame, double t) {
  NavigatorStep out = second;
  out.frame = frame;
  out.t = t;
  out.handed_over = first.handed_over || second.handed_over;
  for (std::size_t k = 0; k < out.tracks.size() && k < first.tracks.size(); ++k)
    out.tracks[k] = merge_tracks(first.tracks[k], second.tracks[k]);
  if (first.fix.ok && !second.fix.ok) out.fix = first.fix;
  if (first.fix.ok && second.fix.ok) {
    Pose2& p = out.fix.pose;
    p.x = 0.5 * (first.fix.pose.x + second.fix.pose.x);
    p.y = 0.5 * (first.fix.pose.y + second.fix.pose.y);
    // the mean heading on the circle (the two differ by the turn in 20 ms)
    p.theta_rad = std::atan2(std::sin(first.fix.pose.theta_rad) + std::sin(second.fix.pose.theta_rad),
                         std::cos(first.fix.pose.theta_rad) + std::cos(second.fix.pose.theta_rad));
    out.fix.covariance = 0.25 * (first.fix.covariance + second.fix.covariance);  // two independent fixes
    out.fix.residual_rms_px = 0.5 * (first.fix.residual_rms_px + second.fix.residual_rms_px);
  }
  return out;
}

}  // namespace omninav
