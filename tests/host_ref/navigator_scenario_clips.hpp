// Short rendered clips of the built-in scenarios for the navigator tests, one folder per process
// (ctest runs every test in its own process, several at once), removed by the caller's fixture.
#pragma once

#include "host_ref/eval/eval_json.hpp"
#include "host_ref/eval/run_files.hpp"
#include "host_ref/navigator/navigator_run.hpp"
#include "host_ref/render/builtin_scenarios.hpp"
#include "host_ref/render/render_sequence.hpp"

#include <unistd.h>

#include <filesystem>
#include <string>

namespace omninav::test {

struct ClipRun {
  std::string clip, run;
  nlohmann::json summary;
  eval::TrackingEvaluation tracking;
  eval::PoseMetrics pose;
};

inline std::filesystem::path clip_root(const std::string& test_name) {
  return std::filesystem::temp_directory_path() / (test_name + "_" + std::to_string(getpid()));
}

// Runs the navigator (FMEPF-100, seed 1, default options: --window auto; auto_window false:
// --window 16) with `engine` (float, fixed or firmware) on a rendered clip; the run goes beside it.
inline ClipRun run_on_clip(const std::string& clip, bool auto_window = true, const std::string& engine = "float") {
  ClipRun r;
  r.clip = clip;
  r.run = clip + "_run" + (engine == "float" ? "" : "_" + engine);
  RunOptions run;
  run.input = r.clip;
  run.out_dir = r.run;
  run.progress = false;
  run.force = true;
  run.auto_window = auto_window;
  run.engine = engine;
  r.summary = run_navigator(run);
  r.tracking = eval::evaluate_tracking(eval::load_truth_landmarks(r.clip), eval::load_tracks_csv(r.run + "/tracks.csv"));
  r.pose = eval::evaluate_poses(eval::load_truth_poses(r.clip), eval::load_poses_csv(r.run + "/poses.csv"));
  return r;
}

// Renders `frames` frames of `scenario` and runs the float navigator on them (run_on_clip).
inline ClipRun render_and_run(const std::filesystem::path& root, const std::string& scenario, int frames,
                              bool auto_window = true) {
  const std::string clip = (root / scenario).string();
  render::RenderOptions options;
  options.frames = frames;
  options.force = true;
  render::render_sequence(*render::builtin_scenario(scenario), clip, options);
  return run_on_clip(clip, auto_window);
}

}  // namespace omninav::test
