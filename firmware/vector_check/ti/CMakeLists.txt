# The vector runner for the DM6437 with TI's cl6x (firmware/vector_check/README.md), beside the
# firmware's own TI build (firmware/ti/: the same toolchain file). A project of its own, never part
# of the host build; the source list is explicit so that check_ti_files.sh can hold it against the
# CCS project spec (vector_check.projectspec). NOT run here: no cl6x on this machine.
cmake_minimum_required(VERSION 3.25)
project(vector_check_dm6437 C)

get_filename_component(OMNINAV_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)

set(VECTOR_CHECK_SOURCES
  firmware/vector_check/vector_check.c
  firmware/vector_check/vc_case.c
  firmware/vector_check/vc_kernels.c
  dsp_kernels/fmepf/bhattacharyya.c
  dsp_kernels/fmepf/bhattacharyya_cn.c
  dsp_kernels/fmepf/fmepf_model.c
  dsp_kernels/fmepf/fmepf_roi_slots.c
  dsp_kernels/fmepf/fmepf_scalar.c
  dsp_kernels/fmepf/fmepf_tables.c
  dsp_kernels/fmepf/hist_uv_uyvy.c
  dsp_kernels/fmepf/hist_uv_uyvy_cn.c
  dsp_kernels/fmepf/particle_weights.c
  dsp_kernels/fmepf/particle_weights_cn.c
  dsp_kernels/fmepf/propagate_cv.c
  dsp_kernels/fmepf/propagate_cv_cn.c
  dsp_kernels/fmepf/resample_q31.c
  dsp_kernels/fmepf/resample_q31_cn.c
  dsp_kernels/fmepf/roi_match.c
  dsp_kernels/fmepf/roi_match_cn.c
  dsp_kernels/fmepf/roi_match_dense.c
  dsp_kernels/fmepf/roi_match_dense_cn.c
  dsp_kernels/recognition/box_counts.c
  dsp_kernels/recognition/box_counts_cn.c
  dsp_kernels/recognition/class_map_uyvy.c
  dsp_kernels/recognition/class_map_uyvy_cn.c
  dsp_kernels/cycle_model/c64x_kernel_plan.c
  dsp_kernels/cycle_model/c64x_loop_model.c
  dsp_kernels/cycle_model/c64x_ops.c
  dsp_kernels/cycle_model/cm_bhattacharyya_q15.c
  dsp_kernels/cycle_model/cm_hist_uv_uyvy.c
  dsp_kernels/cycle_model/cm_particle_weights.c
  dsp_kernels/cycle_model/cm_propagate_cv.c
  dsp_kernels/cycle_model/cm_resample_q31.c
  dsp_kernels/cycle_model/cm_roi_match.c
  dsp_kernels/cycle_model/cm_roi_match_dense.c
  dsp_kernels/cycle_model/cm_box_counts.c
  dsp_kernels/cycle_model/cm_class_map_uyvy.c
)
list(TRANSFORM VECTOR_CHECK_SOURCES PREPEND "${OMNINAV_ROOT}/")

add_executable(vector_check_dm6437 ${VECTOR_CHECK_SOURCES})
set_target_properties(vector_check_dm6437 PROPERTIES SUFFIX ".out")
target_include_directories(vector_check_dm6437 PRIVATE "${OMNINAV_ROOT}")
target_link_options(vector_check_dm6437 PRIVATE "-m${CMAKE_BINARY_DIR}/vector_check_dm6437.map"
  "${CMAKE_CURRENT_SOURCE_DIR}/vector_check.cmd")
target_link_libraries(vector_check_dm6437 PRIVATE rts64plus.lib)
