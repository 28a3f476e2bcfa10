/* The recognizer's summed-area table, natural C: the specification of box_counts.c. */
#include "dsp_kernels/recognition/box_counts.h"

int box_counts_rows_check(int w, int y_from, int y_to, int counts_stride)
{
  if (w < 1 || w > BOX_COUNTS_MAX_W || y_from < 0 || y_to <= y_from) return -1;
  return counts_stride >= w + 1 ? 0 : -1;
}

int box_counts_rows_cn(const uint8_t *map, int map_stride, int w, int y_from, int y_to, int32_t *counts,
                       int counts_stride)
{
  int x, y;
  if (box_counts_rows_check(w, y_from, y_to, counts_stride) != 0) return -1;
  for (y = y_from; y < y_to; ++y) {
    const uint8_t *row = map + (long)y * map_stride;
    const int32_t *above = counts + (long)y * counts_stride;
    int32_t *here = counts + (long)(y + 1) * counts_stride;
    int32_t n = 0;
    here[0] = 0;
    for (x = 0; x < w; ++x) {
      n += row[x];
      here[x + 1] = above[x + 1] + n;
    }
  }
  return 0;
}
