// The addresses under which the firmware in the loop's L1D model (firmware_core.cpp) keeps the
// data its kernels read. The firmware runs as host code, so a kernel gets host pointers; keying the
// cache on them made the modelled misses depend on how the host build laid its data out (a 64-byte
// line's boundaries fall elsewhere in the release and the asan build: budget.json's l1d_stall
// differed by one miss, scripts/release_vs_asan.sh). Instead:
//   - a buffer inside the model's DDR2 (the capture frames) is at its DM6437 address;
//   - any other buffer the firmware passes (its statics: the L2 data and ROI band, the fw_ddr2_*
//     recognizer buffers) is known by the pointer the kernel got as its argument, and gets a
//     line-aligned slot of its own in a range no DM6437 memory uses (the chip's linker places
//     them, dm6437.cmd; the host build cannot say where: ASSUMPTION line-aligned, no two in one line).
// The same firmware run gives the same addresses in every build.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace omninav::sc {

class L1dAddressMap {
 public:
  // `ddr2` / `ddr2_bytes`: the DDR2 model's memory, whose byte 0 is the DM6437's `ddr2_base`.
  L1dAddressMap(const uint8_t* ddr2, uint64_t ddr2_bytes, uint64_t ddr2_base);
  // The model address of byte `offset` of the buffer a kernel got as `base`, for `bytes` bytes.
  // Throws std::length_error when a buffer outgrows its slot (kSlotBytes).
  uint32_t address(const void* base, size_t offset, size_t bytes);
  // The model ranges a host write [host, host + bytes) covers (an EDMA write into the L2 data):
  // each passed to `each` (address, bytes); only buffers a kernel has read so far.
  void host_ranges(const void* host, size_t bytes, const std::function<void(uint32_t, uint32_t)>& each) const;

  static constexpr uint32_t kSlotsBase = 0xC0000000u;  // no DM6437 memory there (SPRS345 memory map)
  static constexpr uint32_t kSlotBytes = 16u << 20;     // a whole PAL frame's buffer fits 8 times
  static constexpr uint32_t kSlots = 64;

 private:
  struct Buffer {
    const uint8_t* host;
    uint64_t extent;  // bytes from `host` a kernel has read
    uint32_t address;
  };
  const uint8_t* ddr2_;
  uint64_t ddr2_bytes_, ddr2_base_;
  std::vector<Buffer> buffers_;  // in the order the firmware first passed them
};

}  // namespace omninav::sc
