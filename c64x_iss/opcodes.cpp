#include "c64x_iss/opcodes.hpp"

#include <array>
#include <cctype>
#include <string>

namespace omninav::c64x {

namespace {
struct MnemonicTable {
  std::array<std::string, size_t(Op::kCount)> names;
  MnemonicTable() {
    const char* upper[] = {
#define OMNINAV_C64X_NAME(name) #name,
        OMNINAV_C64X_OPS(OMNINAV_C64X_NAME)
#undef OMNINAV_C64X_NAME
    };
    for (size_t i = 0; i < names.size(); ++i) {
      std::string s = upper[i];
      for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
      names[i] = s;
    }
    // Forms that share one mnemonic in the assembler.
    names[size_t(Op::MPY32LL)] = "mpy32";
    names[size_t(Op::DOTP2LL)] = "dotp2";
    names[size_t(Op::BREG)] = "b";
    names[size_t(Op::BIRP)] = "b";
    names[size_t(Op::BNRP)] = "b";
    names[size_t(Op::BNOPREG)] = "bnop";
    names[size_t(Op::MVCFROM)] = "mvc";
    names[size_t(Op::MVCTO)] = "mvc";
    names[size_t(Op::ADDL)] = "add";
    names[size_t(Op::SUBL)] = "sub";
  }
};
}  // namespace

const char* op_mnemonic(Op op) {
  static const MnemonicTable table;
  return table.names[size_t(op)].c_str();
}

const char* unit_name(Unit unit) {
  static const char* names[] = {".L1", ".L2", ".S1", ".S2", ".M1", ".M2", ".D1", ".D2", ""};
  return names[size_t(unit)];
}

}  // namespace omninav::c64x
