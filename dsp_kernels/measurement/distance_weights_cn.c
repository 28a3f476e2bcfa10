/* FMEPF Step 4d weights, natural C (distance_weights.h). */
#include "dsp_kernels/measurement/distance_weights.h"

#include "dsp_kernels/fmepf/fmepf_scalar.h"
#include "dsp_kernels/fmepf/fmepf_tables.h"

/* exp(-t) in Q15 for t in Q20 >= 0 (table steps of 1/64 = 2^14 in Q20). */
static uint32_t likelihood_q15(uint64_t t_q20)
{
  uint32_t i, f;
  int32_t lo, hi;
  if (t_q20 >= ((uint64_t)(FMEPF_EXP_LUT_SIZE - 1) << 14)) return 0;
  i = (uint32_t)(t_q20 >> 14);
  f = (uint32_t)(((t_q20 & 0x3FFFu) << 1)); /* 15-bit fraction of a step (exact: 14 bits << 1) */
  lo = fmepf_exp_neg_q15[i];
  hi = fmepf_exp_neg_q15[i + 1];
  return (uint32_t)(lo - (((lo - hi) * (int32_t)f + (1 << 14)) >> 15)); /* (lo - hi) * f < 2^24 */
}

int distance_weights_cn(const int32_t *d2_q8, int n, uint32_t k_q12, uint32_t *w_q31)
{
  int32_t d2_min = 0x7FFFFFFF;
  uint32_t sum = 0;
  int i;
  if (n < 1 || n > DISTANCE_WEIGHTS_MAX_N || k_q12 > 65535u) return -1;
  for (i = 0; i < n; ++i) {
    const int32_t d2 = d2_q8[i] > 0 ? d2_q8[i] : 0;
    if (d2 < d2_min) d2_min = d2;
  }
  for (i = 0; i < n; ++i) {
    const int32_t d2 = d2_q8[i] > 0 ? d2_q8[i] : 0;
    const uint32_t p = likelihood_q15((uint64_t)(uint32_t)(d2 - d2_min) * k_q12);
    w_q31[i] = (uint32_t)(((uint64_t)w_q31[i] * p + (1u << 14)) >> 15);
    sum += w_q31[i];
  }
  fmepf_normalize_q31(w_q31, n, sum);
  return 0;
}
