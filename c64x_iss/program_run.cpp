#include "c64x_iss/program_run.hpp"

#include <chrono>

#include "c64x_iss/cio_host.hpp"
#include "c64x_iss/cpu.hpp"

namespace omninav::c64x {

namespace {
constexpr uint32_t kArgsArea = kDdr2Base + kDdr2Size - 0x1000u;  // iss.ld keeps the stack below

// Writes argv strings and the pointer array into the top page of DDR2; returns argv.
uint32_t place_arguments(Memory& memory, const std::vector<std::string>& args) {
  uint32_t at = kArgsArea + uint32_t(4 * (args.size() + 1));
  std::vector<uint32_t> pointers;
  for (const std::string& a : args) {
    if (at + a.size() + 1 > kDdr2Base + kDdr2Size) throw ExecutionError("c64x program: arguments exceed 4 KiB");
    pointers.push_back(at);
    memory.load_bytes(at, reinterpret_cast<const uint8_t*>(a.c_str()), a.size() + 1);
    at += uint32_t(a.size() + 1);
  }
  pointers.push_back(0);
  for (size_t i = 0; i < pointers.size(); ++i) memory.write(kArgsArea + uint32_t(4 * i), 4, pointers[i]);
  return kArgsArea;
}
}  // namespace

ProgramResult run_program(const ElfImage& image, const ProgramOptions& options, std::ostream& out) {
  FlatMemory memory;
  memory.add_region(kL2Base, kL2Size);
  memory.add_region(kDdr2Base, kDdr2Size);
  image.load_into(memory);
  const uint32_t cio = image.symbol("C$$IO$$"), exit = image.symbol("C$$EXIT"), main = image.symbol("main");
  const uint32_t buffer = image.symbol("_CIOBUF_");
  CioHost host(options.root, out);
  Cpu cpu(memory);
  cpu.set_pc(image.entry);
  cpu.set_breakpoints({cio, exit, main});
  const auto t0 = std::chrono::steady_clock::now();
  bool at_main = false;
  for (;;) {
    const uint64_t left = options.max_cycles > cpu.cycles() ? options.max_cycles - cpu.cycles() : 0;
    const StopReason why = cpu.run(0xFFFFFFFFu, left);
    if (why == StopReason::CycleLimit)
      throw ExecutionError("c64x program: still running after " + std::to_string(options.max_cycles) + " cycles");
    if (why == StopReason::Idle) throw ExecutionError("c64x program: IDLE with no interrupt to wake it");
    if (why == StopReason::ReachedAddress) throw ExecutionError("c64x program: jumped to 0xffffffff");
    if (cpu.pc() == exit) break;
    if (cpu.pc() == main && !at_main) {
      at_main = true;
      cpu.set_reg(4, uint32_t(options.args.size()));
      cpu.set_reg(kRegB + 4, place_arguments(memory, options.args));
    } else if (cpu.pc() == cio) {
      host.serve(memory, buffer);
    }
    cpu.step();  // past the breakpoint
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return ProgramResult{int32_t(cpu.reg(4)), cpu.cycles(), cpu.instructions(), seconds};
}

}  // namespace omninav::c64x
