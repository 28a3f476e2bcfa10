// Per-instruction table (instruction_cases.inc): each row's word, as GNU as encodes it, runs alone
// on the ISS and must leave the results SPRU732 gives (worked by hand, not by the simulator).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "c64x_iss/decoder.hpp"
#include "tests/c64x_iss/iss_harness.hpp"

namespace omninav::c64x::test {
namespace {

struct Expect {
  enum Kind { Reg, Mem, Ctrl } kind;
  uint32_t where;
  unsigned size;
  uint64_t value;
};
Expect R(uint8_t reg, uint64_t v) { return {Expect::Reg, reg, 4, v}; }
Expect M(uint32_t address, unsigned size, uint64_t v) { return {Expect::Mem, address, size, v}; }
Expect C(uint32_t ctrl, uint64_t v) { return {Expect::Ctrl, ctrl, 4, v}; }

struct Case {
  const char* text;
  uint32_t word;
  std::vector<Expect> expect;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.text; }

#define CASE(text, word, ...) {text, word, {__VA_ARGS__}},
const Case kCases[] = {
#include "tests/c64x_iss/instruction_cases.inc"
};
#undef CASE

std::string reg_name(uint32_t r) { return (r >= kRegB ? "B" : "A") + std::to_string(r % kRegB); }

class InstructionTable : public ::testing::TestWithParam<Case> {};

TEST_P(InstructionTable, LeavesTheResultsSpru732Gives) {
  const Case& c = GetParam();
  ASSERT_NE(c.word, 0u) << "word not filled in: run scripts/c64x_iss/assemble_cases.py";
  Machine m({c.word & ~1u});  // alone in its execute packet, then NOP 5 packets
  for (int packet = 0; packet < 3; ++packet) m.cpu.step();
  for (const Expect& e : c.expect) {
    char want[32];
    std::snprintf(want, sizeof want, "0x%llx", static_cast<unsigned long long>(e.value));
    switch (e.kind) {
      case Expect::Reg:
        EXPECT_EQ(m.cpu.reg(e.where), uint32_t(e.value)) << c.text << ": " << reg_name(e.where) << " should be " << want;
        break;
      case Expect::Mem:
        EXPECT_EQ(m.memory.read(e.where, e.size), e.value) << c.text << ": memory at " << e.where << " should be " << want;
        break;
      case Expect::Ctrl:
        EXPECT_EQ(m.cpu.control(e.where), uint32_t(e.value)) << c.text << ": control register " << e.where;
        break;
    }
  }
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string s = std::to_string(info.index) + "_";
  for (const char* p = info.param.text; *p; ++p) s += std::isalnum(static_cast<unsigned char>(*p)) ? *p : '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Spru732, InstructionTable, ::testing::ValuesIn(kCases), case_name);

// Every row names its mnemonic; the decoder must agree with GNU as about which instruction the
// word is (the disassembler comparison over whole ELFs is tools/c64x_objdump_check).
TEST(InstructionTable, DecoderNamesTheAssembledMnemonic) {
  for (const Case& c : kCases) {
    if (c.word == 0) continue;
    std::string text = c.text;
    if (text[0] == '[') text = text.substr(text.find(']') + 2);
    std::string mnemonic = text.substr(0, text.find(' '));
    if (mnemonic == "mvkl") mnemonic = "mvk";  // the assembler's alias of MVK
    const Insn in = decode(c.word, 0);
    EXPECT_EQ(mnemonic, op_mnemonic(in.op)) << c.text;
  }
}

}  // namespace
}  // namespace omninav::c64x::test
