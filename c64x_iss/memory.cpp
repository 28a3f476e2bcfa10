#include "c64x_iss/memory.hpp"

#include <cstring>
#include <sstream>

namespace omninav::c64x {

namespace {
std::string hex(uint32_t v) {
  std::ostringstream s;
  s << "0x" << std::hex << v;
  return s.str();
}
}  // namespace

void FlatMemory::add_region(uint32_t base, uint32_t size) {
  for (const Region& r : regions_) {
    const uint64_t end = uint64_t(r.base) + r.bytes.size();
    if (uint64_t(base) < end && uint64_t(base) + size > r.base)
      throw std::invalid_argument("c64x memory: region at " + hex(base) + " overlaps one at " + hex(r.base));
  }
  regions_.push_back(Region{base, std::vector<uint8_t>(size, 0)});
  last_ = nullptr;
}

uint8_t* FlatMemory::locate(uint32_t address, size_t count) {
  if (last_ && address >= last_->base && uint64_t(address) - last_->base + count <= last_->bytes.size())
    return last_->bytes.data() + (address - last_->base);
  for (Region& r : regions_) {
    if (address >= r.base && uint64_t(address) - r.base + count <= r.bytes.size()) {
      last_ = &r;
      return r.bytes.data() + (address - r.base);
    }
  }
  throw MemoryFault("c64x memory: access of " + std::to_string(count) + " bytes at " + hex(address) +
                    " is outside every memory region");
}

uint64_t FlatMemory::read(uint32_t address, unsigned size) {
  const uint8_t* p = locate(address, size);
  uint64_t v = 0;
  for (unsigned i = 0; i < size; ++i) v |= uint64_t(p[i]) << (8 * i);
  return v;
}

void FlatMemory::write(uint32_t address, unsigned size, uint64_t value) {
  uint8_t* p = locate(address, size);
  for (unsigned i = 0; i < size; ++i) p[i] = uint8_t(value >> (8 * i));
}

void FlatMemory::load_bytes(uint32_t address, const uint8_t* data, size_t count) {
  if (count == 0) return;
  std::memcpy(locate(address, count), data, count);
}

void FlatMemory::read_bytes(uint32_t address, uint8_t* data, size_t count) {
  if (count == 0) return;
  std::memcpy(data, locate(address, count), count);
}

}  // namespace omninav::c64x
