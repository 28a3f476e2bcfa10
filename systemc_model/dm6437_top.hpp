// The test bench of the peripheral models: VPFE, DDR2 controller, EDMA3 (CC + 3 TCs), L2 SRAM, UART and
// the C64x+ core running a FrameLoop, wired through one address router per bus master.
#pragma once

#include "systemc_model/address_router.hpp"
#include "systemc_model/c64x_core.hpp"
#include "systemc_model/ddr2_controller.hpp"
#include "systemc_model/edma3_channel_controller.hpp"
#include "systemc_model/edma3_transfer_controller.hpp"
#include "systemc_model/l2_sram.hpp"
#include "systemc_model/trace_recorder.hpp"
#include "systemc_model/uart.hpp"
#include "systemc_model/vpfe.hpp"

#include <systemc>

#include <memory>
#include <vector>

namespace omninav::sc {

// Frame buffers: two 1 MB-aligned ping-pong buffers at the start of DDR2.
constexpr uint32_t kFrameBufferA = 0x80000000u;
constexpr uint32_t kFrameBufferB = 0x80100000u;
constexpr uint64_t kDdr2ModelBytes = 4u << 20;  // the part of the 128 MB the model backs

class Dm6437Top : public sc_core::sc_module {
 public:
  Dm6437Top(sc_core::sc_module_name name, const Dm6437Params& params, TraceRecorder& trace, FrameLoop& loop,
            unsigned frames_to_run);

  Ddr2Controller ddr2;
  L2Sram l2;
  std::vector<std::unique_ptr<Edma3TransferController>> tcs;
  Edma3ChannelController cc;
  Uart uart;
  Vpfe vpfe;
  C64xCore core;

 private:
  std::vector<Edma3TransferController*> tc_pointers();
  std::vector<std::unique_ptr<AddressRouter>> routers_;
};

}  // namespace omninav::sc
