/* Once-per-call scalar helpers of the FMEPF kernels, shared by the natural-C and intrinsic forms
 * (plain C, no intrinsics: they run once per kernel call, not per sample, so both forms use
 * the same code and stay bit-exact).
 *
 * fmepf_rsqrt_q30(n)        = floor(2^30 / sqrt(n)) for n >= 1 (exact integer square root of
 *                             floor(2^60 / n)); 0 for n = 0. Max 2^30 (n = 1). Division-free
 *                             (a table seed and two Newton steps, below), inline.
 * fmepf_recip_q63(s)        = floor((2^63 - 1) / s) for a normalized s in [2^31, 2^32): the
 *                             reciprocal used for weight normalization, in [2^31 - 1, 2^32).
 * fmepf_rho_q15(acc, n)     = round(acc / (sqrt(n) * 2^9)), clamped to [0, 32767]: turns the
 *                             Bhattacharyya dot product acc (Q24 of sqrt(n) * rho: UQ6.9 square
 *                             roots of counts times Q15 model weights) into rho in Q15.
 *                             Equal to fmepf_rho_q15_scaled(acc, fmepf_rsqrt_q30(n)) for n >= 1.
 * fmepf_rho_q15_scaled(acc, r) = round(acc * r / 2^39), clamped to [0, 32767], 0 for acc <= 0:
 *                             the per-position half of fmepf_rho_q15, for callers whose n is fixed
 *                             per call (roi_match): r = fmepf_rsqrt_q30(n) in UQ2.30 is computed
 *                             once, and each position costs one 32x32 -> 64 multiply, a rounding
 *                             add, a shift and the clamp, no division or square root. acc < 2^31
 *                             and r <= 2^30: the product fits 61 bits; + 2^38 rounds the >> 39
 *                             half up (to nearest); the clamp saturates at 32767.
 * fmepf_normalize_q31(w, n, S) = the weights' normalization to a Q31 sum, natural C, for the
 *                             weighting kernels' sum S = w_0 + ... + w_{n-1}: S = 0 gives the
 *                             uniform floor(2^31 / n); otherwise with z = leading zeros of S and
 *                             r = fmepf_recip_q63(S << z), w_i = (w_i r + 2^(31 - z)) >> (32 - z),
 *                             i.e. round(w_i 2^31 / S) to nearest, half up (the uint64 product
 *                             w_i r < 2^64 since w_i <= S). particle_weights_cn.c and
 *                             distance_weights_cn.c share it; particle_weights.c is its intrinsic
 *                             form (_lmbd, _mpy32u pairs), bit-exact.
 */
#ifndef OMNINAV_FMEPF_SCALAR_H
#define OMNINAV_FMEPF_SCALAR_H

#include "dsp_kernels/fmepf/fmepf_tables.h"

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

uint32_t fmepf_recip_q63(uint32_t normalized);
void fmepf_normalize_q31(uint32_t *w_q31, int n, uint32_t sum);

static inline int32_t fmepf_rho_q15_scaled(int32_t acc, uint32_t rsqrt_q30)
{
  uint64_t scaled;
  if (acc <= 0) return 0;
  scaled = ((uint64_t)(uint32_t)acc * rsqrt_q30 + ((uint64_t)1 << 38)) >> 39;
  return scaled > 32767u ? 32767 : (int32_t)scaled;
}

/* floor(2^30 / sqrt(n)) without a division or a bit-serial square root: the largest r with
 * r^2 n <= 2^60.
 *   m  = n << 2j in [2^30, 2^32) (j = 0..15 by a 4-step binary search: an even shift, so
 *        sqrt(n) = sqrt(m) / 2^j); x = m / 2^32 in [1/4, 1); the answer is 2^(14 + j) / sqrt(x).
 *   y1 = a_t - floor(b_t m / 2^32), t = m >> 24: one Newton step y0 (3 - x y0^2) / 2 of 1 / sqrt(x)
 *        from the seed y0 of x's interval (fmepf_rsqrt_newton_q30, |y0 sqrt(x) - 1| <= 2^-8),
 *        in Q30; relative error about 1.5 * 2^-16, from below.
 *   r0 = y1 >> (16 - j), the answer's scale.
 *   r1 = r0 + floor(r0 floor(e / 2^17) / 2^44), e = 2^60 - r0^2 n exact in int64 (|e| < 2^47.1
 *        measured over every n, so e / 2^17 fits int32): the second Newton step on the exact
 *        residual (r0 (3 - n r0^2 / 2^60) / 2); it lands on the answer or one below.
 *   r  = r1 + [(r1 + 1)^2 n <= 2^60]: one candidate test. The products are taken modulo 2^64:
 *        (r1 + 1)^2 n < 2^61 for every n, so they are exact.
 * Checked against the defining inequality r^2 n <= 2^60 < (r + 1)^2 n for EVERY n in [1, 2^32)
 * (one exhaustive run: r1 needed the +1 for 256 220 of the 2^32 - 1 values, never two);
 * tests/dsp_kernels/fmepf_tables_test.cpp samples them. Products: r0 n (32 x 32 -> 64, < 2^47),
 * times r0 (the low 64 bits of 64 x 32). Bit-identical to the bit-serial floor(sqrt(2^60 / n))
 * it replaced (same definition). */
static inline uint32_t fmepf_rsqrt_q30(uint32_t n)
{
  uint32_t m = n, j = 0, t, y1, r0, r1;
  uint64_t next;
  int64_t e;
  if (n == 0) return 0;
  if (m < (1u << 16)) m <<= 16, j += 8;
  if (m < (1u << 24)) m <<= 8, j += 4;
  if (m < (1u << 28)) m <<= 4, j += 2;
  if (m < (1u << 30)) m <<= 2, j += 1;
  t = (m >> 24) - 64u;
  y1 = fmepf_rsqrt_newton_q30[2u * t] - (uint32_t)(((uint64_t)fmepf_rsqrt_newton_q30[2u * t + 1u] * m) >> 32);
  r0 = y1 >> (16u - j);
  e = (int64_t)(((uint64_t)1 << 60) - (uint64_t)r0 * n * r0);
  /* arithmetic shifts of a negative e and product: floor, as the C64x+ SHR (C99 leaves >> of a
   * negative value implementation-defined; GCC, clang and TI's cl6x shift arithmetically) */
  r1 = r0 + (uint32_t)(int32_t)(((int64_t)r0 * (int32_t)(e >> 17)) >> 44);
  next = (uint64_t)(r1 + 1u) * n * (r1 + 1u);
  return r1 + (next <= ((uint64_t)1 << 60) ? 1u : 0u);
}

static inline int32_t fmepf_rho_q15(int32_t acc, uint32_t n)
{
  if (acc <= 0 || n == 0) return 0;
  return fmepf_rho_q15_scaled(acc, fmepf_rsqrt_q30(n));
}

#ifdef __cplusplus
}
#endif

#endif
