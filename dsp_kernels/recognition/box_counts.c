/* The recognizer's summed-area table, C64x+ intrinsics (bit-exact with box_counts_cn.c for class
 * map bytes 0..63, box_counts.h). */
#include "dsp_kernels/c6x/c6x_intrinsics.h"
#include "dsp_kernels/recognition/box_counts.h"

int box_counts_rows(const uint8_t *restrict map, int map_stride, int w, int y_from, int y_to,
                    int32_t *restrict counts, int counts_stride)
{
  const int quads = w >> 2;
  int x, y, q;
  if (box_counts_rows_check(w, y_from, y_to, counts_stride) != 0) return -1;
  for (y = y_from; y < y_to; ++y) {
    const uint8_t *restrict row = map + (long)y * map_stride;
    const int32_t *restrict above = counts + (long)y * counts_stride + 1;
    int32_t *restrict here = counts + (long)(y + 1) * counts_stride + 1;
    int n = 0;
    here[-1] = 0;
    OMNINAV_MUST_ITERATE(0, BOX_COUNTS_MAX_W / 4, 1)
    for (q = 0; q < quads; ++q) {
      /* byte k of sums = bytes 0..k of the word added (each <= 4 * 63 < 256: no carry) */
      const unsigned sums = _mem4_const(row + 4 * q) * 0x01010101u;
      const long long a01 = _mem8_const(above + 4 * q), a23 = _mem8_const(above + 4 * q + 2);
      const int s0 = (int)_extu(sums, 24, 24), s1 = (int)_extu(sums, 16, 24);
      const int s2 = (int)_extu(sums, 8, 24), s3 = (int)_extu(sums, 0, 24);
      _mem8(here + 4 * q) = _itoll((unsigned)((int)_hill(a01) + n + s1), (unsigned)((int)_loll(a01) + n + s0));
      _mem8(here + 4 * q + 2) = _itoll((unsigned)((int)_hill(a23) + n + s3), (unsigned)((int)_loll(a23) + n + s2));
      n += s3;
    }
    for (x = 4 * quads; x < w; ++x) {
      n += row[x];
      here[x] = above[x] + n;
    }
  }
  return 0;
}
