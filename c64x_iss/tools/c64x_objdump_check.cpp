// c64x_objdump_check LISTING...: compares the ISS decoder with binutils on every instruction of
// `tic6x-elf-objdump -d` listings; prints each disagreement and a count. Exit 0 when they agree
// on every word, 1 otherwise, 2 for an unreadable listing.
#include <fstream>
#include <iostream>

#include "c64x_iss/objdump_check.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: c64x_objdump_check LISTING...\n";
    return 2;
  }
  size_t instructions = 0, errors = 0;
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i]);
    if (!in) {
      std::cerr << "omninav: error: cannot read " << argv[i] << "\n";
      return 2;
    }
    const auto r = omninav::c64x::compare_with_objdump(in);
    for (const auto& e : r.errors) std::cout << argv[i] << ": " << e << "\n";
    instructions += r.instructions;
    errors += r.errors.size();
  }
  std::cout << "c64x_objdump_check: " << instructions << " instructions, " << errors << " disagreements\n";
  return errors == 0 && instructions > 0 ? 0 : 1;
}
