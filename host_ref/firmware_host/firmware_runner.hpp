// Runs the firmware's host build (firmware/app/ over hal/host/) on any frame source, the way the
// chip would see it: frames into a DDR2-like buffer one at a time, search windows by (emulated)
// EDMA into L2 buffers, fixed-point kernels, the pose out as 32-byte UART frames. The UART stream
// is kept as uart.bin and decoded into poses.csv, so the poses a user reads went through the wire
// format. `omninav run --engine firmware` calls run_firmware_on_source.
#pragma once

#include "algo/camera/camera_model.hpp"
#include "algo/map/landmark_map.hpp"
#include "firmware/app/fw_site.h"
#include "firmware/hal/host/hal_host.h"
#include "host_ref/navigator/navigator.hpp"
#include "host_ref/sequence/frame_source.hpp"

#include <functional>

#include <string>

namespace omninav {

struct FirmwareRunOptions {
  int particles = 100;      // per landmark, <= FW_MAX_PARTICLES
  int window_px = 16;       // tracked region side, even, FW_ROI_MIN..FW_ROI_MAX (the paper's DSP
                            // test: 30 at 720x576; 16 suits the rendered scenes' ~10 px landmarks,
                            // as `omninav run --window`)
  bool auto_window = true;  // --window auto (the default): windows fitted to each blob and refitted
                            // (tuning/window_size_rule.h); window_px is then the identity span's floor
  uint32_t seed = 1;        // 0 is replaced by 1 (xorshift32 needs a non-zero state)
  int max_frames = 0;       // 0 = the whole source
  bool force = false;       // overwrite uart.bin / poses.csv in out_dir
  // Called after every frame with the frame the firmware saw and what it did (firmware_step.hpp):
  // tracks.csv, the overlay and the run summary are written from it.
  std::function<void(const Frame&, const NavigatorStep&)> on_frame;
};

struct FirmwareRunResult {
  int frames = 0;
  int fixes = 0;
  unsigned rejected_bytes_frames = 0;  // decoder rejections (0 for a clean stream)
  std::string uart_path, poses_path;
  hal_host_counters counters{};
  double seconds = 0.0;                // wall clock of the firmware loop
};

// The firmware's site table from the camera (equidistant only: the firmware implements r = k omega)
// and the map (colour classes, landmarks, pairs in travel order). UserError when the firmware
// cannot represent them (another camera model, too many landmarks, a pair sharing a colour, ...).
fw_site firmware_site(const CameraModel& camera, const LandmarkMap& map, const FirmwareRunOptions& options);

// The localization the firmware runs (summary.json's "method"; it takes no --method).
const char* firmware_localization_method();

// Runs the firmware over the source; writes out_dir/uart.bin and out_dir/poses.csv.
FirmwareRunResult run_firmware_on_source(FrameSource& source, const CameraModel& camera,
                                         const LandmarkMap& map, const std::string& out_dir,
                                         const FirmwareRunOptions& options = {});

}  // namespace omninav
