/* The length of a blob along its major axis from its member pixels' moments: 4 sqrt(lambda_max) of
 * their coordinate covariance, + 1/12 per axis for a pixel's own width (a uniform disc of diameter
 * d: d; an ellipse: its major axis) - algo/recognition/class_membership.cpp, major_extent, in the
 * same double operations in the same order, so the firmware fits the very window side
 * (tuning/window_size_rule.h) the reference fits to the same pixels. */
#ifndef OMNINAV_FIRMWARE_FW_BLOB_MOMENTS_H
#define OMNINAV_FIRMWARE_FW_BLOB_MOMENTS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Integer sums of integer offsets: the reference's double sums to the bit (every partial sum is an
 * integer far below 2^53), without a run-time-support double operation per pixel. */
typedef struct fw_blob_moments {
  int64_t n, sx, sy, sxx, syy, sxy; /* offsets from the scanned rectangle's corner keep them small */
} fw_blob_moments;

void fw_blob_moments_clear(fw_blob_moments *m);
void fw_blob_moments_add(fw_blob_moments *m, int dx, int dy);
/* 0 below 2 members. */
double fw_blob_major_extent(const fw_blob_moments *m);

#ifdef __cplusplus
}
#endif

#endif
