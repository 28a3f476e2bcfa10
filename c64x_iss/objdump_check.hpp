// The decoder checked against binutils' disassembler: every instruction line of a
// `tic6x-elf-objdump -d` listing (address, the word's bytes, the mnemonic and unit binutils
// decodes) is decoded here too and must name the same operation on the same functional unit.
#pragma once

#include <istream>
#include <string>
#include <vector>

namespace omninav::c64x {

struct ObjdumpComparison {
  size_t instructions = 0;          // listing lines compared
  std::vector<std::string> errors;  // "0x10800040 0x0280a35a: objdump 'dotp2 .M1X', iss 'dotpn2 .M1'"
};

ObjdumpComparison compare_with_objdump(std::istream& listing);

}  // namespace omninav::c64x
