# Floating-point reference library: camera models, colour, recognizer, trackers, map, localizer.
# Knows nothing of files, CLIs or the DSP (docs/README.md). Every .cpp below this folder is built.
file(GLOB_RECURSE OMNINAV_ALGO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(omninav_algo STATIC ${OMNINAV_ALGO_SOURCES})
target_include_directories(omninav_algo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(omninav_algo PUBLIC omninav_tuning Eigen3::Eigen opencv_core opencv_imgproc)
omninav_warnings(omninav_algo)
