/* The firmware's landmark recognition: region of feature shift (paper sec. 2, Fig. 1) exactly as
 * algo/recognition/feature_shift_recognizer.cpp over class_membership.cpp reads it (Steps 1-3 with
 * mean shift, the compactness test, Step 3's noise-scaled growth and box match on a summed-area
 * count table, reject-and-retry with 8-connected blob suppression, several detections per colour),
 * with the parameters of tuning/omninav_tuning.h.
 *
 * Memory: the class mask (1 byte per pixel of the searched area) and its summed-area count table
 * (int32) of a whole PAL frame are 0.4 MB and 1.7 MB: they live in DDR2 (section .ddr2data,
 * symbols fw_ddr2_*), as does the blob fill's stack. The mask is built by the class_map_uyvy kernel
 * (dsp_kernels/recognition/) on bands of frame rows EDMA'd into L2 (the tracker's ROI buffer, idle
 * while recognition runs), the count table by box_counts_rows from the first changed row down; the
 * rest (centroid rescans, the best-box scan, suppression) is C over the mask, its visited pixels and
 * positions counted for the budget (hal_work_done's items). Static memory only; limits FW_FRAME_MAX_W x FW_FRAME_MAX_H and
 * FW_RECOGNIZER_MAX_DETECTIONS. */
#ifndef OMNINAV_FIRMWARE_FW_FEATURE_SHIFT_H
#define OMNINAV_FIRMWARE_FW_FEATURE_SHIFT_H

#include "firmware/app/fw_site.h"
#include "firmware/hal/hal.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FW_RECOGNIZER_MAX_DETECTIONS 8

typedef struct fw_rect {
  int x, y, w, h;
} fw_rect;

/* a & b (cv::Rect's &): all zero when they do not overlap. */
fw_rect fw_rect_intersect(fw_rect a, fw_rect b);

typedef struct fw_blob {
  double u, v;      /* sub-pixel: member centroid in the window */
  double score;     /* member share of the window, 0..1 */
  double size_px;   /* equivalent disc diameter 2 sqrt(members / pi) */
  int window_px;    /* the target window it was accepted in */
  int members;      /* member pixels of twice that window: the blob's */
  double extent_px; /* the blob's length along its major axis (fw_blob_moments.h) */
} fw_blob;

/* A blob a tracker follows (feature_shift_recognizer.hpp, FollowedBlob): every blob with a member
 * in the `side`-pixel square at (u, v) is set aside before Step 1, so that with many landmarks of
 * one colour the detections go to those not yet tracked. */
typedef struct fw_followed {
  double u, v;
  int side;
} fw_followed;

/* Every blob of colour class `color` found in `area` (clipped to the frame), best score first,
 * starting Step 1 at (centre_u, centre_v); window_px the target window side. l2 (l2_bytes, 8-byte
 * aligned; may be null: the frame is then read in DDR2) receives bands of the area's frame rows by
 * EDMA (channel 0) for the class map kernel. max_window_px >
 * window_px: landmarks of any apparent size (the reference's RecognizerConfig::max_window_px) -
 * Step 2 doubles the window, up to this side, while a candidate with enough members is not
 * compact, and a blob that still fills half of the largest window is a large patch. The
 * `followed_count` blobs of `followed` (may be null when 0) are never detected. Returns the count. */
int fw_feature_shift_detect(const hal_frame *frame, const fw_color_box *color, int window_px, int max_window_px,
                            double centre_u, double centre_v, fw_rect area, const fw_followed *followed,
                            unsigned followed_count, uint8_t *l2, uint32_t l2_bytes,
                            fw_blob found[FW_RECOGNIZER_MAX_DETECTIONS]);

#ifdef __cplusplus
}
#endif

#endif
