# The DM6437 application (app/) over its HAL (hal/hal.h). Two host-side builds of the same sources:
#   omninav_firmware_host          hal/host/ backend (linked into omninav_host: `omninav run
#                                  --engine firmware`, the tests); hal/soft/ does its EDMA copies
#   omninav_firmware_dm6437_model  the chip's own backend, hal/dm6437/hal_dm6437.c, built for the
#                                  SystemC model (OMNINAV_HAL_DM6437_MODEL: its register accesses
#                                  are TLM transactions, dm6437_access.h); systemc_model/ links it
# The chip's build uses hal/dm6437/ and TI's cl6x (firmware/ti/: toolchain file, linker command
# file, CCS project spec); scripts/firmware.sh checks those files on the host.
file(GLOB OMNINAV_FIRMWARE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.c)
file(GLOB OMNINAV_FIRMWARE_SOFT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hal/soft/*.c)
file(GLOB OMNINAV_FIRMWARE_HOST_HAL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hal/host/*.c)

function(omninav_firmware_library name)
  add_library(${name} STATIC ${OMNINAV_FIRMWARE_APP_SOURCES} ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC omninav_kernels omninav_tuning m)
  omninav_warnings(${name})
  # The sources must also build with TI CGT 7.4, which has no C99 mode: keep to declarations at
  # the top of blocks (scripts/firmware.sh checks strict C99 and C89 separately).
  target_compile_options(${name} PRIVATE -Wdeclaration-after-statement)
endfunction()

omninav_firmware_library(omninav_firmware_host ${OMNINAV_FIRMWARE_HOST_HAL} ${OMNINAV_FIRMWARE_SOFT_SOURCES})
if(OMNINAV_BUILD_SYSTEMC)
  omninav_firmware_library(omninav_firmware_dm6437_model ${CMAKE_CURRENT_SOURCE_DIR}/hal/dm6437/hal_dm6437.c)
  target_compile_definitions(omninav_firmware_dm6437_model PRIVATE OMNINAV_HAL_DM6437_MODEL)
  # Every libm call stays a call, so the model can charge each at the RTS's cost (no FPU on the
  # C64x+); the values are libm's either way, so the poses match the host build's.
  target_compile_options(omninav_firmware_dm6437_model PRIVATE -fno-builtin)
endif()
