/* The recognizer's class map, natural C: the specification of class_map_uyvy.c. */
#include "dsp_kernels/recognition/class_map_uyvy.h"

int class_map_uyvy_check(int x0, int y0, int w, int h, int mask_stride)
{
  if (x0 < 0 || y0 < 0 || w < 1 || h < 1 || w > CLASS_MAP_MAX_SIDE || h > CLASS_MAP_MAX_SIDE) return -1;
  return mask_stride >= w ? 0 : -1;
}

int class_map_uyvy_cn(const uint8_t *uyvy, int stride, int x0, int y0, int w, int h, const uint8_t box[4],
                      uint8_t *mask, int mask_stride)
{
  int x, y;
  if (class_map_uyvy_check(x0, y0, w, h, mask_stride) != 0) return -1;
  for (y = 0; y < h; ++y) {
    const uint8_t *row = uyvy + (long)(y0 + y) * stride;
    uint8_t *out = mask + (long)y * mask_stride;
    for (x = 0; x < w; ++x) {
      const uint8_t *pair = row + 4 * ((x0 + x) >> 1);
      const int u = pair[0], v = pair[2];
      out[x] = (uint8_t)(u >= box[0] && u <= box[1] && v >= box[2] && v <= box[3]);
    }
  }
  return 0;
}
