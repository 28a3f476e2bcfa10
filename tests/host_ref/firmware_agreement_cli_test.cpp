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
// full-length figures.
#include "tests/host_ref/cli_runner.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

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
  double x, y, theta_deg;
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
    if (field[9] == "ok") rows[frame] = PoseRow{std::stod(field[2]), std::stod(field[3]), std::stod(field[4])};
    else rows[frame] = std::nullopt;
  }
  return rows;
}

struct Agreement {
  int frames = 0, both = 0, reference_fixes = 0, firmware_fixes = 0;
  double max_pos_cm = 0.0, max_heading_deg = 0.0;
};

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
  }
  return g;
}

struct Clip {
  const char* scenario;
  int frames;
  double max_pos_cm, max_heading_deg;  // against fixed and float: room for the UART quantisation
  int max_fix_difference;
};

class FirmwareAgreesWithHostEngines : public ::testing::TestWithParam<Clip> {};

TEST_P(FirmwareAgreesWithHostEngines, FrameByFrame) {
  const Clip c = GetParam();
  const fs::path root = fs::temp_directory_path() / ("omninav_fw_agree_" + std::string(c.scenario) + "_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string clip = (root / "clip").string();
  ASSERT_EQ(run_omninav("render --scenario " + std::string(c.scenario) + " --frames " + std::to_string(c.frames) +
                            " --out " + clip,
                        root.string())
                .status,
            0);
  for (const char* engine : {"float", "fixed", "firmware"})  // default options: no --window
    ASSERT_EQ(run_omninav("run --input " + clip + " --out " + (root / engine).string() + " --engine " + engine +
                              " --no-progress",
                          root.string())
                  .status,
              0)
        << engine;
  const Agreement g = compare((root / "fixed").string(), (root / "firmware").string());
  const Agreement f = compare((root / "float").string(), (root / "firmware").string());
  std::printf("%s, %d frames: fixes float %d fixed %d firmware %d; firmware vs fixed max |d pos| %.3f cm, "
              "|d heading| %.3f deg; vs float %.3f cm, %.3f deg\n",
              c.scenario, g.frames, f.reference_fixes, g.reference_fixes, g.firmware_fixes, g.max_pos_cm, g.max_heading_deg,
              f.max_pos_cm, f.max_heading_deg);
  EXPECT_EQ(g.frames, c.frames);
  EXPECT_GT(g.both, c.frames / 2);
  EXPECT_LE(std::abs(g.reference_fixes - g.firmware_fixes), c.max_fix_difference);
  EXPECT_LE(g.max_pos_cm, c.max_pos_cm);
  EXPECT_LE(g.max_heading_deg, c.max_heading_deg);
  EXPECT_LE(std::abs(f.reference_fixes - f.firmware_fixes), c.max_fix_difference);
  EXPECT_LE(f.max_pos_cm, c.max_pos_cm);
  EXPECT_LE(f.max_heading_deg, c.max_heading_deg);
  fs::remove_all(root);
}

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

}  // namespace
}  // namespace omninav
