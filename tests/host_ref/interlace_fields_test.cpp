// `omninav run --fields` (host_ref/navigator/interlace_fields.hpp): a field keeps its own rows and
// fills the other field's from its neighbours; two field steps merge into the frame's (pose mean
// on the circle, the one fix when only one field has it); bad --fields values are one-line errors.
#include "host_ref/navigator/interlace_fields.hpp"
#include "tests/host_ref/cli_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

#include <filesystem>

namespace omninav {
namespace {

// 4 x 6 UYVY frame whose every byte of row r is 10 r.
Frame ramp_frame() {
  Frame f;
  f.index = 7;
  f.t = 0.28;
  f.uyvy = cv::Mat(6, 4, CV_8UC2);
  for (int r = 0; r < 6; ++r) f.uyvy.row(r).setTo(cv::Scalar(10 * r, 10 * r));
  return f;
}

TEST(InterlaceFields, AFieldKeepsItsRowsAndAveragesTheOthersFromItsOwn) {
  const Frame woven = ramp_frame();
  const Frame even = field_frame(woven, 0, 14, 0.27), odd = field_frame(woven, 1, 15, 0.29);
  EXPECT_EQ(even.index, 14);
  EXPECT_DOUBLE_EQ(odd.t, 0.29);
  for (int c = 0; c < 8; ++c) {
    // even field: rows 0, 2, 4 as woven; 1 = (0 + 20) / 2, 3 = (20 + 40) / 2, 5 = row 4 (no row 6)
    const int even_rows[6] = {0, 10, 20, 30, 40, 40};
    // odd field: rows 1, 3, 5 as woven; 0 = row 1 (no row -1), 2 = (10 + 30) / 2, 4 = (30 + 50) / 2
    const int odd_rows[6] = {10, 10, 20, 30, 40, 50};
    for (int r = 0; r < 6; ++r) {
      EXPECT_EQ(even.uyvy.ptr<std::uint8_t>(r)[c], even_rows[r]) << "row " << r;
      EXPECT_EQ(odd.uyvy.ptr<std::uint8_t>(r)[c], odd_rows[r]) << "row " << r;
    }
  }
  EXPECT_EQ(woven.uyvy.ptr<std::uint8_t>(1)[0], 10);  // the woven frame is left as it was
}

NavigatorStep step_with(bool ok, double x, double theta_deg, LandmarkTrack::Status status, double u) {
  NavigatorStep s;
  s.fix.ok = ok;
  s.fix.pose = {x, 2.0 * x, theta_deg * M_PI / 180.0};
  LandmarkTrack t;
  t.status = status;
  t.center = {u, 100.0};
  s.tracks = {t};
  return s;
}

TEST(InterlaceFields, MergedStepIsTheMeanOfTwoFixesOnTheCircleOrTheOneFix) {
  const auto both = merge_field_steps(step_with(true, 1.0, 179.0, LandmarkTrack::tracking, 10.0),
                                      step_with(true, 2.0, -179.0, LandmarkTrack::tracking, 14.0), 3, 0.12);
  EXPECT_EQ(both.frame, 3);
  EXPECT_DOUBLE_EQ(both.t, 0.12);
  EXPECT_NEAR(both.fix.pose.x, 1.5, 1e-12);
  EXPECT_NEAR(both.fix.pose.y, 3.0, 1e-12);
  EXPECT_NEAR(std::abs(both.fix.pose.theta_rad), M_PI, 1e-9);  // 180 deg, not 0
  EXPECT_NEAR(both.tracks[0].center.x(), 12.0, 1e-12);
  const auto first_only = merge_field_steps(step_with(true, 1.0, 30.0, LandmarkTrack::tracking, 10.0),
                                            step_with(false, 9.0, 90.0, LandmarkTrack::occluded, 50.0), 3, 0.12);
  EXPECT_TRUE(first_only.fix.ok);
  EXPECT_DOUBLE_EQ(first_only.fix.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(first_only.tracks[0].center.x(), 10.0);
  EXPECT_EQ(first_only.tracks[0].status, LandmarkTrack::tracking);
}

TEST(InterlaceFields, BadFieldsAreOneLineErrors) {
  const auto scratch = std::filesystem::temp_directory_path() / ("omninav_fields_" + std::to_string(getpid()));
  std::filesystem::create_directories(scratch);
  const std::string input = std::string(OMNINAV_SOURCE_DIR) + "/tests";
  for (const char* args : {" --fields sideways", " --fields both --engine firmware --window 16"}) {
    const auto r = test::run_omninav("run --input " + input + " --out " + (scratch / "o").string() + std::string(args), scratch.string());
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err.rfind("omninav: error: --fields", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  std::filesystem::remove_all(scratch);
}

}  // namespace
}  // namespace omninav
