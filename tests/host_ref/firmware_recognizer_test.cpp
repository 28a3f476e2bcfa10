// The firmware's recognizer (firmware/app/fw_feature_shift.c) against the float reference's
// (algo/recognition/feature_shift_recognizer.cpp), detection for detection and to the bit, stage by
// stage of what the firmware does its own way:
//   - the class map by the class_map_uyvy kernel on bands of frame rows EDMA'd into L2 (the
//     tracker's 18 KB ROI buffer), on one-row bands, and straight from the DDR2 frame;
//   - the count table by box_counts_rows, re-summed from the first changed row after suppressions
//     (distractors: clutter set aside; several detections per colour);
//   - centroid and moment sums in integers (the reference's double sums of integers);
//   - Step 2's window doubling and the extent a track's window is fitted to (pal_turn_in_place's
//     40 px discs: 16 -> 32 -> 64);
//   - the blobs trackers follow, set aside before Step 1 (8-connected, as clutter is);
//   - a search area with an odd left edge (a half UYVY pair first), as map-aided recognition has;
//   - the shortcuts on a class map with no member left (landmark_sequence's colours not in view):
//     no detection, as the reference, and a few hundred visits instead of a million.
#include "algo/recognition/feature_shift_recognizer.hpp"
#include "firmware/app/fw_feature_shift.h"
#include "firmware/app/fw_limits.h"
#include "firmware/hal/host/hal_host.h"
#include "host_ref/io/map_file.hpp"
#include "host_ref/render/builtin_scenarios.hpp"
#include "host_ref/render/render_sequence.hpp"
#include "host_ref/sequence/frame_source.hpp"
#include "tests/algo/tracker_scene.hpp"
#include "tuning/window_size_rule.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <vector>

namespace omninav {
namespace {

namespace fs = std::filesystem;

struct Clip {
  std::vector<Frame> frames;
  LandmarkMap map;
};

Clip render_clip(const std::string& scenario, int frames) {
  const fs::path dir = fs::temp_directory_path() / ("omninav_fw_recognizer_" + scenario + "_" + std::to_string(getpid()));
  render::RenderOptions options;
  options.frames = frames;
  options.force = true;
  render::render_sequence(*render::builtin_scenario(scenario), dir.string(), options);
  Clip clip;
  clip.map = load_map_file((dir / "map.yaml").string());
  auto source = open_frame_source(dir.string());
  while (auto f = source->next()) clip.frames.push_back(*f);
  fs::remove_all(dir);
  return clip;
}

hal_frame hal_view(const Frame& f) {
  hal_frame h{};
  h.uyvy = f.uyvy.ptr<uint8_t>(0);
  h.pitch_bytes = static_cast<uint32_t>(f.uyvy.step[0]);
  h.width = static_cast<uint16_t>(f.width());
  h.height = static_cast<uint16_t>(f.height());
  return h;
}

fw_color_box fw_box(const ColorBox& b) {
  return {static_cast<uint8_t>(b.u_lo), static_cast<uint8_t>(b.u_hi), static_cast<uint8_t>(b.v_lo),
          static_cast<uint8_t>(b.v_hi)};
}

// The auto-window recognizer of both builds (multi_landmark_tracker.cpp, fw_frame_loop.c).
const FeatureShiftRecognizer& reference() {
  static const FeatureShiftRecognizer r([] {
    RecognizerConfig c;
    c.window_px = TUNING_WINDOW_START_PX;
    c.max_window_px = TUNING_WINDOW_MAX_PX;
    return c;
  }());
  return r;
}

alignas(FW_L2_BUFFER_ALIGN) uint8_t l2_buffer[FW_SEARCH_BYTES];

// Every colour of the map on every frame, the area given: the firmware's detections are the
// reference's. `l2_bytes` 0: the kernel reads the frame in place. `followed`: blobs trackers follow,
// set aside in both. Returns the detections compared.
int expect_same_detections(const Clip& clip, const cv::Rect& area, uint32_t l2_bytes,
                           const std::vector<FollowedBlob>& followed = {}) {
  std::vector<fw_followed> fw_follow;
  for (const FollowedBlob& b : followed) fw_follow.push_back({b.centre.x(), b.centre.y(), b.side});
  int compared = 0;
  for (const Frame& frame : clip.frames) {
    const hal_frame h = hal_view(frame);
    const Eigen::Vector2d centre(0.5 * (frame.width() - 1), 0.5 * (frame.height() - 1));
    for (const ColorBox& colour : clip.map.colors) {
      const std::vector<Detection> want = reference().detect(frame, colour, centre, area, followed);
      fw_blob got[FW_RECOGNIZER_MAX_DETECTIONS];
      const fw_color_box box = fw_box(colour);
      const int n = fw_feature_shift_detect(&h, &box, TUNING_WINDOW_START_PX, TUNING_WINDOW_MAX_PX, centre.x(), centre.y(),
                                            {area.x, area.y, area.width, area.height}, fw_follow.data(),
                                            static_cast<unsigned>(fw_follow.size()), l2_bytes ? l2_buffer : nullptr,
                                            l2_bytes, got);
      EXPECT_EQ(static_cast<size_t>(n), want.size()) << colour.name << " frame " << frame.index;
      if (static_cast<size_t>(n) != want.size()) continue;
      for (int k = 0; k < n; ++k) {
        const Detection& d = want[static_cast<size_t>(k)];
        EXPECT_EQ(got[k].u, d.center.x()) << colour.name << " frame " << frame.index << " detection " << k;
        EXPECT_EQ(got[k].v, d.center.y()) << colour.name;
        EXPECT_EQ(got[k].score, d.score) << colour.name;
        EXPECT_EQ(got[k].size_px, d.size_px) << colour.name;
        EXPECT_EQ(got[k].window_px, d.window_px) << colour.name;
        EXPECT_EQ(got[k].members, d.members) << colour.name;
        EXPECT_EQ(got[k].extent_px, d.extent_px) << colour.name;
      }
      compared += n;
    }
  }
  return compared;
}

const cv::Rect kWhole(0, 0, 720, 576);

TEST(FirmwareRecognizer, ClassMapFromL2BandsOneRowBandsOrDdr2GivesTheReferencesDetections) {
  const Clip clip = render_clip("landmark_sequence", 3);
  const int bands = expect_same_detections(clip, kWhole, FW_SEARCH_BYTES);
  EXPECT_EQ(expect_same_detections(clip, kWhole, 2 * 720), bands);  // one frame row per EDMA band
  EXPECT_EQ(expect_same_detections(clip, kWhole, 0), bands);        // no L2: the DDR2 frame
  EXPECT_GE(bands, 6);  // measured 6: both landmarks of the first pair on each frame
}

TEST(FirmwareRecognizer, CountTableAfterSuppressionsGivesTheReferencesDetectionsAmongClutter) {
  const Clip clip = render_clip("distractors", 3);
  EXPECT_GE(expect_same_detections(clip, kWhole, FW_SEARCH_BYTES), 6);
}

TEST(FirmwareRecognizer, FollowedBlobsAreSetAsideAsTheReferenceSetsThemAside) {
  // Eight red discs round the image centre and one farther off; the eight are followed by trackers
  // and so never detected again (issue 12: twins of a colour re-found every frame used up the
  // class's detections). Both builds find the ninth alone, and the same first four when none is.
  Clip clip;
  clip.map.colors = table1_color_boxes();
  std::vector<test::SceneDisc> discs;
  std::vector<FollowedBlob> followed;
  for (int k = 0; k < 8; ++k) {
    const double a = k * M_PI / 4.0;
    discs.push_back(test::red_disc(359.5 + 90.0 * std::cos(a), 287.5 + 90.0 * std::sin(a), 8.0));
    followed.push_back({{discs.back().cx, discs.back().cy}, TUNING_WINDOW_START_PX});
  }
  discs.push_back(test::red_disc(120.0, 480.0, 8.0));
  clip.frames.push_back(test::render_scene(720, 576, discs, 5.0, 17));
  EXPECT_EQ(expect_same_detections(clip, kWhole, FW_SEARCH_BYTES, followed), 1);
  const std::vector<Detection> rest =
      reference().detect(clip.frames[0], *clip.map.find_color("red"), {359.5, 287.5}, kWhole, followed);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_NEAR(rest[0].center.x(), 120.0, 0.5);
  EXPECT_NEAR(rest[0].center.y(), 480.0, 0.5);
  EXPECT_EQ(expect_same_detections(clip, kWhole, FW_SEARCH_BYTES), TUNING_RECOGNIZER_MAX_DETECTIONS_PER_CLASS);
}

TEST(FirmwareRecognizer, WindowDoublingAndExtentOfLargeBlobsAreTheReferences) {
  const Clip clip = render_clip("pal_turn_in_place", 3);
  EXPECT_GE(expect_same_detections(clip, kWhole, FW_SEARCH_BYTES), 9);
  for (const Frame& frame : clip.frames) {  // the discs are ~40 px: accepted in a doubled window
    const std::vector<Detection> found =
        reference().detect(frame, *clip.map.find_color("red"), {359.5, 287.5}, kWhole);
    ASSERT_FALSE(found.empty());
    EXPECT_GT(found.front().window_px, TUNING_WINDOW_START_PX);
  }
}

TEST(FirmwareRecognizer, AnAreaWithAnOddLeftEdgeGivesTheReferencesDetections) {
  const Clip clip = render_clip("paper_path", 2);
  EXPECT_GE(expect_same_detections(clip, cv::Rect(101, 37, 517, 489), FW_SEARCH_BYTES), 2);
}

TEST(FirmwareRecognizer, AColourNotInViewEndsAtOnceWithNoDetection) {
  const Clip clip = render_clip("landmark_sequence", 1);
  const Frame& frame = clip.frames.front();
  const hal_frame h = hal_view(frame);
  const ColorBox* purple = clip.map.find_color("purple");  // its landmarks hang farther down the corridor
  ASSERT_NE(purple, nullptr);
  ASSERT_TRUE(reference().detect(frame, *purple, {359.5, 287.5}, kWhole).empty());
  hal_host_configure(nullptr, nullptr);  // clears the work counters
  fw_blob got[FW_RECOGNIZER_MAX_DETECTIONS];
  const fw_color_box box = fw_box(*purple);
  EXPECT_EQ(fw_feature_shift_detect(&h, &box, TUNING_WINDOW_START_PX, TUNING_WINDOW_MAX_PX, 359.5, 287.5,
                                    {0, 0, 720, 576}, nullptr, 0, l2_buffer, FW_SEARCH_BYTES, got),
            0);
  // what the C visited besides the kernels: nothing (the whole search would be ~1 M positions)
  EXPECT_LT(hal_host_get_counters()->work_items[HAL_WORK_RECOGNITION], 1000u);
}

}  // namespace
}  // namespace omninav
