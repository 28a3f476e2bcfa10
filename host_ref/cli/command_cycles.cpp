// omninav cycles [--json] [--window PX] [--region PX] [--bins-log2 N] [--particles N]: the C64x+
// kernel cycle model - for each of our kernels its formula, modelled and physical-bound cycles and
// the schedule of each loop (ii, resource and recurrence bounds, stages), for the per-landmark step
// and for the kernels outside it (track start, the recognizer); and the calibration
// against TI's published cycle counts (DSP_dotprod, IMG_mad_16x16, IMG_histogram).
#include "dsp_kernels/cycle_model/calibration.h"
#include "dsp_kernels/cycle_model/fmepf_plans.h"
#include "dsp_kernels/cycle_model/kernel_catalog.h"
#include "host_ref/cli/command_registry.hpp"
#include "host_ref/common/user_error.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace omninav::cli {
namespace {

nlohmann::json loops_json(const c64x_kernel_plan& plan) {
  nlohmann::json loops = nlohmann::json::array();
  for (unsigned i = 0; i < plan.n_runs; ++i) {
    const c64x_loop_run& run = plan.runs[i];
    const c64x_loop_schedule s = c64x_run_schedule(&run);
    loops.push_back({{"name", run.loop->name},
                     {"trips", run.trips},
                     {"entries", run.entries},
                     {"pipelined", run.loop->pipelined != 0},
                     {"ii", s.ii},
                     {"resource_bound", s.resource_bound_exact},
                     {"recurrence_bound", s.recurrence_bound},
                     {"iteration_latency", s.iteration_latency},
                     {"stages", s.stages},
                     {"cycles", run.entries * c64x_loop_cycles(&s, run.trips)}});
  }
  return loops;
}

nlohmann::json kernels_json(const cm_catalog_entry* entries, size_t n) {
  nlohmann::json kernels = nlohmann::json::array();
  for (size_t i = 0; i < n; ++i) {
    const c64x_kernel_cycles c = c64x_plan_cycles(&entries[i].plan);
    kernels.push_back({{"name", entries[i].plan.kernel},
                       {"sizes", entries[i].sizes},
                       {"formula", entries[i].plan.formula},
                       {"modelled_cycles", c.modelled},
                       {"bound_cycles", c.bound},
                       {"over_bound", c.bound > 0.0 ? static_cast<double>(c.modelled) / c.bound : 0.0},
                       {"calls_per_landmark", entries[i].calls_per_landmark},
                       {"straight_cycles", entries[i].plan.straight_cycles},
                       {"loops", loops_json(entries[i].plan)}});
  }
  return kernels;
}

nlohmann::json cycles_json(const cm_frame_sizes& sizes) {
  cm_catalog_entry entries[CM_CATALOG_MAX];
  const size_t n = cm_kernel_catalog(&sizes, entries, CM_CATALOG_MAX);
  unsigned long per_landmark = 0;
  double per_landmark_bound = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const c64x_kernel_cycles c = c64x_plan_cycles(&entries[i].plan);
    per_landmark += c.modelled * entries[i].calls_per_landmark;
    per_landmark_bound += c.bound * static_cast<double>(entries[i].calls_per_landmark);
  }
  const nlohmann::json kernels = kernels_json(entries, n);
  const size_t m_other = cm_other_kernel_catalog(&sizes, entries, CM_CATALOG_MAX);
  const nlohmann::json other_kernels = kernels_json(entries, m_other);
  cm_calibration_point points[16];
  const size_t m = cm_calibration_points(points, 16);
  nlohmann::json calibration = nlohmann::json::array();
  for (size_t i = 0; i < m; ++i) {
    calibration.push_back({{"name", points[i].name},
                           {"source", points[i].source},
                           {"unit", points[i].unit},
                           {"published_cycles", points[i].published},
                           {"predicted_cycles", points[i].predicted},
                           {"bound_cycles", points[i].bound},
                           {"error_pct", points[i].error_pct}});
  }
  return {{"sizes",
           {{"window_px", sizes.window_px},
            {"search_region_px", sizes.search_region_px},
            {"bins", 1u << sizes.bins_log2},
            {"particles", sizes.particles}}},
          {"call_overhead_cycles", C64X_CALL_OVERHEAD_CYCLES},
          {"loop_setup_cycles", C64X_LOOP_SETUP_CYCLES},
          {"rho_q15_cycles", CM_RHO_Q15_CYCLES},
          {"kernels", kernels},
          {"other_kernels", other_kernels},
          {"cycles_per_landmark", per_landmark},
          {"bound_cycles_per_landmark", per_landmark_bound},
          {"calibration", calibration}};
}

void print_kernels(const nlohmann::json& kernels) {
  for (const auto& k : kernels) {
    std::printf("%-18s %-56s %6lu %10lu %10.0f %6.2f  %s\n", k["name"].get<std::string>().c_str(),
                k["sizes"].get<std::string>().c_str(), k["calls_per_landmark"].get<unsigned long>(),
                k["modelled_cycles"].get<unsigned long>(), k["bound_cycles"].get<double>(),
                k["over_bound"].get<double>(), k["formula"].get<std::string>().c_str());
  }
}

void print_text(const nlohmann::json& j) {
  std::printf("%-18s %-56s %6s %10s %10s %6s  formula\n", "kernel", "sizes", "calls", "modelled", "bound", "x");
  print_kernels(j["kernels"]);
  std::printf("per landmark and frame: %lu cycles modelled, %.0f bound\n", j["cycles_per_landmark"].get<unsigned long>(),
              j["bound_cycles_per_landmark"].get<double>());
  std::printf("\noutside the per-landmark step (track start, recognition):\n");
  print_kernels(j["other_kernels"]);
  std::printf("\n%-42s %10s %10s %8s  unit, source\n", "calibration", "published", "predicted", "error");
  for (const auto& c : j["calibration"]) {
    std::printf("%-42s %10lu %10lu %7.1f%%  %s, %s\n", c["name"].get<std::string>().c_str(),
                c["published_cycles"].get<unsigned long>(), c["predicted_cycles"].get<unsigned long>(),
                c["error_pct"].get<double>(), c["unit"].get<std::string>().c_str(),
                c["source"].get<std::string>().c_str());
  }
}

void add_cycles(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  auto sizes = std::make_shared<cm_frame_sizes>(cm_frame_sizes{30, 60, 4, 100});
  app.add_flag("--json", *json, "print JSON");
  app.add_option("--window", sizes->window_px, "tracked window, pixels (square)")->check(CLI::Range(2u, 60u));
  app.add_option("--region", sizes->search_region_px, "search region, pixels (square)")->check(CLI::Range(2u, 576u));
  app.add_option("--bins-log2", sizes->bins_log2, "histogram bins per axis = 2^N")->check(CLI::Range(3u, 5u));
  app.add_option("--particles", sizes->particles, "particles per landmark")->check(CLI::Range(1u, 10000u));
  app.callback([json, sizes] {
    if (sizes->window_px % 2 != 0) throw UserError("--window must be even (UYVY macropixels)");
    if (sizes->search_region_px < sizes->window_px) throw UserError("--region must be at least --window");
    const nlohmann::json j = cycles_json(*sizes);
    if (*json) {
      std::cout << j.dump(1) << "\n";
    } else {
      print_text(j);
    }
  });
}

const CommandRegistration reg{"cycles", "C64x+ kernel cycle model and its calibration against TI's figures",
                              add_cycles};

}  // namespace
}  // namespace omninav::cli
