// `omninav budget --input`: the firmware in the DM6437 model over a rendered clip, end to end
// through the CLI, beside `omninav run --engine firmware` (the firmware's host build) on the same
// frames and seed; `omninav budget --sweep` at small track counts - and how the command fails.
#include "tests/host_ref/cli_runner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace omninav {
namespace {

namespace fs = std::filesystem;
using test::run_omninav;
using test::slurp;

class BudgetCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs the tests of this suite in parallel processes.
    scratch_ = (fs::temp_directory_path() / ("omninav_budget_cli_test_" + std::to_string(getpid()))).string();
    fs::remove_all(scratch_);
    fs::create_directories(scratch_);
    const auto r = run_omninav("render --scenario paper_path --frames 12 --out " + scratch_ + "/clip", scratch_);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static std::string scratch_;
};
std::string BudgetCli::scratch_;

TEST_F(BudgetCli, TheModelsUartBytesAreTheHostBuildsAndEveryFrameIsBudgeted) {
  const std::string clip = scratch_ + "/clip";
  auto host = run_omninav("run --engine firmware --no-progress --input " + clip + " --out " + scratch_ + "/host --force",
                          scratch_);
  ASSERT_EQ(host.status, 0) << host.err;
  auto model = run_omninav("budget --input " + clip + " --out " + scratch_ + "/model --force", scratch_);
  ASSERT_EQ(model.status, 0) << model.err;
  // SystemC says nothing of its own without --verbose; the command prints one summary line.
  EXPECT_EQ(test::line_count(model.out), 1) << model.out;
  EXPECT_EQ(model.out.find("Info:"), std::string::npos) << model.out;
  const std::string host_uart = slurp(scratch_ + "/host/uart.bin"), model_uart = slurp(scratch_ + "/model/uart.bin");
  ASSERT_EQ(host_uart.size(), 12u * 32u);
  EXPECT_EQ(model_uart, host_uart);

  std::ifstream in(scratch_ + "/model/budget.json");
  const nlohmann::json b = nlohmann::json::parse(in);
  ASSERT_EQ(b["frames"].size(), 12u);
  EXPECT_EQ(b["frames_dropped"], 0);
  EXPECT_TRUE(b["model_flags"].empty()) << b["model_flags"].dump();
  unsigned tracking = 0;
  for (const auto& f : b["frames"]) {
    EXPECT_FALSE(f["dropped"].get<bool>());
    EXPECT_FALSE(f["torn"].get<bool>());
    const std::string work = f["work"];
    EXPECT_TRUE(work == "tracking" || work == "recognition" || work == "handover" || work == "lost") << work;
    tracking += work == "tracking";
    // The pose leaves after the frame's work: at least the kernels' time, well inside a frame.
    const double latency = f["latency_ms"], kernel_ms = f["kernel_cycles_total"].get<double>() / 594e3;
    EXPECT_GT(latency, kernel_ms);
    EXPECT_LT(latency, 40.0);
  }
  // The clip starts by finding its first pair, then tracks.
  const std::string first = b["frames"][0]["work"];
  EXPECT_TRUE(first == "recognition" || first == "handover") << first;
  EXPECT_GE(tracking, 8u);
  // Steady tracking: two landmarks, every kernel charged per call.
  const auto& steady = b["frames"][11];
  EXPECT_EQ(steady["kernel_calls"]["roi_match"], 2);
  EXPECT_EQ(steady["kernel_calls"]["propagate_cv"], 2);
  EXPECT_EQ(steady["kernel_calls"]["resample_q31"], 2);
  // The pose's second FIFO load goes once the FIFO has drained, without the core spinning on LSR
  // (it spun ~1330 us per frame before): no UART wait in the frame.
  EXPECT_FALSE(steady["stalls_us"].contains("poll_uart")) << steady["stalls_us"].dump();
  EXPECT_EQ(b["worst_frame"]["frame"], 0);
  // the first recognition: its kernels (class map, count table) and the EDMA of the frame's rows
  EXPECT_NE(b["worst_frame"]["work"], "tracking");
  const std::string why = b["worst_frame"]["why"].get<std::string>();
  EXPECT_TRUE(why.find("box_counts_rows") != std::string::npos || why.find("class_map_uyvy") != std::string::npos ||
              why.find("recognition") != std::string::npos)
      << why;
  // The firmware's double code is charged call by call (no FPU on the C64x+).
  EXPECT_GT(b["libm_calls"]["sin"].get<int>(), 0);
  EXPECT_TRUE(fs::exists(scratch_ + "/model/trace.json"));
  EXPECT_FALSE(fs::exists(scratch_ + "/model/.budget_scratch"));
  fs::remove_all(scratch_);
}

TEST_F(BudgetCli, RefusesWhatItCannotDoInOneLine) {
  const std::string clip = scratch_ + "/clip";
  for (const std::string& args :
       {"budget --input " + scratch_ + "/nothing_here --out " + scratch_ + "/x",
        "budget --input " + clip + " --tracks 4 --out " + scratch_ + "/x",
        "budget --input " + clip + " --particles 500 --out " + scratch_ + "/x",
        "budget --camera " + clip + "/camera.yaml --out " + scratch_ + "/x"}) {
    const auto r = run_omninav(args, scratch_);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(test::line_count(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("omninav: error: ", 0), 0u) << r.err;
  }
  // Nothing a user wrote is overwritten without --force.
  fs::create_directories(scratch_ + "/kept");
  { std::ofstream(scratch_ + "/kept/budget.json") << "mine\n"; }
  const auto r = run_omninav("budget --input " + clip + " --out " + scratch_ + "/kept", scratch_);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(slurp(scratch_ + "/kept/budget.json"), "mine\n");
  fs::remove_all(scratch_);
}

// The sweep: the firmware in the loop on ring scenes with 2 and 3 landmarks in view, short.
TEST_F(BudgetCli, SweepFitsWhatTheFirmwareCostsPerTrack) {
  const std::string out = scratch_ + "/sweep";
  const auto r = run_omninav("budget --sweep --tracks 2,3 --frames 8 --out " + out, scratch_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::line_count(r.out), 1) << r.out;
  std::ifstream in(out + "/budget.json");
  const nlohmann::json b = nlohmann::json::parse(in);
  ASSERT_EQ(b["points"].size(), 2u);
  for (const auto& p : b["points"]) {
    // After the first frame's recognition every landmark of the ring is tracked.
    EXPECT_GE(p["steady_frames"].get<unsigned>(), 5u) << p.dump();
    EXPECT_EQ(p["frames_dropped"], 0) << p.dump();
    EXPECT_EQ(p["particles"], 100);
  }
  // Measured (seed 1, 100 particles): 2 tracks 339 k cycles (0.57 ms at 594 MHz), 3 tracks 493 k a
  // steady frame: a third track costs one tracker's frame more (153 k), and the fit says so.
  const double two = b["points"][0]["steady_cycles_p50"], three = b["points"][1]["steady_cycles_p50"];
  EXPECT_GT(three - two, 80e3);
  EXPECT_LT(three - two, 200e3);
  const nlohmann::json& fit = b["fit"];
  EXPECT_TRUE(fit["per_track_particle_cycles"].is_null());  // one particle count
  EXPECT_GT(fit["per_track_cycles_at_100_particles"].get<double>(), 80e3);
  EXPECT_LT(fit["per_track_cycles_at_100_particles"].get<double>(), 200e3);
  // 40 ms at 594 MHz hold well over the firmware's 8 trackers, far fewer than 1000.
  EXPECT_EQ(b["frame_cycles_at_25fps"], 23760000);
  EXPECT_GT(b["tracks_at_25fps_100_particles"].get<int>(), 8);
  EXPECT_LT(b["tracks_at_25fps_100_particles"].get<int>(), 1000);
  EXPECT_TRUE(b["tracks_256_100_particles"]["estimate"].get<bool>());
  if (b["l2"].contains("tracker_bytes_per_track")) {  // a build with the C64x+ toolchain
    EXPECT_GE(b["l2"]["tracks_fit_estimate"].get<unsigned>(), 8u);  // the 8 built fit
    EXPECT_LE(b["l2"]["l2_used_bytes"].get<unsigned>(), 131072u);
  }
  EXPECT_FALSE(fs::exists(out + "/.sweep_scratch"));
  fs::remove_all(scratch_);
}

TEST_F(BudgetCli, SweepRefusesBadCountsInOneLine) {
  for (const std::string& args :
       {std::string("budget --sweep --tracks 1,2"), std::string("budget --sweep --tracks 2,9"),
        std::string("budget --sweep --tracks 4"), std::string("budget --sweep --tracks 2,x"),
        std::string("budget --sweep --sweep-particles 200"), std::string("budget --sweep --frames 3"),
        std::string("budget --sweep --particles 50"), std::string("budget --sweep-particles 50 --input ") + scratch_ + "/clip",
        std::string("budget --sweep --input ") + scratch_ + "/clip"}) {
    const auto r = run_omninav(args + " --out " + scratch_ + "/bad", scratch_);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(test::line_count(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("omninav: error: ", 0), 0u) << r.err;
  }
  EXPECT_FALSE(fs::exists(scratch_ + "/bad/budget.json"));
  fs::remove_all(scratch_);
}

}  // namespace
}  // namespace omninav
