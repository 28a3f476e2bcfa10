/* The recognizer's class map, C64x+ intrinsics (bit-exact with class_map_uyvy_cn.c). */
#include "dsp_kernels/c6x/c6x_intrinsics.h"
#include "dsp_kernels/recognition/class_map_uyvy.h"

/* Map bytes of two pairs from their out-of-box bits o (bit 0 U0, 1 V0, 2 U1, 3 V1, the byte
 * order of _packl4): bytes 0, 1 are pair 0's pixels, 1 when bits 0 and 1 are clear; bytes 2, 3
 * pair 1's. */
static const uint32_t map_of_out_bits[16] = {
    0x01010101u, 0x01010000u, 0x01010000u, 0x01010000u, 0x00000101u, 0x00000000u, 0x00000000u, 0x00000000u,
    0x00000101u, 0x00000000u, 0x00000000u, 0x00000000u, 0x00000101u, 0x00000000u, 0x00000000u, 0x00000000u,
};

static inline uint8_t member(const uint8_t *pair, const uint8_t box[4])
{
  const unsigned u = pair[0], v = pair[2];
  return (uint8_t)(u >= box[0] && u <= box[1] && v >= box[2] && v <= box[3]);
}

int class_map_uyvy(const uint8_t *restrict uyvy, int stride, int x0, int y0, int w, int h,
                   const uint8_t box[4], uint8_t *restrict mask, int mask_stride)
{
  /* bounds in the byte order of _packl4 (U0 V0 U1 V1) */
  const unsigned lo = 0x00010001u * ((unsigned)box[0] | ((unsigned)box[2] << 8));
  const unsigned hi = 0x00010001u * ((unsigned)box[1] | ((unsigned)box[3] << 8));
  const int lead = x0 & 1;                  /* pixel x0 is the right half of its pair */
  const int pairs = (w - lead) >> 1;        /* whole pairs after it */
  const int quads = pairs >> 2;
  const int rest = w - lead - 8 * quads;    /* pixels after the last whole quad: 0..7 */
  int y, q, x;
  if (class_map_uyvy_check(x0, y0, w, h, mask_stride) != 0) return -1;
  for (y = 0; y < h; ++y) {
    const uint8_t *restrict row = uyvy + (long)(y0 + y) * stride;
    const uint8_t *restrict line = row + 2 * (x0 + lead); /* first whole pair */
    uint8_t *restrict out = mask + (long)y * mask_stride;
    if (lead) out[0] = member(row + 2 * (x0 - 1), box);
    OMNINAV_MUST_ITERATE(0, CLASS_MAP_MAX_SIDE / 8, 1)
    for (q = 0; q < quads; ++q) {
      const long long first = _mem8_const(line + 16 * q);
      const long long second = _mem8_const(line + 16 * q + 8);
      const unsigned uv01 = _packl4(_hill(first), _loll(first));
      const unsigned uv23 = _packl4(_hill(second), _loll(second));
      const unsigned out01 = _cmpgtu4(lo, uv01) | _cmpgtu4(uv01, hi);
      const unsigned out23 = _cmpgtu4(lo, uv23) | _cmpgtu4(uv23, hi);
      _mem8(out + lead + 8 * q) = _itoll(map_of_out_bits[out23], map_of_out_bits[out01]);
    }
    for (x = 0; x < rest; ++x) out[lead + 8 * quads + x] = member(line + 16 * quads + 4 * (x >> 1), box);
  }
  return 0;
}
