// The ISS's memory timing glue (systemc_model/iss_memory_timing.hpp) on the model's own L1D,
// L1P, L2 SRAM and DDR2: what each load, store and fetch stalls the core, against figures worked
// out by hand from the parameters (600 MHz: 1.667 ns a cycle; DDR2 162 MHz, tRCD 15 ns, a 64-byte
// burst 8 clocks = 49.38 ns, 32 bytes 24.69 ns, 8 bytes one 16-byte burst 12.35 ns).
#include "systemc_model/address_router.hpp"
#include "systemc_model/ddr2_controller.hpp"
#include "systemc_model/iss_memory_timing.hpp"
#include "systemc_model/l2_sram.hpp"
#include "tests/systemc_model/testbench.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace omninav::sc {
namespace {

using test::ScriptedMaster;

constexpr double kHopNs = 5.0;  // the router's SCR hop (this test's choice)

// The core's bus as firmware_top.cpp wires it: a router to DDR2 and L2, the core a DDR2 master.
struct Bench {
  Dm6437Params p;
  TraceRecorder trace;
  L2Sram l2{"l2", p};
  Ddr2Controller ddr2{"ddr2", p, trace, 1u << 20};
  AddressRouter router{"router", sc_core::sc_time(kHopNs, sc_core::SC_NS)};
  c64x::FlatMemory flat;
  c64x::Cpu cpu{flat};
  Bench() {
    router.out.bind(ddr2.socket);
    router.out.bind(l2.socket);
    router.map(kDdr2Base, 1u << 20, 0);
    router.map(kL2Base, static_cast<uint64_t>(p.l2_bytes), 1);
    ddr2.add_master("core", 0);
  }
  // Runs `script` on a thread whose socket is the core's bus.
  void run(const std::function<void(IssMemoryTiming&)>& script) {
    ScriptedMaster master("core", [&](ScriptedMaster& m) {
      IssMemoryTiming timing(p, cpu, l2, [&m](tlm::tlm_generic_payload& t, sc_core::sc_time& d) { m.socket->b_transport(t, d); });
      script(timing);
      summary = timing.summary();
    });
    master.socket.bind(router.in);
    sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_MS));
  }
  // DDR2 time of a request as the core sees it, in whole core cycles (the stall rounds up).
  uint64_t cycles(double ns) const { return static_cast<uint64_t>(std::ceil(ns / p.cpu_period_ns() - 1e-6)); }
  // The core's cycle count now (after the accesses so far), into `after`.
  void mark() { after.push_back(cpu.cycles()); }
  std::vector<uint64_t> after;
  nlohmann::json summary;
};

const double kTck = 1000.0 / 162.0;

TEST(IssMemoryTiming, L2SramLoadsMissOncePerLineAndAStreamingMissCostsLess) {
  Bench b;
  b.run([&](IssMemoryTiming& t) {
    t.load(kL2Base + 0, 4, IssMemoryKind::L2Sram);     // miss: l1d_miss_l2_cycles
    b.mark();
    t.load(kL2Base + 60, 4, IssMemoryKind::L2Sram);    // same 64-byte line: hit
    b.mark();
    t.load(kL2Base + 64, 8, IssMemoryKind::L2Sram);    // the next line: pipelined miss
    b.mark();
    t.load(kL2Base + 1024, 2, IssMemoryKind::L2Sram);  // elsewhere: a first miss again
    b.mark();
    t.load(kL2Base + 4, 4, IssMemoryKind::L2Sram);     // the first line is still resident
    b.mark();
    t.invalidate_l1d(kL2Base, 64);                     // an EDMA write into it
    t.load(kL2Base + 4, 4, IssMemoryKind::L2Sram);
    b.mark();
  });
  EXPECT_EQ(b.after, (std::vector<uint64_t>{10, 10, 14, 24, 24, 34}));
  EXPECT_EQ(b.summary["l1d_miss_l2"]["count"], 4);
  EXPECT_EQ(b.summary["l1d_miss_l2"]["stall_cycles"], 34);
  EXPECT_EQ(b.summary["l2_sram"]["loads"], 6);
}

TEST(IssMemoryTiming, ACacheableDdr2MissWaitsForTheLineFillFromDdr2) {
  Bench b;
  b.run([&](IssMemoryTiming& t) {
    t.load(kDdr2Base + 0x100, 4, IssMemoryKind::Ddr2Cached);  // bank 0 closed: tRCD + 64 bytes
    b.mark();
    t.load(kDdr2Base + 0x13C, 4, IssMemoryKind::Ddr2Cached);  // same line: hit
    b.mark();
    t.load(kDdr2Base + 0x140, 4, IssMemoryKind::Ddr2Cached);  // next line, open row: 64 bytes
    b.mark();
  });
  const uint64_t first = b.cycles(kHopNs + 15.0 + 8.0 * kTck) + 10, second = b.cycles(kHopNs + 8.0 * kTck) + 10;
  EXPECT_EQ(b.after, (std::vector<uint64_t>{first, first, first + second}));
  EXPECT_EQ(b.summary["l1d_miss_ddr2"]["count"], 2);
  EXPECT_EQ(b.ddr2.stats().requests, 2u);
  EXPECT_EQ(b.ddr2.stats().bytes_read, 128u);
}

TEST(IssMemoryTiming, EveryUncachedLoadIsItsOwnDdr2Read) {
  Bench b;
  b.run([&](IssMemoryTiming& t) {
    t.load(kDdr2Base + 0x200, 4, IssMemoryKind::Ddr2Uncached);  // closed bank: tRCD + one burst
    b.mark();
    t.load(kDdr2Base + 0x204, 4, IssMemoryKind::Ddr2Uncached);  // row hit: one burst, again
    b.mark();
  });
  const uint64_t first = b.cycles(kHopNs + 15.0 + 2.0 * kTck) + 10, second = b.cycles(kHopNs + 2.0 * kTck) + 10;
  EXPECT_EQ(b.after, (std::vector<uint64_t>{first, first + second}));
  EXPECT_EQ(b.ddr2.stats().requests, 2u);
  EXPECT_EQ(b.summary["ddr2_uncached_loads"]["stall_cycles"], first + second);
}

TEST(IssMemoryTiming, StoresAndTheStackCostNothing) {
  Bench b;
  b.run([&](IssMemoryTiming& t) {
    t.store(IssMemoryKind::Ddr2Cached);
    t.store(IssMemoryKind::Ddr2Uncached);
    t.store(IssMemoryKind::L2Sram);
    t.load(0x10F04000u, 8, IssMemoryKind::L1dSram);
  });
  EXPECT_EQ(b.cpu.cycles(), 0u);
  EXPECT_EQ(b.ddr2.stats().requests, 0u);
  EXPECT_EQ(b.summary["ddr2_uncached"]["stores"], 1);
  EXPECT_EQ(b.summary["l1d_sram"]["loads"], 1);
}

TEST(IssMemoryTiming, L1pIsDirectMappedWith32ByteLines) {
  Bench b;
  b.run([&](IssMemoryTiming& t) {
    t.fetch(kDdr2Base + 0x400, IssMemoryKind::Ddr2Cached);          // miss: tRCD + 32 bytes
    b.mark();
    t.fetch(kDdr2Base + 0x400, IssMemoryKind::Ddr2Cached);          // resident
    b.mark();
    t.fetch(kDdr2Base + 0x400 + 32768, IssMemoryKind::Ddr2Cached);  // same set, 32 KB on: evicts
    t.fetch(kDdr2Base + 0x400, IssMemoryKind::Ddr2Cached);          // so this misses again
    t.fetch(kL2Base, IssMemoryKind::L2Sram);                        // code in L2 SRAM
  });
  EXPECT_EQ(b.after[0], b.cycles(kHopNs + 15.0 + 4.0 * kTck) + 10);
  EXPECT_EQ(b.after[1], b.after[0]);
  EXPECT_EQ(b.summary["l1p_miss_ddr2"]["count"], 3);
  EXPECT_EQ(b.summary["l1p_miss_l2"]["stall_cycles"], 10);
  EXPECT_EQ(b.summary["fetch_packets_entered"], 5);
}

}  // namespace
}  // namespace omninav::sc
