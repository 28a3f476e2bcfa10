#include "c64x_iss/vector_check_on_iss.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "c64x_iss/built_elves.hpp"
#include "c64x_iss/program_run.hpp"

namespace omninav::c64x {

int vector_check_on_iss(const std::string& vectors_dir, unsigned long random, unsigned long seed, std::ostream& out) {
  const std::string elf = vector_check_elf();
  if (elf.empty() || !std::filesystem::exists(elf))
    throw std::invalid_argument("vectors --on iss: no C64x+ build of vector_check (" +
                                (elf.empty() ? std::string("this build found no tic6x-elf toolchain") : elf + " is missing") +
                                "; ./dev toolchain, then ./dev build)");
  if (!std::filesystem::exists(std::filesystem::path(vectors_dir) / "index.txt"))
    throw std::invalid_argument("vectors --on iss: " + vectors_dir + "/index.txt not found");
  ProgramOptions options;
  options.args = {"vector_check", std::filesystem::absolute(vectors_dir).string(), "--random", std::to_string(random),
                  "--seed", std::to_string(seed)};
  const ProgramResult r = run_program(read_elf_file(elf), options, out);
  char line[160];
  std::snprintf(line, sizeof line, "iss: %llu cycles, %llu instructions simulated in %.1f s (%.1f Mcycles/s)\n",
                static_cast<unsigned long long>(r.cycles), static_cast<unsigned long long>(r.instructions), r.seconds,
                r.seconds > 0 ? double(r.cycles) / r.seconds / 1e6 : 0.0);
  out << line;
  return r.exit_status;
}

}  // namespace omninav::c64x
