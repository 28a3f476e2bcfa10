/* Census build names: with OMNINAV_C6X_CENSUS every intrinsic kernel is compiled as <name>_census
 * (library omninav_kernels_census) so it links beside the normal <name>. c6x_intrinsics.h
 * includes this first in a census build; a C/C++ file that wants to call the census variants
 * includes it before the kernel headers:
 *   #include "dsp_kernels/c6x/c6x_census_names.h"
 *   #include "dsp_kernels/fmepf/hist_uv_uyvy.h"     // hist_uv_uyvy() now means hist_uv_uyvy_census()
 * Only the intrinsic forms are renamed (natural-C *_cn and shared helpers keep their names). */
#ifndef OMNINAV_C6X_CENSUS_NAMES_H
#define OMNINAV_C6X_CENSUS_NAMES_H

#define hist_uv_uyvy hist_uv_uyvy_census
#define bhattacharyya_q15 bhattacharyya_q15_census
#define roi_match roi_match_census
#define roi_match_dense roi_match_dense_census
#define particle_weights particle_weights_census
#define resample_q31 resample_q31_census
#define propagate_cv propagate_cv_census
#define class_map_uyvy class_map_uyvy_census
#define box_counts_rows box_counts_rows_census

#endif
