/* Particle weighting, natural C: the specification of particle_weights.c. */
#include "dsp_kernels/fmepf/particle_weights.h"

#include "dsp_kernels/fmepf/fmepf_scalar.h"
#include "dsp_kernels/fmepf/fmepf_tables.h"

static uint32_t likelihood_q15(int32_t t_q23)
{
  const int32_t i = t_q23 >> 17;                 /* 1/64 steps of t */
  const int32_t f = (t_q23 >> 2) & 0x7FFF;       /* 15-bit fraction of a step */
  int32_t lo, hi;
  if (i >= FMEPF_EXP_LUT_SIZE - 1) return 0;
  lo = fmepf_exp_neg_q15[i];
  hi = fmepf_exp_neg_q15[i + 1];
  return (uint32_t)(lo - (((lo - hi) * f + (1 << 14)) >> 15)); /* (lo - hi) * f < 2^24 */
}

int particle_weights_cn(const int16_t *rho_q15, int n, int k_q8, uint32_t *w_q31)
{
  int32_t rho_max = 0;
  uint32_t sum = 0;
  int i;
  if (n < 1 || n > PARTICLE_WEIGHTS_MAX_N || k_q8 < 0 || k_q8 > 32767) return -1;
  for (i = 0; i < n; ++i)
    if (rho_q15[i] > rho_max) rho_max = rho_q15[i];
  for (i = 0; i < n; ++i) {
    const int32_t rho = rho_q15[i] > 0 ? rho_q15[i] : 0;
    const uint32_t p = likelihood_q15((rho_max - rho) * k_q8);
    w_q31[i] = (uint32_t)(((uint64_t)w_q31[i] * p + (1u << 14)) >> 15);
    sum += w_q31[i];
  }
  fmepf_normalize_q31(w_q31, n, sum);
  return 0;
}
