# The tuning rules both builds compile (C89-clean, tuning/*.h): linked by the float reference
# (algo/) and by the firmware (firmware/), so the two fit the very same windows.
add_library(omninav_tuning STATIC window_size_rule.c)
target_include_directories(omninav_tuning PUBLIC ${PROJECT_SOURCE_DIR})
omninav_warnings(omninav_tuning)
