// Tracking results unchanged by the kernels' intrinsic forms: the navigator on the fixed engine
// (--engine fixed, FMEPF, 100 particles) gives the same tracks and poses, to the last bit, with
// the intrinsic kernels (what `omninav run --engine fixed` uses; resample_q31.c is the counting
// walk) as with the natural-C kernels (the specifications, unchanged), on the first frames of
// every built-in scenario. Each scenario must also track something, so the comparison is not of
// two empty runs.
#include <gtest/gtest.h>

#include "host_ref/fixed_engine/fixed_fmepf_kernels.hpp"
#include "host_ref/navigator/navigator.hpp"
#include "host_ref/render/builtin_scenarios.hpp"
#include "host_ref/render/scene_renderer.hpp"

#include <string>
#include <vector>

namespace omninav {
namespace {

constexpr int kFrames = 20;

struct Step {
  std::vector<LandmarkTrack::Status> status;
  std::vector<double> centre;  // u, v per track
  bool fix = false;
  double x = 0.0, y = 0.0, theta = 0.0;
};

std::vector<Step> run(const render::Scenario& scenario, const std::vector<Frame>& frames, FixedKernelForm form) {
  const EquidistantFisheye camera(scenario.camera);
  const LandmarkMap map = scenario.map();
  NavigatorConfig config;
  config.tracking.tracker_kind = "fmepf";
  config.tracking.tracker.particles = 100;
  config.tracking.tracker.kernels = fixed_fmepf_kernels_factory(form);
  Navigator navigator(camera, map, config);
  std::vector<Step> out;
  for (const Frame& frame : frames) {
    const NavigatorStep step = navigator.step(frame);
    Step s;
    for (const LandmarkTrack& t : step.tracks) {
      s.status.push_back(t.status);
      s.centre.push_back(t.center.x());
      s.centre.push_back(t.center.y());
    }
    s.fix = step.fix.ok;
    s.x = step.fix.pose.x;
    s.y = step.fix.pose.y;
    s.theta = step.fix.pose.theta_rad;
    out.push_back(s);
  }
  return out;
}

TEST(FixedEngineForms, IntrinsicAndNaturalKernelsTrackIdenticallyOnEveryBuiltInScenario) {
  for (const std::string& name : render::builtin_scenario_names()) {
    SCOPED_TRACE(name);
    const render::Scenario scenario = *render::builtin_scenario(name);
    render::SceneRenderer renderer(scenario, scenario.seed);
    std::vector<Frame> frames;
    for (int i = 0; i < kFrames; ++i) frames.push_back(renderer.render(i).frame);
    const std::vector<Step> intrinsic = run(scenario, frames, FixedKernelForm::kIntrinsic);
    const std::vector<Step> natural = run(scenario, frames, FixedKernelForm::kNatural);
    ASSERT_EQ(intrinsic.size(), natural.size());
    int tracked = 0;
    for (size_t f = 0; f < intrinsic.size(); ++f) {
      SCOPED_TRACE("frame " + std::to_string(f));
      EXPECT_EQ(intrinsic[f].status, natural[f].status);
      EXPECT_EQ(intrinsic[f].centre, natural[f].centre);  // exact: bit-identical kernels
      EXPECT_EQ(intrinsic[f].fix, natural[f].fix);
      EXPECT_EQ(intrinsic[f].x, natural[f].x);
      EXPECT_EQ(intrinsic[f].y, natural[f].y);
      EXPECT_EQ(intrinsic[f].theta, natural[f].theta);
      for (LandmarkTrack::Status st : intrinsic[f].status) tracked += st == LandmarkTrack::tracking ? 1 : 0;
    }
    EXPECT_GE(tracked, kFrames / 2) << "hardly anything tracked: the comparison would be vacuous";
  }
}

}  // namespace
}  // namespace omninav
