/* The recognizer's class map (paper sec. 2, Table 1: a pixel belongs to a colour class when its
 * (U, V) lies in the class's box): one byte per pixel of an area of a UYVY 4:2:2 frame, 1 for a
 * member and 0 otherwise, pixel x taking the U, V of its pair (x & ~1) - the member mask of
 * firmware/app/fw_feature_shift.c (build_mask) and of the float reference's ClassMembership
 * (algo/recognition/class_membership.hpp), whose box sums and centroids read it.
 *
 * Inputs
 *   uyvy        byte 0 of row 0 of the frame; any alignment
 *   stride      bytes per frame row
 *   x0, y0      top-left pixel of the area, x0 may be odd (its first pixel is half a pair); >= 0
 *   w, h        area size in pixels, 1..CLASS_MAP_MAX_SIDE each
 *   box         the class box, inclusive, already widened by any tolerance and clamped to 0..255:
 *               members have box[0] <= U <= box[1] and box[2] <= V <= box[3] (lo > hi: no member)
 *   mask        out: h rows of w bytes, row r at mask + r * mask_stride; any alignment
 *   mask_stride bytes per mask row, >= w
 * Formats: the map is bytes 0 / 1 (the box sums add them). No rounding, no saturation.
 * Returns 0, or -1 (nothing written) when an argument breaks the restrictions above.
 * Intrinsic form: 4 pairs (16 bytes, two non-aligned doubleword loads) per step: _packl4 gathers
 * U0 V0 U1 V1 of two pairs into one word, two _cmpgtu4 against the packed bounds give the four
 * out-of-box bits, a 16-entry table turns them into the four map bytes of the two pairs; 8 map
 * bytes per non-aligned doubleword store. A half pair at either end and 1..3 trailing pairs are
 * done one pixel at a time. */
#ifndef OMNINAV_CLASS_MAP_UYVY_H
#define OMNINAV_CLASS_MAP_UYVY_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CLASS_MAP_MAX_SIDE 4096

int class_map_uyvy_cn(const uint8_t *uyvy, int stride, int x0, int y0, int w, int h, const uint8_t box[4],
                      uint8_t *mask, int mask_stride);
int class_map_uyvy(const uint8_t *uyvy, int stride, int x0, int y0, int w, int h, const uint8_t box[4],
                   uint8_t *mask, int mask_stride);

/* The shared argument check of both forms: 0 when valid, -1 otherwise. */
int class_map_uyvy_check(int x0, int y0, int w, int h, int mask_stride);

#ifdef __cplusplus
}
#endif

#endif
