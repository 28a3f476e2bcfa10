/* Resampling with exact fixed-point cumulative weights, C64x+ intrinsics: the same parents as
 * resample_q31_cn.c (its merge walk is the specification), computed by an O(n) counting walk
 * with no data-dependent branch, so that every loop software-pipelines.
 *
 * Notation (resample_q31.h): T = total weight, C_i = w_0 + ... + w_i, the boundary of particle i
 * B_i = C_i n 2^16 and the pointer P_j = (j 2^16 + u_j) T, both exact uint64. The walk's parent of
 * pointer j is the number of boundaries i <= n - 2 with B_i <= P_j (B is non-decreasing, so those
 * i are a prefix). P is strictly increasing in j when T > 0 (u_j < 2^16), so
 *   cnt_i = #{j : P_j < B_i}        (the pointers a boundary lies above: a prefix 0 .. cnt_i - 1)
 *   parent[j] = #{i <= n - 2 : cnt_i <= j} = max {i + 1 : cnt_i <= j} (0 if none)
 * The second line is a scatter and a running maximum: mark[cnt_i] = i + 1 in increasing i (a
 * later store to the same place wins, and its value is the larger), then parent[j] = the maximum
 * of mark[0..j]. The marks live in parent itself (cleared first; cnt_i = n marks nothing).
 *
 * Counting without a division: with q = floor(C_i n / T), every j < q has P_j < (j + 1) 2^16 T
 * <= B_i and every j > q has P_j >= (q + 1) 2^16 T > B_i, so cnt_i is q or q + 1. The kernel
 * estimates q from one reciprocal of the total (fmepf_recip_q63, once per call):
 *   S = T << z in [2^31, 2^32) (z = _lmbd(1, T)), recip = floor((2^63 - 1) / S),
 *   K = floor(n recip / 2^11) >= n 2^52 / S - 1.5 (n <= 1024),
 *   q_est = floor((C_i << z) K / 2^52): at most q and more than C_i n / T - 2^-19, so q - 1 or q;
 * and then counts the two candidate pointers exactly: cnt_i = q_est + [P_{q_est} < B_i] +
 * [P_{q_est+1} < B_i]. A pointer index past n - 1 needs no test of its own: P_n >= n 2^16 T >=
 * B_i for any u (C_i <= T), so it counts 0 with u clamped to index n - 1 (only the load needs the
 * clamp). Each comparison is the sign of the 64-bit difference P - B (both < 2^59), and
 * x = j 2^16 + u_j is one _pack2 (j <= 1025 < 2^16). T = 0 (every weight 0): every pointer is at
 * or past every boundary, parent n - 1 throughout, as the walk.
 * Checked bit for bit against resample_q31_cn.c on every committed vector and on seeded random
 * cases (ties P = B, zero weights, T near 2^32, n = 1 .. RESAMPLE_MAX_N) in
 * tests/dsp_kernels/resample_q31_test.cpp and firmware/vector_check. */
#include "dsp_kernels/c6x/c6x_intrinsics.h"
#include "dsp_kernels/fmepf/fmepf_scalar.h"
#include "dsp_kernels/fmepf/resample_q31.h"

/* 1 when the signed 64-bit difference p - b is negative (p < b for |p - b| < 2^63). */
static inline unsigned below(unsigned long long p, unsigned long long b)
{
  return (unsigned)_hill((long long)(p - b)) >> 31;
}

int resample_q31(const uint32_t *restrict w_q31, int n, const uint16_t *restrict u_q16, int u_stride,
                 uint16_t *restrict parent)
{
  unsigned long long total = 0;
  const unsigned scale = (unsigned)n << 16; /* < 2^27 */
  const unsigned last = (unsigned)n - 1u;
  unsigned t, z, k, c = 0, u_last;
  int i, j;
  if (n < 1 || n > RESAMPLE_MAX_N || (u_stride != 0 && u_stride != 1)) return -1;
  OMNINAV_NASSERT(((uintptr_t)w_q31 & 7u) == 0);
  for (i = 0; i + 1 < n; i += 2) {
    const long long pair = _amem8_const(w_q31 + i);
    total += (unsigned long long)_loll(pair) + _hill(pair);
  }
  if (n & 1) total += w_q31[n - 1];
  if (total > 0xFFFFFFFFu) return -1;
  t = (unsigned)total;
  if (t == 0) {
    for (j = 0; j < n; ++j) parent[j] = (uint16_t)last;
    return 0;
  }
  z = _lmbd(1u, t);
  k = (unsigned)((unsigned long long)_mpy32u((unsigned)n, fmepf_recip_q63(t << z)) >> 11);
  u_last = u_stride ? last : 0u; /* the last offset index: u_j (stratified) or u_0 (systematic) */

  /* Clear the marks four at a time (non-aligned doubleword stores), then the odd tail. */
  for (j = 0; j + 3 < n; j += 4) _mem8(parent + j) = 0;
  for (; j < n; ++j) parent[j] = 0;
  /* Boundaries 0 .. n - 2: count the pointers below each, mark where its copies end. */
  for (i = 0; i + 1 < n; ++i) {
    unsigned long long boundary;
    unsigned q0, q1, x0, x1, count;
    c += w_q31[i];
    boundary = (unsigned long long)_mpy32u(c, scale);
    q0 = _hill(_mpy32u(c << z, k)) >> 20;
    q1 = q0 + 1u;
    x0 = _pack2(q0, u_q16[_min2((int)q0, (int)u_last)]);
    x1 = _pack2(q1, u_q16[_min2((int)q1, (int)u_last)]);
    count = q0 + below((unsigned long long)_mpy32u(x0, t), boundary) +
            below((unsigned long long)_mpy32u(x1, t), boundary);
    if (count < (unsigned)n) parent[count] = (uint16_t)(i + 1);
  }
  /* parent[j] = the largest mark at or before j (marks <= 1023: _max2 on the low halves). */
  {
    int m = 0;
    for (j = 0; j < n; ++j) {
      m = _max2(m, (int)parent[j]);
      parent[j] = (uint16_t)m;
    }
  }
  return 0;
}
