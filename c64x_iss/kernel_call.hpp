// Calling a C function of a loaded C6000 ELF the way the C6000 EABI does (SPRAB89 3.3-3.4, the
// calling convention TI's and GNU's compilers share): the first ten 32-bit arguments in A4, B4,
// A6, B6, A8, B8, A10, B10, A12, B12; the return address in B3; the return value in A4; the
// stack pointer B15 (8-byte aligned, growing down); the data page pointer B14.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "c64x_iss/cpu.hpp"

namespace omninav::c64x {

struct CallResult {
  uint32_t value = 0;      // A4
  uint64_t cycles = 0;     // from the first issue cycle to the return landing at the sentinel
  uint64_t instructions = 0;
};

struct CallSetup {
  uint32_t stack_top = 0;       // B15 at entry
  uint32_t data_page = 0;       // B14 at entry
  uint32_t return_sentinel = 0;  // never executed: the call ends when the return branch lands here
  uint64_t max_cycles = 50'000'000;
};

// Runs function(args...) to its return. Throws ExecutionError if it does not return within
// max_cycles, idles, or corrupts the callee-saved registers (A10-A15, B10-B15 per the EABI).
CallResult call_function(Cpu& cpu, uint32_t function, const std::vector<uint32_t>& args, const CallSetup& setup);

}  // namespace omninav::c64x
