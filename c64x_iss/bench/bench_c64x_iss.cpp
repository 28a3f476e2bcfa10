// Speed of the ISS in simulated cycles per second (issue 16 asks >= 10 million): a loop of
// full execute packets (eight instructions, a BDEC and a NOP 5 per six cycles) from
// tests/c64x_iss/program_cases.inc. A benchmark, not a test: ./dev bench prints it.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "tests/c64x_iss/iss_harness.hpp"

namespace {

#define PROGRAM(name, text, ...) {#name, std::vector<uint32_t> __VA_ARGS__},
const std::map<std::string, std::vector<uint32_t>> kPrograms = {
#include "tests/c64x_iss/program_cases.inc"
};
#undef PROGRAM

void BM_IssFullPacketLoop(benchmark::State& state) {
  const std::vector<uint32_t>& code = kPrograms.at("benchmark_loop");
  uint64_t cycles = 0;
  for (auto _ : state) {
    omninav::c64x::test::Machine m(code);
    m.cpu.run(uint32_t(4 * code.size()), 1u << 30);
    cycles += m.cpu.cycles();
  }
  state.counters["sim_cycles_per_s"] = benchmark::Counter(double(cycles), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_IssFullPacketLoop)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
