// The multi-landmark tracker: recognition -> one tracker per landmark -> validity, occlusion,
// re-acquisition and map-aided identity for repeated colours.
#include "algo/camera/equidistant_fisheye.hpp"
#include "algo/tracking/multi_landmark_tracker.hpp"
#include "tests/algo/tracker_scene.hpp"

#include <gtest/gtest.h>

namespace omninav {
namespace {

constexpr int kW = 320, kH = 240;

EquidistantFisheye small_camera() {
  EquidistantParams p;
  p.width = kW;
  p.height = kH;
  p.cx = 159.5;
  p.cy = 119.5;
  p.k_px_per_deg = 2.0;  // omega 70 deg (the default usable limit) at 140 px from the centre
  return EquidistantFisheye(p);
}

LandmarkMap map_of(const std::vector<std::pair<int, std::string>>& landmarks) {
  LandmarkMap map;
  for (const auto& [id, colour] : landmarks) map.landmarks.push_back({id, colour, Eigen::Vector3d(id, 0, 2.5)});
  map.colors = table1_color_boxes();
  return map;
}

const LandmarkTrack& by_id(const std::vector<LandmarkTrack>& tracks, int id) {
  for (const LandmarkTrack& t : tracks) {
    if (t.landmark_id == id) return t;
  }
  throw std::runtime_error("no track for landmark " + std::to_string(id));
}

TEST(MultiLandmarkTracker, RecognizesThenTracksTwoFastLandmarks) {
  const EquidistantFisheye camera = small_camera();
  MultiLandmarkTracker tracker(map_of({{1, "red"}, {2, "yellow"}}), camera, {});
  for (int k = 0; k < 20; ++k) {
    const test::SceneDisc red = test::red_disc(80.0 + 8.0 * k, 100.0 + 2.0 * k);
    const test::SceneDisc yellow = test::yellow_disc(250.0 - 7.0 * k, 40.0 + 1.0 * k);  // never meets red
    const auto tracks = tracker.step(test::render_scene(kW, kH, {red, yellow}, 5.0, 50 + static_cast<uint64_t>(k), k), nullptr);
    ASSERT_EQ(tracks.size(), 2u);
    for (const LandmarkTrack& t : tracks) {
      const test::SceneDisc& truth = t.landmark_id == 1 ? red : yellow;
      EXPECT_EQ(t.status, LandmarkTrack::tracking) << k;
      EXPECT_EQ(t.reacquired_this_frame, k == 0) << k;
      EXPECT_LT(std::hypot(t.center.x() - truth.cx, t.center.y() - truth.cy), 1.5) << "frame " << k << " id " << t.landmark_id;
    }
  }
}

TEST(MultiLandmarkTracker, CoveredLandmarkIsReacquiredWhenTheOccluderLeaves) {
  const EquidistantFisheye camera = small_camera();
  MultiLandmarkTracker tracker(map_of({{1, "red"}, {2, "yellow"}}), camera, {});
  int reacquired_at = -1;
  for (int k = 0; k < 20; ++k) {
    const test::SceneDisc red = test::red_disc(120.0 + 3.0 * k, 110.0);
    const test::SceneDisc yellow = test::yellow_disc(200, 160);
    std::vector<cv::Rect> chaff;
    if (k >= 5 && k < 10) chaff.push_back(cv::Rect(static_cast<int>(red.cx) - 20, 85, 40, 50));  // black chaff block
    const auto tracks = tracker.step(test::render_scene(kW, kH, {red, yellow}, 5.0, 7 + static_cast<uint64_t>(k), k, chaff), nullptr);
    const LandmarkTrack& r = by_id(tracks, 1);
    EXPECT_EQ(by_id(tracks, 2).status, LandmarkTrack::tracking) << k;  // the other landmark is untouched
    if (k >= 5 && k < 10) {
      EXPECT_EQ(r.status, LandmarkTrack::occluded) << k;
    }
    if (k >= 10 && r.reacquired_this_frame && reacquired_at < 0) reacquired_at = k;
    if (k >= 12) {
      EXPECT_EQ(r.status, LandmarkTrack::tracking) << k;
      EXPECT_LT(std::hypot(r.center.x() - red.cx, r.center.y() - red.cy), 1.5) << k;
    }
  }
  EXPECT_GE(reacquired_at, 10);
  EXPECT_LE(reacquired_at, 12);  // within 3 frames of the occluder leaving
}

TEST(MultiLandmarkTracker, PredictionsKeepIdentityAcrossARepeatedColour) {
  // Two red landmarks; id 9's disc is larger, so recognition alone ranks it first and would hand it
  // to id 7 (first in the map). The predicted pixels (5 px off) must decide instead, on the first
  // frame and again after both are covered and uncovered.
  const EquidistantFisheye camera = small_camera();
  MultiLandmarkTracker tracker(map_of({{7, "red"}, {9, "red"}}), camera, {});
  for (int k = 0; k < 16; ++k) {
    const test::SceneDisc d7 = test::red_disc(110.0 + 4.0 * k, 90.0, 10.0);
    const test::SceneDisc d9 = test::red_disc(210.0 - 4.0 * k, 150.0, 13.0);
    PosePrediction prediction;
    prediction.pixels = {{7, {d7.cx + 4.0, d7.cy - 3.0}}, {9, {d9.cx - 3.0, d9.cy + 4.0}}};
    std::vector<cv::Rect> chaff;
    if (k >= 6 && k < 9) chaff = {cv::Rect(static_cast<int>(d7.cx) - 18, 70, 36, 40), cv::Rect(static_cast<int>(d9.cx) - 20, 128, 40, 44)};
    const auto tracks = tracker.step(test::render_scene(kW, kH, {d7, d9}, 5.0, 90 + static_cast<uint64_t>(k), k, chaff), &prediction);
    for (const LandmarkTrack& t : tracks) {
      if (t.status != LandmarkTrack::tracking) continue;
      const test::SceneDisc& truth = t.landmark_id == 7 ? d7 : d9;
      EXPECT_LT(std::hypot(t.center.x() - truth.cx, t.center.y() - truth.cy), 2.0) << "frame " << k << " id " << t.landmark_id;
    }
    if (k < 6 || k >= 9) {
      EXPECT_EQ(by_id(tracks, 7).status, LandmarkTrack::tracking) << k;
      EXPECT_EQ(by_id(tracks, 9).status, LandmarkTrack::tracking) << k;
    }
  }
}

TEST(MultiLandmarkTracker, BlobsAlreadyTrackedDoNotStarveAWaitingLandmarkOfTheirColour) {
  // Seven red landmarks: 3..7 in a cluster, 2 apart, and 1 (first in the map, so where the search
  // starts) predicted amid the cluster but not in view. Recognition's detections of the class (4 a
  // frame) must not all go to the cluster's blobs, already tracked: landmark 2 is found (issue 12,
  // 256 landmarks: 15 never acquired).
  const EquidistantFisheye camera = small_camera();
  MultiLandmarkTracker tracker(map_of({{1, "red"}, {2, "red"}, {3, "red"}, {4, "red"}, {5, "red"}, {6, "red"}, {7, "red"}}),
                               camera, {});
  const std::vector<test::SceneDisc> cluster = {test::red_disc(200, 120, 7.0), test::red_disc(200, 80, 7.0),
                                                test::red_disc(160, 120, 7.0), test::red_disc(200, 160, 7.0),
                                                test::red_disc(160, 80, 7.0)};
  const test::SceneDisc far = test::red_disc(90, 170, 7.0);
  PosePrediction prediction;
  prediction.pixels = {{1, {180.0, 100.0}}, {2, {far.cx, far.cy}}};
  for (size_t i = 0; i < cluster.size(); ++i) prediction.pixels.push_back({static_cast<int>(i) + 3, {cluster[i].cx, cluster[i].cy}});
  std::vector<test::SceneDisc> discs = cluster;
  discs.push_back(far);
  for (int k = 0; k < 6; ++k) {
    const auto tracks = tracker.step(test::render_scene(kW, kH, discs, 5.0, 40 + static_cast<uint64_t>(k), k), &prediction);
    if (k < 3) continue;  // the cluster takes two frames (4 detections a frame)
    for (int id = 3; id <= 7; ++id) EXPECT_EQ(by_id(tracks, id).status, LandmarkTrack::tracking) << "frame " << k << " id " << id;
    const LandmarkTrack& two = by_id(tracks, 2);
    ASSERT_EQ(two.status, LandmarkTrack::tracking) << "frame " << k;
    EXPECT_LT(std::hypot(two.center.x() - far.cx, two.center.y() - far.cy), 2.0) << k;
    // it may hold a cluster blob on the first frame, before those are tracked; never afterwards
    EXPECT_NE(by_id(tracks, 1).status, LandmarkTrack::tracking) << k;
  }
}

TEST(MultiLandmarkTracker, LandmarkLeavingTheUsableAreaIsOutside) {
  const EquidistantFisheye camera = small_camera();
  MultiLandmarkTracker tracker(map_of({{1, "red"}}), camera, {});
  EXPECT_TRUE(tracker.inside_usable_area({160, 120}));
  EXPECT_FALSE(tracker.inside_usable_area({300, 230}));  // 178 px: omega 89 deg
  LandmarkTrack::Status last = LandmarkTrack::not_found;
  for (int k = 0; k < 16; ++k) {
    const test::SceneDisc red = test::red_disc(180.0 + 8.0 * k, 130.0 + 6.0 * k);
    const auto tracks = tracker.step(test::render_scene(kW, kH, {red}, 5.0, 3 + static_cast<uint64_t>(k), k), nullptr);
    last = tracks[0].status;
    const double r = std::hypot(red.cx - 159.5, red.cy - 119.5);
    if (r < 125.0) {
      EXPECT_EQ(last, LandmarkTrack::tracking) << k;
    }
  }
  EXPECT_EQ(last, LandmarkTrack::outside);

  PosePrediction out;
  out.pixels = {{1, {310.0, 235.0}}};
  MultiLandmarkTracker fresh(map_of({{1, "red"}}), camera, {});
  const auto tracks = fresh.step(test::render_scene(kW, kH, {test::red_disc(160, 120)}, 5.0, 1), &out);
  EXPECT_EQ(tracks[0].status, LandmarkTrack::outside);  // the map says so: not recognized elsewhere
}

TEST(MultiLandmarkTracker, NothingToFindIsNotFound) {
  const EquidistantFisheye camera = small_camera();
  MultiLandmarkTracker tracker(map_of({{1, "red"}, {2, "blue"}}), camera, {});
  const auto tracks = tracker.step(test::render_scene(kW, kH, {test::red_disc(160, 120)}, 5.0, 1), nullptr);
  EXPECT_EQ(by_id(tracks, 1).status, LandmarkTrack::tracking);
  EXPECT_EQ(by_id(tracks, 2).status, LandmarkTrack::not_found);
  EXPECT_STREQ(to_string(by_id(tracks, 2).status), "not_found");
}

TEST(MultiLandmarkTracker, RejectsUnknownTrackersAndColours) {
  const EquidistantFisheye camera = small_camera();
  MultiLandmarkTrackerConfig bad;
  bad.tracker_kind = "nope";
  EXPECT_THROW(MultiLandmarkTracker(map_of({{1, "red"}}), camera, bad), std::invalid_argument);
  EXPECT_THROW(MultiLandmarkTracker(map_of({{1, "magenta"}}), camera, {}), std::invalid_argument);
}

}  // namespace
}  // namespace omninav

namespace omninav {
namespace {

// A small purple landmark on a grey ceiling: purple's (140, 135) and grey's (128, 128) share the
// (U >> 4, V >> 4) bin, so the tracker's own histogram cannot tell them apart. The colour-class
// tests (min_member_share, class_centroid) keep the track on the disc every frame.
TEST(MultiLandmarkTracker, ColourClassTestsKeepALandmarkTheHistogramCannotSeparate) {
  const EquidistantFisheye camera = small_camera();
  MultiLandmarkTrackerConfig config;
  config.auto_window = true;
  config.class_centroid = true;
  config.min_member_share = TUNING_TRACK_MIN_MEMBER_SHARE;
  MultiLandmarkTracker tracker(map_of({{1, "purple"}}), camera, config);
  double worst = 0.0;
  for (int k = 0; k < 40; ++k) {
    const test::SceneDisc purple{120.0 + 1.5 * k, 90.0 + 0.7 * k, 4.0, 110, 140, 135};
    const auto tracks = tracker.step(test::render_scene(kW, kH, {purple}, 2.0, 900 + static_cast<uint64_t>(k), k), nullptr);
    const LandmarkTrack& t = by_id(tracks, 1);
    ASSERT_EQ(t.status, LandmarkTrack::tracking) << k;
    worst = std::max(worst, std::hypot(t.center.x() - purple.cx, t.center.y() - purple.cy));
  }
  EXPECT_LT(worst, 1.0);
}

// The video chain's chroma delay: the colour image lags the geometric one; tracks are reported,
// and predictions taken, in the geometric image.
TEST(MultiLandmarkTracker, ChromaDelayIsTakenOutOfTheTrackedCentre) {
  const EquidistantFisheye camera = small_camera();
  MultiLandmarkTrackerConfig config;
  config.chroma_delay_px = 1.35;
  MultiLandmarkTracker tracker(map_of({{1, "red"}}), camera, config);
  PosePrediction prediction;
  prediction.pixels = {{1, Eigen::Vector2d(100.0, 100.0)}};  // where the lens puts it
  for (int k = 0; k < 5; ++k) {
    const test::SceneDisc red = test::red_disc(100.0 + 1.35, 100.0);  // where its colour arrives
    const auto tracks = tracker.step(test::render_scene(kW, kH, {red}, 2.0, 70 + static_cast<uint64_t>(k), k), &prediction);
    const LandmarkTrack& t = by_id(tracks, 1);
    ASSERT_EQ(t.status, LandmarkTrack::tracking) << k;
    EXPECT_NEAR(t.center.x(), 100.0, 0.3) << k;
    EXPECT_NEAR(t.center.y(), 100.0, 0.3) << k;
  }
}

}  // namespace
}  // namespace omninav
