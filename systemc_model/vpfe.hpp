// Video processing front end (CCDC) capturing BT.656 PAL: 720x576 UYVY, 25 frames/s, 27 MHz byte
// clock (docs/dm6437_facts.md). The model captures FRAMES: the two 288-line fields of an interlaced frame are
// woven into one frame buffer (SDOFST interleave: field 0 on even lines, field 1 on odd lines), and
// the VD interrupt (VDINT0 programmed to the last active line of field 1) fires once per frame,
// when the frame's last line is in DDR2. Frames alternate between two DDR2 buffers (ping-pong).
//
// Line timing: a line lasts line_clocks byte clocks (64 us); its 1440 active bytes arrive during
// the first 1440 clocks and are written to DDR2 in bursts of vpfe_burst_bytes as they arrive.
// Field f's active lines are the 288 lines after its vertical blanking (the rest of its 312.5).
#pragma once

#include "systemc_model/dm6437_params.hpp"
#include "systemc_model/trace_recorder.hpp"

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include <array>
#include <cstdint>
#include <vector>

namespace omninav::sc {

class Vpfe : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<Vpfe> socket;
  sc_core::sc_signal<bool> vd_interrupt;  // pulses for one line period at each frame end (VCD)
  sc_core::sc_event frame_done;           // the VD interrupt as the core sees it

  Vpfe(sc_core::sc_module_name name, const Dm6437Params& params, TraceRecorder& trace,
       std::array<uint32_t, 2> buffers);

  // The buffer and index of the frame the last VD interrupt announced.
  uint32_t last_buffer() const { return last_buffer_; }
  unsigned frames_captured() const { return frames_; }
  double last_vd_ns() const { return last_vd_ns_; }
  // Time of a frame's VD interrupt (frame 0 = the first captured), from the line timing.
  double vd_time_ns(unsigned frame) const;
  double line_ns() const;
  // Extra time beyond the nominal burst spacing that DDR2 made the CCDC wait (its FIFO would
  // absorb it; a positive total means the capture could not keep pace).
  double max_write_lag_ns() const { return max_lag_ns_; }

 private:
  void capture();
  const Dm6437Params& params_;
  TraceRecorder& trace_;
  std::array<uint32_t, 2> buffers_;
  uint32_t last_buffer_ = 0;
  unsigned frames_ = 0;
  double last_vd_ns_ = -1.0;
  double max_lag_ns_ = 0.0;
  // The line being sent. A member, not a local of capture(): that SC_THREAD never returns (it is
  // still suspended when the simulation ends), so a local's heap buffer was never freed -
  // LeakSanitizer's finding in omninav-sc under the asan preset.
  std::vector<uint8_t> line_;
};

}  // namespace omninav::sc
