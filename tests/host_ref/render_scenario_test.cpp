// Scenarios (files and built-ins), the trajectory, determinism of the rendered bytes, and the
// physics the truth rests on (projected centre vs the camera model, occlusion bookkeeping).
#include "host_ref/common/user_error.hpp"
#include "host_ref/io/text_file.hpp"
#include "host_ref/render/builtin_scenarios.hpp"
#include "host_ref/render/render_sequence.hpp"
#include "host_ref/render/scenario_file.hpp"
#include "host_ref/render/scene_renderer.hpp"
#include "host_ref/render/trajectory.hpp"
#include "host_ref/sequence/frame_source.hpp"
#include "host_ref/sequence/sequence_folder.hpp"
#include "sequence_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

namespace omninav::render {
namespace {

using test::expect_error_mentions;
using test::scratch_dir;

TEST(Trajectory, HoldsDrivesAndJumpsAsSpecified) {
  Trajectory t;
  t.waypoints = {{0.0, 0.0, 0.0, 0.5, 90.0, 1.0},   // hold 1 s
                 {1.0, 0.0, 90.0, 0.5, 90.0, 0.5},  // 2 s: distance 1 m at 0.5 m/s (the turn needs only 1 s)
                 {5.0, 5.0, 0.0, 0.0, 0.0, 1.0}};   // jump
  const TrajectoryPath path(t);
  EXPECT_DOUBLE_EQ(path.duration(), 4.5);
  EXPECT_DOUBLE_EQ(path.at(0.5).x, 0.0);
  EXPECT_DOUBLE_EQ(path.at(2.0).x, 0.5);
  EXPECT_DOUBLE_EQ(path.at(2.0).theta_deg, 45.0);
  EXPECT_DOUBLE_EQ(path.at(3.2).x, 1.0);
  EXPECT_DOUBLE_EQ(path.at(3.5).x, 5.0);
  EXPECT_DOUBLE_EQ(path.at(99.0).y, 5.0);
  t.smooth = true;
  const TrajectoryPath smooth(t);
  EXPECT_DOUBLE_EQ(smooth.at(3.0).x, 1.0);  // still passes through the waypoints
}

TEST(Scenarios, EveryBuiltInValidatesAndMeetsItsBrief) {
  for (const auto& name : builtin_scenario_names()) {
    const Scenario s = load_scenario(name);
    EXPECT_EQ(s.name, name);
    EXPECT_GT(s.frames, 0);
    EXPECT_LE(s.frames, 500) << name;
  }
  const Scenario seq = *builtin_scenario("landmark_sequence");
  EXPECT_GE(seq.pairs.size(), 4U);
  EXPECT_GE(seq.room.x_max - seq.room.x_min, 15.0);
  EXPECT_LT(std::set<std::string>({seq.landmarks[0].color, seq.landmarks[1].color, seq.landmarks[2].color,
                                   seq.landmarks[3].color, seq.landmarks[4].color, seq.landmarks[5].color})
                .size(),
            6U);  // colours are reused across pairs
  const Scenario table2 = *builtin_scenario("paper_table2");
  ASSERT_EQ(table2.landmarks.size(), 2U);
  EXPECT_DOUBLE_EQ(table2.landmarks[1].shape.centre.x(), 2.65);
  EXPECT_DOUBLE_EQ(table2.landmarks[0].shape.centre.z(), 2.56);
  EXPECT_DOUBLE_EQ(table2.camera.lens_height_m, 0.87);
}

TEST(Scenarios, JsonRoundTripRendersTheSameBytes) {
  const Scenario original = *builtin_scenario("occlusion_chaff");
  const Scenario back = scenario_from_json(scenario_to_json(original), "roundtrip");
  EXPECT_EQ(scenario_to_json(back), scenario_to_json(original));
  SceneRenderer a(original, 5), b(back, 5);
  for (int i : {0, 40}) EXPECT_EQ(cv::norm(a.render(i).frame.uyvy, b.render(i).frame.uyvy, cv::NORM_INF), 0.0);
}

TEST(Scenarios, YamlFileWithBaseAndOverrides) {
  const std::string path = scratch_dir("scenario_yaml") + "/my.yaml";
  std::ofstream(path) << "base: paper_table2\nframes: 3\ncamera: {pal_pixels: true}\n"
                         "landmarks:\n  - {id: 7, color: green, x: 0.5, y: 0.2, z: 2.5, shape: square, size: 0.3}\n"
                         "realism: {noise_y_sigma: 2, occluders: [{z: 1.5, size: 0.2, from: [0, 0], to: [1, 0], t0: 0, t1: 1}]}\n";
  const Scenario s = load_scenario(path);
  EXPECT_EQ(s.frames, 3);
  EXPECT_NEAR(s.camera.aspect, 12.0 / 11.0, 1e-12);
  ASSERT_EQ(s.landmarks.size(), 1U);
  EXPECT_EQ(s.landmarks[0].shape.shape, Shape::Square);
  EXPECT_TRUE(s.pairs.empty());
  EXPECT_EQ(s.realism.occluders.size(), 1U);
  EXPECT_DOUBLE_EQ(s.realism.noise_y_sigma, 2.0);
  EXPECT_EQ(s.trajectory.waypoints.size(), 8U);  // from the base
}

TEST(Scenarios, BadFilesAreOneLineErrorsNamingTheField) {
  const std::string dir = scratch_dir("scenario_bad");
  auto expect_bad = [&](const std::string& text, std::initializer_list<std::string> parts) {
    const std::string path = dir + "/bad.yaml";
    std::ofstream(path) << text;
    expect_error_mentions<UserError>([&] { load_scenario(path); }, parts);
  };
  expect_bad("base: paper_table2\nfps: -1\n", {"fps"});
  expect_bad("base: paper_table2\nrealism: {nosie_y_sigma: 2}\n", {"realism", "unknown field 'nosie_y_sigma'"});
  expect_bad("base: paper_table2\nlandmarks: [{id: 1, color: mauve, x: 0, y: 0, z: 2.5}]\n", {"mauve"});
  expect_bad("base: paper_table2\nlandmarks: [{id: 1, color: red, x: 0, y: 0, z: 0.5}]\n", {"landmark 1", "above the lens"});
  expect_bad("base: paper_table2\ntrajectory: {waypoints: [{x: 40, y: 0}]}\n", {"outside the room"});
  expect_bad("base: nowhere\n", {"no built-in scenario 'nowhere'"});
  // integers: a float beyond int (a fuzz finding: nlohmann's cast was undefined), a fraction, a string
  expect_bad("base: paper_table2\nframes: 55555555555555555555555555555555555555555555555555555555555555555555552\n",
             {"frames", "not an integer in range"});
  expect_bad("base: paper_table2\nframes: 12.5\n", {"frames", "not an integer in range"});
  expect_bad("base: paper_table2\nframes: many\n", {"frames", "wrong type", "an integer is expected"});
  expect_bad("landmarks: [\n", {"bad.yaml", "not valid"});
  expect_error_mentions<UserError>([&] { load_scenario("no_such_scenario"); }, {"no_such_scenario", "paper_table2"});
}

TEST(Renderer, SameSeedSameBytesOtherSeedOtherNoise) {
  const Scenario s = *builtin_scenario("illumination");
  SceneRenderer a(s, 11), b(s, 11), c(s, 12);
  for (int i : {0, 1, 37}) {
    const cv::Mat fa = a.render(i).frame.uyvy, fb = b.render(i).frame.uyvy, fc = c.render(i).frame.uyvy;
    EXPECT_EQ(cv::norm(fa, fb, cv::NORM_INF), 0.0) << "frame " << i;
    EXPECT_GT(cv::norm(fa, fc, cv::NORM_L1), 0.0) << "frame " << i;
  }
}

TEST(Renderer, RenderedFoldersAreByteIdenticalForASeed) {
  const std::string dir = scratch_dir("render_twice");
  RenderOptions options;
  options.frames = 4;
  options.seed = 3;
  const Scenario s = *builtin_scenario("distractors");
  render_sequence(s, dir + "/a", options);
  render_sequence(s, dir + "/b", options);
  for (const char* file : {kFramesFile, kTruthPosesFile, kTruthLandmarksFile, kMetaFile})
    EXPECT_EQ(read_text_file(dir + "/a/" + file), read_text_file(dir + "/b/" + file)) << file;
}

TEST(Renderer, MetaJsonReRendersTheSameSequence) {
  const std::string dir = scratch_dir("render_from_meta");
  RenderOptions options;
  options.frames = 3;
  options.seed = 21;
  render_sequence(*builtin_scenario("illumination"), dir + "/first", options);
  RenderOptions again;  // frames and seed come from meta.json this time
  render_sequence(load_scenario(dir + "/first/meta.json"), dir + "/second", again);
  EXPECT_EQ(read_text_file(dir + "/first/frames.uyvy"), read_text_file(dir + "/second/frames.uyvy"));
  EXPECT_EQ(read_sequence_meta(dir + "/second").seed, 21U);
}

TEST(Renderer, TruthCentreIsTheCameraProjectionOfTheLandmark) {
  // At the Table 2 pose P5 (1.33, -0.23, 6 deg), landmark A's centre relative to the lens, turned
  // into the vehicle frame by hand, projected with the equidistant model r = k * omega.
  const Scenario s = *builtin_scenario("paper_table2");
  SceneRenderer renderer(s, 1);
  const RenderedFrame f = renderer.render(20);  // pose 5 of 8 (5 frames each)
  EXPECT_DOUBLE_EQ(f.pose.x, 1.33);
  const double th = 6.0 * M_PI / 180.0, dx = 0.0 - 1.33, dy = 0.0 + 0.23;
  const double fx = std::cos(th) * dx + std::sin(th) * dy, fy = -std::sin(th) * dx + std::cos(th) * dy;
  const double omega = std::atan2(std::hypot(fx, fy), 2.56 - 0.87);
  const double r = 3.2 * omega * 180.0 / M_PI;
  const double u = 359.5 - r * fy / std::hypot(fx, fy), v = 287.5 - r * fx / std::hypot(fx, fy);
  ASSERT_FALSE(f.landmarks.empty());
  EXPECT_EQ(f.landmarks[0].id, 1);
  EXPECT_NEAR(f.landmarks[0].u, u, 1e-9);
  EXPECT_NEAR(f.landmarks[0].v, v, 1e-9);
  // Its image area matches the disc's solid angle to first order: pi r^2 / (range^2 / cos omega) px^2 per sr.
  const double k_rad = 3.2 * 180.0 / M_PI, range = std::hypot(std::hypot(fx, fy), 2.56 - 0.87);
  const double solid_angle = M_PI * 0.125 * 0.125 * std::cos(omega) / (range * range);
  const double px_per_sr = k_rad * k_rad * omega / std::sin(omega);  // equidistant: dA = k^2 omega / sin(omega) dOmega
  EXPECT_NEAR(f.landmarks[0].area_px, solid_angle * px_per_sr, 0.02 * solid_angle * px_per_sr);
}

TEST(Renderer, FastMotionMovesLandmarksAtLeast20PxPerFrame) {
  const Scenario s = *builtin_scenario("fast_motion");
  SceneRenderer renderer(s, s.seed);
  std::map<int, std::pair<double, double>> last;
  double fastest = 0.0;
  int fast_steps = 0;
  for (int i = 0; i < s.frames; ++i) {
    const RenderedFrame f = renderer.render(i);
    for (const auto& l : f.landmarks) {
      const auto it = last.find(l.id);
      if (it != last.end()) {
        const double step = std::hypot(l.u - it->second.first, l.v - it->second.second);
        fastest = std::max(fastest, step);
        fast_steps += step >= 20.0;
      }
      last[l.id] = {l.u, l.v};
    }
  }
  EXPECT_GE(fastest, 20.0);
  EXPECT_GE(fast_steps, 20);  // not a single jerk: a sustained fast stretch
  std::printf("[ speed    ] fast_motion: fastest landmark %.1f px/frame, %d landmark-steps >= 20 px\n", fastest, fast_steps);
}

TEST(Renderer, ChaffHidesEachLandmarkAndLeavesItAgain) {
  const Scenario s = *builtin_scenario("occlusion_chaff");
  SceneRenderer renderer(s, s.seed);
  std::map<int, std::vector<int>> visible;  // per landmark, visibility over the frames
  std::map<int, double> most_hidden;
  for (int i = 0; i < s.frames; i += 4) {
    for (const auto& l : renderer.render(i).landmarks) {
      visible[l.id].push_back(l.visible);
      most_hidden[l.id] = std::max(most_hidden[l.id], l.occluded_frac);
      if (!l.in_view) ADD_FAILURE() << "landmark " << l.id << " out of view in frame " << i;
    }
  }
  for (const int id : {1, 2}) {
    const auto& v = visible[id];
    ASSERT_FALSE(v.empty());
    EXPECT_TRUE(v.front()) << id;
    EXPECT_TRUE(v.back()) << id;  // left again
    EXPECT_NE(std::find(v.begin(), v.end(), 0), v.end()) << id;
    EXPECT_GT(most_hidden[id], 0.99) << id;  // fully covered at some point
  }
}

}  // namespace
}  // namespace omninav::render
