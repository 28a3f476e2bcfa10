// `omninav track` on real footage: vtest.avi from Debian's opencv-doc (installed by ./dev setup), the
// pedestrian in the red jacket from frame 540 against the truth annotated by hand
// (tests/host_ref/real_footage/vtest_red_jacket.csv): she walks out at the left edge after frame
// 577 and comes back at 605. FMEPF (the default) must follow her out, report every frame she is gone
// `lost`, and be on her again - never `ok` on someone else - once she is back.
#include "host_ref/eval/csv_table.hpp"
#include "tests/host_ref/cli_runner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace omninav {
namespace {

namespace fs = std::filesystem;

const char* const kVideo = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";

fs::path root() { return fs::temp_directory_path() / ("omninav_track_real_footage_" + std::to_string(getpid())); }

// The truth file's key rows interpolated (scripts/reports/real_footage.py reads it the same way):
// frame -> centre, or nullopt while she is gone.
std::map<int, std::optional<std::pair<double, double>>> load_truth(const std::string& path) {
  struct Key {
    int frame;
    double cx, cy;
    bool visible;
  };
  std::vector<Key> keys;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("frame,", 0) == 0) continue;
    std::stringstream row(line);
    std::string f, x, y, state;
    std::getline(row, f, ',');
    std::getline(row, x, ',');
    std::getline(row, y, ',');
    std::getline(row, state, ',');
    const bool visible = state == "visible";
    keys.push_back({std::stoi(f), visible ? std::stod(x) : 0.0, visible ? std::stod(y) : 0.0, visible});
  }
  std::map<int, std::optional<std::pair<double, double>>> truth;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const Key& a = keys[k];
    const Key* b = k + 1 < keys.size() ? &keys[k + 1] : nullptr;
    if (!a.visible) {
      for (int f = a.frame; f < (b ? b->frame : a.frame + 1); ++f) truth[f] = std::nullopt;
      continue;
    }
    truth[a.frame] = std::make_pair(a.cx, a.cy);
    for (int f = a.frame + 1; b && b->visible && f < b->frame; ++f) {
      const double t = double(f - a.frame) / (b->frame - a.frame);
      truth[f] = std::make_pair(a.cx + t * (b->cx - a.cx), a.cy + t * (b->cy - a.cy));
    }
  }
  return truth;
}

TEST(TrackRealFootage, FmepfReportsLostWhileTheTargetIsGoneAndIsOnItWhenOk) {
  ASSERT_TRUE(fs::exists(kVideo)) << kVideo << " is missing: ./dev setup installs Debian's opencv-doc";
  fs::remove_all(root());
  fs::create_directories(root());
  const auto truth = load_truth(std::string(OMNINAV_SOURCE_DIR) + "/tests/host_ref/real_footage/vtest_red_jacket.csv");
  ASSERT_TRUE(truth.count(540) && truth.at(540));
  // a 30 x 36 box centred on her jacket in frame 540 (truth 170,191). Whether FMEPF takes her again
  // at 605 depends on the random stream (her re-entry at the edge against the cloud left where she
  // went out): measured on seeds 1-8, 6 take her back (not 1 and 3; with the former Box-Muller
  // reseed draws 5, not 2, 3 and 7), so every seed must follow her out, never be `ok` while she is
  // gone or on someone else, and most must be on her once she is back.
  constexpr int kSeeds = 8;
  int seeds_back = 0;
  std::string out;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    out = (root() / ("track" + std::to_string(seed))).string();
    const auto r = test::run_omninav(std::string("track --input ") + kVideo +
                                         " --start-frame 540 --init 155,173,30,36 --seed " + std::to_string(seed) +
                                         " --out " + out,
                                     root().string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto csv = eval::CsvTable::load(out + "/track.csv");
    int ok_leaving = 0, ok_gone = 0, ok_back = 0;
    for (std::size_t k = 0; k < csv.rows(); ++k) {
      const int frame = static_cast<int>(csv.number(k, "frame"));
      if (frame > 656) break;
      if (csv.text(k, "status") != "ok") continue;
      const auto t = truth.at(frame);
      if (!t) {
        ++ok_gone;
        continue;
      }
      const double cx = csv.number(k, "x") + (csv.number(k, "w") - 1) / 2, cy = csv.number(k, "y") + (csv.number(k, "h") - 1) / 2;
      // Measured: at most 5.1 px while she leaves, 6.4 px once back; someone else is >= 15 px away.
      EXPECT_LT(std::hypot(cx - t->first, cy - t->second), 10.0) << "seed " << seed << " frame " << frame;
      (frame < 600 ? ok_leaving : ok_back) += 1;
    }
    EXPECT_GE(ok_leaving, 33) << "seed " << seed << ": of 37 frames 541-577 (measured 37 on every seed)";
    EXPECT_EQ(ok_gone, 0) << "seed " << seed << ": frames 578-604, she is out of the frame";
    if (ok_back >= 40) ++seeds_back;  // of 52 frames 605-656 (measured 50 when back, 1 when not)
  }
  EXPECT_GE(seeds_back, 5) << "of " << kSeeds << " seeds on her again after 605 (measured 6)";
  std::ifstream summary(out + "/summary.json");
  const auto s = nlohmann::json::parse(summary);
  EXPECT_GT(s.at("target_only_share").get<double>(), 0.3);  // her red is her own (measured 0.6 at 430)
  fs::remove_all(root());
}

// Megamind's purple dress under the film's dim warm light: its chroma is in the near-neutral bins its
// surround fills too, and summary.json says so (measured 0.0), so the user knows `ok` cannot be trusted.
TEST(TrackRealFootage, SummarySaysWhenTheTargetHasNoColourOfItsOwn) {
  const std::string video = "/usr/share/doc/opencv-doc/examples/data/Megamind.avi";
  ASSERT_TRUE(fs::exists(video)) << video << " is missing: ./dev setup installs Debian's opencv-doc";
  fs::remove_all(root());
  fs::create_directories(root());
  const std::string out = (root() / "dress").string();
  const auto r = test::run_omninav("track --input " + video + " --start-frame 4 --init 242,427,120,100 --out " + out,
                                   root().string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream summary(out + "/summary.json");
  EXPECT_LT(nlohmann::json::parse(summary).at("target_only_share").get<double>(), 0.05);
  fs::remove_all(root());
}

}  // namespace
}  // namespace omninav
