/* The recognizer's box sums (paper sec. 2, Step 3: the target-sized window with the most member
 * pixels): the summed-area table of a class map (class_map_uyvy.h), from which the member count
 * of any rectangle is four reads - counts[r][c] = the members of map rows < r and columns < c, as
 * firmware/app/fw_feature_shift.c keeps it (bring_counts_up_to_date) and the float reference's
 * ClassMembership (algo/recognition/class_membership.hpp). The recognizer suppresses accepted
 * blobs and rebuilds the table from the first changed row, so the kernel fills rows y_from + 1 ..
 * y_to from the map rows y_from .. y_to - 1 and the table row y_from, which must be valid
 * (row 0 is all zero).
 *
 * Inputs
 *   map            class map bytes, 0 or 1; row r at map + r * map_stride; any alignment
 *   map_stride     bytes per map row
 *   w              map columns, 1..BOX_COUNTS_MAX_W; the table has w + 1 columns
 *   y_from, y_to   0 <= y_from < y_to: the table rows y_from + 1 .. y_to are written
 *   counts         the table, int32, row r at counts + r * counts_stride; 4-byte aligned
 *   counts_stride  int32 per table row, >= w + 1
 * Formats: exact integer counts; (w + 1) * (rows) members <= 2^31 - 1 (no saturation needed
 *   for any frame up to 4096 x 4096). The intrinsic form adds four map bytes in one multiply
 *   (byte k of m * 0x01010101 is the sum of bytes 0..k): exact for bytes 0..63, which a class map's
 *   0 / 1 always is; the natural form adds any bytes.
 * Returns 0, or -1 (nothing written) when an argument breaks the restrictions above.
 * Intrinsic form: 4 pixels per step: one non-aligned word of map bytes, their running sums by one
 * MPY32 and four _extu, the row above by two non-aligned doubleword loads, four ADD each of the
 * row's running total and the row above, two non-aligned doubleword stores; 1..3 pixels left are
 * done one at a time. */
#ifndef OMNINAV_BOX_COUNTS_H
#define OMNINAV_BOX_COUNTS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define BOX_COUNTS_MAX_W 4096

int box_counts_rows_cn(const uint8_t *map, int map_stride, int w, int y_from, int y_to, int32_t *counts,
                       int counts_stride);
int box_counts_rows(const uint8_t *map, int map_stride, int w, int y_from, int y_to, int32_t *counts,
                    int counts_stride);

/* The shared argument check of both forms: 0 when valid, -1 otherwise. */
int box_counts_rows_check(int w, int y_from, int y_to, int counts_stride);

#ifdef __cplusplus
}
#endif

#endif
