/* Bhattacharyya coefficient, C64x+ intrinsics (bit-exact with bhattacharyya_cn.c): the counts of
 * 4 bins come in one _amem8, their square roots from the table are paired with _pack2 and
 * multiplied-accumulated against the model pairs with _dotp2. */
#include "dsp_kernels/c6x/c6x_intrinsics.h"
#include "dsp_kernels/fmepf/bhattacharyya.h"
#include "dsp_kernels/fmepf/fmepf_scalar.h"
#include "dsp_kernels/fmepf/fmepf_tables.h"

int32_t bhattacharyya_q15(const uint16_t *restrict hist, const int16_t *restrict model_q15, int nbins, int total,
                          int32_t *acc)
{
  const int16_t *restrict root = fmepf_sqrt_count_q9;
  int32_t sum = 0;
  unsigned over = 0; /* any count >= 4096 sets bits here */
  int b;
  OMNINAV_NASSERT(((uintptr_t)hist & 7u) == 0);
  OMNINAV_NASSERT(((uintptr_t)model_q15 & 3u) == 0);
  OMNINAV_NASSERT((nbins & 3) == 0);
  OMNINAV_MUST_ITERATE(1, 1024, 1)
  for (b = 0; b < nbins; b += 4) {
    const long long counts = _amem8_const(hist + b);
    const unsigned c10 = _loll(counts), c32 = _hill(counts);
    const unsigned masked10 = c10 & 0x0FFF0FFFu, masked32 = c32 & 0x0FFF0FFFu; /* table-safe indices */
    const unsigned roots10 = _pack2((unsigned)root[masked10 >> 16], (unsigned)root[masked10 & 0xFFFFu]);
    const unsigned roots32 = _pack2((unsigned)root[masked32 >> 16], (unsigned)root[masked32 & 0xFFFFu]);
    over |= (c10 | c32) & 0xF000F000u;
    /* modulo 2^32 like the natural C form (bhattacharyya_cn.c): ADD wraps on the C64x+ */
    sum = (int32_t)((uint32_t)sum + (uint32_t)_dotp2((int)roots10, (int)_amem4_const(model_q15 + b)));
    sum = (int32_t)((uint32_t)sum + (uint32_t)_dotp2((int)roots32, (int)_amem4_const(model_q15 + b + 2)));
  }
  if (over) return -1;
  if (acc) *acc = sum;
  return total > 0 ? fmepf_rho_q15(sum, (uint32_t)total) : 0;
}
