#include "systemc_model/l1d_address_map.hpp"

#include <algorithm>
#include <stdexcept>

namespace omninav::sc {

L1dAddressMap::L1dAddressMap(const uint8_t* ddr2, uint64_t ddr2_bytes, uint64_t ddr2_base)
    : ddr2_(ddr2), ddr2_bytes_(ddr2_bytes), ddr2_base_(ddr2_base) {}

uint32_t L1dAddressMap::address(const void* base, size_t offset, size_t bytes) {
  const auto* p = static_cast<const uint8_t*>(base);
  if (p >= ddr2_ && p < ddr2_ + ddr2_bytes_) return static_cast<uint32_t>(ddr2_base_ + static_cast<uint64_t>(p - ddr2_) + offset);
  auto it = std::find_if(buffers_.begin(), buffers_.end(), [p](const Buffer& b) { return b.host == p; });
  if (it == buffers_.end()) {
    if (buffers_.size() == kSlots) throw std::length_error("the L1D model's address map holds 64 buffers");
    buffers_.push_back({p, 0, kSlotsBase + static_cast<uint32_t>(buffers_.size()) * kSlotBytes});
    it = buffers_.end() - 1;
  }
  if (offset + bytes > kSlotBytes) throw std::length_error("a kernel read beyond its buffer's 16 MB slot in the L1D model");
  it->extent = std::max<uint64_t>(it->extent, offset + bytes);
  return it->address + static_cast<uint32_t>(offset);
}

void L1dAddressMap::host_ranges(const void* host, size_t bytes,
                                const std::function<void(uint32_t, uint32_t)>& each) const {
  const auto* from = static_cast<const uint8_t*>(host);
  const uint8_t* to = from + bytes;
  for (const Buffer& b : buffers_) {
    const uint8_t* lo = std::max(from, b.host);
    const uint8_t* hi = std::min(to, b.host + b.extent);
    if (lo < hi) each(b.address + static_cast<uint32_t>(lo - b.host), static_cast<uint32_t>(hi - lo));
  }
}

}  // namespace omninav::sc
