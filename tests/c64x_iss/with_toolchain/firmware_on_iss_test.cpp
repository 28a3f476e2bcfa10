// `omninav budget --input DIR --core iss`: the firmware's C64x+ ELF (firmware/gcc, tic6x-elf-gcc
// -O3) on the instruction-set simulator inside the DM6437 model, beside the firmware's host build
// (`omninav run --engine firmware`) on the same rendered paper_path frames. Built only with the
// tic6x-elf toolchain (tests/CMakeLists.txt). The 50-frame run is in docs/c64x_iss.md.
#include "tests/host_ref/cli_runner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <set>

namespace omninav {
namespace {

namespace fs = std::filesystem;
using test::run_omninav;
using test::slurp;

constexpr unsigned kFrames = 8, kPoseBytes = 32;

class FirmwareOnIss : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = (fs::temp_directory_path() / ("omninav_firmware_on_iss_" + std::to_string(getpid()))).string();
    fs::remove_all(scratch_);
    fs::create_directories(scratch_);
    auto r = run_omninav("render --scenario paper_path --frames " + std::to_string(kFrames) + " --out " + scratch_ +
                             "/clip",
                         scratch_);
    ASSERT_EQ(r.status, 0) << r.err;
    r = run_omninav("run --engine firmware --no-progress --input " + scratch_ + "/clip --out " + scratch_ + "/host",
                    scratch_);
    ASSERT_EQ(r.status, 0) << r.err;
    host_uart_ = slurp(scratch_ + "/host/uart.bin");
  }
  static void TearDownTestSuite() { fs::remove_all(scratch_); }
  static nlohmann::json budget(const std::string& dir) { return nlohmann::json::parse(slurp(dir + "/budget.json")); }
  static std::string scratch_, host_uart_;
};
std::string FirmwareOnIss::scratch_, FirmwareOnIss::host_uart_;

// A core that keeps up (4 issue cycles per tick of the 594 MHz time base) hands every frame to
// the firmware, so its pose stream must be the host build's byte for byte.
TEST_F(FirmwareOnIss, TheMachineCodesUartBytesAreTheHostBuildsWhenNoFrameIsDropped) {
  const std::string out = scratch_ + "/iss4";
  const auto r = run_omninav("budget --input " + scratch_ + "/clip --core iss --iss-clock-ratio 4 --out " + out, scratch_);
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(host_uart_.size(), kFrames * kPoseBytes);
  EXPECT_EQ(slurp(out + "/uart.bin"), host_uart_);
  const nlohmann::json b = budget(out);
  EXPECT_EQ(b["config"]["core"], "iss");
  EXPECT_EQ(b["frames_dropped"], 0);
  EXPECT_EQ(b["iss"]["clock_ratio"], 4);
  // The kernels the frame loop calls were measured as executed (outermost calls only).
  for (const char* kernel : {"roi_match", "particle_weights", "propagate_cv", "resample_q31"}) {
    const auto& k = b["iss"]["calls"][kernel];
    EXPECT_GE(k["calls"].get<unsigned>(), kFrames - 1) << kernel;
    EXPECT_GT(k["cycles_per_call"].get<double>(), 100.0) << kernel;
  }
  // A stack deeper than firmware/gcc's static worst case (-fstack-usage) would mean a frame was lost.
  EXPECT_GT(b["iss"]["stack_bytes_max"].get<unsigned>(), 512u);
  EXPECT_LE(b["iss"]["stack_bytes_max"].get<unsigned>(), 8192u);
}

// At the DM6437's own timing on GCC's code: the poses the firmware sends are those of the frames
// budget.json lists as processed, and the first one is the host build's. The first frame's
// whole-frame recognition (its class map and count table on the recognizer's kernels, the map's
// rows EDMA'd into L2: fw_feature_shift.c) and the two tracks' Step 1 draws, with the L1D, L1P
// and DDR2 timing (iss_memory_timing.hpp), take 29.7 ms (measured: 102805 L1D misses to DDR2 on
// the recognizer's fw_ddr2_* buffers, 48 cycles each; 34636 L1P misses on .text in DDR2): inside
// the 40 ms period, so no frame is dropped. (It was 41.7 ms and one frame dropped while Step 1 drew
// its 400 normals per track by Box-Muller in newlib's soft double: log, sqrt, sin, cos per pair;
// the draws are now quantized normals, a table load each: algo/tracking/quantized_gaussian.hpp.)
TEST_F(FirmwareOnIss, AtTheChipsTimingEveryPoseSentIsOfAProcessedFrame) {
  const std::string out = scratch_ + "/iss1";
  const auto r = run_omninav("budget --input " + scratch_ + "/clip --core iss --out " + out, scratch_);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string uart = slurp(out + "/uart.bin");
  const nlohmann::json b = budget(out);
  EXPECT_EQ(b["iss"]["clock_ratio"], 1);
  std::set<unsigned> processed;
  for (const auto& f : b["frames"])
    if (!f["dropped"].get<bool>()) processed.insert(f["frame"].get<unsigned>());
  ASSERT_EQ(uart.size(), processed.size() * kPoseBytes);
  EXPECT_EQ(processed.size() + b["frames_dropped"].get<unsigned>(), kFrames);
  ASSERT_GE(uart.size(), kPoseBytes);
  EXPECT_EQ(uart.substr(0, kPoseBytes), host_uart_.substr(0, kPoseBytes));
  const double first = b["frames"][0]["latency_ms"].get<double>();
  EXPECT_GT(first, 26.0);  // 29.7 ms measured
  EXPECT_LT(first, 34.0);
  EXPECT_EQ(b["frames_dropped"], 0);
  // Each kind of miss was charged, at what its path costs (DDR2 line fills: hop, row, 64 bytes and
  // the L2 controller, ~48 cycles measured; uncached loads ~23; L1P fills ~37; L2 SRAM misses 4-10).
  const nlohmann::json& m = b["iss"]["memory"];
  const auto per_miss = [&](const char* kind) {
    return m[kind]["stall_cycles"].get<double>() / m[kind]["count"].get<double>();
  };
  EXPECT_GT(m["l1d_miss_ddr2"]["count"].get<unsigned>(), 50000u);
  EXPECT_GT(m["l1p_miss_ddr2"]["count"].get<unsigned>(), 25000u);  // 34636 measured
  EXPECT_GT(m["ddr2_uncached_loads"]["count"].get<unsigned>(), 50000u);
  EXPECT_NEAR(per_miss("l1d_miss_ddr2"), 48.0, 12.0);
  EXPECT_NEAR(per_miss("ddr2_uncached_loads"), 23.0, 6.0);
  EXPECT_NEAR(per_miss("l1p_miss_ddr2"), 37.0, 9.0);
  EXPECT_GE(per_miss("l1d_miss_l2"), 4.0);
  EXPECT_LE(per_miss("l1d_miss_l2"), 12.0);
}

TEST(FirmwareOnIssOptions, RefusesAClockRatioWithoutTheIssInOneLine) {
  const std::string scratch = fs::temp_directory_path() / ("omninav_firmware_on_iss_options_" + std::to_string(getpid()));
  fs::create_directories(scratch);
  const auto r = run_omninav("budget --input " + scratch + "/none --iss-clock-ratio 4 --out " + scratch + "/bad", scratch);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(test::line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--iss-clock-ratio goes with --core iss"), std::string::npos) << r.err;
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace omninav
