// `omninav vectors --check DIR --on iss`: firmware/vector_check, built for the C64x+ by
// tic6x-elf-gcc (c64x_iss/target/CMakeLists.txt), run on the ISS over the vector folder and
// `random` seeded cases per kernel. Its report (a PASS/FAIL line per case, per-kernel TSCL cycles
// of both forms beside the cycle model) goes to out, then the simulator's own line.
#pragma once

#include <ostream>
#include <string>

namespace omninav::c64x {

// vector_check's exit status (0: every case passes, 1: a mismatch). Throws std::invalid_argument
// when the ELF is missing and the ISS's errors when the simulation faults.
int vector_check_on_iss(const std::string& vectors_dir, unsigned long random, unsigned long seed, std::ostream& out);

}  // namespace omninav::c64x
