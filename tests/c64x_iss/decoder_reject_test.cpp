// Words the simulator does not execute are rejected with their address and the word (never run
// as something else): reserved fields, floating-point (C67x) forms, compact-instruction fetch
// packets, and execution running off the end of memory.
#include <gtest/gtest.h>

#include <string>

#include "c64x_iss/cpu.hpp"
#include "c64x_iss/decoder.hpp"
#include "c64x_iss/memory.hpp"

namespace omninav::c64x {
namespace {

std::string decode_error(uint32_t word, uint32_t address) {
  try {
    decode(word, address);
  } catch (const DecodeError& e) {
    EXPECT_EQ(e.address, address);
    EXPECT_EQ(e.word, word);
    return e.what();
  }
  return "";
}

TEST(DecoderRejects, ReservedConditionRegister) {
  const std::string why = decode_error(0xE0000018u, 0x10800040u);  // creg 111 on a .L word
  EXPECT_NE(why.find("0xe0000018 at 0x10800040"), std::string::npos) << why;
  EXPECT_NE(why.find("reserved condition"), std::string::npos) << why;
}

TEST(DecoderRejects, FloatingPointForms) {
  // ADDSP .L1 (C67x, op 0x10 of the .L 1-or-2-source format) is not a C64x+ instruction.
  EXPECT_NE(decode_error(0x00000218u, 0x20u).find("unknown .L1 opcode"), std::string::npos);
}

TEST(DecoderRejects, NopWithStrayBits) {
  EXPECT_NE(decode_error(0x00100000u, 0x0u).find("NOP"), std::string::npos);  // bit 20 set
}

TEST(DecoderRejects, DoublewordLoadIntoAnOddRegister) {
  // LDDW .D1T1 *A8, A3:A2 with the register field odd (A3): not an encodable pair.
  const uint32_t word = (3u << 23) | (8u << 18) | (6u << 4) | (1u << 8) | (1u << 2);
  EXPECT_NE(decode_error(word, 0x0u).find("odd register"), std::string::npos);
}

TEST(DecoderRejects, HeaderBasedFetchPacket) {
  FlatMemory memory;
  memory.add_region(0, 0x100);
  memory.write(0x1c, 4, 0xE0000000u);  // word 7 is a compact-instruction header
  Cpu cpu(memory);
  try {
    cpu.packet_at(0);
    FAIL() << "a header-based fetch packet was accepted";
  } catch (const DecodeError& e) {
    EXPECT_EQ(e.address, 0x1cu);
    EXPECT_NE(std::string(e.what()).find("compact"), std::string::npos) << e.what();
  }
}

TEST(DecoderRejects, RunningOffTheEndOfMemory) {
  FlatMemory memory;
  memory.add_region(0, 0x20);  // one fetch packet of NOP 1: the next fetch is outside memory
  Cpu cpu(memory);
  EXPECT_THROW(cpu.run(0xFFFFFFF0u, 100), MemoryFault);
}

}  // namespace
}  // namespace omninav::c64x
