// The firmware in the loop's L1D model counts its misses on DM6437 addresses, not on the host
// build's: the same kernel calls cost the same stall in the release and the asan build
// (scripts/release_vs_asan.sh found one miss more in one build's budget.json when the model keyed
// the cache on host pointers). A buffer a kernel reads starts a line wherever the host put it; the
// capture frames in the DDR2 model are at their chip addresses.
#include "systemc_model/firmware_top.hpp"
#include "systemc_model/l1d_address_map.hpp"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace omninav::sc {
namespace {

TEST(L1dAddressMap, DdrFramesAtTheirChipAddressOtherBuffersEachInALineAlignedSlot) {
  std::vector<uint8_t> ddr2(1u << 20);
  L1dAddressMap map(ddr2.data(), ddr2.size(), kDdr2Base);
  EXPECT_EQ(map.address(ddr2.data() + 0x1000, 0, 64), 0x80001000u);
  EXPECT_EQ(map.address(ddr2.data() + 0x1000, 0x48, 8), 0x80001048u);
  alignas(64) static uint8_t statics[256];
  // Two buffers 32 bytes apart in one host line: each starts a line of its own.
  const uint32_t a = map.address(statics + 16, 0, 32), b = map.address(statics + 48, 0, 32);
  EXPECT_EQ(a, L1dAddressMap::kSlotsBase);
  EXPECT_EQ(b, L1dAddressMap::kSlotsBase + L1dAddressMap::kSlotBytes);
  EXPECT_EQ(map.address(statics + 16, 100, 8), a + 100);  // the first buffer now read to byte 108
  // A host write over bytes 64..263 of the first buffer covers what kernels read of it (to 108);
  // the second buffer (host bytes 48..79) lies before the write.
  std::vector<std::pair<uint32_t, uint32_t>> ranges;
  map.host_ranges(statics + 16 + 64, 200, [&](uint32_t at, uint32_t n) { ranges.emplace_back(at, n); });
  ASSERT_EQ(ranges.size(), 1u);
  EXPECT_EQ(ranges[0], std::make_pair(a + 64, 44u));
  EXPECT_THROW(map.address(statics, L1dAddressMap::kSlotBytes, 1), std::length_error);
}

TEST(FirmwareCore, L1dStallOfAKernelsReadDoesNotDependOnTheHostsAlignment) {
  Dm6437Params p;
  TraceRecorder trace;
  ModelFlags flags;
  const fw_site site{};
  FirmwareTop top("top", p, trace, flags, [](unsigned, const uint8_t**, unsigned*, unsigned*) { return false; }, site, 0,
                  0);
  alignas(64) static uint8_t buffer[64 * 12];
  uint8_t* frame = top.ddr2.data() + (kFirmwareFramesAddress - kDdr2Base);
  std::vector<double> stall_ns;
  top.core.set_program([&] {
    for (const FirmwareCore::Span span : {FirmwareCore::Span{buffer + 16, 0, 640}, FirmwareCore::Span{frame, 0, 640},
                                          FirmwareCore::Span{buffer + 16, 0, 640}}) {
      const double start = sc_core::sc_time_stamp().to_seconds() * 1e9;
      top.core.charge_kernel("kernel", 0, {span});
      stall_ns.push_back(sc_core::sc_time_stamp().to_seconds() * 1e9 - start);
    }
  });
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_MS));
  // 640 bytes = 10 lines from a line boundary: the first miss from L2, 9 pipelined behind it
  // (keyed on the host address, buffer + 16 straddled 11 lines; the DDR2 model's memory, from the
  // heap, is not 64-byte aligned either).
  const double ten_misses_ns = (p.l1d_miss_l2_cycles + 9 * p.l1d_miss_pipelined_cycles) * p.cpu_period_ns();
  // SystemC's time resolution is 1 ps; one more miss is 4 cycles (6.7 ns).
  ASSERT_EQ(stall_ns.size(), 3u);
  EXPECT_NEAR(stall_ns[0], ten_misses_ns, 1e-2);
  EXPECT_NEAR(stall_ns[1], ten_misses_ns, 1e-2);
  EXPECT_NEAR(stall_ns[2], 0.0, 1e-9);  // still in L1D: 20 of its 512 lines used
  EXPECT_TRUE(flags.all().empty());
}

}  // namespace
}  // namespace omninav::sc
