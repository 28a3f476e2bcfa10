// What the ISS's loads, stores and program fetches cost on the DM6437 (`budget --core iss`): the
// glue between the C64x+ core (c64x_iss/) and the model's L1D cache (l1d_cache.hpp), L2 SRAM
// (l2_sram.hpp) and DDR2 controller (ddr2_controller.hpp), used through their interfaces. The core
// runs ahead of SystemC time by up to a quantum; only a miss synchronizes (SystemC time = the
// core's TSCL), goes to L2 or DDR2 as a TLM transaction through the core's bus (the router, the
// DDR2 arbitration among the VPFE and EDMA3 masters) and adds what it took to the core's cycle
// count as a stall (c64x::Cpu::stall: the pipeline freezes). A hit costs nothing and never waits.
//
// The chip's configuration (firmware/hal/dm6437/hal_dm6437.c): L2 all SRAM (no L2 cache), L1D and
// L1P 32 KB cache, DDR2 below DDR2_FRAMES cacheable (MAR128), the capture frames not.
//   L1D SRAM (the stack)      zero wait (SPRU871: L1D SRAM is the core's own, like an L1D hit)
//   L2 SRAM, cacheable DDR2   loads through L1D (64-byte lines, read allocate): a hit is free; a
//                             miss in L2 SRAM stalls l1d_miss_l2_cycles, or l1d_miss_pipelined_cycles
//                             when it is the line after the previous miss (a streaming pass; both
//                             ASSUMPTIONs of dm6437_params.hpp), plus any L2 bank-conflict wait the
//                             line fill meets; a miss in DDR2 stalls for the 64-byte DDR2 read
//                             (router hop, arbitration, row state, data) plus kL2ControllerCycles
//   uncached DDR2             each load is a DDR2 read of its own size (kL2ControllerCycles plus
//                             the DDR2 time); nothing is cached
//   stores                    posted into the L1D write buffer (SPRU871: L1D is write-back, read
//                             allocate: a write miss does not allocate): no stall, and (ASSUMPTION)
//                             the buffer never fills and its DDR2 traffic is not charged
//   program fetch             L1P (iss_l1p_cache.hpp): a miss on code in DDR2 stalls for a 32-byte
//                             DDR2 read plus kL2ControllerCycles (in L2 SRAM: l1d_miss_l2_cycles);
//                             the hit path's fetch, decode and dispatch are the pipeline's own
// EDMA3 writes into L2 invalidate the L1D lines they cover (the C64x+ snoops them, l1d_cache.hpp).
// Stall cycles are in the 594 MHz time base (TSCL ticks) whatever the core's clock ratio: a
// faster core meets the same memories.
#pragma once

#include "c64x_iss/cpu.hpp"
#include "systemc_model/dm6437_params.hpp"
#include "systemc_model/l1d_cache.hpp"
#include "systemc_model/iss_l1p_cache.hpp"
#include "systemc_model/l2_sram.hpp"

#include <nlohmann/json.hpp>
#include <systemc>
#include <tlm>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace omninav::sc {

enum class IssMemoryKind : uint8_t { L2Sram, L1dSram, Ddr2Cached, Ddr2Uncached };

class IssMemoryTiming {
 public:
  // transport: a blocking TLM transaction on the core's bus (FirmwareCore's socket).
  using Transport = std::function<void(tlm::tlm_generic_payload&, sc_core::sc_time&)>;
  // stalled(category, cycles): each memory stall, for the frame's record.
  using StallObserver = std::function<void(const std::string&, uint64_t)>;

  IssMemoryTiming(const Dm6437Params& params, c64x::Cpu& cpu, L2Sram& l2, Transport transport);
  void on_stall(StallObserver observer) { observer_ = std::move(observer); }

  void load(uint32_t address, unsigned size, IssMemoryKind kind);
  void store(IssMemoryKind kind) { ++stores_[static_cast<unsigned>(kind)]; }
  void fetch(uint32_t fetch_packet, IssMemoryKind kind);
  // A DMA write into L2 SRAM at [address, address + bytes).
  void invalidate_l1d(uint32_t address, uint32_t bytes);

  // SystemC time up to the core's TSCL (before anything that must meet the rest of the chip).
  void synchronize();
  // The core's TSCL up to SystemC time (what a transaction took): the stall added, in cycles.
  uint64_t charge_elapsed();

  // Loads, stores, misses and stall cycles per kind (budget.json iss.memory).
  nlohmann::json summary() const;

  // ASSUMPTION (no DM6437 figure found, SPRU871/SPRU862 give the C64x+ structure, not the L2
  // controller's latency to the EMIF): a miss to DDR2 passes the L2 controller as an L2 SRAM
  // miss does, on top of the DDR2 request.
  static constexpr double kL2ControllerCycles = 10.0;

 private:
  enum Counter : unsigned { kL1dMissL2, kL1dMissDdr2, kUncachedLoad, kL1pMissDdr2, kL1pMissL2, kCounters };
  void note_stall(Counter what, uint64_t cycles);
  // A read of `bytes` at `address` on the bus at the core's time (synchronized): its annotated delay.
  sc_core::sc_time transact(uint32_t address, uint32_t bytes);
  // A DDR2 read (line fill, uncached load, L1P fill): the core waits for it; the stall it took.
  uint64_t ddr2_read(uint32_t address, uint32_t bytes);
  void l1d_line_miss(uint32_t line_address, IssMemoryKind kind);

  const Dm6437Params& params_;
  c64x::Cpu& cpu_;
  L2Sram& l2_;
  Transport transport_;
  StallObserver observer_;
  double period_ns_;
  L1dCache l1d_;
  IssL1pCache l1p_;
  uint32_t line_shift_;
  uint32_t last_line_ = 0xFFFFFFFFu;       // the line the previous load hit (resident, most recent)
  uint32_t last_miss_line_ = 0xFFFFFFFFu;  // the line the previous L2 SRAM miss filled
  std::vector<uint8_t> scratch_;           // line-fill data (the ISS reads the model's bytes itself)
  std::array<uint64_t, 4> loads_{}, stores_{};
  std::array<uint64_t, kCounters> events_{}, stall_cycles_{};
  uint64_t fetches_ = 0;
};

}  // namespace omninav::sc
