/* Bhattacharyya coefficient, natural C: the specification of bhattacharyya.c. */
#include "dsp_kernels/fmepf/bhattacharyya.h"

#include "dsp_kernels/fmepf/fmepf_scalar.h"
#include "dsp_kernels/fmepf/fmepf_tables.h"

int32_t bhattacharyya_q15_cn(const uint16_t *hist, const int16_t *model_q15, int nbins, int total, int32_t *acc)
{
  int32_t sum = 0;
  int b;
  for (b = 0; b < nbins; ++b) {
    if (hist[b] >= FMEPF_SQRT_LUT_SIZE) return -1;
    /* Modulo 2^32, as the C64x+ ADD wraps: defined here (unsigned) where a signed += overflows
     * (UB, found by UBSan on vector_check's roi_match cases) once a window passes ~16384 pixels. */
    sum = (int32_t)((uint32_t)sum + (uint32_t)((int32_t)fmepf_sqrt_count_q9[hist[b]] * model_q15[b]));
  }
  if (acc) *acc = sum;
  return total > 0 ? fmepf_rho_q15(sum, (uint32_t)total) : 0;
}
