/* UV histogram of a UYVY window, C64x+ intrinsics (bit-exact with hist_uv_uyvy_cn.c).
 *
 * Per 16 bytes (4 pairs U0 Y0 V0 Y1 | U1 Y2 V1 Y3 | ...): _packl4 gathers the U and V bytes of two
 * pairs into one word (V1 U1 V0 U0), _shru2 plus a byte mask truncates all four to bins, and
 * _dotpu4 against the byte weights (bins, 1) forms each bin index U * bins + V. Each pair adds 2
 * (two pixels) to its own sub-histogram; the last pass adds the four with _add2, 4 bins a step.
 *
 * Loop structure (the cycle model's plan, cycle_model/cm_hist_uv_uyvy.c): every loop runs over
 * ALL rows of the window, so the pipeline fills once per call, not once per row (the tracker's
 * 30-pixel rows are only 3 steps of 4 pairs). The row change is a predicated pointer jump: a
 * countdown of the steps left in the row, and when it reaches 0 the pointer jumps to the next
 * row and the countdown restarts. The 4-pair steps of every row form one loop, the 0..3 tail
 * pairs of every row another, each half pair at the window's edges a third. The tail and half
 * loops send the k-th pair to sub-histogram k mod 4, so a store feeds a load of the same
 * sub-histogram 4 iterations later at the earliest (recurrence 7 / 4 -> 2 cycles). Which
 * sub-histogram gets a pair does not change the sum: bit-exact by construction. */
#include "dsp_kernels/c6x/c6x_intrinsics.h"
#include "dsp_kernels/fmepf/hist_uv_uyvy.h"

/* Bin of the pair whose U byte is at p: (U >> shift) * bins + (V >> shift). */
OMNINAV_ALWAYS_INLINE unsigned pair_bin(const uint8_t *restrict p, unsigned shift, unsigned weights_pair)
{
  return _dotpu4(_shru2(_mem4_const(p) & 0x00FF00FFu, shift), weights_pair);
}

/* One pair per row over h rows from `first` (rows `stride` bytes apart), adding `count` to
 * its bin in sub-histogram (row index mod 4); `log2_nbins` places the four tables. */
static void column_of_pairs(const uint8_t *restrict first, int stride, int h, unsigned shift, unsigned weights_pair,
                            unsigned log2_nbins, unsigned count, uint16_t *restrict scratch)
{
  int k;
  for (k = 0; k < h; ++k, first += stride)
    scratch[((unsigned)(k & 3) << log2_nbins) + pair_bin(first, shift, weights_pair)] += count;
}

int hist_uv_uyvy(const uint8_t *restrict uyvy, int stride, int x0, int y0, int w, int h, int bin_shift,
                 uint16_t *restrict hist, uint16_t *restrict scratch)
{
  const unsigned shift = (unsigned)bin_shift;
  const unsigned bins = 256u >> shift;
  const int nbins = (int)(bins * bins);
  const unsigned log2_nbins = 16u - 2u * shift;
  const unsigned byte_mask = 0x01010101u * (0xFFu >> shift);
  const unsigned weights_01 = (1u << 8) | bins;          /* bytes 0, 1 of V1 U1 V0 U0: U0 * bins + V0 */
  const unsigned weights_23 = (1u << 24) | (bins << 16); /* bytes 2, 3: U1 * bins + V1 */
  const unsigned weights_pair = (1u << 16) | bins;       /* U, V in the halves of (pair & 0x00FF00FF) */
  uint16_t *restrict sub0 = scratch;
  uint16_t *restrict sub1 = scratch + nbins;
  uint16_t *restrict sub2 = scratch + 2 * nbins;
  uint16_t *restrict sub3 = scratch + 3 * nbins;
  const int first_even = (x0 + 1) & ~1;       /* first pixel that starts a whole pair */
  const int end = x0 + w;                     /* one past the last pixel */
  const int pairs = end > first_even ? (end - first_even) >> 1 : 0;
  const int quads = pairs >> 2, tail = pairs & 3;
  const int lead_half = (x0 & 1) && w >= 1;   /* pixel x0 is the right half of its pair */
  const int trail_half = (end - first_even) > 0 && ((end - first_even) & 1); /* last pixel alone */
  const uint8_t *restrict top = uyvy + (long)y0 * stride; /* row y0 */
  int i;

  if (hist_uv_uyvy_check(x0, y0, w, h, bin_shift) != 0) return -1;
  OMNINAV_NASSERT(((uintptr_t)hist & 7u) == 0);
  OMNINAV_NASSERT(((uintptr_t)scratch & 7u) == 0);

  OMNINAV_MUST_ITERATE(8, 2048, 8) /* 4 * B counts, two stores of 4 a step (both .D units) */
  for (i = 0; i < 4 * nbins; i += 8) {
    _amem8(scratch + i) = 0;
    _amem8(scratch + i + 4) = 0;
  }

  if (quads > 0) { /* the 4-pair steps of every row: h * quads iterations */
    const uint8_t *restrict line = top + 2 * first_even;
    const long row_jump = (long)stride - 16L * (quads - 1); /* last step of a row -> first of the next */
    const int steps = h * quads;
    int left = quads, s;
    for (s = 0; s < steps; ++s) {
      const long long first = _mem8_const(line);
      const long long second = _mem8_const(line + 8);
      const unsigned uv01 = _shru2(_packl4(_hill(first), _loll(first)), shift) & byte_mask;
      const unsigned uv23 = _shru2(_packl4(_hill(second), _loll(second)), shift) & byte_mask;
      sub0[_dotpu4(uv01, weights_01)] += 2;
      sub1[_dotpu4(uv01, weights_23)] += 2;
      sub2[_dotpu4(uv23, weights_01)] += 2;
      sub3[_dotpu4(uv23, weights_23)] += 2;
      --left; /* predicated on the countdown: the row change */
      line += left == 0 ? row_jump : 16;
      left = left == 0 ? quads : left;
    }
  }

  if (tail > 0) { /* the 1..3 pairs after the last step of every row: h * tail iterations */
    const uint8_t *restrict pair = top + 2 * first_even + 16 * quads;
    const long row_jump = (long)stride - 4L * (tail - 1);
    const int trips = h * tail;
    int left = tail, k;
    for (k = 0; k < trips; ++k) {
      scratch[((unsigned)(k & 3) << log2_nbins) + pair_bin(pair, shift, weights_pair)] += 2;
      --left;
      pair += left == 0 ? row_jump : 4;
      left = left == 0 ? tail : left;
    }
  }

  /* The half pairs at the window's edges: one pixel (count 1) per row. */
  if (lead_half) column_of_pairs(top + 2 * (x0 - 1), stride, h, shift, weights_pair, log2_nbins, 1u, scratch);
  if (trail_half) column_of_pairs(top + 2 * first_even + 4 * pairs, stride, h, shift, weights_pair, log2_nbins, 1u, scratch);

  OMNINAV_MUST_ITERATE(4, 1024, 4) /* B / 4 steps */
  for (i = 0; i < nbins; i += 4) {
    const long long a = _amem8_const(sub0 + i), b = _amem8_const(sub1 + i);
    const long long c = _amem8_const(sub2 + i), d = _amem8_const(sub3 + i);
    const unsigned lo = (unsigned)_add2(_add2((int)_loll(a), (int)_loll(b)), _add2((int)_loll(c), (int)_loll(d)));
    const unsigned hi = (unsigned)_add2(_add2((int)_hill(a), (int)_hill(b)), _add2((int)_hill(c), (int)_hill(d)));
    _amem8(hist + i) = _itoll(hi, lo);
  }
  return 0;
}
