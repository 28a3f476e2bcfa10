// `omninav run` end to end on a short rendered paper_path clip: fixes with a bounded pose error,
// the same bytes for the same seed, raw-file input equal to the folder input, --force protection,
// and one-line errors for bad input.
#include "host_ref/common/user_error.hpp"
#include "host_ref/eval/pose_metrics.hpp"
#include "host_ref/eval/run_files.hpp"
#include "host_ref/navigator/navigator_run.hpp"
#include "host_ref/render/builtin_scenarios.hpp"
#include "host_ref/render/render_sequence.hpp"
#include "tests/host_ref/cli_runner.hpp"

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include <unistd.h>

#include <filesystem>

namespace omninav {
namespace {

namespace fs = std::filesystem;

class RunNavigator : public ::testing::Test {
 protected:
  // One folder per process: ctest runs each test in its own process, several at once.
  static fs::path root() {
    return fs::temp_directory_path() / ("omninav_run_navigator_test_" + std::to_string(getpid()));
  }
  static std::string clip() { return (root() / "paper_path_30").string(); }

  static void SetUpTestSuite() {
    fs::remove_all(root());
    fs::create_directories(root());
    render::RenderOptions options;
    options.frames = 30;
    render::render_sequence(*render::builtin_scenario("paper_path"), clip(), options);
  }
  static void TearDownTestSuite() { fs::remove_all(root()); }

  static RunOptions options_for(const std::string& out) {
    RunOptions o;
    o.input = clip();
    o.out_dir = (root() / out).string();
    o.progress = false;
    o.force = true;
    return o;
  }
};

TEST_F(RunNavigator, PaperPathClipGivesFixesWithBoundedError) {
  const auto summary = run_navigator(options_for("fmepf"));
  EXPECT_EQ(summary["frames"].get<int>(), 30);
  const auto m = eval::evaluate_poses(eval::load_truth_poses(clip()),
                                      eval::load_poses_csv((root() / "fmepf" / "poses.csv").string()));
  EXPECT_GE(m.fix_ratio, 0.9);
  ASSERT_TRUE(m.pos_err_cm_rms.has_value());
  EXPECT_LT(*m.pos_err_cm_rms, 5.0);
  EXPECT_LT(*m.heading_err_deg_rms, 1.5);
  EXPECT_EQ(summary["distinct_pairs_used"].get<int>(), 1);
}

TEST_F(RunNavigator, FixedPointEngineAlsoFixesThePath) {
  RunOptions o = options_for("fixed");
  o.engine = "fixed";
  const auto summary = run_navigator(o);
  EXPECT_EQ(summary["engine"], "fixed");
  const auto m = eval::evaluate_poses(eval::load_truth_poses(clip()),
                                      eval::load_poses_csv((root() / "fixed" / "poses.csv").string()));
  EXPECT_GE(m.fix_ratio, 0.9);
  ASSERT_TRUE(m.pos_err_cm_rms.has_value());
  EXPECT_LT(*m.pos_err_cm_rms, 5.0);
}

TEST_F(RunNavigator, FirmwareEngineFixesThePathThroughTheUartStream) {
  RunOptions o = options_for("firmware");
  o.engine = "firmware";
  const auto summary = run_navigator(o);
  EXPECT_EQ(summary["engine"], "firmware");
  EXPECT_EQ(summary["frames"].get<int>(), 30);
  EXPECT_TRUE(fs::file_size(root() / "firmware" / "uart.bin") >= 30u * 32u);  // one 32-byte frame per video frame
  EXPECT_EQ(summary["uart_frames_rejected"].get<unsigned>(), 0u);
  const auto m = eval::evaluate_poses(eval::load_truth_poses(clip()),
                                      eval::load_poses_csv((root() / "firmware" / "poses.csv").string()));
  EXPECT_GE(m.fix_ratio, 0.9);
  ASSERT_TRUE(m.pos_err_cm_rms.has_value());
  EXPECT_LT(*m.pos_err_cm_rms, 5.0);

  RunOptions csrt = options_for("firmware_csrt");
  csrt.engine = "firmware";
  csrt.tracker = "csrt";
  EXPECT_THROW(run_navigator(csrt), UserError);
}

TEST_F(RunNavigator, SameSeedSameBytesAndRawInputMatchesFolder) {
  run_navigator(options_for("a"));
  run_navigator(options_for("b"));
  RunOptions raw = options_for("raw");
  raw.input = clip() + "/frames.uyvy";
  raw.camera = clip() + "/camera.yaml";
  raw.map = clip() + "/map.yaml";
  run_navigator(raw);
  const std::string a = test::slurp((root() / "a" / "poses.csv").string());
  ASSERT_GT(test::line_count(a), 30);
  EXPECT_EQ(a, test::slurp((root() / "b" / "poses.csv").string()));
  EXPECT_EQ(test::slurp((root() / "a" / "tracks.csv").string()), test::slurp((root() / "b" / "tracks.csv").string()));
  EXPECT_EQ(a, test::slurp((root() / "raw" / "poses.csv").string()));
}

TEST_F(RunNavigator, OverlayVideoAndPlainProgressOffATerminal) {
  const std::string out = (root() / "overlay").string();
  const auto r = test::run_omninav("run --input " + clip() + " --out " + out + " --overlay --force", root().string());
  ASSERT_EQ(r.status, 0) << r.err;
  // stderr is a file here, so the progress is plain lines, no carriage-return redraws.
  EXPECT_NE(r.err.find("30/30 frames"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  cv::VideoCapture video(out + "/overlay.avi");
  ASSERT_TRUE(video.isOpened());
  int frames = 0;
  cv::Mat image;
  while (video.read(image)) {
    ++frames;
    EXPECT_EQ(image.size(), cv::Size(720, 576));
  }
  EXPECT_EQ(frames, 30);
}

TEST_F(RunNavigator, RefusesToOverwriteWithoutForce) {
  const std::string out = (root() / "protected").string();
  const std::string args = "run --input " + clip() + " --out " + out + " --max-frames 2";
  ASSERT_EQ(test::run_omninav(args, root().string()).status, 0);
  const std::string before = test::slurp(out + "/poses.csv");
  const auto again = test::run_omninav(args, root().string());
  EXPECT_EQ(again.status, 2);
  EXPECT_EQ(test::line_count(again.err), 1);
  EXPECT_NE(again.err.find("--force"), std::string::npos);
  EXPECT_EQ(test::slurp(out + "/poses.csv"), before);
  EXPECT_EQ(test::run_omninav(args + " --force", root().string()).status, 0);
}

// --max-frames 0 is every frame (as calibrate drive's); it once wrote an empty run and exited 0,
// and -1 did the same.
TEST_F(RunNavigator, MaxFramesZeroIsEveryFrameAndANegativeCountIsRefused) {
  const std::string out = (root() / "max_frames").string();
  const auto all = test::run_omninav("run --input " + clip() + " --out " + out + " --max-frames 0 --no-progress",
                                     root().string());
  ASSERT_EQ(all.status, 0) << all.err;
  EXPECT_EQ(eval::load_poses_csv(out + "/poses.csv").size(), 30u);
  const auto negative = test::run_omninav("run --input " + clip() + " --out " + out + "_neg --max-frames -1",
                                          root().string());
  EXPECT_EQ(negative.status, 2);
  EXPECT_EQ(test::line_count(negative.err), 1) << negative.err;
  EXPECT_NE(negative.err.find("--max-frames must be >= 0"), std::string::npos) << negative.err;
  EXPECT_FALSE(fs::exists(out + "_neg"));
}

TEST_F(RunNavigator, BadInputIsOneLineErrorAndNoOutput) {
  const std::string out = (root() / "bad").string();
  const std::string camera = clip() + "/camera.yaml", map = clip() + "/map.yaml";
  for (const std::string& args : {
           "run --input " + (root() / "missing_dir").string() + " --out " + out,
           "run --input " + clip() + "/frames.uyvy --camera " + camera + " --map " + map + " --size 700x576 --out " + out,
           "run --input " + clip() + "/frames.uyvy --camera " + camera + " --map " + map + " --size 720x --out " + out,
           "run --input " + clip() + " --tracker nosuch --out " + out,
           "run --input " + clip() + " --method nosuch --out " + out,
           "run --input " + clip() + " --particles 0 --out " + out,
           "run --input " + clip() + " --engine nosuch --out " + out,
           "run --input " + clip() + " --engine fixed --tracker csrt --out " + out,
           "run --input " + clip() + "/frames.uyvy --out " + out,  // raw input needs --camera and --map
       }) {
    const auto r = test::run_omninav(args, root().string());
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(test::line_count(r.err), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("omninav: error: ", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(out + "/poses.csv")) << args;
  }
}

}  // namespace
}  // namespace omninav
