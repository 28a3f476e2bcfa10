// Recognition's share of a frame (tuning/omninav_tuning.h, TUNING_RECOGNITION_BUDGET_PX): with many
// landmarks revealed at once, the colours are searched over several frames rather than all in one,
// and the float reference and the firmware acquire each landmark in the same frame (one algorithm).
#include "host_ref/render/render_sequence.hpp"
#include "host_ref/render/track_ring_scenario.hpp"
#include "tests/host_ref/navigator_scenario_clips.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <cstdio>
#include <map>

namespace omninav {
namespace {

// The first frame each landmark is tracked ("ok") in a run's tracks.csv.
std::map<int, int> first_tracked_frame(const std::string& run) {
  std::map<int, int> first;
  for (const eval::TrackSample& s : eval::load_tracks_csv(run + "/tracks.csv"))
    if (s.status == "ok" && !first.count(s.id)) first[s.id] = s.frame;
  return first;
}

TEST(RecognitionShare, ManyLandmarksRevealedAtOnceAreAcquiredOverFramesAlikeInBothBuilds) {
  const std::filesystem::path root = test::clip_root("recognition_share");
  const std::string clip = (root / "ring_160").string();
  render::RenderOptions options;
  options.force = true;
  // 160 landmarks of 23 colours; only landmarks 1 and 2 show in frames 0-1, the rest from frame 2.
  // At frame 2 the 2 tracks leave a share of 3 x 720 x 576 - 2 x 8192 pixels: 3 of the waiting
  // colours' (near whole-frame) areas, so the 158 waiting ones cannot all start in that frame.
  render::render_sequence(render::track_ring_scenario(160, 30), clip, options);
  const test::ClipRun reference = test::run_on_clip(clip, true, "float");
  const test::ClipRun firmware = test::run_on_clip(clip, true, "firmware");
  const std::map<int, int> ref = first_tracked_frame(reference.run), fw = first_tracked_frame(firmware.run);

  ASSERT_EQ(ref.size(), 160u) << "the reference acquired only " << ref.size() << " of 160 in 30 frames";
  std::map<int, int> started_in;  // frame -> landmarks first tracked in it
  int last = 0;
  for (const auto& [id, frame] : ref) {
    ++started_in[frame];
    last = std::max(last, frame);
  }
  // Measured (seed 1): 1 and 2 at frame 0; 20 at frame 2, 16, 16, 12, 15 in the next frames, then
  // fewer as the tracks take the share (from ~150 tracks one gate a frame), the last at frame 28.
  // Without the share frame 2 would search every colour, and its 4 detections per colour cover the
  // ~7 landmarks of each: nearly all 158 would start there.
  for (const auto& [frame, n] : started_in) std::printf("frame %d: %d started\n", frame, n);
  EXPECT_EQ(ref.at(1), 0);
  EXPECT_EQ(ref.at(2), 0);
  EXPECT_GT(started_in[2], 0);
  EXPECT_LE(started_in[2], 30) << "frame 2 started " << started_in[2] << " landmarks";
  EXPECT_GE(last, 10) << "all acquired by frame " << last << ": the share did not spread the search";
  // One algorithm: the firmware starts every landmark in the same frame as the reference.
  EXPECT_EQ(fw, ref);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace omninav
