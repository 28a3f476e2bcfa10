#include "c64x_iss/kernel_call.hpp"

namespace omninav::c64x {

namespace {
constexpr uint8_t kArgumentRegisters[10] = {4, kRegB + 4, 6, kRegB + 6, 8, kRegB + 8, 10, kRegB + 10, 12, kRegB + 12};
constexpr uint8_t kCalleeSaved[] = {10, 11, 12, 13, 14, 15, kRegB + 10, kRegB + 11, kRegB + 12, kRegB + 13, kRegB + 14, kRegB + 15};
}  // namespace

CallResult call_function(Cpu& cpu, uint32_t function, const std::vector<uint32_t>& args, const CallSetup& setup) {
  if (args.size() > 10) throw ExecutionError("c64x call: more than ten arguments need the stack (not supported)");
  for (size_t i = 0; i < args.size(); ++i) cpu.set_reg(kArgumentRegisters[i], args[i]);
  cpu.set_reg(kRegB + 3, setup.return_sentinel);
  cpu.set_reg(kRegB + 15, setup.stack_top & ~7u);
  cpu.set_reg(kRegB + 14, setup.data_page);
  uint32_t saved[sizeof kCalleeSaved];
  for (size_t i = 0; i < sizeof kCalleeSaved; ++i) saved[i] = cpu.reg(kCalleeSaved[i]);
  cpu.set_pc(function);
  const uint64_t start_cycles = cpu.cycles(), start_insns = cpu.instructions();
  const StopReason why = cpu.run(setup.return_sentinel, setup.max_cycles);
  if (why == StopReason::CycleLimit)
    throw ExecutionError("c64x call: no return within " + std::to_string(setup.max_cycles) + " cycles");
  if (why == StopReason::Idle) throw ExecutionError("c64x call: the function executed IDLE");
  for (size_t i = 0; i < sizeof kCalleeSaved; ++i)
    if (cpu.reg(kCalleeSaved[i]) != saved[i])
      throw ExecutionError("c64x call: callee-saved register " +
                           std::string(kCalleeSaved[i] >= kRegB ? "B" : "A") +
                           std::to_string(kCalleeSaved[i] % kRegB) + " not restored");
  return CallResult{cpu.reg(4), cpu.cycles() - start_cycles, cpu.instructions() - start_insns};
}

}  // namespace omninav::c64x
