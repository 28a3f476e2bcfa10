# C99 fixed-point kernels for the C64x+ (natural C *_cn.c beside intrinsic *.c) and the host
# emulation of TI intrinsics. Knows nothing above it (docs/README.md). Every .c below this folder is built.
file(GLOB_RECURSE OMNINAV_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(omninav_kernels STATIC ${OMNINAV_KERNEL_SOURCES})
target_include_directories(omninav_kernels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(omninav_kernels PUBLIC m)
omninav_warnings(omninav_kernels)

# Census variant (c6x/c6x_census.h): the intrinsic kernel forms (fmepf/ and recognition/<name>.c, not *_cn.c nor the
# shared fmepf_*.c support files) compiled again with OMNINAV_C6X_CENSUS, so each intrinsic counts;
# their names get a _census suffix (c6x/c6x_census_names.h) and both variants link side by side.
file(GLOB OMNINAV_CENSUS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fmepf/*.c
     ${CMAKE_CURRENT_SOURCE_DIR}/recognition/*.c)
list(FILTER OMNINAV_CENSUS_SOURCES EXCLUDE REGEX "(_cn\\.c|/fmepf_[^/]*\\.c)$")
add_library(omninav_kernels_census STATIC ${OMNINAV_CENSUS_SOURCES})
target_compile_definitions(omninav_kernels_census PRIVATE OMNINAV_C6X_CENSUS)
target_link_libraries(omninav_kernels_census PUBLIC omninav_kernels)
omninav_warnings(omninav_kernels_census)
