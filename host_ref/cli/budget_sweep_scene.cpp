#include "host_ref/cli/budget_sweep_scene.hpp"

#include "host_ref/render/builtin_scenarios.hpp"

#include <cmath>
#include <string>

namespace omninav::cli {

render::Scenario track_ring_scenario(unsigned tracks, unsigned frames) {
  static const char* const kColours[] = {"red", "yellow", "green", "blue", "purple", "orange", "red", "yellow"};
  constexpr double kRadius = 1.0, kHeight = 2.56, kDiameter = 0.25, kTurnDegPerS = 10.0;
  render::Scenario s = *render::builtin_scenario("paper_path");
  s.name = "track_ring_" + std::to_string(tracks);
  s.description = std::to_string(tracks) + " landmarks in view on a 1 m ring, the vehicle turning in place at 10 deg/s";
  s.frames = static_cast<int>(frames);
  s.landmarks.clear();
  s.pairs.clear();
  for (unsigned k = 0; k < tracks; ++k) {
    const double a = 2.0 * M_PI * k / tracks;
    render::SceneLandmark l;
    l.id = static_cast<int>(k + 1);
    l.color = kColours[k % (sizeof kColours / sizeof kColours[0])];
    l.shape.centre = {kRadius * std::cos(a), kRadius * std::sin(a), kHeight};
    l.shape.shape = render::Shape::Disc;
    l.shape.size_m = kDiameter;
    s.landmarks.push_back(l);
    if (k > 0) s.pairs.emplace_back(static_cast<int>(k), static_cast<int>(k + 1));
  }
  const double seconds = frames / s.fps;
  render::Waypoint start, end;
  start.speed_m_s = end.speed_m_s = 0.0;
  start.turn_rate_deg_s = end.turn_rate_deg_s = kTurnDegPerS;
  end.theta_deg = kTurnDegPerS * seconds;
  end.hold_s = 1.0;
  s.trajectory.smooth = false;
  s.trajectory.waypoints = {start, end};
  return s;
}

}  // namespace omninav::cli
