// The seam between the model of the chip and the software that runs on it. The C64x+ core model
// waits for the VD interrupt and calls FrameLoop::run_frame with the services a DM6437 program
// has: run code (time from the kernel cycle model), program and trigger EDMA3 channels, wait for
// their completion interrupts, store to L2, arm the UART's TX DMA. It is the test bench of the
// VPFE, EDMA3, DDR2 and UART models (Dm6437Top, tests/systemc_model/): the tests drive those
// models through it. The budget runs the firmware itself instead (firmware_top.hpp; the synthetic
// frame loop that once implemented this seam is gone: it disagreed with the firmware).
#pragma once

#include "systemc_model/dm6437_params.hpp"
#include "systemc_model/edma3_param.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace omninav::sc {

// What the VD interrupt announces.
struct FrameContext {
  unsigned index = 0;         // frame number since capture started
  uint32_t frame_buffer = 0;  // DDR2 address of the completed frame (720x576 UYVY, 1440 B pitch)
  double vd_ns = 0.0;         // when the interrupt fired
};

class CoreServices {
 public:
  virtual ~CoreServices() = default;
  virtual const Dm6437Params& params() const = 0;
  // Kernel code: `cycles` from the cycle model, plus the L1D misses of touching `data_bytes` at
  // `data_address` (L2 or DDR2); charged under `name` in the breakdown.
  virtual void run_kernel(const std::string& name, unsigned long cycles, uint32_t data_address,
                          uint32_t data_bytes) = 0;
  // Other code, charged under `category`.
  virtual void compute(const std::string& category, unsigned long cycles) = 0;
  // PaRAM writes over the configuration bus.
  virtual void edma_program(unsigned set_index, const Edma3Param& set) = 0;
  // ESR write: a manual sync event.
  virtual void edma_trigger(unsigned channel) = 0;
  // Blocks until IPR[tcc] is seen, then clears it (ICR); charged as "edma_wait".
  virtual void edma_wait(unsigned tcc) = 0;
  // CPU stores into L2 (the pose frame), functional; charged by the caller's compute().
  virtual void store_l2(uint32_t address, const uint8_t* data, size_t bytes) = 0;
  // Arms the UART's TX DMA: the pose leaves on the wire from here, by EDMA, without the CPU.
  virtual void uart_arm_tx_dma() = 0;
  virtual double now_ns() const = 0;
};

class FrameLoop {
 public:
  virtual ~FrameLoop() = default;
  virtual void run_frame(CoreServices& core, const FrameContext& frame) = 0;
};

}  // namespace omninav::sc
