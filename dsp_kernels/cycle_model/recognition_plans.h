/* Cycle-model plans of the recognizer's kernels (dsp_kernels/recognition/, the intrinsic forms),
 * read off the source as fmepf_plans.h's are: intrinsic operations carry the intrinsic's name
 * (the census of the kernel must count the same), plain C operations their C64x+ mnemonic. */
#ifndef OMNINAV_CYCLE_MODEL_RECOGNITION_PLANS_H
#define OMNINAV_CYCLE_MODEL_RECOGNITION_PLANS_H

#include "dsp_kernels/cycle_model/c64x_kernel_plan.h"

#ifdef __cplusplus
extern "C" {
#endif

/* class_map_uyvy(x0, w, h): only x0's parity matters to the loop structure. */
void cm_class_map_uyvy_plan(int x0, unsigned w, unsigned h, c64x_kernel_plan *plan);
/* box_counts_rows(w, y_to - y_from = rows). */
void cm_box_counts_rows_plan(unsigned w, unsigned rows, c64x_kernel_plan *plan);

#ifdef __cplusplus
}
#endif

#endif
