// Landmarks of any apparent size (tuning/window_size_rule.h): on size_sweep a 0.4 m disc is
// approached from the fisheye's horizon to its zenith, its image growing from ~10 to ~60 px. With
// --window auto it keeps one track from acquisition to the end, never lost, and
// its centre stays accurate while the window is refitted - in the float reference and in the
// firmware (--engine firmware: the same rule, tuning/window_size_rule.h, with the FMEPF's window
// capped at its kernels' 63 px, fw_fmepf.h).
#include "host_ref/sequence/truth_files.hpp"
#include "tests/host_ref/navigator_scenario_clips.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace omninav {
namespace {

// Landmark 1 of a size_sweep run: acquired early, never lost after, its centre on the truth's.
void expect_one_track(const test::ClipRun& r, const std::map<int, TruthLandmark>& truth1, const std::string& engine) {
  int first_ok = -1, not_ok_after = 0, frames = 0;
  double error_sum = 0.0, error_max = 0.0;
  for (const auto& s : eval::load_tracks_csv(r.run + "/tracks.csv")) {
    if (s.id != 1) continue;
    ++frames;
    if (first_ok < 0 && s.status == "ok") first_ok = s.frame;
    if (first_ok < 0) continue;
    if (s.status != "ok") {
      ++not_ok_after;
      continue;
    }
    const TruthLandmark& t = truth1.at(s.frame);
    const double e = std::hypot(s.u - t.cu, s.v - t.cv);
    error_sum += e;
    error_max = std::max(error_max, e);
  }
  ASSERT_EQ(frames, 208) << engine;
  ASSERT_GE(first_ok, 0) << engine;
  EXPECT_LT(first_ok, 60) << engine;     // acquired soon after entering the usable area (omega <= 70 deg)
  EXPECT_EQ(not_ok_after, 0) << engine;  // one track, never lost
  const int tracked = 208 - first_ok;
  EXPECT_LT(error_sum / tracked, 0.12) << engine;  // measured 0.059 px mean, 0.26 px max, float and firmware alike
  EXPECT_LT(error_max, 0.5) << engine;
  EXPECT_GE(r.pose.fix_ratio, 0.75) << engine;
}

TEST(NavigatorSize, ALandmarkGrowingFromTenToSixtyPixelsKeepsOneTrack) {
  const auto root = test::clip_root("omninav_navigator_size_test");
  const test::ClipRun r = test::render_and_run(root, "size_sweep", 208);  // default options

  double smallest = 1e9, largest = 0.0;
  std::map<int, TruthLandmark> truth1;
  for (const auto& t : read_truth_landmarks(r.clip)) {
    if (t.id != 1 || !t.visible) continue;
    truth1[t.frame] = t;
    const double diameter = 2.0 * std::sqrt(t.area_px / M_PI);  // equivalent disc diameter
    smallest = std::min(smallest, diameter);
    largest = std::max(largest, diameter);
  }
  EXPECT_LT(smallest, 12.5);  // the scenario does what it claims (measured 12.04 px area-equivalent; 7 px radially)
  EXPECT_GT(largest, 58.0);

  expect_one_track(r, truth1, "float");
  expect_one_track(test::run_on_clip(r.clip, true, "firmware"), truth1, "firmware");
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace omninav
