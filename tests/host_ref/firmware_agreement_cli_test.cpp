// The firmware is the navigator (issues 10, 13): `omninav run --engine firmware` against `--engine
// fixed` and the float reference frame by frame, through the CLI, at the default options (--window
// auto: windows fitted to each blob and refitted, the colour-class tests, the chroma delay) on a
// rendered clip of every built-in scenario. Firmware and fixed engine run the same algorithm on the
// same kernels (firmware/app/ in C, the reference in C++), and with --window auto a valid track's
// centre is its colour-class members' mean-shifted centroid, which the three engines compute
// alike: measured over the full scenarios, the firmware's poses differ from both only by the UART
// frame's quantisation (round to 1 mm per axis: <= 0.071 cm; to 0.01 deg: <= 0.005 deg), with the
// same fixes - size_sweep too, whose 0.4 m disc outgrows the firmware FMEPF's largest window (63 px,
// fw_fmepf.h; the fixed engine falls back to float kernels there). The margins are that bound plus
// a little (the issue asks 1 cm / 0.2 deg, fix ratios within 1 pp); any divergence of the
// algorithm (a track elsewhere, a fix lost or gained) breaks them. reports/firmware.md has the
// full-length figures. The poses' standard deviations are held to their UART quantisation too (1 mm,
// 0.01 deg): a fix from other landmarks than the reference's has another covariance.
// track_ring_32 (issue 12): 32 landmarks in view, more than one fix takes (TUNING_MAX_FIX_LANDMARKS),
// so the engines agree only if they pick the same ones; before the reference applied the firmware's
// rule it used all 32: measured 0.103 cm, 0.016 deg and 1.5 mm in sigma x apart (all 32: 2.5 mm;
// the firmware's 16: 4 mm after the UART's rounding).
#include "tests/host_ref/cli_runner.hpp"
#include "tuning/omninav_tuning.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace omninav {
namespace {

namespace fs = std::filesystem;
using test::run_omninav;

struct PoseRow {
  double x, y, theta_deg, sx, sy, stheta_deg;
  int landmarks;  // ids in the landmarks field (0 when the file leaves it empty: the firmware's)
};

// poses.csv -> frame -> pose (nullopt: no fix).
std::map<int, std::optional<PoseRow>> read_poses(const std::string& path) {
  std::map<int, std::optional<PoseRow>> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string field[10];
    for (auto& f : field) std::getline(s, f, ',');
    const int frame = std::stoi(field[0]);
    const int landmarks = field[8].empty() ? 0 : 1 + static_cast<int>(std::count(field[8].begin(), field[8].end(), ';'));
    if (field[9] == "ok")
      rows[frame] = PoseRow{std::stod(field[2]), std::stod(field[3]), std::stod(field[4]), std::stod(field[5]),
                            std::stod(field[6]),  std::stod(field[7]), landmarks};
    else rows[frame] = std::nullopt;
  }
  return rows;
}

struct Agreement {
  int frames = 0, both = 0, reference_fixes = 0, firmware_fixes = 0;
  double max_pos_cm = 0.0, max_heading_deg = 0.0, max_sigma_mm = 0.0, max_sigma_heading_deg = 0.0;
};

// Room for the UART frame's rounding of the standard deviations (to 1 mm and 0.01 deg) plus a little.
constexpr double kMaxSigmaMm = 0.6, kMaxSigmaHeadingDeg = 0.006;

Agreement compare(const std::string& fixed_dir, const std::string& firmware_dir) {
  const auto a = read_poses(fixed_dir + "/poses.csv"), b = read_poses(firmware_dir + "/poses.csv");
  Agreement g;
  for (const auto& [frame, pa] : a) {
    ++g.frames;
    const auto it = b.find(frame);
    const bool fb = it != b.end() && it->second.has_value();
    g.reference_fixes += pa.has_value();
    g.firmware_fixes += fb;
    if (!pa || !fb) continue;
    ++g.both;
    g.max_pos_cm = std::max(g.max_pos_cm, 100.0 * std::hypot(pa->x - it->second->x, pa->y - it->second->y));
    g.max_heading_deg = std::max(g.max_heading_deg, std::abs(std::remainder(pa->theta_deg - it->second->theta_deg, 360.0)));
    g.max_sigma_mm = std::max({g.max_sigma_mm, 1000.0 * std::abs(pa->sx - it->second->sx), 1000.0 * std::abs(pa->sy - it->second->sy)});
    g.max_sigma_heading_deg = std::max(g.max_sigma_heading_deg, std::abs(pa->stheta_deg - it->second->stheta_deg));
  }
  return g;
}

struct Clip {
  const char* scenario;
  int frames;
  double max_pos_cm, max_heading_deg;  // against fixed and float: room for the UART quantisation
  int max_fix_difference;
};

// Renders the clip and runs the three engines on it at the default options; checks the firmware's
// poses against the fixed and float engines' within the clip's bounds. Returns the scratch folder.
fs::path expect_agreement(const Clip& c) {
  const fs::path root = fs::temp_directory_path() / ("omninav_fw_agree_" + std::string(c.scenario) + "_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string clip = (root / "clip").string();
  EXPECT_EQ(run_omninav("render --scenario " + std::string(c.scenario) + " --frames " + std::to_string(c.frames) +
                            " --out " + clip,
                        root.string())
                .status,
            0);
  for (const char* engine : {"float", "fixed", "firmware"})  // default options: no --window
    EXPECT_EQ(run_omninav("run --input " + clip + " --out " + (root / engine).string() + " --engine " + engine +
                              " --no-progress",
                          root.string())
                  .status,
              0)
        << engine;
  const Agreement g = compare((root / "fixed").string(), (root / "firmware").string());
  const Agreement f = compare((root / "float").string(), (root / "firmware").string());
  std::printf("%s, %d frames: fixes float %d fixed %d firmware %d; firmware vs fixed max |d pos| %.3f cm, "
              "|d heading| %.3f deg, |d sigma| %.2f mm, %.4f deg; vs float %.3f cm, %.3f deg, %.2f mm, %.4f deg\n",
              c.scenario, g.frames, f.reference_fixes, g.reference_fixes, g.firmware_fixes, g.max_pos_cm, g.max_heading_deg,
              g.max_sigma_mm, g.max_sigma_heading_deg, f.max_pos_cm, f.max_heading_deg, f.max_sigma_mm,
              f.max_sigma_heading_deg);
  EXPECT_EQ(g.frames, c.frames);
  EXPECT_GT(g.both, c.frames / 2);
  EXPECT_LE(std::abs(g.reference_fixes - g.firmware_fixes), c.max_fix_difference);
  EXPECT_LE(g.max_pos_cm, c.max_pos_cm);
  EXPECT_LE(g.max_heading_deg, c.max_heading_deg);
  EXPECT_LE(std::abs(f.reference_fixes - f.firmware_fixes), c.max_fix_difference);
  EXPECT_LE(f.max_pos_cm, c.max_pos_cm);
  EXPECT_LE(f.max_heading_deg, c.max_heading_deg);
  for (const Agreement* a : {&g, &f}) {
    EXPECT_LE(a->max_sigma_mm, kMaxSigmaMm);
    EXPECT_LE(a->max_sigma_heading_deg, kMaxSigmaHeadingDeg);
  }
  return root;
}

class FirmwareAgreesWithHostEngines : public ::testing::TestWithParam<Clip> {};

TEST_P(FirmwareAgreesWithHostEngines, FrameByFrame) { fs::remove_all(expect_agreement(GetParam())); }

INSTANTIATE_TEST_SUITE_P(Scenarios, FirmwareAgreesWithHostEngines,
                         ::testing::Values(Clip{"paper_path", 40, 0.08, 0.006, 0}, Clip{"paper_table2", 40, 0.08, 0.006, 0},
                                           Clip{"fast_motion", 40, 0.08, 0.006, 0},
                                           Clip{"occlusion_chaff", 60, 0.08, 0.006, 0},
                                           Clip{"illumination", 40, 0.08, 0.006, 0}, Clip{"distractors", 40, 0.08, 0.006, 0},
                                           Clip{"landmark_sequence", 60, 0.08, 0.006, 0},
                                           Clip{"pal_turn_in_place", 40, 0.08, 0.006, 0},
                                           Clip{"pal_drive", 40, 0.08, 0.006, 0}, Clip{"size_sweep", 80, 0.08, 0.006, 0},
                                           Clip{"calibration_drive", 40, 0.08, 0.006, 0}),
                         [](const ::testing::TestParamInfo<Clip>& info) { return std::string(info.param.scenario); });

// Frames of a tracks.csv with more than `n` landmarks tracked (status ok).
int frames_tracking_more_than(const std::string& path, int n) {
  std::map<int, int> tracked;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header frame,id,u,v,score,status
  while (std::getline(in, line)) {
    const auto comma = line.rfind(',');
    if (line.substr(comma + 1) == "ok") ++tracked[std::stoi(line.substr(0, line.find(',')))];
  }
  return static_cast<int>(std::count_if(tracked.begin(), tracked.end(), [&](const auto& t) { return t.second > n; }));
}

// More landmarks in view than one fix takes (issue 12): the firmware picks TUNING_MAX_FIX_LANDMARKS
// spread over them, and so must the reference, or the fixes differ (in position, heading and
// covariance) although every track agrees.
TEST(FirmwareAgreesWithHostEnginesBeyondOneFix, TrackRing32) {
  const Clip c{"track_ring_32", 40, 0.08, 0.006, 0};
  const fs::path root = expect_agreement(c);
  // Not vacuous: most frames track more than one fix takes, and the reference's fixes take no more.
  EXPECT_GT(frames_tracking_more_than((root / "float" / "tracks.csv").string(), TUNING_MAX_FIX_LANDMARKS), c.frames / 2);
  int fixes = 0, widest = 0;
  for (const auto& [frame, pose] : read_poses((root / "float" / "poses.csv").string()))
    if (pose) ++fixes, widest = std::max(widest, pose->landmarks);
  EXPECT_GT(fixes, c.frames / 2);
  EXPECT_EQ(widest, TUNING_MAX_FIX_LANDMARKS);
  fs::remove_all(root);
}

}  // namespace
}  // namespace omninav
