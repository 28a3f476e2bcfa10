// c64x_run ELF [ARGS...]: runs a C6000 program (newlib, linked with c64x_iss/target/iss.ld) on the
// ISS; its stdout/stderr appear here, then one line "c64x_run: N cycles, M instructions, S s
// (R Mcycles/s)" on stderr. Exit status: the program's, 2 for bad input, 3 when the simulation
// stops on a fault (the message names the address and word).
#include <cstdio>
#include <iostream>

#include "c64x_iss/cpu.hpp"
#include "c64x_iss/program_run.hpp"

int main(int argc, char** argv) {
  using namespace omninav::c64x;
  if (argc < 2) {
    std::cerr << "usage: c64x_run ELF [ARGS...]\n";
    return 2;
  }
  ProgramOptions options;
  for (int i = 1; i < argc; ++i) options.args.emplace_back(argv[i]);
  try {
    const ElfImage image = read_elf_file(argv[1]);
    const ProgramResult r = run_program(image, options, std::cout);
    std::cout.flush();
    std::fprintf(stderr, "c64x_run: %llu cycles, %llu instructions, %.2f s (%.1f Mcycles/s)\n",
                 static_cast<unsigned long long>(r.cycles), static_cast<unsigned long long>(r.instructions),
                 r.seconds, r.seconds > 0 ? double(r.cycles) / r.seconds / 1e6 : 0.0);
    return r.exit_status;
  } catch (const ElfError& e) {
    std::cerr << "omninav: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cout.flush();
    std::cerr << "omninav: error: " << e.what() << "\n";
    return 3;
  }
}
