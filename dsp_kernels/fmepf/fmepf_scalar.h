/* Once-per-call scalar helpers of the FMEPF kernels, shared by the natural-C and intrinsic forms
 * (plain C, no intrinsics: they run once per kernel call, not per sample, so both forms use
 * the same code and stay bit-exact).
 *
 * fmepf_rsqrt_q30(n)        = floor(2^30 / sqrt(n)) for n >= 1 (exact integer square root of
 *                             floor(2^60 / n)); 0 for n = 0. Max 2^30 (n = 1).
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

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

uint32_t fmepf_rsqrt_q30(uint32_t n);
uint32_t fmepf_recip_q63(uint32_t normalized);
int32_t fmepf_rho_q15(int32_t acc, uint32_t n);
void fmepf_normalize_q31(uint32_t *w_q31, int n, uint32_t sum);

static inline int32_t fmepf_rho_q15_scaled(int32_t acc, uint32_t rsqrt_q30)
{
  uint64_t scaled;
  if (acc <= 0) return 0;
  scaled = ((uint64_t)(uint32_t)acc * rsqrt_q30 + ((uint64_t)1 << 38)) >> 39;
  return scaled > 32767u ? 32767 : (int32_t)scaled;
}

#ifdef __cplusplus
}
#endif

#endif
