// A whole program through the runner (c64x_iss/program_run.hpp): data/cio_hello.elf (assembled
// and linked by binutils from data/cio_hello.s with c64x_iss/target/iss.ld) reads argc at main,
// prints through a CIO write and stops at C$$EXIT with A4 = 7.
#include <gtest/gtest.h>

#include <sstream>

#include "c64x_iss/cpu.hpp"
#include "c64x_iss/program_run.hpp"

namespace omninav::c64x {
namespace {

const std::string kElf = std::string(OMNINAV_SOURCE_DIR) + "/tests/c64x_iss/data/cio_hello.elf";

TEST(ProgramRun, CioWriteReachesTheHostAndExitStatusIsA4) {
  ProgramOptions options;
  options.args = {"cio_hello", "a", "b"};
  std::ostringstream out;
  const ProgramResult r = run_program(read_elf_file(kElf), options, out);
  EXPECT_EQ(out.str(), "hello, argc=3\n");
  EXPECT_EQ(r.exit_status, 7);
  EXPECT_GT(r.cycles, 13u * 6u);  // the copy loop alone is 13 iterations of 6+ cycles
}

TEST(ProgramRun, RunawayProgramStopsAtTheCycleLimit) {
  ProgramOptions options;
  options.args = {"cio_hello"};
  options.max_cycles = 50;  // fewer than the program needs
  std::ostringstream out;
  EXPECT_THROW(run_program(read_elf_file(kElf), options, out), ExecutionError);
}

TEST(ProgramRun, UnreadableElfIsAnElfError) {
  EXPECT_THROW(read_elf_file(std::string(OMNINAV_SOURCE_DIR) + "/tests/c64x_iss/data/no_such.elf"), ElfError);
}

}  // namespace
}  // namespace omninav::c64x
