#include "systemc_model/vpfe.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace omninav::sc {

namespace {
double now_ns() { return sc_core::sc_time_stamp().to_seconds() * 1e9; }
}  // namespace

Vpfe::Vpfe(sc_core::sc_module_name name, const Dm6437Params& params, TraceRecorder& trace,
           std::array<uint32_t, 2> buffers)
    : sc_module(name), socket("socket"), vd_interrupt("vd_interrupt"), params_(params), trace_(trace), buffers_(buffers) {
  SC_HAS_PROCESS(Vpfe);
  SC_THREAD(capture);
}

double Vpfe::line_ns() const { return params_.vpfe_line_clocks / params_.vpfe_byte_clock_mhz * 1e3; }

double Vpfe::vd_time_ns(unsigned frame) const {
  // The VD follows the last active line of the second field of each frame.
  return (frame + 1) * params_.vpfe_lines_per_frame * line_ns();
}

void Vpfe::capture() {
  const auto width_bytes = static_cast<uint32_t>(2 * params_.vpfe_width);
  const auto field_lines = static_cast<unsigned>(params_.vpfe_height / 2);
  const double field_ns = params_.vpfe_lines_per_frame / 2.0 * line_ns();
  const double byte_ns = 1e3 / params_.vpfe_byte_clock_mhz;
  const auto burst = static_cast<uint32_t>(params_.vpfe_burst_bytes);
  line_.assign(width_bytes, 0);
  std::vector<uint8_t>& line = line_;
  for (unsigned frame = 0;; ++frame) {
    const uint32_t buffer = buffers_[frame % 2];
    const double frame_start = frame * params_.vpfe_lines_per_frame * line_ns();
    for (unsigned field = 0; field < 2; ++field) {
      // Active lines end with the field: the blanking lines come first.
      const double active_start = frame_start + (field + 1) * field_ns - field_lines * line_ns();
      const double field_begin_ns = now_ns();
      for (unsigned l = 0; l < field_lines; ++l) {
        const double line_start = active_start + l * line_ns();
        // A recognizable pattern: byte = (frame + row + column) mod 256, row in frame lines.
        const unsigned row = 2 * l + field;
        for (uint32_t i = 0; i < width_bytes; ++i) line[i] = static_cast<uint8_t>(frame + row + i);
        for (uint32_t at = 0; at < width_bytes; at += burst) {
          const uint32_t bytes = std::min(burst, width_bytes - at);
          // The burst is complete once its last byte has arrived on the port.
          const double ready = line_start + (at + bytes) * byte_ns;
          if (ready > now_ns()) sc_core::wait(sc_core::sc_time(ready - now_ns(), sc_core::SC_NS));
          tlm::tlm_generic_payload trans;
          sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
          trans.set_command(tlm::TLM_WRITE_COMMAND);
          trans.set_address(buffer + row * width_bytes + at);
          trans.set_data_ptr(line.data() + at);
          trans.set_data_length(bytes);
          trans.set_streaming_width(bytes);
          socket->b_transport(trans, delay);
          sc_core::wait(delay);
          max_lag_ns_ = std::max(max_lag_ns_, now_ns() - ready);
        }
      }
      trace_.span("vpfe", "field " + std::to_string(field), std::max(field_begin_ns, active_start), now_ns());
    }
    // The VD interrupt at the end of the frame's last active line.
    const double vd = vd_time_ns(frame);
    if (vd > now_ns()) sc_core::wait(sc_core::sc_time(vd - now_ns(), sc_core::SC_NS));
    last_buffer_ = buffer;
    last_vd_ns_ = now_ns();
    frames_ = frame + 1;
    trace_.instant("vpfe", "VD frame " + std::to_string(frame), now_ns());
    vd_interrupt.write(true);
    frame_done.notify();
    sc_core::wait(sc_core::sc_time(line_ns(), sc_core::SC_NS));
    vd_interrupt.write(false);
  }
}

}  // namespace omninav::sc
