#include "host_ref/cli/budget_sweep.hpp"

#include "c64x_iss/built_elves.hpp"
#include "c64x_iss/elf_image.hpp"
#include "firmware/app/fw_limits.h"
#include "host_ref/cli/budget_sweep_scene.hpp"
#include "host_ref/common/user_error.hpp"
#include "host_ref/render/render_sequence.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace omninav::cli {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kL2Base = 0x10800000u;  // L2 SRAM, 128 KB (firmware/ti/dm6437.cmd, L2RAM)
constexpr uint32_t kL2Bytes = 0x20000u;
constexpr unsigned kParticlesAsked = 100;  // issue 12: N landmarks x 100 particles
constexpr unsigned kTracksAsked = 256;

double nearest_rank(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

unsigned calls(const nlohmann::json& frame, const char* kernel) {
  const auto& c = frame["kernel_calls"];
  return c.contains(kernel) ? c[kernel].get<unsigned>() : 0u;
}

// A frame of N tracks: tracking work, each of the N trackers updated once (one particle_weights
// call per update), no recognition kernel.
bool tracking_all(const nlohmann::json& frame, unsigned tracks) {
  return !frame["dropped"].get<bool>() && frame["work"] == "tracking" && calls(frame, "particle_weights") == tracks &&
         calls(frame, "class_map_uyvy") == 0;
}

// A tracker that reseeds its particles draws Gaussians (log, sin and cos in the RTS): an event of
// that frame, not a cost of every track; such frames are counted apart.
bool reseeds(const nlohmann::json& frame) { return frame["other_cycles"].contains("rts_log"); }

bool steady(const nlohmann::json& frame, unsigned tracks) { return tracking_all(frame, tracks) && !reseeds(frame); }

// A frame's work in cycles: its kernels, its other code and its stalls (EDMA waits, L1D and DDR2),
// not the time between the VD and the frame's start (after a dropped frame the firmware may start a
// frame late: that is latency, not work).
double work_cycles(const nlohmann::json& frame, double cpu_mhz) {
  double stalls_us = 0.0;
  for (const auto& [name, us] : frame["stalls_us"].items()) stalls_us += us.get<double>();
  return frame["kernel_cycles_total"].get<double>() + frame["other_cycles_total"].get<double>() + stalls_us * cpu_mhz;
}

nlohmann::json point_summary(const nlohmann::json& budget, unsigned tracks, unsigned particles, double cpu_mhz,
                             std::vector<double>& steady_cycles) {
  std::vector<double> processing, latency, reseed_cycles;
  for (const auto& f : budget["frames"]) {
    if (tracking_all(f, tracks) && reseeds(f)) reseed_cycles.push_back(work_cycles(f, cpu_mhz));
    if (!steady(f, tracks)) continue;
    processing.push_back(f["processing_ms"].get<double>());
    steady_cycles.push_back(work_cycles(f, cpu_mhz));
    if (!f["latency_ms"].is_null()) latency.push_back(f["latency_ms"].get<double>());
  }
  if (processing.empty())
    throw UserError("budget --sweep: the firmware never tracked all " + std::to_string(tracks) +
                    " landmarks of the ring scene in one frame (" + std::to_string(budget["frames"].size()) +
                    " frames); try more --frames");
  auto stats = [](const std::vector<double>& v) {
    return v.empty() ? nlohmann::json(nullptr)
                     : nlohmann::json{{"p50", nearest_rank(v, 50)}, {"p99", nearest_rank(v, 99)},
                                      {"max", *std::max_element(v.begin(), v.end())}};
  };
  return {{"tracks", tracks},
          {"particles", particles},
          {"frames", budget["frames"].size()},
          {"steady_frames", processing.size()},
          {"steady_processing_ms", stats(processing)},
          {"steady_latency_ms", stats(latency)},
          {"steady_cycles_p50", std::llround(nearest_rank(steady_cycles, 50))},
          {"reseed_frames", reseed_cycles.size()},
          {"reseed_cycles_p50",
           reseed_cycles.empty() ? nlohmann::json(nullptr) : nlohmann::json(std::llround(nearest_rank(reseed_cycles, 50)))},
          {"frames_dropped", budget["frames_dropped"]},
          {"work_frames", budget["work_frames"]},
          {"latency_ms", budget["latency_ms"]},
          {"worst_frame", budget["worst_frame"]}};
}

struct Sample {
  double tracks, particles, cycles;
};

// Least squares over the points (each its median steady frame); max_residual_pct is the worst point.
nlohmann::json fit_cycles(const std::vector<Sample>& samples, bool per_particle) {
  const int columns = per_particle ? 3 : 2;
  Eigen::MatrixXd a(static_cast<Eigen::Index>(samples.size()), columns);
  Eigen::VectorXd b(static_cast<Eigen::Index>(samples.size()));
  for (size_t i = 0; i < samples.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    a(r, 0) = 1.0;
    a(r, 1) = samples[i].tracks;
    if (per_particle) a(r, 2) = samples[i].tracks * samples[i].particles;
    b(r) = samples[i].cycles;
  }
  const Eigen::VectorXd x = a.colPivHouseholderQr().solve(b);
  const double fixed = x(0), per_track = x(1), per_track_particle = per_particle ? x(2) : 0.0;
  double worst = 0.0;
  for (const Sample& s : samples) {
    const double model = fixed + s.tracks * (per_track + s.particles * per_track_particle);
    worst = std::max(worst, std::abs(model - s.cycles) / s.cycles);
  }
  const unsigned one_count = static_cast<unsigned>(samples.front().particles);
  const double at_100 = per_track + (per_particle ? kParticlesAsked * per_track_particle : 0.0);
  return {{"model", per_particle ? "cycles = fixed + tracks x (per_track + particles x per_track_particle)"
                                 : "cycles = fixed + tracks x per_track (one particle count: per_track is at it)"},
          {"samples", samples.size()},
          {"fixed_cycles", std::llround(fixed)},
          {"per_track_cycles", std::llround(per_track)},
          {"per_track_particle_cycles", per_particle ? nlohmann::json(per_track_particle) : nlohmann::json(nullptr)},
          {"per_track_cycles_at_100_particles",
           per_particle || one_count == kParticlesAsked ? nlohmann::json(std::llround(at_100)) : nlohmann::json(nullptr)},
          {"max_residual_pct", 100.0 * worst}};
}

// One tracker's L2 state and the L2 the firmware's C64x+ image uses, from its ELF (firmware/gcc).
nlohmann::json l2_figures() {
  const std::string elf = c64x::firmware_elf();
  if (elf.empty() || !fs::exists(elf))
    return {{"elf", nullptr}, {"note", "no C64x+ build of the firmware (./dev toolchain, then ./dev build)"}};
  const c64x::ElfImage image = c64x::read_elf_file(elf);
  uint64_t used = 0;
  for (const auto& seg : image.segments)
    if (seg.address >= kL2Base && seg.address < kL2Base + kL2Bytes) used += seg.memory_size;
  const auto trackers = image.symbols.find("fw_trackers");
  if (trackers == image.symbols.end()) return {{"elf", elf}, {"note", "the ELF has no fw_trackers symbol"}};
  const uint32_t per_track = trackers->second.size / FW_MAX_TRACKS;
  const uint64_t free_bytes = used < kL2Bytes ? kL2Bytes - used : 0;
  return {{"elf", elf},
          {"l2_bytes", kL2Bytes},
          {"l2_used_bytes", used},
          {"tracker_bytes_per_track", per_track},
          {"tracks_built", FW_MAX_TRACKS},
          {"tracks_fit_estimate", FW_MAX_TRACKS + free_bytes / per_track},
          {"note", "ESTIMATE: FW_MAX_TRACKS plus the free L2 divided by one tracker's state (fw_trackers / "
                   "FW_MAX_TRACKS); the per-landmark state (fw_states, sized by FW_MAX_LANDMARKS) not grown"}};
}

// 256 tracks x 100 particles: the fit extrapolated, the tracker state paged from DDR2 by EDMA.
nlohmann::json tracks_256(const nlohmann::json& fit, const nlohmann::json& l2, double cpu_mhz, double ddr2_mhz,
                          double frame_cycles) {
  if (fit["per_track_cycles_at_100_particles"].is_null()) return nullptr;
  const double cycles = fit["fixed_cycles"].get<double>() +
                        kTracksAsked * fit["per_track_cycles_at_100_particles"].get<double>();
  nlohmann::json out = {{"estimate", true},
                        {"tracks", kTracksAsked},
                        {"cycles", std::llround(cycles)},
                        {"ms", cycles / cpu_mhz / 1e3},
                        {"holds_25fps", cycles < frame_cycles}};
  if (l2.contains("tracker_bytes_per_track")) {
    // Each track's state in and out once a frame; the 32-bit DDR2 moves 2 x 4 bytes per clock at best.
    const double bytes = 2.0 * kTracksAsked * l2["tracker_bytes_per_track"].get<double>();
    out["paging_bytes_per_frame"] = bytes;
    out["paging_ms_at_ddr2_peak"] = bytes / (2.0 * 4.0 * ddr2_mhz * 1e6) * 1e3;
  }
  out["note"] = "ESTIMATE: the fit at 256 tracks (the firmware builds FW_MAX_TRACKS and maps FW_MAX_LANDMARKS); the "
                "tracker states paged between DDR2 and L2 by EDMA, ping-pong behind the previous track's kernels as "
                "the ROI fetches are, so their DDR2 time is charged as not on the core's path";
  return out;
}

}  // namespace

void check_sweep_request(const SweepRequest& request) {
  if (request.tracks.empty()) throw UserError("--tracks: give at least two track counts, e.g. 2,4,8");
  for (unsigned n : request.tracks)
    if (n < 2 || n > FW_MAX_TRACKS)
      throw UserError("--tracks " + std::to_string(n) + ": the firmware tracks 2 to " + std::to_string(FW_MAX_TRACKS) +
                      " landmarks at once (a pose needs a pair)");
  if (std::set<unsigned>(request.tracks.begin(), request.tracks.end()).size() < 2)
    throw UserError("--tracks: the fit needs at least two different track counts");
  if (request.particles.empty()) throw UserError("--sweep-particles: give at least one particle count");
  for (unsigned p : request.particles)
    if (p < 4 || p > FW_MAX_PARTICLES)
      throw UserError("--sweep-particles " + std::to_string(p) + ": the firmware runs 4 to " +
                      std::to_string(FW_MAX_PARTICLES) + " particles per landmark");
  if (request.frames < 4) throw UserError("--frames: the sweep needs at least 4 frames per point");
}

nlohmann::json run_budget_sweep(const SweepRequest& request, const std::string& scratch,
                                const SweepPointRunner& run_point) {
  check_sweep_request(request);
  nlohmann::json points = nlohmann::json::array();
  std::vector<Sample> samples;
  double cpu_mhz = 0.0;
  nlohmann::json parameters;
  for (unsigned tracks : request.tracks) {
    const fs::path scene = fs::path(scratch) / ("ring_" + std::to_string(tracks));
    render::RenderOptions options;
    options.force = true;
    render::render_sequence(track_ring_scenario(tracks, request.frames), scene.string(), options);
    for (unsigned particles : request.particles) {
      const fs::path out = fs::path(scratch) / ("t" + std::to_string(tracks) + "_p" + std::to_string(particles));
      const nlohmann::json budget = run_point(scene.string(), particles, out.string());
      cpu_mhz = budget["config"]["cpu_mhz"].get<double>();
      parameters = budget["config"]["parameters"];
      std::vector<double> cycles;
      points.push_back(point_summary(budget, tracks, particles, cpu_mhz, cycles));
      // The point's median steady frame: a window refit or a re-initialised tracker makes single frames
      // cost up to ~3x the median, which would otherwise pull the fit.
      samples.push_back({static_cast<double>(tracks), static_cast<double>(particles), nearest_rank(cycles, 50)});
    }
    fs::remove_all(scene);
  }
  const bool per_particle = std::set<unsigned>(request.particles.begin(), request.particles.end()).size() > 1;
  const nlohmann::json fit = fit_cycles(samples, per_particle);
  const double frame_cycles = cpu_mhz * 1e3 * 40.0;  // 25 frames/s
  nlohmann::json at_25 = nullptr;
  if (!fit["per_track_cycles_at_100_particles"].is_null()) {
    const double per_track = fit["per_track_cycles_at_100_particles"].get<double>();
    at_25 = per_track > 0.0 ? nlohmann::json(static_cast<long>(
                                  std::floor((frame_cycles - fit["fixed_cycles"].get<double>()) / per_track)))
                            : nlohmann::json(nullptr);
  }
  const nlohmann::json l2 = l2_figures();
  return {{"config",
           {{"mode", "firmware sweep"},
            {"scene", "track_ring_N (host_ref/cli/budget_sweep_scene.hpp): N landmarks in view on a 1 m ring, the vehicle turning in place at 10 deg/s"},
            {"tracks", request.tracks},
            {"particles", request.particles},
            {"frames", request.frames},
            {"seed", request.seed},
            {"cpu_mhz", cpu_mhz},
            {"ddr2_mhz", request.ddr2_mhz},
            {"steady_frame", "tracking work, every track updated (one particle_weights call each), no recognition, no "
                             "reseed (no Gaussian draws: rts_log); reseeding frames counted apart"},
            {"parameters", parameters}}},
          {"points", points},
          {"fit", fit},
          {"frame_cycles_at_25fps", std::llround(frame_cycles)},
          {"tracks_at_25fps_100_particles", at_25},
          {"l2", l2},
          {"tracks_256_100_particles", tracks_256(fit, l2, cpu_mhz, request.ddr2_mhz, frame_cycles)}};
}

}  // namespace omninav::cli
