#include "c64x_iss/objdump_check.hpp"

#include <cctype>
#include <cstdio>
#include <map>
#include <regex>
#include <sstream>

#include "c64x_iss/decoder.hpp"

namespace omninav::c64x {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// binutils spells a few operations by an assembler alias of the encoding.
std::string canonical(const std::string& mnemonic) {
  static const std::map<std::string, std::string> aliases = {
      {"mvkl", "mvk"}, {"mvklh", "mvkh"}, {"zero", "?"}, {"mv", "?"}, {"neg", "sub"}, {"not", "xor"},
  };
  const auto it = aliases.find(mnemonic);
  return it == aliases.end() ? mnemonic : it->second;
}

}  // namespace

ObjdumpComparison compare_with_objdump(std::istream& listing) {
  // "  18:	018432f8 	sub .L1X b1,a1,a3" (binutils prints the word, then the instruction)
  static const std::regex line_re(R"(^\s*([0-9a-f]+):\s+([0-9a-f]{8})\s+(.*)$)");
  ObjdumpComparison result;
  std::string line;
  std::smatch m;
  while (std::getline(listing, line)) {
    if (!std::regex_match(line, m, line_re)) continue;
    const uint32_t address = uint32_t(std::stoul(m[1], nullptr, 16));
    const uint32_t word = uint32_t(std::stoul(m[2], nullptr, 16));
    std::istringstream text(m[3].str());
    std::string token, mnemonic, unit;
    while (text >> token) {
      if (token == "||" || token[0] == '[') continue;
      mnemonic = lower(token);
      if (text >> token && token[0] == '.') unit = token.substr(0, 3);
      break;
    }
    if (mnemonic.empty() || mnemonic[0] == '.' || mnemonic[0] == '<') continue;  // data, not code
    ++result.instructions;
    char where[40];
    std::snprintf(where, sizeof where, "0x%08x 0x%08x: ", address, word);
    try {
      const Insn in = decode(word, address);
      const std::string expect = canonical(mnemonic);
      const std::string ours = op_mnemonic(in.op), our_unit = unit_name(in.unit);
      const bool name_ok = expect == "?" || expect == ours;
      const bool unit_ok = unit.empty() || lower(unit) == lower(our_unit);
      if (!name_ok || !unit_ok)
        result.errors.push_back(std::string(where) + "objdump '" + mnemonic + " " + unit + "', iss '" + ours + " " +
                                our_unit + "'");
    } catch (const DecodeError& e) {
      result.errors.push_back(std::string(where) + "objdump '" + mnemonic + " " + unit + "', iss rejects: " + e.what());
    }
  }
  return result;
}

}  // namespace omninav::c64x
