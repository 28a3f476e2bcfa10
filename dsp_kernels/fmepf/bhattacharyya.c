/* Bhattacharyya coefficient, C64x+ intrinsics (bit-exact with bhattacharyya_cn.c): the counts of
 * 4 bins come in one _amem8 and the model's 4 weights in one non-aligned _mem8, _extu turns each
 * count into its (masked) table index, the square roots are paired with _pack2 and
 * multiplied-accumulated against the model pairs with _dotp2. Per 4 bins: 6 loads on the two .D
 * units (3 cycles, the loop's bound; cycle_model/cm_bhattacharyya_q15.c). */
#include "dsp_kernels/c6x/c6x_intrinsics.h"
#include "dsp_kernels/fmepf/bhattacharyya.h"
#include "dsp_kernels/fmepf/fmepf_scalar.h"
#include "dsp_kernels/fmepf/fmepf_tables.h"

int32_t bhattacharyya_q15(const uint16_t *restrict hist, const int16_t *restrict model_q15, int nbins, int total,
                          int32_t *acc)
{
  const int16_t *restrict root = fmepf_sqrt_count_q9;
  int32_t sum = 0;
  unsigned over = 0; /* OR of every count pair: a count >= 4096 sets a high nibble */
  int b;
  OMNINAV_NASSERT(((uintptr_t)hist & 7u) == 0);
  OMNINAV_NASSERT(((uintptr_t)model_q15 & 3u) == 0);
  OMNINAV_NASSERT((nbins & 3) == 0);
  OMNINAV_MUST_ITERATE(1, 1024, 1)
  for (b = 0; b < nbins; b += 4) {
    const long long counts = _amem8_const(hist + b);
    const long long model = _mem8_const(model_q15 + b); /* LDNDW: the model is only 4-byte aligned */
    const unsigned c10 = _loll(counts), c32 = _hill(counts);
    /* _extu keeps bits 0..11 / 16..27 of a count pair: the table index already masked in range */
    const unsigned roots10 = _pack2((unsigned)root[_extu(c10, 4u, 20u)], (unsigned)root[_extu(c10, 20u, 20u)]);
    const unsigned roots32 = _pack2((unsigned)root[_extu(c32, 4u, 20u)], (unsigned)root[_extu(c32, 20u, 20u)]);
    over |= c10 | c32; /* the high nibbles are tested once, after the loop */
    /* modulo 2^32 like the natural C form (bhattacharyya_cn.c): ADD wraps on the C64x+ */
    sum = (int32_t)((uint32_t)sum + (uint32_t)_dotp2((int)roots10, (int)_loll(model)));
    sum = (int32_t)((uint32_t)sum + (uint32_t)_dotp2((int)roots32, (int)_hill(model)));
  }
  if (over & 0xF000F000u) return -1; /* a count >= 4096 */
  if (acc) *acc = sum;
  return total > 0 ? fmepf_rho_q15(sum, (uint32_t)total) : 0;
}
