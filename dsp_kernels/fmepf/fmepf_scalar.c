/* Once-per-call scalar helpers of the FMEPF kernels (fmepf_scalar.h). */
#include "dsp_kernels/fmepf/fmepf_scalar.h"

/* floor((2^63 - 1) / s) without a division (the C64x+ has no divider; TI's run-time 64-bit
 * division costs ~150 cycles): a linear first guess, three Newton steps for 2^63 / s, one
 * correction by the remainder. Every product is 32 x 32 -> 64 bits (MPY32U).
 *   q0 = 2^31 (48/17 - 32/17 s / 2^32): the minimax line through 1/x on [1/2, 1), relative error
 *        at most 1/17 on either side; q0 < 2^32.
 *   q1 = floor(q0 * floor((2^64 - q0 s) / 2^32) / 2^31): Newton's q (2 - q s / 2^63) with the
 *        factor taken positive, so q0 may be on either side; relative error < 2^-8, and from
 *        here on every truncation is a floor, so q <= 2^63 / s and e = 2^63 - q s >= 0.
 *   q2 = q1 + floor(q1 floor(e / 2^23) / 2^40)   (e < 2^55: e / 2^23 fits 32 bits)
 *   q3 = q2 + floor(q2 floor(e / 2^15) / 2^48)   (e < 2^47), q3 within 1 of the answer from below
 *   r  = 2^63 - 1 - q3 s; q3 + 1 if r >= s.
 * Checked against the division for every s in [2^31, 2^32) (tests/dsp_kernels/fmepf_scalar_test.cpp
 * samples them; one exhaustive run found a correction needed for 213 991 388 of the 2^31 values,
 * never two). */
uint32_t fmepf_recip_q63(uint32_t normalized)
{
  const uint64_t two63 = (uint64_t)1 << 63;
  const uint64_t s = normalized;
  uint64_t q, e;
  q = (((uint64_t)1 << 32) + 1768339795u) - ((s * 4042322160u) >> 32); /* 2^31 * 48/17, 2^32 * 16/17 */
  q = (q * (uint32_t)(((uint64_t)0 - q * s) >> 32)) >> 31;
  e = two63 - q * s;
  q += (q * (uint32_t)(e >> 23)) >> 40;
  e = two63 - q * s;
  q += (q * (uint32_t)(e >> 15)) >> 48;
  if ((two63 - 1) - q * s >= s) q += 1;
  return (uint32_t)q;
}

static unsigned leading_zeros(uint32_t x)
{
  unsigned n = 0;
  while (n < 32 && !(x & (0x80000000u >> n))) ++n;
  return n;
}

void fmepf_normalize_q31(uint32_t *w_q31, int n, uint32_t sum)
{
  uint32_t r;
  unsigned z;
  int i;
  if (sum == 0) {
    for (i = 0; i < n; ++i) w_q31[i] = 0x80000000u / (uint32_t)n;
    return;
  }
  z = leading_zeros(sum);
  r = fmepf_recip_q63(sum << z);
  for (i = 0; i < n; ++i)
    w_q31[i] = (uint32_t)(((uint64_t)w_q31[i] * r + ((uint64_t)1 << (31 - z))) >> (32 - z));
}
