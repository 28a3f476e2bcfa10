/* Our kernels as the frame loop calls them, each with its cycle-model plan at given sizes: the
 * one list that `omninav cycles` prints and the SystemC budget charges. */
#ifndef OMNINAV_CYCLE_MODEL_KERNEL_CATALOG_H
#define OMNINAV_CYCLE_MODEL_KERNEL_CATALOG_H

#include "dsp_kernels/cycle_model/c64x_kernel_plan.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct cm_frame_sizes {
  unsigned window_px;        /* tracked window, square (paper: 30) */
  unsigned search_region_px; /* search region around the track, square */
  unsigned bins_log2;        /* histogram bins per axis = 2^bins_log2 */
  unsigned particles;        /* per landmark */
} cm_frame_sizes;

typedef struct cm_catalog_entry {
  char sizes[96];              /* e.g. "30x30 px, 16x16 bins" */
  unsigned long calls_per_landmark; /* per frame */
  c64x_kernel_plan plan;
} cm_catalog_entry;

#define CM_CATALOG_MAX 8
/* Non-zero bins of the tracked model the ROI match is charged for: the most in the committed
 * vectors (vectors/roi_match, rendered landmarks: 6 to 12 of 256). */
#define CM_CATALOG_MODEL_BINS 12u

/* Fills up to `capacity` entries (CM_CATALOG_MAX suffices); returns how many. */
size_t cm_kernel_catalog(const cm_frame_sizes *sizes, cm_catalog_entry *entries, size_t capacity);

/* Our kernels that run outside the per-landmark step (calls_per_landmark 0): the model histogram
 * and its Bhattacharyya coefficient when a track starts (window, bins), and the recognizer's class
 * map and box counts over its widest region, the whole PAL frame (CM_RECOGNIZER_FRAME_W x _H). */
#define CM_RECOGNIZER_FRAME_W 720u
#define CM_RECOGNIZER_FRAME_H 576u
size_t cm_other_kernel_catalog(const cm_frame_sizes *sizes, cm_catalog_entry *entries, size_t capacity);

#ifdef __cplusplus
}
#endif

#endif
