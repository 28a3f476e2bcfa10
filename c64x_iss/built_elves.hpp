// The C64x+ ELFs this build made with the tic6x-elf toolchain (c64x_iss/target/CMakeLists.txt):
// "" when configure found no toolchain. An environment variable of the same name overrides each.
#pragma once

#include <string>

namespace omninav::c64x {

// firmware/vector_check and every kernel (OMNINAV_C64X_VECTOR_CHECK_ELF).
std::string vector_check_elf();
// The firmware itself as firmware/gcc/build.sh links it for the DM6437 (OMNINAV_C64X_FIRMWARE_ELF).
std::string firmware_elf();

}  // namespace omninav::c64x
