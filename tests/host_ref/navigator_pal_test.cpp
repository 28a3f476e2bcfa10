// The PAL test bed with default options (issue 13): pal_turn_in_place's video chain delays the
// chroma by 100 ns (1.35 px at 13.5 MHz), which biases every colour blob to the right. The rendered
// folder's camera.yaml states the delay (as a site measures it once) and the navigator takes it out
// of the tracked centres: measured 0.06 cm pose RMS with the correction, 1.13 cm without.
#include "host_ref/io/camera_file.hpp"
#include "tests/host_ref/navigator_scenario_clips.hpp"

#include <gtest/gtest.h>

namespace omninav {
namespace {

TEST(NavigatorPal, ChromaDelayOfThePalChainIsCorrectedWithDefaultOptions) {
  const auto root = test::clip_root("omninav_navigator_pal_test");
  const test::ClipRun r = test::render_and_run(root, "pal_turn_in_place", 115);  // default options
  EXPECT_NEAR(chroma_delay_px(*load_camera_file(r.clip + "/camera.yaml")), 1.35, 1e-9);
  EXPECT_GE(r.pose.fix_ratio, 0.99);  // measured 1.0
  ASSERT_TRUE(r.pose.pos_err_cm_rms.has_value());
  EXPECT_LT(*r.pose.pos_err_cm_rms, 0.4);      // measured 0.061 cm (1.13 cm uncorrected)
  EXPECT_LT(*r.pose.heading_err_deg_rms, 0.1);  // measured 0.036 deg
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace omninav
