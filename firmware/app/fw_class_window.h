/* The colour-class tests on a tracked landmark's window (--window auto, the reference's
 * multi_landmark_tracker.cpp: class_members, class_centroid, refit_window), read straight from the
 * frame: a pixel is a member when its pair's (U, V) lies in the landmark's colour box widened by
 * TUNING_RECOGNIZER_BOX_TOLERANCE (algo/recognition/class_membership.cpp). Rectangles are clipped
 * to the frame; sums are integers in the reference's order, so the counts, centroids and extents
 * are the reference's to the bit. No buffer: the few thousand pixels of a window are read in the
 * DDR2 frame. */
#ifndef OMNINAV_FIRMWARE_FW_CLASS_WINDOW_H
#define OMNINAV_FIRMWARE_FW_CLASS_WINDOW_H

#include "firmware/app/fw_feature_shift.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The side x side window centred at (cu, cv): top-left lround(c - (side - 1) / 2). */
fw_rect fw_class_window_at(double cu, double cv, int side);

/* Members of the colour class in `rect`. */
int fw_class_count(const hal_frame *frame, const fw_color_box *box, fw_rect rect);

/* The reference's class centroid of a track: mean shift of the members' centroid in a side x side
 * window from (*cu, *cv), over the members within one window of the start (TUNING_RECOGNIZER_MEAN_
 * SHIFT_ITERATIONS steps, settled below 0.05 px); *cu, *cv updated in place. */
void fw_class_centroid(const hal_frame *frame, const fw_color_box *box, int side, double *cu, double *cv);

/* The window side the rule (tuning/window_size_rule.h) fits to the members within one window
 * `side` of (cu, cv): the reference's refit measure. */
int fw_class_fitted_side(const hal_frame *frame, const fw_color_box *box, int side, double cu, double cv);

#ifdef __cplusplus
}
#endif

#endif
