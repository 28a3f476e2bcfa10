/* ROI feature matching (FMEPF Step 4, paper sec. 3.2): the target window slid over every position
 * of a search region; the position of the highest Bhattacharyya coefficient wins. Same definition
 * as the float reference (algo/tracking/fmepf_kernels.hpp, roi_match): positions
 * (roi_w - win_w + 1) x (roi_h - win_h + 1), raster order, ties to the first.
 *
 * Incremental histograms: the first window of each row of positions comes from the previous
 * row's first window by one pixel row out and one in; along a row one column goes out and one
 * comes in per step, and the dot product acc (bhattacharyya.h) is updated bin by bin:
 *   acc += (S[c - 1] - S[c]) m_b for a pixel leaving bin b, (S[c + 1] - S[c]) m_b for one entering.
 * acc is an exact integer, so the update never drifts and the natural form (which recomputes the
 * whole dot product at every position) gives the same acc, the same best position, the same score.
 *
 * Normalisation once per call: rho_q15 of a position is round(acc * R / 2^39), clamped to
 * [0, 32767], with R = floor(2^30 / sqrt(win_w * win_h)) in UQ2.30 (fmepf_scalar.h). R depends on
 * the window area only, so both forms compute it once per call (fmepf_rsqrt_q30: a table seed
 * and two Newton steps, division-free) and each position does the multiply, the rounding
 * add, the shift and the clamp (fmepf_rho_q15_scaled). This is the very arithmetic of
 * fmepf_rho_q15(acc, area), so the score map and best->rho_q15 are bit-identical to computing it
 * per position (the committed vectors/ check this).
 *
 * Inputs
 *   uyvy, stride   the frame (hist_uv_uyvy.h conventions)
 *   roi_x0, roi_y0 top-left pixel of the search region, >= 0; roi_w >= win_w, roi_h >= win_h
 *   win_w, win_h   window, >= 1 each, win_w * win_h <= 4095 (the square-root table)
 *   bin_shift      2..6 as hist_uv_uyvy
 *   model_q15      bhattacharyya.h; 4-byte aligned
 *   score_map      optional (NULL: none): rho_q15 of every position, row-major
 *   scratch        6 * B uint16, 8-byte aligned (running histograms + the first window's sub-histograms)
 * Output: best->x0, y0 (frame pixels), best->rho_q15, best->acc.
 * Returns 0, or -1 (nothing written) for arguments outside these restrictions. */
#ifndef OMNINAV_ROI_MATCH_H
#define OMNINAV_ROI_MATCH_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ROI_MATCH_MAX_WINDOW_PIXELS 4095

typedef struct roi_match_result {
  int32_t x0, y0;   /* top-left of the best window, frame pixels */
  int32_t rho_q15;  /* its Bhattacharyya coefficient, Q15 */
  int32_t acc;      /* its exact dot product (bhattacharyya.h) */
} roi_match_result;

int roi_match_cn(const uint8_t *uyvy, int stride, int roi_x0, int roi_y0, int roi_w, int roi_h, int win_w,
                 int win_h, int bin_shift, const int16_t *model_q15, int16_t *score_map, roi_match_result *best,
                 uint16_t *scratch);
int roi_match(const uint8_t *uyvy, int stride, int roi_x0, int roi_y0, int roi_w, int roi_h, int win_w,
              int win_h, int bin_shift, const int16_t *model_q15, int16_t *score_map, roi_match_result *best,
              uint16_t *scratch);

/* Both forms' bookkeeping of one position: the score map entry and the first strict maximum
 * (ties keep the earlier position in raster order). */
static inline void roi_match_record(roi_match_result *best, int16_t *score_map, int index, int x0, int y0,
                                    int32_t acc, int32_t rho_q15)
{
  if (score_map) score_map[index] = (int16_t)rho_q15;
  if (acc > best->acc) {
    best->x0 = x0;
    best->y0 = y0;
    best->acc = acc;
    best->rho_q15 = rho_q15;
  }
}

/* The shared argument check of both forms: 0 when valid. */
int roi_match_check(int roi_x0, int roi_y0, int roi_w, int roi_h, int win_w, int win_h, int bin_shift);

#ifdef __cplusplus
}
#endif

#endif
