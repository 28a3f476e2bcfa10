// Running a whole C6000 program (a newlib/libgloss executable linked with c64x_iss/target/iss.ld)
// on the ISS from its entry point: its C I/O through CioHost, argc/argv handed to main as a
// loader would (A4, B4 at main's first instruction), until it reaches C$$EXIT (libgloss _exit).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "c64x_iss/elf_image.hpp"

namespace omninav::c64x {

// The memory the program sees (SPRS345 DM6437 map): L2 RAM and DDR2, zero wait states here.
constexpr uint32_t kL2Base = 0x10800000u, kL2Size = 0x20000u;
constexpr uint32_t kDdr2Base = 0x80000000u, kDdr2Size = 0x04000000u;

struct ProgramOptions {
  std::vector<std::string> args;  // argv[0] first
  std::string root = ".";         // host folder relative paths of the program resolve against
  uint64_t max_cycles = 20'000'000'000ull;
};

struct ProgramResult {
  int exit_status = 0;  // A4 at C$$EXIT (the argument of _exit)
  uint64_t cycles = 0, instructions = 0;
  double seconds = 0;   // host wall time of the simulation
};

// Throws ExecutionError / DecodeError / MemoryFault with the address at fault.
ProgramResult run_program(const ElfImage& image, const ProgramOptions& options, std::ostream& out);

}  // namespace omninav::c64x
