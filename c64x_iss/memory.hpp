// Data and program memory as the C64x+ core sees it: little-endian byte addresses (SPRU732 ch. 2,
// "memory addressing"). The core reaches memory only through this interface so that a SystemC
// L1D / L2 / DDR2 model can stand behind it (systemc_model/iss_memory_timing.hpp: it stalls the
// core for what an access cost; the flat memory costs nothing). Bad addresses throw MemoryFault
// naming the address.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace omninav::c64x {

struct MemoryFault : std::runtime_error {
  explicit MemoryFault(const std::string& what) : std::runtime_error(what) {}
};

class Memory {
 public:
  virtual ~Memory() = default;
  // size is 1, 2, 4 or 8 bytes; the value is little endian, zero-extended to 64 bits.
  virtual uint64_t read(uint32_t address, unsigned size) = 0;
  virtual void write(uint32_t address, unsigned size, uint64_t value) = 0;
  // The core starts executing from the fetch packet at this 32-byte aligned address (called each
  // time execution enters another fetch packet; the decoder's own reads go through read_bytes).
  virtual void fetch(uint32_t /*fetch_packet*/) {}
  // Bulk access for loaders, the decoder and test harnesses (no timing).
  virtual void load_bytes(uint32_t address, const uint8_t* data, size_t count) = 0;
  virtual void read_bytes(uint32_t address, uint8_t* data, size_t count) = 0;
};

// Zero-wait-state memory made of disjoint regions (e.g. the DM6437's L2 at 0x10800000 and DDR2 at
// 0x80000000, SPRS345 memory map); an access outside every region is a MemoryFault.
class FlatMemory final : public Memory {
 public:
  void add_region(uint32_t base, uint32_t size);
  uint64_t read(uint32_t address, unsigned size) override;
  void write(uint32_t address, unsigned size, uint64_t value) override;
  void load_bytes(uint32_t address, const uint8_t* data, size_t count) override;
  void read_bytes(uint32_t address, uint8_t* data, size_t count) override;

 private:
  struct Region {
    uint32_t base;
    std::vector<uint8_t> bytes;
  };
  uint8_t* locate(uint32_t address, size_t count);
  std::vector<Region> regions_;
  Region* last_ = nullptr;  // the region of the previous access: most accesses repeat it
};

}  // namespace omninav::c64x
