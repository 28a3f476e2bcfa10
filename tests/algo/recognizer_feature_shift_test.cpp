// Region-of-feature-shift recognition (paper sec. 2) on synthetic frames.
#include "algo/recognition/feature_shift_recognizer.hpp"
#include "tests/algo/tracker_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace omninav {
namespace {

const ColorBox& table1(const std::string& name) {
  static const std::vector<ColorBox> boxes = table1_color_boxes();
  for (const ColorBox& b : boxes) {
    if (b.name == name) return b;
  }
  throw std::runtime_error("no Table 1 class " + name);
}

TEST(Recognizer, FindsTwoBlobsOfOneColourAndIgnoresAnotherClass) {
  const Frame f = test::render_scene(
      320, 240, {test::red_disc(90.3, 80.6), test::red_disc(250.0, 170.5), test::blue_disc(160, 120)}, 5.0, 3);
  const FeatureShiftRecognizer rec;
  const Eigen::Vector2d centre(160, 120);
  const std::vector<Detection> red = rec.detect(f, table1("red"), centre);
  ASSERT_EQ(red.size(), 2u);
  const bool first_is_left = red[0].center.x() < 160;
  const Detection& left = first_is_left ? red[0] : red[1];
  const Detection& right = first_is_left ? red[1] : red[0];
  EXPECT_NEAR(left.center.x(), 90.3, 0.5);
  EXPECT_NEAR(left.center.y(), 80.6, 0.5);
  EXPECT_NEAR(right.center.x(), 250.0, 0.5);
  EXPECT_NEAR(right.center.y(), 170.5, 0.5);
  EXPECT_GT(left.score, 0.3);  // well above accept_fill; chroma noise pushes some disc pixels out of the box
  EXPECT_EQ(left.color, "red");

  const std::vector<Detection> blue = rec.detect(f, table1("blue"), centre);
  ASSERT_EQ(blue.size(), 1u);
  EXPECT_NEAR(blue[0].center.x(), 160.0, 0.5);
  EXPECT_TRUE(rec.detect(f, table1("yellow"), centre).empty());
}

TEST(Recognizer, GrowsTheRegionToReachAFarBlob) {
  const Frame f = test::render_scene(320, 240, {test::yellow_disc(290, 25)}, 5.0, 4);
  const std::vector<Detection> d = FeatureShiftRecognizer().detect(f, table1("yellow"), {160, 120});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_GT(d[0].iterations, 1);  // not inside the Step 1 region
  EXPECT_NEAR(d[0].center.x(), 290.0, 0.5);
  EXPECT_NEAR(d[0].center.y(), 25.0, 0.5);
}

TEST(Recognizer, RejectsSpecksBelowTheThreshold) {
  // 12 and 20 px blobs, below min_blob_pixels (30)
  const Frame f = test::render_scene(320, 240, {test::red_disc(100, 100, 2.0), test::red_disc(200, 60, 2.5)}, 5.0, 5);
  EXPECT_TRUE(FeatureShiftRecognizer().detect(f, table1("red"), {160, 120}).empty());
}

TEST(Recognizer, FindsASmallFarBlobButNotALargePatch) {
  // ~64 px: a landmark near omega 60 deg; a 45 px radius patch of the same colour is ceiling decor
  const Frame f = test::render_scene(320, 240, {test::red_disc(250.4, 60.7, 4.5), test::red_disc(90, 150, 45)}, 3.0, 8);
  const std::vector<Detection> d = FeatureShiftRecognizer().detect(f, table1("red"), {160, 120});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].center.x(), 250.4, 0.5);
  EXPECT_NEAR(d[0].center.y(), 60.7, 0.5);
  EXPECT_NEAR(d[0].size_px, 9.0, 1.5);
}

TEST(Recognizer, SearchAreaConfinesTheSearch) {
  const Frame f = test::render_scene(320, 240, {test::red_disc(90.3, 80.6), test::red_disc(250.0, 170.5)}, 5.0, 3);
  const FeatureShiftRecognizer rec;
  const std::vector<Detection> d = rec.detect(f, table1("red"), {240, 160}, cv::Rect(180, 100, 140, 140));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].center.x(), 250.0, 0.5);
  EXPECT_TRUE(rec.detect(f, table1("red"), {160, 20}, cv::Rect(120, 0, 80, 40)).empty());
}

TEST(Recognizer, FollowedBlobsAreSetAsideSoAnUntrackedTwinIsFound) {
  // Six red blobs round the search centre, all followed by trackers, and a seventh farther off:
  // the nearer ones use up the detections of the class unless they are set aside first (issue 12,
  // 256 landmarks: the twins of a colour re-found every frame, some landmarks never acquired).
  std::vector<test::SceneDisc> discs;
  std::vector<FollowedBlob> followed;
  for (int k = 0; k < 6; ++k) {
    const double a = k * M_PI / 3.0;
    discs.push_back(test::red_disc(190.0 + 50.0 * std::cos(a), 110.0 + 50.0 * std::sin(a), 8.0));
    followed.push_back({{discs.back().cx, discs.back().cy}, 30});
  }
  discs.push_back(test::red_disc(45.0, 200.0, 8.0));
  const Frame f = test::render_scene(320, 240, discs, 5.0, 11);
  const FeatureShiftRecognizer rec;
  const cv::Rect whole(0, 0, 320, 240);
  // Without them set aside, the class's detections all go to the followed blobs (the situation tested).
  const std::vector<Detection> all = rec.detect(f, table1("red"), {190, 110}, whole);
  ASSERT_EQ(static_cast<int>(all.size()), rec.config().max_detections_per_class);
  for (const Detection& d : all) EXPECT_GT(std::hypot(d.center.x() - 45.0, d.center.y() - 200.0), 30.0);
  const std::vector<Detection> rest = rec.detect(f, table1("red"), {190, 110}, whole, followed);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_NEAR(rest[0].center.x(), 45.0, 0.5);
  EXPECT_NEAR(rest[0].center.y(), 200.0, 0.5);
}

TEST(Recognizer, CoveredBlobIsNotFound) {
  const Frame f = test::render_scene(320, 240, {test::red_disc(100, 100)}, 5.0, 6, 0, {cv::Rect(80, 80, 40, 40)});
  EXPECT_TRUE(FeatureShiftRecognizer().detect(f, table1("red"), {160, 120}).empty());
}

TEST(Recognizer, EmptyOrTinyFramesGiveNothing) {
  const FeatureShiftRecognizer rec;
  EXPECT_TRUE(rec.detect(Frame{}, table1("red"), {0, 0}).empty());
  EXPECT_TRUE(rec.detect(test::render_scene(20, 16, {test::red_disc(10, 8, 6)}, 0.0, 1), table1("red"), {10, 8}).empty());
}

}  // namespace
}  // namespace omninav
