#include "dsp_kernels/cycle_model/kernel_catalog.h"

#include "dsp_kernels/cycle_model/fmepf_plans.h"
#include "dsp_kernels/cycle_model/recognition_plans.h"

#include <stdio.h>

static cm_catalog_entry *next_entry(cm_catalog_entry *entries, size_t *n, size_t capacity, unsigned long calls) {
  cm_catalog_entry *e;
  if (*n >= capacity) return NULL;
  e = &entries[(*n)++];
  e->calls_per_landmark = calls;
  e->sizes[0] = '\0';
  return e;
}

/* One FMEPF step per landmark and frame (algo/tracking/fmepf_tracker.cpp): propagate the
 * particles, match the window over the search region (the score map), weigh the particles from
 * the score map, weigh them again around the refined match, resample. The ROI match is charged
 * for a model of CM_CATALOG_MODEL_BINS non-zero bins (its sparse form; the dense form, for larger
 * models, at its worst case: every column step updates the histogram). */
size_t cm_kernel_catalog(const cm_frame_sizes *sizes, cm_catalog_entry *entries, size_t capacity) {
  const unsigned bins = 1u << sizes->bins_log2, shift = 8u - sizes->bins_log2;
  const unsigned w = sizes->window_px, r = sizes->search_region_px, n = sizes->particles;
  size_t count = 0;
  cm_catalog_entry *e;
  if ((e = next_entry(entries, &count, capacity, 1)) != NULL) {
    cm_propagate_cv_plan(n, &e->plan);
    snprintf(e->sizes, sizeof e->sizes, "%u particles", n);
  }
  if ((e = next_entry(entries, &count, capacity, 1)) != NULL) {
    cm_roi_match_plan(0, r, r, w, w, shift, CM_CATALOG_MODEL_BINS, cm_roi_match_dense_max_updates(r, r, w, w),
                      &e->plan);
    snprintf(e->sizes, sizeof e->sizes, "%ux%u region, %ux%u window, %ux%u bins, %u model bins", r, r, w, w, bins,
             bins, CM_CATALOG_MODEL_BINS);
  }
  if ((e = next_entry(entries, &count, capacity, 2)) != NULL) {
    cm_particle_weights_plan(n, &e->plan);
    snprintf(e->sizes, sizeof e->sizes, "%u particles", n);
  }
  if ((e = next_entry(entries, &count, capacity, 1)) != NULL) {
    cm_resample_q31_plan(n, n > 0 ? n - 1u : 0u, &e->plan);
    snprintf(e->sizes, sizeof e->sizes, "%u particles", n);
  }
  return count;
}

size_t cm_other_kernel_catalog(const cm_frame_sizes *sizes, cm_catalog_entry *entries, size_t capacity) {
  const unsigned bins = 1u << sizes->bins_log2, shift = 8u - sizes->bins_log2, w = sizes->window_px;
  const unsigned fw = CM_RECOGNIZER_FRAME_W, fh = CM_RECOGNIZER_FRAME_H;
  size_t count = 0;
  cm_catalog_entry *e;
  if ((e = next_entry(entries, &count, capacity, 0)) != NULL) {
    cm_hist_uv_uyvy_plan(0, w, w, shift, &e->plan);
    snprintf(e->sizes, sizeof e->sizes, "%ux%u window, %ux%u bins (track start)", w, w, bins, bins);
  }
  if ((e = next_entry(entries, &count, capacity, 0)) != NULL) {
    cm_bhattacharyya_q15_plan(bins * bins, &e->plan);
    snprintf(e->sizes, sizeof e->sizes, "%u bins (track start)", bins * bins);
  }
  if ((e = next_entry(entries, &count, capacity, 0)) != NULL) {
    cm_class_map_uyvy_plan(0, fw, fh, &e->plan);
    snprintf(e->sizes, sizeof e->sizes, "%ux%u frame (recognition)", fw, fh);
  }
  if ((e = next_entry(entries, &count, capacity, 0)) != NULL) {
    cm_box_counts_rows_plan(fw, fh, &e->plan);
    snprintf(e->sizes, sizeof e->sizes, "%ux%u frame (recognition)", fw, fh);
  }
  return count;
}
