#include "c64x_iss/built_elves.hpp"

#include <cstdlib>

#ifndef OMNINAV_C64X_VECTOR_CHECK_ELF
#define OMNINAV_C64X_VECTOR_CHECK_ELF ""
#endif
#ifndef OMNINAV_C64X_FIRMWARE_ELF
#define OMNINAV_C64X_FIRMWARE_ELF ""
#endif

namespace omninav::c64x {

namespace {
std::string from_environment_or(const char* name, const char* built) {
  if (const char* e = std::getenv(name)) return e;
  return built;
}
}  // namespace

std::string vector_check_elf() { return from_environment_or("OMNINAV_C64X_VECTOR_CHECK_ELF", OMNINAV_C64X_VECTOR_CHECK_ELF); }
std::string firmware_elf() { return from_environment_or("OMNINAV_C64X_FIRMWARE_ELF", OMNINAV_C64X_FIRMWARE_ELF); }

}  // namespace omninav::c64x
