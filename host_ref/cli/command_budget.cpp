// omninav budget --input DIR|FILE [--camera C] [--map M] [--frames N] [--particles N] [--window PX]
//                [--seed S] [--ddr2-mhz F] [--core analytic|iss [--iss-clock-ratio K]] [--verbose] --out DIR [--force]
// Firmware in the loop: the firmware itself (firmware/app over hal/dm6437, its register code
// against the model's registers) runs on the DM6437 model over the sequence's frames, which the
// model's CCDC captures field by field. This process opens the input (as `omninav run` does),
// writes the frames as raw UYVY and the firmware's site table (firmware_site, as `run --engine
// firmware` builds it) into DIR/.budget_scratch, and runs omninav-sc on them once; DIR gets
// budget.json (per-frame records, latency, dropped frames, the worst frame), trace.json (the worst
// frame) and uart.bin (the firmware's UART bytes). --core iss runs the firmware's C64x+ ELF
// (firmware/gcc, built by this build's tic6x-elf toolchain) on the instruction-set simulator in
// the same model instead of its host build (systemc_model/iss_firmware.hpp).
//
// omninav budget [--landmarks N] [--particles N] [--frames K] [--sweep] [--ddr2-mhz F] [--seed S]
//                --out DIR [--force]
// The SystemC frame budget of the DM6437. SystemC allows one elaboration per process, so every
// configuration is its own run of the omninav-sc program found next to this executable: one run
// with traces for the asked configuration (DIR/trace.json, DIR/budget.vcd), one per sweep point
// (landmarks 1-64 x particles 50-400 with --sweep), and a search over landmarks at 100 particles
// for the largest count that holds 25 frames/s. Writes DIR/budget.json (keys: docs/file_formats.md).
#include "c64x_iss/built_elves.hpp"
#include "host_ref/cli/command_registry.hpp"
#include "host_ref/cli/window_option.hpp"
#include "host_ref/common/user_error.hpp"
#include "host_ref/firmware_host/firmware_runner.hpp"
#include "host_ref/io/camera_file.hpp"
#include "host_ref/io/map_file.hpp"
#include "host_ref/io/text_file.hpp"
#include "host_ref/sequence/frame_source.hpp"
#include "host_ref/sequence/sequence_folder.hpp"

#include <nlohmann/json.hpp>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <opencv2/core.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

extern char** environ;

namespace omninav::cli {
namespace {

namespace fs = std::filesystem;

struct BudgetOptions {
  unsigned landmarks = 2, particles = 100, frames = 10, seed = 1;
  double ddr2_mhz = 162.0;
  bool sweep = false, force = false, verbose = false;
  std::string out;
  // Firmware in the loop.
  std::string input, camera, map;
  std::string window = "auto";  // or a fixed side in pixels, as `omninav run --window`
  bool frames_given = false;  // --frames with --input: at most this many (default: all)
  std::string core = "analytic";  // or "iss": the firmware's C64x+ ELF on the instruction-set simulator
  unsigned iss_clock_ratio = 1;    // --core iss: issue cycles per 594 MHz tick
};

fs::path simulator_path() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path sim = (ec ? fs::path(".") : self.parent_path()) / "omninav-sc";
  if (!fs::exists(sim)) throw UserError("omninav-sc not found next to omninav (" + sim.string() + "); build it");
  return sim;
}

// Runs omninav-sc with `args`; throws with its exit status when it fails.
void run_simulator(const fs::path& sim, const std::vector<std::string>& args) {
  std::vector<std::string> all = {sim.string()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, all[0].c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw UserError("cannot start " + all[0]);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw UserError("omninav-sc failed (status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                    ") for: " + [&] {
                      std::string s;
                      for (const std::string& a : args) s += a + " ";
                      return s;
                    }());
  }
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw UserError("cannot read " + path.string());
  return nlohmann::json::parse(in);
}

std::vector<std::string> point_args(const BudgetOptions& o, unsigned landmarks, unsigned particles, unsigned frames,
                                    const fs::path& dir, bool trace) {
  std::vector<std::string> args = {"--landmarks", std::to_string(landmarks), "--particles", std::to_string(particles),
                                   "--frames",    std::to_string(frames),    "--seed",      std::to_string(o.seed),
                                   "--ddr2-mhz",  std::to_string(o.ddr2_mhz), "--out",      dir.string()};
  if (!trace) args.push_back("--no-trace");
  return args;
}

// One untraced sweep point: its budget.json.
nlohmann::json run_point(const fs::path& sim, const BudgetOptions& o, unsigned landmarks, unsigned particles,
                         const fs::path& scratch) {
  const fs::path dir = scratch / ("l" + std::to_string(landmarks) + "_p" + std::to_string(particles));
  run_simulator(sim, point_args(o, landmarks, particles, 4, dir, false));
  return read_json(dir / "budget.json");
}

// Largest landmark count that holds 25 frames/s at 100 particles: doubling, then bisection (the
// work grows with the count, so holding is monotone in it). Capped at omninav-sc's 1024.
unsigned max_landmarks_at_100(const fs::path& sim, const BudgetOptions& o, const fs::path& scratch) {
  auto holds = [&](unsigned n) { return run_point(sim, o, n, 100, scratch)["holds_25fps"].get<bool>(); };
  if (!holds(1)) return 0;
  unsigned good = 1, bad = 0;
  for (unsigned n = 2; n <= 1024; n *= 2) {
    if (!holds(n)) {
      bad = n;
      break;
    }
    good = n;
  }
  if (bad == 0) return good;
  while (bad - good > 1) {
    const unsigned mid = (good + bad) / 2;
    (holds(mid) ? good : bad) = mid;
  }
  return good;
}

// ---- firmware in the loop ---------------------------------------------------------------------

struct FirmwareInputs {
  std::unique_ptr<CameraModel> camera;
  LandmarkMap map;
  std::unique_ptr<FrameSource> source;
};

FirmwareInputs open_firmware_inputs(const BudgetOptions& o) {
  FirmwareInputs in;
  const InputFiles files = input_camera_and_map(o.input, o.camera, o.map);
  in.camera = load_camera_file(files.camera);
  in.map = load_map_file(files.map);
  FrameSourceOptions source_options;
  const std::string ext = fs::path(o.input).extension().string();
  if (ext == ".uyvy" || ext == ".yuyv") {
    source_options.width = in.camera->width();
    source_options.height = in.camera->height();
  }
  in.source = open_frame_source(o.input, source_options);
  return in;
}

void run_firmware_budget_command(const BudgetOptions& o) {
  const fs::path out(o.out);
  for (const char* name : {"budget.json", "trace.json", "uart.bin"}) ensure_writable((out / name).string(), o.force);
  std::string iss_elf;
  if (o.core == "iss") {
    iss_elf = c64x::firmware_elf();
    if (iss_elf.empty() || !fs::exists(iss_elf))
      throw UserError("--core iss: no C64x+ build of the firmware (" +
                      (iss_elf.empty() ? std::string("this build found no tic6x-elf toolchain") : iss_elf + " is missing") +
                      "; ./dev toolchain, then ./dev build)");
  }
  FirmwareInputs in = open_firmware_inputs(o);
  FirmwareRunOptions options;
  options.particles = static_cast<int>(o.particles);
  const std::optional<int> window = parse_window(o.window);
  options.auto_window = !window;
  if (window) options.window_px = *window;
  options.seed = o.seed;
  const fw_site site = firmware_site(*in.camera, in.map, options);
  const fs::path sim = simulator_path();
  fs::create_directories(out);
  const fs::path scratch = out / ".budget_scratch";
  fs::create_directories(scratch);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{scratch};
  {
    std::ofstream site_file(scratch / "site.bin", std::ios::binary);
    site_file.write(reinterpret_cast<const char*>(&site), sizeof site);
    if (!site_file) throw UserError("cannot write " + (scratch / "site.bin").string());
  }
  // The frames as the camera will send them, raw UYVY.
  unsigned count = 0;
  const int width = in.source->width(), height = in.source->height();
  if (width > 720 || height > 576 || width < 96 || height < 96)
    throw UserError(in.source->name() + ": " + std::to_string(width) + "x" + std::to_string(height) +
                    " frames; the DM6437's PAL capture takes up to 720x576 (and the firmware at least 96x96)");
  {
    std::ofstream frames(scratch / "frames.uyvy", std::ios::binary);
    while (!o.frames_given || count < o.frames) {
      std::optional<Frame> frame = in.source->next();
      if (!frame) break;
      const cv::Mat& m = frame->uyvy;
      for (int y = 0; y < m.rows; ++y) frames.write(reinterpret_cast<const char*>(m.ptr(y)), m.cols * 2);
      ++count;
    }
    if (!frames) throw UserError("cannot write " + (scratch / "frames.uyvy").string());
  }
  if (count < 2) throw UserError(in.source->name() + ": the budget needs at least 2 frames");
  const nlohmann::json input = {{"input", o.input}, {"camera", o.camera}, {"map", o.map}};
  std::vector<std::string> args = {"--firmware-frames", (scratch / "frames.uyvy").string(),
                                   "--size", std::to_string(width) + "x" + std::to_string(height),
                                   "--sequence-frames", std::to_string(count),
                                   "--frames", std::to_string(count),
                                   "--site", (scratch / "site.bin").string(),
                                   "--ddr2-mhz", std::to_string(o.ddr2_mhz),
                                   "--input-json", input.dump(),
                                   "--out", out.string()};
  if (o.verbose) args.push_back("--verbose");
  if (!iss_elf.empty()) args.insert(args.end(), {"--iss-elf", iss_elf, "--iss-clock-ratio", std::to_string(o.iss_clock_ratio)});
  setenv("SC_COPYRIGHT_MESSAGE", "DISABLE", 0);
  run_simulator(sim, args);
  const nlohmann::json budget = read_json(out / "budget.json");
  const nlohmann::json& worst = budget["worst_frame"];
  std::cout << "budget: " << budget["frames"].size() << " frames, " << budget["frames_dropped"].get<unsigned>()
            << " dropped; latency p99 " << budget["latency_ms"]["p99"] << " ms, steady p99 "
            << budget["steady_latency_ms"]["p99"] << " ms; worst frame " << worst["frame"] << " ("
            << worst["work"].get<std::string>() << ", " << worst["latency_ms"] << " ms) -> " << o.out << "\n";
}

void run_budget_command(const BudgetOptions& o) {
  if (!o.input.empty()) {
    run_firmware_budget_command(o);
    return;
  }
  const fs::path out(o.out);
  const fs::path budget_path = out / "budget.json";
  ensure_writable(budget_path.string(), o.force);
  ensure_writable((out / "trace.json").string(), o.force);
  ensure_writable((out / "budget.vcd").string(), o.force);
  const fs::path sim = simulator_path();
  setenv("SC_COPYRIGHT_MESSAGE", "DISABLE", 0);  // one SystemC banner per sweep point is noise
  fs::create_directories(out);
  const fs::path scratch = out / "points";
  run_simulator(sim, point_args(o, o.landmarks, o.particles, o.frames, out, true));
  nlohmann::json budget = read_json(budget_path);
  nlohmann::json sweep = nlohmann::json::array();
  if (o.sweep) {
    for (unsigned particles : {50u, 100u, 200u, 300u, 400u}) {
      for (unsigned landmarks : {1u, 2u, 4u, 8u, 16u, 24u, 32u, 40u, 48u, 56u, 64u}) {
        const nlohmann::json point = run_point(sim, o, landmarks, particles, scratch);
        sweep.push_back({{"landmarks", landmarks},
                         {"particles", particles},
                         {"latency_ms_p99", point["latency_ms"]["p99"]},
                         {"processing_ms_p99", point["processing_ms"]["p99"]},
                         {"holds_25fps", point["holds_25fps"]}});
      }
    }
  }
  budget["sweep"] = sweep;
  budget["max_landmarks_at_25fps_100_particles"] = max_landmarks_at_100(sim, o, scratch);
  fs::remove_all(scratch);
  write_text_file(budget_path.string(), budget.dump(1) + "\n");
  std::cout << "latency p99 " << budget["latency_ms"]["p99"].get<double>() << " ms, holds 25 fps: "
            << (budget["holds_25fps"].get<bool>() ? "yes" : "no") << ", max landmarks at 100 particles: "
            << budget["max_landmarks_at_25fps_100_particles"].get<unsigned>() << "\n";
}

void add_budget(CLI::App& app) {
  auto o = std::make_shared<BudgetOptions>();
  app.add_option("--landmarks", o->landmarks, "landmarks tracked per frame")->check(CLI::Range(1u, 1024u));
  app.add_option("--particles", o->particles, "particles per landmark")->check(CLI::Range(1u, 10000u));
  app.add_option("--frames", o->frames, "frames to simulate (default: 10; with --input: every frame, or at most this many)")
      ->check(CLI::Range(2u, 100000u));
  app.add_option("--input", o->input, "firmware in the loop: rendered folder, raw .uyvy file, video or image files");
  app.add_option("--camera", o->camera, "camera YAML (default: the rendered folder's camera.yaml)");
  app.add_option("--map", o->map, "landmark map YAML (default: the rendered folder's map.yaml)");
  app.add_option("--window", o->window,
                 "with --input: auto (the firmware fits each track's window to its blob, as run) or a fixed side "
                 "in pixels, even, 8 to 32 (the paper: 30)")
      ->capture_default_str();
  app.add_option("--core", o->core,
                 "with --input: the firmware's host build on the analytic core (cycle model), or its C64x+ ELF "
                 "(firmware/gcc) on the instruction-set simulator")
      ->check(CLI::IsMember({"analytic", "iss"}))
      ->capture_default_str();
  app.add_option("--iss-clock-ratio", o->iss_clock_ratio,
                 "with --core iss: the core executes K cycles per 594 MHz tick of TSCL and the peripherals "
                 "(a functional run that cannot fall behind the camera; 1 = the DM6437's timing)")
      ->check(CLI::Range(1u, 64u))
      ->capture_default_str();
  app.add_flag("--verbose", o->verbose, "keep SystemC's own info messages");
  app.add_option("--seed", o->seed, "random seed: the synthetic tracks' motion, or with --input the firmware's particles");
  app.add_option("--ddr2-mhz", o->ddr2_mhz, "DDR2 clock in MHz (EVM: 162)")->check(CLI::Range(50.0, 800.0));
  app.add_flag("--sweep", o->sweep, "sweep landmarks 1-64 x particles 50-400");
  app.add_option("--out", o->out, "output folder")->required();
  app.add_flag("--force", o->force, "overwrite existing outputs");
  app.callback([o, &app] {
    o->frames_given = app.count("--frames") > 0;
    if (!o->input.empty() && (app.count("--landmarks") || app.count("--sweep")))
      throw UserError("--landmarks and --sweep are the synthetic frame loop's; with --input the firmware tracks its pairs");
    if (o->input.empty() && (app.count("--camera") || app.count("--map") || app.count("--window") || app.count("--core")))
      throw UserError("--camera, --map, --window and --core go with --input");
    if (o->core != "iss" && app.count("--iss-clock-ratio")) throw UserError("--iss-clock-ratio goes with --core iss");
    parse_window(o->window);  // a bad --window is named before any input is read
    run_budget_command(*o);
  });
}

const CommandRegistration reg{"budget", "SystemC frame budget of the DM6437 (latency, breakdown, utilization, sweep)",
                              add_budget};

}  // namespace
}  // namespace omninav::cli
